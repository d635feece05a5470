//! A `#![no_std]` crate using generated code two ways: the crate `symdyn build` wrote
//! (`generated/puma560`, without its `std` feature) and the derive macro. CI builds this
//! package on its own (`cargo build -p symdyn-no-std-check`) so no other member turns
//! `std` back on.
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
    (Puma::gravity(q6), Planar2::gravity(q2))
}
