//! Copying expressions from one arena into another, with variables replaced.

use super::{Arena, ExprId, Node, Var};

/// `roots` of `from`, rebuilt in `into` through the smart constructors with each variable
/// `v` replaced by `leaf(into, v)`: substituting constants folds and cancels what they
/// make foldable (a zero parameter drops every product it is in).
pub fn transfer(
    from: &Arena,
    roots: &[ExprId],
    into: &mut Arena,
    leaf: &mut dyn FnMut(&mut Arena, Var) -> ExprId,
) -> Vec<ExprId> {
    let n = from.len();
    let (reach, _) = super::reach(from, roots);
    let zero = into.zero();
    let mut map = vec![zero; n];
    for i in 0..n {
        if !reach[i] {
            continue;
        }
        map[i] = match from.nodes()[i] {
            Node::Const(bits) => into.constant(f64::from_bits(bits)),
            Node::Var(v) => leaf(into, v),
            Node::Add(a, b) => into.add(map[a.index()], map[b.index()]),
            Node::Mul(a, b) => into.mul(map[a.index()], map[b.index()]),
            Node::Neg(a) => into.neg(map[a.index()]),
            Node::Recip(a) => into.recip(map[a.index()]),
        };
    }
    roots.iter().map(|r| map[r.index()]).collect()
}

/// `roots` rebuilt in their own arena with each variable `v` for which `leaf` gives
/// `Some(e)` replaced by `e` (through the smart constructors, so what the replacement makes
/// foldable folds); nodes that do not reach a replaced variable keep their ids.
pub fn substitute(
    ar: &mut Arena,
    roots: &[ExprId],
    leaf: &mut dyn FnMut(&mut Arena, Var) -> Option<ExprId>,
) -> Vec<ExprId> {
    let n = ar.len();
    let (reach, _) = super::reach(ar, roots);
    let mut map: Vec<ExprId> = (0..n).map(ExprId::from_index).collect();
    for i in 0..n {
        if !reach[i] {
            continue;
        }
        let node = ar.nodes()[i];
        if node.children().all(|c| map[c.index()] == c) {
            if let Node::Var(v) = node
                && let Some(e) = leaf(ar, v)
            {
                map[i] = e;
            }
            continue;
        }
        map[i] = match node {
            Node::Add(a, b) => ar.add(map[a.index()], map[b.index()]),
            Node::Mul(a, b) => ar.mul(map[a.index()], map[b.index()]),
            Node::Neg(a) => ar.neg(map[a.index()]),
            Node::Recip(a) => ar.recip(map[a.index()]),
            Node::Const(_) | Node::Var(_) => map[i],
        };
    }
    roots.iter().map(|r| map[r.index()]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_zero_parameter_drops_its_products_and_others_are_kept() {
        let mut a = Arena::default();
        let (p0, p1, qd) = (a.var(Var::Param(0)), a.var(Var::Param(1)), a.var(Var::Qd(0)));
        let t0 = a.mul(p0, qd);
        let t1 = a.mul(p1, qd);
        let e = a.add(t0, t1); // (p0 + p1 terms) as two products
        let mut b = Arena::default();
        let out = transfer(&a, &[e], &mut b, &mut |ar, v| match v {
            Var::Param(0) => ar.zero(),
            Var::Param(_) => ar.constant(2.5),
            v => ar.var(v),
        });
        let qd_b = b.var(Var::Qd(0));
        let c = b.constant(2.5);
        assert_eq!(out[0], b.mul(c, qd_b));
    }

    #[test]
    fn substitution_replaces_a_variable_and_keeps_what_does_not_reach_it() {
        let mut a = Arena::default();
        let (s, qdd, qd) = (a.var(Var::Sin(0)), a.var(Var::Qdd(0)), a.var(Var::Qd(0)));
        let sq = a.mul(s, qd);
        let e = a.add(sq, qdd);
        let two = a.constant(2.0);
        let x = a.mul(two, s);
        let out = substitute(&mut a, &[e, sq], &mut |_, v| (v == Var::Qdd(0)).then_some(x));
        let want = a.add(sq, x);
        assert_eq!(out, vec![want, sq]);
    }
}
