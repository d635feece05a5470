#![deny(warnings)]

use symdyn_macros::Dynamics;

#[derive(Dynamics)]
#[dynamics(model = "robots/planar2.yaml")]
struct Arm;

fn main() {
    use symdyn_runtime::{Parameterised, WithParameters};
    let q = [0.1, 0.2];
    let g = Arm::gravity(&q);
    let t = <Arm as symdyn_runtime::Dynamics<2>>::torque(&Arm, &q, &[0.0; 2], &[0.0; 2]);
    assert_eq!(Arm::DOF, 2);
    assert!((g[0] - t[0]).abs() < 1e-12);
    let _ = (Arm::inertia(&q), Arm::coriolis(&q, &q), Arm::jacobian0(&q), Arm::fkine(&q));
    let p = <Arm as Parameterised<2, { Arm::BASE_COUNT }>>::BASE_VALUES;
    let w = Arm.torque_with(&p, &q, &[0.0; 2], &[0.0; 2]);
    assert!((w[0] - t[0]).abs() < 1e-9);
    let identified = WithParameters::new(Arm, p);
    let _ = symdyn_runtime::Dynamics::gravity(&identified, &q);
}
