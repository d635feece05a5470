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
}
