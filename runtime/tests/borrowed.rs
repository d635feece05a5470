//! `&D` as a model: each method of every model trait is `D`'s own, the provided ones
//! included (they are exact, so a borrow that fell back to them would only be slower, but
//! it would change these marker values).

use symdyn_runtime::{
    Derivatives, Dynamics, ForwardDerivatives, Frames, Kinematics, Parameterised, ReferenceFrame,
    TorqueDerivatives,
};

/// Every method overridden to return its own marker value.
struct Marked;

type M1 = [[f64; 1]; 1];

impl Dynamics<1> for Marked {
    fn torque(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [1.0]
    }
    fn gravity(&self, _: &[f64; 1]) -> [f64; 1] {
        [2.0]
    }
    fn inertia(&self, _: &[f64; 1]) -> M1 {
        [[3.0]]
    }
    fn coriolis(&self, _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [4.0]
    }
    fn forward_dynamics(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [7.0]
    }
    fn inverse_inertia(&self, _: &[f64; 1]) -> M1 {
        [[8.0]]
    }
    fn inverse_dynamics(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [15.0]
    }
    fn inertia_times(&self, _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [16.0]
    }
    fn kinetic_energy(&self, _: &[f64; 1], _: &[f64; 1]) -> f64 {
        17.0
    }
    fn bias(&self, _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [18.0]
    }
}

impl Kinematics<1> for Marked {
    fn jacobian0(&self, _: &[f64; 1]) -> [[f64; 1]; 6] {
        [[5.0]; 6]
    }
    fn fkine(&self, _: &[f64; 1]) -> [[f64; 4]; 4] {
        [[6.0; 4]; 4]
    }
}

impl Frames<1> for Marked {
    fn frame_count(&self) -> usize {
        24
    }
    fn frame_name(&self, _: usize) -> Option<&str> {
        Some("25")
    }
    fn frame_index(&self, _: &str) -> Option<usize> {
        Some(26)
    }
    fn frame_pose(&self, _: usize, _: &[f64; 1]) -> [[f64; 4]; 4] {
        [[27.0; 4]; 4]
    }
    fn frame_jacobian(&self, _: usize, _: &[f64; 1], _: ReferenceFrame) -> [[f64; 1]; 6] {
        [[28.0]; 6]
    }
    fn frame_jdot_qd(&self, _: usize, _: &[f64; 1], _: &[f64; 1], _: ReferenceFrame) -> [f64; 6] {
        [29.0; 6]
    }
}

impl Derivatives<1> for Marked {
    fn torque_derivatives(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> TorqueDerivatives<1> {
        TorqueDerivatives { dq: [[9.0]], dqd: [[10.0]] }
    }
    fn coriolis_matrix(&self, _: &[f64; 1], _: &[f64; 1]) -> M1 {
        [[11.0]]
    }
    fn forward_derivatives(
        &self,
        _: &[f64; 1],
        _: &[f64; 1],
        _: &[f64; 1],
    ) -> ForwardDerivatives<1> {
        ForwardDerivatives { dq: [[12.0]], dqd: [[13.0]], inverse_inertia: [[14.0]] }
    }
}

impl Parameterised<1, 1> for Marked {
    const BASE_VALUES: [f64; 1] = [19.0];
    const BASE_IS_FRICTION: [bool; 1] = [true];
    fn torque_with(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [20.0]
    }
    fn torque_with_derivatives(
        &self,
        _: &[f64; 1],
        _: &[f64; 1],
        _: &[f64; 1],
        _: &[f64; 1],
    ) -> TorqueDerivatives<1> {
        TorqueDerivatives { dq: [[21.0]], dqd: [[22.0]] }
    }
    fn regressor(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [[f64; 1]; 1] {
        [[23.0]]
    }
}

/// Every method of `m`, in the order of their markers.
fn all<D: Derivatives<1> + Kinematics<1> + Frames<1> + Parameterised<1, 1>>(m: D) -> Vec<f64> {
    let x = [0.5];
    let t = m.torque_derivatives(&x, &x, &x);
    let f = m.forward_derivatives(&x, &x, &x);
    let w = m.torque_with_derivatives(&x, &x, &x, &x);
    vec![
        m.torque(&x, &x, &x)[0],
        m.gravity(&x)[0],
        m.inertia(&x)[0][0],
        m.coriolis(&x, &x)[0],
        m.jacobian0(&x)[0][0],
        m.fkine(&x)[0][0],
        m.forward_dynamics(&x, &x, &x)[0],
        m.inverse_inertia(&x)[0][0],
        t.dq[0][0],
        t.dqd[0][0],
        m.coriolis_matrix(&x, &x)[0][0],
        f.dq[0][0],
        f.dqd[0][0],
        f.inverse_inertia[0][0],
        m.inverse_dynamics(&x, &x, &x)[0],
        m.inertia_times(&x, &x)[0],
        m.kinetic_energy(&x, &x),
        m.bias(&x, &x)[0],
        D::BASE_VALUES[0],
        m.torque_with(&x, &x, &x, &x)[0],
        w.dq[0][0],
        w.dqd[0][0],
        m.regressor(&x, &x, &x)[0][0],
        m.frame_count() as f64,
        m.frame_name(0).and_then(|n| n.parse().ok()).unwrap_or(0.0),
        m.frame_index("any").unwrap_or(0) as f64,
        m.frame_pose(0, &x)[0][0],
        m.frame_jacobian(0, &x, ReferenceFrame::World)[0][0],
        m.frame_jdot_qd(0, &x, &x, ReferenceFrame::Local)[0],
    ]
}

#[test]
fn a_borrowed_model_is_the_model_itself_in_every_method() {
    let want: Vec<f64> = (1..=29).map(f64::from).collect();
    assert_eq!(all(Marked), want);
    assert_eq!(all(&Marked), want);
    assert_eq!(<&Marked as Parameterised<1, 1>>::BASE_IS_FRICTION, [true]);
}
