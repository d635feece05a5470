//! Operation counts of a set of expressions (book Tables 2.2, 2.23).

use std::collections::HashSet;

use super::{Arena, ExprId, Node, Var};

/// Multiplications, additions and trigonometric functions needed to evaluate a set of
/// expressions once, every shared node counted once.
///
/// A subtraction is an addition (`a + -b`); a bare negation is free; `trig` counts the
/// distinct `sin` and `cos` of the joint angles used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OpCount {
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
    /// Sines and cosines.
    pub trig: usize,
    /// Divisions (the reciprocal pivots of `LDLᵀ`).
    pub div: usize,
}

/// Counts what evaluating every root needs, with common subexpressions shared.
pub fn count_ops(arena: &Arena, roots: &[ExprId]) -> OpCount {
    let mut seen = HashSet::new();
    let mut stack: Vec<ExprId> = roots.to_vec();
    let mut count = OpCount::default();
    while let Some(id) = stack.pop() {
        if !seen.insert(id) {
            continue;
        }
        match arena.node(id) {
            Node::Const(_) => {}
            Node::Var(Var::Sin(_) | Var::Cos(_)) => count.trig += 1,
            Node::Var(_) => {}
            Node::Add(a, b) => {
                count.add += 1;
                stack.extend([a, b]);
            }
            Node::Mul(a, b) => {
                count.mul += 1;
                stack.extend([a, b]);
            }
            Node::Neg(a) => stack.push(a),
            Node::Recip(a) => {
                count.div += 1;
                stack.push(a);
            }
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_nodes_count_once_and_negation_is_free() {
        let mut a = Arena::default();
        let (s, c, qd) = (a.var(Var::Sin(0)), a.var(Var::Cos(0)), a.var(Var::Qd(0)));
        let sc = a.mul(s, c);
        let x = a.mul(sc, qd); // 2 mul
        let y = a.sub(sc, qd); // 1 add (a subtraction), sc shared
        let z = a.neg(x); // free
        assert_eq!(count_ops(&a, &[x, y, z]), OpCount { mul: 2, add: 1, trig: 2, div: 0 });
    }
}
