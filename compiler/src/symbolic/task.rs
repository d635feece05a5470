//! Task-space inertia in symbols: for a frame's Jacobian `J` (6 × nv), `Λ = (J M⁻¹ Jᵀ)⁻¹`
//! and the dynamically consistent inverse `J̄ = M⁻¹ Jᵀ Λ` (Khatib's operational-space
//! formulation), for the 6-D task and the 3-D linear one (`J`'s first three rows).
//!
//! `M⁻¹` is the forward program's (`ldlt.rs`), `Λ` the same `L D Lᵀ` program on the task's
//! `J M⁻¹ Jᵀ`: where the task is singular, `Λ`'s entries in the directions whose pivots
//! are not positive are NaN, never a trap.

use super::ldlt;
use crate::expr::{Arena, ExprId};

/// `(Λ, J̄)` of the task whose Jacobian rows are `jacobian`: `Λ` k × k, `J̄` nv × k.
pub(crate) fn operational_inertia(
    ar: &mut Arena,
    jacobian: &[Vec<ExprId>],
    inverse_inertia: &[Vec<ExprId>],
) -> (Vec<Vec<ExprId>>, Vec<Vec<ExprId>>) {
    let (k, n) = (jacobian.len(), inverse_inertia.len());
    let dot = |ar: &mut Arena, a: &mut dyn Iterator<Item = (ExprId, ExprId)>| {
        let mut acc = ar.zero();
        for (x, y) in a {
            let t = ar.mul(x, y);
            acc = ar.add(acc, t);
        }
        acc
    };
    // B = M⁻¹ Jᵀ, nv × k.
    let b: Vec<Vec<ExprId>> = (0..n)
        .map(|i| {
            (0..k)
                .map(|c| dot(ar, &mut (0..n).map(|j| (inverse_inertia[i][j], jacobian[c][j]))))
                .collect()
        })
        .collect();
    // A = J B, k × k (upper triangle; the lower one the same nodes).
    let mut a = vec![vec![ar.zero(); k]; k];
    for r in 0..k {
        for c in r..k {
            let x = dot(ar, &mut (0..n).map(|j| (jacobian[r][j], b[j][c])));
            a[r][c] = x;
            a[c][r] = x;
        }
    }
    let factors = ldlt::factor(ar, &a);
    let lambda = ldlt::inverse(ar, &factors);
    let bar = (0..n)
        .map(|i| (0..k).map(|c| dot(ar, &mut (0..k).map(|m| (b[i][m], lambda[m][c])))).collect())
        .collect();
    (lambda, bar)
}
