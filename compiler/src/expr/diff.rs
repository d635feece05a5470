//! Symbolic differentiation in the arena: forward mode, one sweep over the reachable nodes
//! in index order (children first), each node's derivative built by the smart
//! constructors, so zeros vanish and shared structure stays shared.

use super::{Arena, ExprId, Node, Var};

/// `∂ root / ∂ var` for every root. Sines and cosines are variables of their own here (the
/// arena's joint variables), so `∂ S_i / ∂ C_i = 0`: differentiate with respect to
/// `qd`, `qdd`, a prismatic `q` or a [`Var::Param`] (for a joint angle, see `tangent`).
pub fn derivative(ar: &mut Arena, roots: &[ExprId], var: Var) -> Vec<ExprId> {
    let one = ar.one();
    tangent(ar, roots, &[(var, one)])
}

/// The directional derivative of every root when each variable `v` of `seeds` moves at the
/// rate given beside it (others fixed): with `(S_j, C_j)` and `(C_j, −S_j)` it is `∂/∂q_j`
/// of a revolute joint's angle.
pub fn tangent(ar: &mut Arena, roots: &[ExprId], seeds: &[(Var, ExprId)]) -> Vec<ExprId> {
    let n = ar.len();
    let (reach, _) = super::reach(ar, roots);
    let zero = ar.zero();
    let mut d = vec![zero; n];
    for i in 0..n {
        if !reach[i] {
            continue;
        }
        d[i] = match ar.nodes()[i] {
            Node::Const(_) => zero,
            Node::Var(v) => seeds.iter().find(|(s, _)| *s == v).map_or(zero, |&(_, rate)| rate),
            Node::Add(a, b) => {
                let (da, db) = (d[a.index()], d[b.index()]);
                ar.add(da, db)
            }
            Node::Mul(a, b) => {
                let (da, db) = (d[a.index()], d[b.index()]);
                let x = ar.mul(da, b);
                let y = ar.mul(a, db);
                ar.add(x, y)
            }
            Node::Neg(a) => {
                let da = d[a.index()];
                ar.neg(da)
            }
            // d(1/a) = −(1/a)² da
            Node::Recip(a) => {
                let da = d[a.index()];
                let r = ExprId::from_index(i);
                let rr = ar.mul(r, r);
                let t = ar.mul(rr, da);
                ar.neg(t)
            }
        };
    }
    roots.iter().map(|r| d[r.index()]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_rule_on_a_shared_square() {
        // f = (p x + 1)·(p x) with x = qd1: ∂f/∂p = x (p x) + (p x + 1) x.
        let mut a = Arena::default();
        let (p, x) = (a.var(Var::Param(0)), a.var(Var::Qd(0)));
        let px = a.mul(p, x);
        let one = a.one();
        let u = a.add(px, one);
        let f = a.mul(u, px);
        let df = derivative(&mut a, &[f], Var::Param(0))[0];
        let tape = super::super::Tape::new(&a, &[df]);
        let (pv, xv) = (0.7, -1.3);
        let state = super::super::TapeState {
            sin: &[],
            cos: &[],
            q: &[],
            qd: &[xv],
            qdd: &[],
            tau: &[],
            params: &[pv],
        };
        let mut out = [0.0];
        tape.eval(&state, &mut Vec::new(), &mut out);
        let expect = xv * (pv * xv) + (pv * xv + 1.0) * xv;
        assert!((out[0] - expect).abs() < 1e-15);
    }
}
