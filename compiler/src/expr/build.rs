//! Smart constructors: every node enters the arena through these, simplified.

use super::{Arena, ExprId, Node, Var};

/// Folding is plain `f64` arithmetic: nothing is rounded away, only exact zeros and ones
/// (and exact right-angle trigonometry) vanish.
impl Arena {
    /// The constant `0`.
    pub fn zero(&self) -> ExprId {
        ExprId(0)
    }

    /// The constant `1`.
    pub fn one(&self) -> ExprId {
        ExprId(1)
    }

    /// A number (`-0.0` becomes `0.0`).
    pub fn constant(&mut self, v: f64) -> ExprId {
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(Node::Const(v.to_bits()))
    }

    /// A variable.
    pub fn var(&mut self, v: Var) -> ExprId {
        self.intern(Node::Var(v))
    }

    fn is(&self, id: ExprId, v: f64) -> bool {
        self.as_const(id) == Some(v)
    }

    /// Canonical operand order: constants first, then by id.
    fn order(&self, a: ExprId, b: ExprId) -> (ExprId, ExprId) {
        let key = |x: ExprId| (self.as_const(x).is_none(), x);
        if key(a) <= key(b) { (a, b) } else { (b, a) }
    }

    /// `-a`: constants folded, double negation removed.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        match self.node(a) {
            Node::Const(bits) => self.constant(-f64::from_bits(bits)),
            Node::Neg(x) => x,
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// `1 / a` if `a > 0`, else NaN ([`Node::Recip`]); a positive constant folds.
    pub fn recip(&mut self, a: ExprId) -> ExprId {
        match self.as_const(a) {
            Some(c) if c > 0.0 => self.constant(1.0 / c),
            _ => self.intern(Node::Recip(a)),
        }
    }

    /// `a + b`.
    pub fn add(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            return self.constant(x + y);
        }
        if self.is(a, 0.0) {
            return b;
        }
        if self.is(b, 0.0) {
            return a;
        }
        match (self.node(a), self.node(b)) {
            // -x + -y = -(x + y)
            (Node::Neg(x), Node::Neg(y)) => {
                let s = self.add(x, y);
                return self.neg(s);
            }
            // x + -x = 0
            (Node::Neg(x), _) if x == b => return self.zero(),
            (_, Node::Neg(y)) if y == a => return self.zero(),
            _ => {}
        }
        // Like terms: c1·x + c2·x = (c1 + c2)·x (x + x included).
        let (ca, xa) = self.split_coefficient(a);
        let (cb, xb) = self.split_coefficient(b);
        if xa == xb {
            let c = self.constant(ca + cb);
            return self.mul(c, xa);
        }
        let (a, b) = self.order(a, b);
        self.intern(Node::Add(a, b))
    }

    /// `a - b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// `a * b`.
    pub fn mul(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            return self.constant(x * y);
        }
        let (a, b) = self.order(a, b);
        if let Some(c) = self.as_const(a) {
            if c == 0.0 {
                return self.zero();
            }
            if c == 1.0 {
                return b;
            }
            if c < 0.0 {
                // Signs live in Neg nodes, where they are free: -c·x = -(c·x).
                let p = self.constant(-c);
                let m = self.mul(p, b);
                return self.neg(m);
            }
            match self.node(b) {
                // c1·(c2·x) = (c1 c2)·x
                Node::Mul(k, x) if self.as_const(k).is_some() => {
                    let kc = self.as_const(k).unwrap_or(1.0);
                    let p = self.constant(c * kc);
                    return self.mul(p, x);
                }
                Node::Neg(x) => {
                    let m = self.mul(a, x);
                    return self.neg(m);
                }
                _ => {}
            }
        }
        match (self.node(a), self.node(b)) {
            (Node::Neg(x), _) => {
                let m = self.mul(x, b);
                self.neg(m)
            }
            (_, Node::Neg(y)) => {
                let m = self.mul(a, y);
                self.neg(m)
            }
            _ => self.intern(Node::Mul(a, b)),
        }
    }

    /// `(c, x)` with `e = c·x` and `c` a constant (`c = ±1` when there is none).
    fn split_coefficient(&self, e: ExprId) -> (f64, ExprId) {
        match self.node(e) {
            Node::Neg(x) => {
                let (c, y) = self.split_coefficient(x);
                (-c, y)
            }
            Node::Mul(k, x) => match self.as_const(k) {
                Some(c) => (c, x),
                None => (1.0, e),
            },
            _ => (1.0, e),
        }
    }

    /// `sin` of a constant angle, exact at multiples of 90°.
    pub fn sin_const(&mut self, angle: f64) -> ExprId {
        let (s, _) = exact_sin_cos(angle);
        self.constant(s)
    }

    /// `cos` of a constant angle, exact at multiples of 90°.
    pub fn cos_const(&mut self, angle: f64) -> ExprId {
        let (_, c) = exact_sin_cos(angle);
        self.constant(c)
    }

    /// `Σ terms`.
    pub fn sum(&mut self, terms: impl IntoIterator<Item = ExprId>) -> ExprId {
        let mut acc = self.zero();
        for t in terms {
            acc = self.add(acc, t);
        }
        acc
    }
}

