use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(model = "../../../../macros/tests/ui/bad_model.yaml")]
struct Arm;

fn main() {}
