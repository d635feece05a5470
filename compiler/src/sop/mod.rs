//! The sum-of-products form (book §2.2.2, §2.6.2): every torque as `Σ coeff · monomial`,
//! and the M, C, G parts read off it.

mod expand;
mod poly;

pub use expand::{ExpandError, expand, expand_within};
pub use poly::{MAX_JOINTS, Monomial, Poly};

use crate::expr::Var;

/// A torque's terms split by what they multiply: `G` (no rates), `C qd` (two rates) and
/// `M qdd` (one acceleration).
#[derive(Debug, Clone, Default)]
pub struct Split {
    /// Terms with neither rates nor accelerations.
    pub gravity: Poly,
    /// Terms quadratic in the rates.
    pub coriolis: Poly,
    /// `inertia[j]`: the coefficient polynomial of `qdd_j` (the row of `M` for this torque).
    pub inertia: Vec<Poly>,
}

/// Splits one torque's expansion into its `G`, `C qd` and `M` parts; `None` if a term fits
/// none of them (which a correct expansion never has).
pub fn split(torque: &Poly, dof: usize) -> Option<Split> {
    let mut s = Split { inertia: vec![Poly::default(); dof], ..Split::default() };
    for &(m, c) in &torque.terms {
        match (m.qd_degree(), m.qdd_degree()) {
            (0, 0) => s.gravity.terms.push((m, c)),
            (2, 0) => s.coriolis.terms.push((m, c)),
            (0, 1) => {
                let j = (0..dof).find(|&j| m.exponent(Var::Qdd(j as u8)) == 1)?;
                s.inertia[j].terms.push((m.with(Var::Qdd(j as u8), 0), c));
            }
            _ => return None,
        }
    }
    for p in s.inertia.iter_mut() {
        p.terms.sort_unstable_by_key(|a| a.0);
    }
    Some(s)
}
