use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(model = "robots/no_such_robot.yaml")]
struct Arm;

fn main() {}