/// How far (rad) an angle may be from a multiple of 90° and still count as one: URDF files
/// write π/2 as `1.57079632679` (4.9e-12 rad short), which is meant as a right angle; a
/// nine-digit `3.141592654` (4.1e-10 rad long, the bravo7's) is not snapped, since its
/// rounding would move the torques by 2e-9 relative from what the file says (and from
/// Pinocchio, which takes it literally).
pub(crate) const RIGHT_ANGLE_TOLERANCE: f64 = 1e-10;

/// `(sin x, cos x)`, exact (0, ±1) when `x` is a multiple of 90° to within
/// [`RIGHT_ANGLE_TOLERANCE`].
pub(crate) fn exact_sin_cos(x: f64) -> (f64, f64) {
    let k = x / std::f64::consts::FRAC_PI_2;
    let r = k.round();
    if (k - r).abs() < RIGHT_ANGLE_TOLERANCE / std::f64::consts::FRAC_PI_2 {
        match (r as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        x.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Arena, ExprId, Node, Var};

    /// A tiny expression language for the table below: builds into the arena.
    enum E {
        C(f64),
        V(Var),
        Add(Box<E>, Box<E>),
        Mul(Box<E>, Box<E>),
        Neg(Box<E>),
        Sin(f64),
        Cos(f64),
    }
    use E::*;

    fn build(a: &mut Arena, e: &E) -> ExprId {
        match e {
            C(v) => a.constant(*v),
            V(v) => a.var(*v),
            Add(x, y) => {
                let (x, y) = (build(a, x), build(a, y));
                a.add(x, y)
            }
            Mul(x, y) => {
                let (x, y) = (build(a, x), build(a, y));
                a.mul(x, y)
            }
            Neg(x) => {
                let x = build(a, x);
                a.neg(x)
            }
            Sin(v) => a.sin_const(*v),
            Cos(v) => a.cos_const(*v),
        }
    }

    fn add(x: E, y: E) -> E {
        Add(Box::new(x), Box::new(y))
    }
    fn mul(x: E, y: E) -> E {
        Mul(Box::new(x), Box::new(y))
    }
    fn neg(x: E) -> E {
        Neg(Box::new(x))
    }
    const S1: E = V(Var::Sin(0));
    const C1: E = V(Var::Cos(0));
    const QD2: E = V(Var::Qd(1));

    /// (input, the simplest equivalent input): both must build to the same id.
    macro_rules! test_fn {
        ($name:ident, $input:expr, $want:expr) => {
            #[test]
            fn $name() {
                let mut a = Arena::default();
                let got = build(&mut a, &$input);
                let want = build(&mut a, &$want);
                assert_eq!(got, want, "{:?} vs {:?}", a.node(got), a.node(want));
            }
        };
    }

    test_fn!(constants_fold, add(mul(C(2.0), C(3.0)), C(-1.0)), C(5.0));
    test_fn!(zero_times_anything, mul(C(0.0), add(S1, QD2)), C(0.0));
    test_fn!(one_times_x, mul(S1, C(1.0)), S1);
    test_fn!(x_plus_zero, add(C(0.0), C1), C1);
    test_fn!(minus_one_times_x_is_negation, mul(C(-1.0), S1), neg(S1));
    test_fn!(double_negation, neg(neg(S1)), S1);
    test_fn!(addition_commutes, add(S1, C1), add(C1, S1));
    test_fn!(multiplication_commutes, mul(QD2, S1), mul(S1, QD2));
    test_fn!(constant_factors_merge, mul(C(2.0), mul(C(3.0), S1)), mul(C(6.0), S1));
    test_fn!(negations_pull_out_of_products, mul(neg(S1), C1), neg(mul(S1, C1)));
    test_fn!(negative_constants_become_negations, mul(C(-2.0), S1), neg(mul(C(2.0), S1)));
    test_fn!(x_minus_x, add(S1, neg(S1)), C(0.0));
    test_fn!(like_terms_merge, add(mul(C(2.0), S1), mul(C(3.0), S1)), mul(C(5.0), S1));
    test_fn!(x_plus_x, add(C1, C1), mul(C(2.0), C1));
    test_fn!(negated_sums, add(neg(S1), neg(C1)), neg(add(S1, C1)));
    test_fn!(sin_of_right_angle, Sin(std::f64::consts::FRAC_PI_2), C(1.0));
    test_fn!(cos_of_right_angle, Cos(std::f64::consts::FRAC_PI_2), C(0.0));
    test_fn!(cos_of_minus_right_angle, Cos(-std::f64::consts::FRAC_PI_2), C(0.0));
    test_fn!(sin_of_half_turn, Sin(std::f64::consts::PI), C(0.0));
    test_fn!(cos_of_half_turn, Cos(std::f64::consts::PI), C(-1.0));
    test_fn!(sin_of_zero_times_x, mul(Sin(0.0), S1), C(0.0));
    test_fn!(minus_zero_is_zero, C(-0.0), C(0.0));

    #[test]
    fn equal_expressions_get_equal_ids_and_children_precede_parents() {
        let mut a = Arena::default();
        let x = build(&mut a, &add(mul(S1, C1), QD2));
        let y = build(&mut a, &add(QD2, mul(C1, S1)));
        assert_eq!(x, y);
        for (i, node) in a.nodes().iter().enumerate() {
            let kids: Vec<ExprId> = match *node {
                Node::Add(p, q) | Node::Mul(p, q) => vec![p, q],
                Node::Neg(p) | Node::Recip(p) => vec![p],
                _ => vec![],
            };
            assert!(kids.iter().all(|k| k.index() < i));
        }
    }

    #[test]
    fn the_node_limit_is_an_error_not_an_abort() {
        let mut a = Arena::with_node_limit(10);
        let mut acc = a.var(Var::Sin(0));
        for k in 0..100 {
            let c = a.constant(k as f64 + 2.0);
            acc = a.mul(acc, c);
            let v = a.var(Var::Qd(1));
            acc = a.add(acc, v);
        }
        assert!(a.check().is_err());
        assert!(a.len() <= 10);
    }

    /// The right angles URDF files write to ten or eleven digits are right angles; nine
    /// digits are taken as written.
    #[test]
    #[allow(clippy::approx_constant)] // the digits model files write, on purpose
    fn right_angles_are_exact_to_their_tolerance() {
        assert_eq!(super::exact_sin_cos(1.57079632679), (1.0, 0.0));
        assert_eq!(super::exact_sin_cos(-4.71238898038), (1.0, 0.0));
        assert_eq!(super::exact_sin_cos(-1.53106e-11), (0.0, 1.0));
        for x in [3.141592654, -1.570796327, 1.5707963259] {
            assert_eq!(super::exact_sin_cos(x), x.sin_cos(), "{x}");
        }
    }
}
