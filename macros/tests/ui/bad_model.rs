use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(model = "robots/bad_model.yaml")]
struct Arm;

fn main() {}
