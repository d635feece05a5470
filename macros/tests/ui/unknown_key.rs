use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(modle = "robot.yaml")]
struct Arm;

fn main() {}
