use symdyn_macros::Dynamics;

#[derive(Dynamics)]
struct Arm;

fn main() {}
