//! A `#![no_std]` crate using generated code two ways: the crate `symdyn build` wrote
//! (`generated/puma560`, without its `std` feature) and the derive macro. CI builds this
//! package on its own (`cargo build -p symdyn-no-std-check`) so no other member turns
//! `std` back on. The generated crate's `nalgebra` feature is on: its wrappers build
//! without `std` too.
#![no_std]
#![deny(missing_docs)]

use symdyn_macros::Dynamics;
use symdyn_runtime::Dynamics as _;

/// The Puma 560 through the generated crate.
#[derive(Debug)]
pub struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

/// The two-link arm through the derive macro.
#[derive(Debug, Dynamics)]
#[dynamics(model = "../../robots/planar2.yaml")]
pub struct Planar2;

/// Gravity torques of both, so the functions are used.
pub fn gravity(q6: &[f64; 6], q2: &[f64; 2]) -> ([f64; 6], [f64; 2]) {
    (Puma.gravity(q6), Planar2::gravity(q2))
}

/// Gravity torques of the Puma 560 with identified base parameters `p`, through the
/// runtime's adapter (so it builds without `std` too).
pub fn identified_gravity(p: &[f64; puma560::BASE_COUNT], q: &[f64; 6]) -> [f64; 6] {
    symdyn_runtime::WithParameters::new(Puma, *p).gravity(q)
}

/// The regressor row sums of the derived arm, so its `Parameterised` impl is used.
pub fn planar2_regressor(q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [f64; 2] {
    use symdyn_runtime::Parameterised as _;
    let y = Planar2.regressor(q, qd, qdd);
    [y[0].iter().sum(), y[1].iter().sum()]
}

/// The Puma 560's inertia diagonal through the generated crate's `nalgebra` wrappers.
pub fn inertia_diagonal(q: &[f64; 6]) -> [f64; 6] {
    puma560::na::inertia(&(*q).into()).diagonal().into()
}
