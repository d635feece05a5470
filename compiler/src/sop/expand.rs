//! DAG → sum of products: each node's polynomial from its children's, bottom-up over the
//! reachable part of the arena, each intermediate dropped once its last parent is done.

use super::poly::{MAX_JOINTS, Overflow, Poly};
use crate::expr::{Arena, ExprId, Node};

/// Why an expression could not be expanded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExpandError {
    /// More joints than the monomial key holds.
    #[error("the sum-of-products form handles at most {MAX_JOINTS} joints, the model has {0}")]
    TooManyJoints(usize),
    /// An exponent ran past 255.
    #[error("a monomial's exponent overflowed while expanding")]
    Overflow,
    /// The expression has run-time parameters, which the joint-variable monomials cannot hold.
    #[error("the expression holds run-time parameters, which the sum-of-products form does not")]
    Parameter,
    /// The expression divides or holds applied torques (forward dynamics): not a polynomial
    /// in the joint variables.
    #[error("the expression divides (forward dynamics), which the sum-of-products form does not")]
    NotPolynomial,
    /// The expansion ran past the term limit.
    #[error("the expansion grew past {0} terms in one expression")]
    TooLarge(usize),
    /// The expressions alive at one time held more terms than the budget.
    #[error("the expansion held more than {0} terms at once")]
    OverBudget(usize),
    /// A mimic joint's own angle (`sin(m q + c)` with `m` not ±1): the monomials are in the
    /// joints' own sines and cosines only.
    #[error(
        "the sum-of-products form covers mimic joints with multipliers 1 and -1 only (a revolute follower with another multiplier has an angle of its own)"
    )]
    OwnAngle,
}

impl From<Overflow> for ExpandError {
    fn from(_: Overflow) -> ExpandError {
        ExpandError::Overflow
    }
}

/// Most terms one intermediate polynomial may reach.
const TERM_LIMIT: usize = 2_000_000;

/// Most terms all the polynomials alive at once may hold (about 300 MB).
const LIVE_LIMIT: usize = 4_000_000;

/// Expands every root into its sum of products.
pub fn expand(arena: &Arena, roots: &[ExprId], dof: usize) -> Result<Vec<Poly>, ExpandError> {
    expand_within(arena, roots, dof, LIVE_LIMIT)
}

/// [`expand`], giving up once the polynomials alive at one time (the roots' included) hold
/// more than `budget` terms: a bound on memory, and on time, since each term is built once.
pub fn expand_within(
    arena: &Arena,
    roots: &[ExprId],
    dof: usize,
    budget: usize,
) -> Result<Vec<Poly>, ExpandError> {
    if dof > MAX_JOINTS {
        return Err(ExpandError::TooManyJoints(dof));
    }
    let n = arena.len();
    // Uses of each node by reachable parents (roots count as a use that never ends).
    let (reach, mut uses) = crate::expr::reach(arena, roots);
    let mut polys: Vec<Option<Poly>> = vec![None; n];
    let mut live = 0;
    for i in 0..n {
        if !reach[i] {
            continue;
        }
        let get =
            |polys: &[Option<Poly>], id: ExprId| polys[id.index()].clone().unwrap_or_default();
        let p = match arena.nodes()[i] {
            Node::Const(bits) => Poly::constant(f64::from_bits(bits)),
            Node::Var(crate::expr::Var::Param(_)) => return Err(ExpandError::Parameter),
            Node::Var(crate::expr::Var::Sin(j) | crate::expr::Var::Cos(j))
                if usize::from(j) >= dof =>
            {
                return Err(ExpandError::OwnAngle);
            }
            Node::Var(crate::expr::Var::Tau(_)) | Node::Recip(_) => {
                return Err(ExpandError::NotPolynomial);
            }
            Node::Var(v) => Poly::var(v),
            Node::Add(a, b) => {
                let (pa, pb) = (&polys[a.index()], &polys[b.index()]);
                Poly::add(
                    pa.as_ref().unwrap_or(&Poly::default()),
                    pb.as_ref().unwrap_or(&Poly::default()),
                )
            }
            Node::Mul(a, b) => {
                let (pa, pb) = (&polys[a.index()], &polys[b.index()]);
                Poly::mul(
                    pa.as_ref().unwrap_or(&Poly::default()),
                    pb.as_ref().unwrap_or(&Poly::default()),
                )?
            }
            Node::Neg(a) => Poly::neg(&get(&polys, a)),
        };
        if p.len() > TERM_LIMIT {
            return Err(ExpandError::TooLarge(TERM_LIMIT));
        }
        for c in arena.nodes()[i].children() {
            let u = &mut uses[c.index()];
            *u -= 1;
            if *u == 0 {
                live -= polys[c.index()].take().map_or(0, |p| p.len());
            }
        }
        live += p.len();
        if live > budget {
            return Err(ExpandError::OverBudget(budget));
        }
        polys[i] = Some(p);
    }
    Ok(roots.iter().map(|r| without_noise(polys[r.index()].clone().unwrap_or_default())).collect())
}

/// A root's terms more than `NOISE` below its largest coefficient are rounding: products of
/// a generic joint origin's rotation entries that are orthogonal only to `f64` precision
/// (`r₁₁ r₁₂ + r₂₁ r₂₂ + r₃₁ r₃₂ ≈ 1e-17`) carried through the recursion. On a seven-joint arm
/// with generic geometry 60 % of the first joint's terms are below 1e-16 of its largest and
/// none lies between 1e-8 and 1e-16; the regressor's columns draw the same line.
const NOISE: f64 = 1e-12;

fn without_noise(mut p: Poly) -> Poly {
    let largest = p.terms.iter().fold(0.0f64, |m, t| m.max(t.1.abs()));
    p.terms.retain(|t| t.1.abs() > NOISE * largest);
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;

    #[test]
    fn terms_far_below_the_largest_are_rounding_and_the_rest_stay() {
        // 2 + 1e-9 qd1 + 3e-17 qd2, and a root with nothing but small terms.
        let mut ar = Arena::default();
        let (qd1, qd2) = (ar.var(Var::Qd(0)), ar.var(Var::Qd(1)));
        let (c1, c2, two) = (ar.constant(1e-9), ar.constant(3e-17), ar.constant(2.0));
        let (t1, t2) = (ar.mul(c1, qd1), ar.mul(c2, qd2));
        let s = ar.add(two, t1);
        let e = ar.add(s, t2);
        let small = ar.mul(c2, qd1);
        let p = expand(&ar, &[e, small], 2).unwrap();
        let kept: Vec<f64> = p[0].terms.iter().map(|t| t.1).collect();
        assert_eq!(kept.len(), 2, "{kept:?}");
        assert!(kept.contains(&2.0) && kept.contains(&1e-9));
        // Relative to the root's own largest term: a root of small terms keeps them.
        assert_eq!(p[1].terms.len(), 1);
    }
}
