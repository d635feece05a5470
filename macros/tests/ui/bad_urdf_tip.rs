use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(model = "robots/puma560.urdf", tip = "no_such_link")]
struct Arm;

fn main() {}
