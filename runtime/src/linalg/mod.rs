//! The runtime's one small numerics module, shared by the model contract and the book's
//! parts: fixed-size matrix helpers and solvers (`matrix.rs`), complex numbers and
//! polynomial roots (`complex.rs`), and [`clamp`].

mod complex;
mod matrix;

pub use complex::{Complex, roots};
pub use matrix::solve_spd;
pub(crate) use matrix::{
    all_finite, dot, identity, inverse_spd, mat_mul, mat_vec, solve, solve_augmented, transpose,
};

/// `x` limited to `[lo, hi]`; NaN becomes 0 (so a bad value never propagates).
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}
