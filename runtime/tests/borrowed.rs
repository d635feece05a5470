//! `&D` as a model: each method is `D`'s own, the overridden defaults included (a borrow
//! that fell back to the trait's finite-difference defaults would change the numbers).

use symdyn_runtime::Dynamics;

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
    fn jacobian0(&self, _: &[f64; 1]) -> [[f64; 1]; 6] {
        [[5.0]; 6]
    }
    fn fkine(&self, _: &[f64; 1]) -> [[f64; 4]; 4] {
        [[6.0; 4]; 4]
    }
    fn forward_dynamics(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> [f64; 1] {
        [7.0]
    }
    fn inverse_inertia(&self, _: &[f64; 1]) -> M1 {
        [[8.0]]
    }
    fn torque_derivatives(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> (M1, M1) {
        ([[9.0]], [[10.0]])
    }
    fn coriolis_matrix(&self, _: &[f64; 1], _: &[f64; 1]) -> M1 {
        [[11.0]]
    }
    fn forward_derivatives(&self, _: &[f64; 1], _: &[f64; 1], _: &[f64; 1]) -> (M1, M1, M1) {
        ([[12.0]], [[13.0]], [[14.0]])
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
}

/// Every method of `m`, in the order of their markers.
fn all<D: Dynamics<1>>(m: D) -> Vec<f64> {
    let x = [0.5];
    let (a, b) = m.torque_derivatives(&x, &x, &x);
    let (c, d, e) = m.forward_derivatives(&x, &x, &x);
    vec![
        m.torque(&x, &x, &x)[0],
        m.gravity(&x)[0],
        m.inertia(&x)[0][0],
        m.coriolis(&x, &x)[0],
        m.jacobian0(&x)[0][0],
        m.fkine(&x)[0][0],
        m.forward_dynamics(&x, &x, &x)[0],
        m.inverse_inertia(&x)[0][0],
        a[0][0],
        b[0][0],
        m.coriolis_matrix(&x, &x)[0][0],
        c[0][0],
        d[0][0],
        e[0][0],
        m.inverse_dynamics(&x, &x, &x)[0],
        m.inertia_times(&x, &x)[0],
        m.kinetic_energy(&x, &x),
    ]
}

#[test]
fn a_borrowed_model_is_the_model_itself_in_every_method() {
    let want: Vec<f64> = (1..=17).map(f64::from).collect();
    assert_eq!(all(Marked), want);
    assert_eq!(all(&Marked), want);
}
