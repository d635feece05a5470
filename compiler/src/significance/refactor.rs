//! Re-factoring a sum of products for fast evaluation: a greedy multivariate Horner scheme.
//! At each step the variable in the most terms is factored out, `v·(…) + (…)`, so shared
//! trig and velocity factors are multiplied once; the arena's hash-consing shares what
//! repeats across joints.

use crate::expr::{Arena, ExprId, Var};
use crate::sop::Monomial;

/// The terms as one expression.
pub fn horner(ar: &mut Arena, terms: &[(Monomial, f64)]) -> ExprId {
    let terms: Vec<(Monomial, f64)> = terms.iter().filter(|t| t.1 != 0.0).copied().collect();
    build(ar, terms)
}

fn build(ar: &mut Arena, terms: Vec<(Monomial, f64)>) -> ExprId {
    if terms.is_empty() {
        return ar.zero();
    }
    // The variable in the most terms (ties: the first slot).
    let mut counts: Vec<(usize, usize)> = Vec::new();
    for (m, _) in &terms {
        for (slot, _) in m.slots() {
            match counts.iter_mut().find(|(s, _)| *s == slot) {
                Some((_, c)) => *c += 1,
                None => counts.push((slot, 1)),
            }
        }
    }
    let Some(&(slot, _)) = counts.iter().max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(&a.0))) else {
        // Only constants.
        let c: f64 = terms.iter().map(|t| t.1).sum();
        return ar.constant(c);
    };
    let v: Var = Monomial::slot_var(slot);
    let (with, without): (Vec<_>, Vec<_>) = terms.into_iter().partition(|(m, _)| m.exponent(v) > 0);
    let inner: Vec<(Monomial, f64)> =
        with.into_iter().map(|(m, c)| (m.divide(v).unwrap_or(m), c)).collect();
    let inner = build(ar, inner);
    let var = ar.var(v);
    let product = ar.mul(var, inner);
    let rest = build(ar, without);
    ar.add(product, rest)
}
