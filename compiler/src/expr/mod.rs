//! The expression core: an arena of hash-consed nodes addressed by `u32` ids.
//!
//! Nodes are created only through the smart constructors in `build.rs`, which fold
//! constants, drop exact zeros and ones, pull negations outwards and order commutative
//! operands canonically, so that structurally equal expressions get equal ids and
//! common-subexpression elimination comes with construction.

mod build;
mod count;
mod diff;
mod eval;
mod transfer;

use rustc_hash::FxHashMap;

pub(crate) use build::exact_sin_cos;
pub use count::{OpCount, count_ops};
pub use diff::{derivative, tangent};
pub use eval::{Tape, TapeState};
pub use transfer::{substitute, transfer};

/// An expression: an index into an [`Arena`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ExprId(u32);

impl ExprId {
    /// The index of the node in its arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The id of the node at `index` (which must exist in the arena it is used with).
    pub(crate) fn from_index(index: usize) -> ExprId {
        ExprId(index as u32)
    }
}

/// A variable of the dynamics: the joint state, with each joint's trigonometry as its own
/// variable. Joint numbers are 0-based here (printed 1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Var {
    /// `sin(q_i + offset_i)` of a revolute joint.
    Sin(u8),
    /// `cos(q_i + offset_i)` of a revolute joint.
    Cos(u8),
    /// `q_i` of a prismatic joint.
    Q(u8),
    /// `qd_i`.
    Qd(u8),
    /// `qdd_i`.
    Qdd(u8),
    /// `tau_i`, the applied joint torque of forward dynamics.
    Tau(u8),
    /// Inertial parameter `k` of a model whose parameters are inputs (`torque_with`): not a
    /// joint variable.
    Param(u16),
}

impl Var {
    /// The 0-based joint the variable belongs to (`None` for a parameter).
    pub fn joint(self) -> Option<usize> {
        match self {
            Var::Sin(j) | Var::Cos(j) | Var::Q(j) | Var::Qd(j) | Var::Qdd(j) | Var::Tau(j) => {
                Some(j as usize)
            }
            Var::Param(_) => None,
        }
    }
}

impl std::fmt::Display for Var {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Var::Sin(j) => write!(f, "S{}", j + 1),
            Var::Cos(j) => write!(f, "C{}", j + 1),
            Var::Q(j) => write!(f, "q{}", j + 1),
            Var::Qd(j) => write!(f, "qd{}", j + 1),
            Var::Qdd(j) => write!(f, "qdd{}", j + 1),
            Var::Tau(j) => write!(f, "tau{}", j + 1),
            Var::Param(k) => write!(f, "p[{k}]"),
        }
    }
}

/// One node. Constants hold their bits so nodes can be hashed (`-0.0` is stored as `0.0`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A number.
    Const(u64),
    /// A variable.
    Var(Var),
    /// `a + b`, with `a <= b` in the canonical order.
    Add(ExprId, ExprId),
    /// `a * b`, with `a <= b` in the canonical order (a constant factor first).
    Mul(ExprId, ExprId),
    /// `-a`.
    Neg(ExprId),
    /// `1 / a` where `a > 0`, NaN otherwise (a pivot of `LDLᵀ`: the one division, and a
    /// matrix that is not positive definite gives NaN, never a trap).
    Recip(ExprId),
}

impl Node {
    /// The node's operands (none for a leaf).
    pub fn children(self) -> impl Iterator<Item = ExprId> {
        let (a, b) = match self {
            Node::Add(a, b) | Node::Mul(a, b) => (Some(a), Some(b)),
            Node::Neg(a) | Node::Recip(a) => (Some(a), None),
            Node::Const(_) | Node::Var(_) => (None, None),
        };
        a.into_iter().chain(b)
    }
}

/// The nodes `roots` reach, and each one's uses: one per occurrence among the roots and
/// one per reachable parent. Children precede parents, so one sweep down the arena does.
pub(crate) fn reach(arena: &Arena, roots: &[ExprId]) -> (Vec<bool>, Vec<u32>) {
    let n = arena.len();
    let mut uses = vec![0u32; n];
    let mut reach = vec![false; n];
    for r in roots {
        reach[r.index()] = true;
        uses[r.index()] += 1;
    }
    for i in (0..n).rev() {
        if reach[i] {
            for c in arena.nodes()[i].children() {
                reach[c.index()] = true;
                uses[c.index()] += 1;
            }
        }
    }
    (reach, uses)
}

/// The arena ran past its node limit.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the expression grew past {limit} nodes (raise the node limit, or the model is too large to expand)"
)]
pub struct NodeLimit {
    /// The limit in force.
    pub limit: usize,
}

/// The arena: nodes in creation order, so children always precede their parents.
#[derive(Debug, Clone)]
pub struct Arena {
    nodes: Vec<Node>,
    index: FxHashMap<Node, ExprId>,
    limit: usize,
    exhausted: bool,
}

impl Default for Arena {
    fn default() -> Arena {
        Arena::with_node_limit(20_000_000)
    }
}

impl Arena {
    /// An empty arena that refuses to grow past `limit` nodes. Construction never fails:
    /// past the limit every constructor returns zero and [`Arena::check`] reports it.
    pub fn with_node_limit(limit: usize) -> Arena {
        let mut a =
            Arena { nodes: Vec::new(), index: FxHashMap::default(), limit, exhausted: false };
        // Ids 0 and 1 are always the constants 0 and 1.
        a.intern(Node::Const(0f64.to_bits()));
        a.intern(Node::Const(1f64.to_bits()));
        a
    }

    /// `Err` if the node limit was hit since the arena was made.
    pub fn check(&self) -> Result<(), NodeLimit> {
        if self.exhausted { Err(NodeLimit { limit: self.limit }) } else { Ok(()) }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when only the two built-in constants exist.
    pub fn is_empty(&self) -> bool {
        self.nodes.len() <= 2
    }

    /// The node behind an id.
    pub fn node(&self, id: ExprId) -> Node {
        self.nodes[id.index()]
    }

    /// The value of a constant node.
    pub fn as_const(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// All nodes in creation order (children first).
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        if self.nodes.len() >= self.limit {
            self.exhausted = true;
            return ExprId(0);
        }
        let id = ExprId(self.nodes.len() as u32);
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }
}
