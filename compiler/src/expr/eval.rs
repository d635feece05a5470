//! An interpreter: a straight-line tape compiled from the reachable part of the arena.

use super::{Arena, ExprId, Node, Var};

#[derive(Debug, Clone, Copy)]
enum Op {
    Const(f64),
    Sin(usize),
    Cos(usize),
    Q(usize),
    Qd(usize),
    Qdd(usize),
    Tau(usize),
    Param(usize),
    Add(u32, u32),
    Mul(u32, u32),
    Neg(u32),
    Recip(u32),
}

/// Compiled expressions: evaluates all roots for one state in one pass.
#[derive(Debug, Clone)]
pub struct Tape {
    ops: Vec<Op>,
    roots: Vec<u32>,
}

impl Tape {
    /// Compiles the expressions `roots` (children before parents, shared nodes once).
    pub fn new(arena: &Arena, roots: &[ExprId]) -> Tape {
        // Reachable nodes, in arena order: children come first by construction.
        let (reach, _) = super::reach(arena, roots);
        let mut slot: Vec<u32> = vec![0; arena.len()];
        let mut ops = Vec::new();
        for (i, node) in arena.nodes().iter().enumerate() {
            if !reach[i] {
                continue;
            }
            let s = |id: ExprId| slot[id.index()];
            let op = match *node {
                Node::Const(bits) => Op::Const(f64::from_bits(bits)),
                Node::Var(Var::Sin(j)) => Op::Sin(j as usize),
                Node::Var(Var::Cos(j)) => Op::Cos(j as usize),
                Node::Var(Var::Q(j)) => Op::Q(j as usize),
                Node::Var(Var::Qd(j)) => Op::Qd(j as usize),
                Node::Var(Var::Qdd(j)) => Op::Qdd(j as usize),
                Node::Var(Var::Tau(j)) => Op::Tau(j as usize),
                Node::Var(Var::Param(k)) => Op::Param(k as usize),
                Node::Add(a, b) => Op::Add(s(a), s(b)),
                Node::Mul(a, b) => Op::Mul(s(a), s(b)),
                Node::Neg(a) => Op::Neg(s(a)),
                Node::Recip(a) => Op::Recip(s(a)),
            };
            slot[i] = ops.len() as u32;
            ops.push(op);
        }
        let roots = roots.iter().map(|r| slot[r.index()]).collect();
        Tape { ops, roots }
    }

    /// Number of roots (outputs).
    pub fn outputs(&self) -> usize {
        self.roots.len()
    }

    /// Evaluates every root. `sin`/`cos` are those of `q_i + offset_i`; `scratch` is reused
    /// between calls to avoid allocating.
    pub fn eval(&self, state: &TapeState<'_>, scratch: &mut Vec<f64>, out: &mut [f64]) {
        scratch.clear();
        scratch.reserve(self.ops.len());
        for op in &self.ops {
            let v = match *op {
                Op::Const(c) => c,
                Op::Sin(j) => state.sin[j],
                Op::Cos(j) => state.cos[j],
                Op::Q(j) => state.q[j],
                Op::Qd(j) => state.qd[j],
                Op::Qdd(j) => state.qdd[j],
                Op::Tau(j) => state.tau[j],
                Op::Param(k) => state.params[k],
                Op::Add(a, b) => scratch[a as usize] + scratch[b as usize],
                Op::Mul(a, b) => scratch[a as usize] * scratch[b as usize],
                Op::Neg(a) => -scratch[a as usize],
                Op::Recip(a) => {
                    let d = scratch[a as usize];
                    if d > 0.0 { 1.0 / d } else { f64::NAN }
                }
            };
            scratch.push(v);
        }
        for (o, r) in out.iter_mut().zip(&self.roots) {
            *o = scratch[*r as usize];
        }
    }
}

/// The values the variables take in one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct TapeState<'a> {
    /// `sin(q_i + offset_i)` per joint.
    pub sin: &'a [f64],
    /// `cos(q_i + offset_i)` per joint.
    pub cos: &'a [f64],
    /// Joint coordinates.
    pub q: &'a [f64],
    /// Joint rates.
    pub qd: &'a [f64],
    /// Joint accelerations.
    pub qdd: &'a [f64],
    /// Applied joint torques (forward dynamics; empty elsewhere).
    pub tau: &'a [f64],
    /// Parameter values (empty for expressions without [`Var::Param`]).
    pub params: &'a [f64],
}
