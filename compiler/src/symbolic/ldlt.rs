//! Forward dynamics as one symbolic program: `M = L D Lᵀ` unrolled over the inertia
//! matrix's DAG (in the order [`Elimination`] gives: a tree's from the leaves, so its
//! branch-induced zeros stay zero), the solve for `q̈ = M⁻¹ (τ − C q̇ − G)`, and
//! `M⁻¹ = Wᵀ D⁻¹ W` with `W = L⁻¹`, all as nodes of the arena the inertia lives in.
//!
//! Being nodes, they are what every consumer sees alike: the emitter prints them, the
//! operation counter counts them (structural zeros of `M` fold away, shared pivots count
//! once), and the tape runs them, so an interpreted model and the generated crate compute
//! the same bits. The one division is [`Arena::recip`], `1/d` for a positive pivot and NaN
//! otherwise: a matrix that is not positive definite gives NaN, never a trap.
//!
//! The statements are Banachiewicz's order (row by row, each entry a left-to-right sum), so
//! the rounding is that of the textbook loop.

// Triangle index arithmetic reads best as the textbook's loops.
#![allow(clippy::needless_range_loop)]

use crate::expr::{Arena, ExprId, Var};

/// The factors of `M = L D Lᵀ`, as nodes.
#[derive(Debug, Clone)]
pub(crate) struct Factors {
    /// `l[i][j]` for `j < i` (unit lower triangle; other entries unused).
    l: Vec<Vec<ExprId>>,
    /// `1 / d_i` (NaN unless the pivot `d_i` is positive).
    r: Vec<ExprId>,
}

/// `M = L D Lᵀ` of the symmetric `m` (its upper triangle is read).
pub(crate) fn factor(ar: &mut Arena, m: &[Vec<ExprId>]) -> Factors {
    let n = m.len();
    let zero = ar.zero();
    let mut l = vec![vec![zero; n]; n];
    // e[i][k] = l[i][k] d[k], kept for the next rows' sums.
    let mut e = vec![vec![zero; n]; n];
    let mut r = vec![zero; n];
    for i in 0..n {
        for j in 0..i {
            let mut acc = m[j][i];
            for k in 0..j {
                let t = ar.mul(e[i][k], l[j][k]);
                acc = ar.sub(acc, t);
            }
            e[i][j] = acc;
            l[i][j] = ar.mul(acc, r[j]);
        }
        let mut d = m[i][i];
        for k in 0..i {
            let t = ar.mul(e[i][k], l[i][k]);
            d = ar.sub(d, t);
        }
        r[i] = ar.recip(d);
    }
    Factors { l, r }
}

/// `x` with `L D Lᵀ x = b`.
pub(crate) fn solve(ar: &mut Arena, f: &Factors, b: &[ExprId]) -> Vec<ExprId> {
    let n = b.len();
    let mut y = Vec::with_capacity(n);
    for i in 0..n {
        let mut acc = b[i];
        for k in 0..i {
            let t = ar.mul(f.l[i][k], y[k]);
            acc = ar.sub(acc, t);
        }
        y.push(acc);
    }
    let mut x = vec![ar.zero(); n];
    for i in (0..n).rev() {
        let mut acc = ar.mul(y[i], f.r[i]);
        for k in i + 1..n {
            let t = ar.mul(f.l[k][i], x[k]);
            acc = ar.sub(acc, t);
        }
        x[i] = acc;
    }
    x
}

/// `M⁻¹ = Wᵀ D⁻¹ W` with `W = L⁻¹`, row-major (`[i][j]` and `[j][i]` one node).
pub(crate) fn inverse(ar: &mut Arena, f: &Factors) -> Vec<Vec<ExprId>> {
    let n = f.r.len();
    let zero = ar.zero();
    // w[i][j] for i > j; the unit diagonal is implicit.
    let mut w = vec![vec![zero; n]; n];
    for j in 0..n {
        for i in j + 1..n {
            let mut acc = ar.neg(f.l[i][j]);
            for k in j + 1..i {
                let t = ar.mul(f.l[i][k], w[k][j]);
                acc = ar.sub(acc, t);
            }
            w[i][j] = acc;
        }
    }
    let mut v = vec![vec![zero; n]; n];
    for i in 0..n {
        for j in i..n {
            let mut acc: Option<ExprId> = None;
            for k in j..n {
                let t = match (k == i, k == j) {
                    (true, true) => f.r[k],
                    (false, true) => ar.mul(w[k][i], f.r[k]),
                    (true, false) => ar.mul(w[k][j], f.r[k]),
                    (false, false) => {
                        let p = ar.mul(w[k][i], w[k][j]);
                        ar.mul(p, f.r[k])
                    }
                };
                acc = Some(match acc {
                    None => t,
                    Some(a) => ar.add(a, t),
                });
            }
            let entry = acc.unwrap_or(zero);
            v[i][j] = entry;
            v[j][i] = entry;
        }
    }
    v
}

/// The order in which the factorisation eliminates the joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Elimination {
    /// Base to tip, `M = L D Lᵀ`: a chain's `M` is dense, and this is the textbook loop.
    FromBase,
    /// Last joint first, `M = Lᵀ D L` (Featherstone's LTDL): on a tree whose joints come
    /// after their parents, eliminating children before parents creates no fill, so the
    /// factors keep the branch-induced zeros of `M` and cost only the pairs of joints on
    /// one branch. It is the base-to-tip program on `M` with its joints in reverse order.
    FromLeaves,
}

impl Elimination {
    /// The order for `robot`: from the base for a serial chain on a fixed base (what chains
    /// have always computed), from the leaves for any other tree and a floating base (whose
    /// six coordinates are every joint's ancestors).
    pub fn of(robot: &crate::model::Robot) -> Elimination {
        if robot.is_chain() && robot.floating.is_none() {
            Elimination::FromBase
        } else {
            Elimination::FromLeaves
        }
    }

    /// Position `a` of the elimination order holds joint `order[a]`.
    fn order(self, n: usize) -> Vec<usize> {
        match self {
            Elimination::FromBase => (0..n).collect(),
            Elimination::FromLeaves => (0..n).rev().collect(),
        }
    }
}

/// Forward dynamics and the inverse inertia of one model, as nodes.
#[derive(Debug, Clone)]
pub struct ForwardProgram {
    /// `q̈ = M⁻¹ (τ − C q̇ − G)`, in the joint variables and [`Var::Tau`].
    pub forward_dynamics: Vec<ExprId>,
    /// `M⁻¹(q)`, row-major, the two triangles the same nodes.
    pub inverse_inertia: Vec<Vec<ExprId>>,
    /// `(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)` at `(q, q̇, τ)`: `−M⁻¹ ∂τ/∂q` and `−M⁻¹ ∂τ/∂q̇` at the
    /// accelerations forward dynamics gives, and the inverse from the same factors.
    pub forward_derivatives: [Vec<Vec<ExprId>>; 3],
    /// `forward_derivatives` before its two products: `(∂τ/∂q, ∂τ/∂q̇)` at the
    /// accelerations forward dynamics gives, and `M⁻¹` — one program sharing the
    /// trigonometry, `M` and its factors, for a model too large to unroll the products
    /// (`2 n³` operations), which it forms by loops.
    pub forward_derivatives_parts: [Vec<Vec<ExprId>>; 3],
}

impl ForwardProgram {
    /// The program over `inertia` (`M`), `bias` (`C q̇ + G`) and the torque's derivatives
    /// (in `q̈`, which forward dynamics' accelerations replace), all in `ar`, factoring in
    /// the order `elimination`.
    pub fn new(
        ar: &mut Arena,
        elimination: Elimination,
        inertia: &[Vec<ExprId>],
        bias: &[ExprId],
        torque_dq: &[Vec<ExprId>],
        torque_dqd: &[Vec<ExprId>],
    ) -> ForwardProgram {
        let n = bias.len();
        let order = elimination.order(n);
        let permuted: Vec<Vec<ExprId>> =
            order.iter().map(|&i| order.iter().map(|&j| inertia[i][j]).collect()).collect();
        let f = factor(ar, &permuted);
        let b: Vec<ExprId> = order
            .iter()
            .map(|&i| {
                let tau = ar.var(Var::Tau(i as u8));
                ar.sub(tau, bias[i])
            })
            .collect();
        let x = solve(ar, &f, &b);
        let mut forward_dynamics = vec![ar.zero(); n];
        for (a, &i) in order.iter().enumerate() {
            forward_dynamics[i] = x[a];
        }
        let v = inverse(ar, &f);
        let mut inverse_inertia = vec![vec![ar.zero(); n]; n];
        for (a, &i) in order.iter().enumerate() {
            for (b, &j) in order.iter().enumerate() {
                inverse_inertia[i][j] = v[a][b];
            }
        }
        // ∂τ/∂q at the accelerations forward dynamics gives.
        let flat: Vec<ExprId> = torque_dq.iter().flatten().copied().collect();
        let at = crate::expr::substitute(ar, &flat, &mut |_, v| match v {
            Var::Qdd(j) => forward_dynamics.get(usize::from(j)).copied(),
            _ => None,
        });
        let dq: Vec<Vec<ExprId>> = at.chunks(n.max(1)).map(<[ExprId]>::to_vec).collect();
        let product = |ar: &mut Arena, a: &[Vec<ExprId>]| -> Vec<Vec<ExprId>> {
            (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| {
                            let mut acc = ar.zero();
                            for (k, row) in a.iter().enumerate() {
                                let t = ar.mul(inverse_inertia[i][k], row[j]);
                                acc = ar.sub(acc, t);
                            }
                            acc
                        })
                        .collect()
                })
                .collect()
        };
        let parts = [dq.clone(), torque_dqd.to_vec(), inverse_inertia.clone()];
        let dq = product(ar, &dq);
        let dqd = product(ar, torque_dqd);
        ForwardProgram {
            forward_dynamics,
            forward_derivatives: [dq, dqd, inverse_inertia.clone()],
            forward_derivatives_parts: parts,
            inverse_inertia,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Tape, TapeState};

    /// A constant 2×2 `M` folds to numbers: the program against the hand-worked inverse and
    /// solve, and NaN (never a trap) for a matrix that is not positive definite.
    fn program(m: [[f64; 2]; 2]) -> ([f64; 2], [[f64; 2]; 2]) {
        let mut ar = Arena::default();
        let mm: Vec<Vec<ExprId>> =
            m.iter().map(|row| row.iter().map(|&v| ar.constant(v)).collect()).collect();
        let bias = vec![ar.constant(1.0), ar.constant(-2.0)];
        let zero = vec![vec![ar.zero(); 2]; 2];
        let p = ForwardProgram::new(&mut ar, Elimination::FromBase, &mm, &bias, &zero, &zero);
        let mut roots = p.forward_dynamics.clone();
        roots.extend(p.inverse_inertia.iter().flatten());
        let tape = Tape::new(&ar, &roots);
        let tau = [3.0, 0.5];
        let st =
            TapeState { sin: &[], cos: &[], q: &[], qd: &[], qdd: &[], tau: &tau, params: &[] };
        let mut out = [0.0; 6];
        tape.eval(&st, &mut Vec::new(), &mut out);
        ([out[0], out[1]], [[out[2], out[3]], [out[4], out[5]]])
    }

    #[test]
    fn the_program_solves_and_inverts_by_hand() {
        let (x, inv) = program([[4.0, 1.0], [1.0, 3.0]]);
        // det 11: M⁻¹ = [[3, −1], [−1, 4]] / 11; b = τ − bias = [2, 2.5].
        let want_inv = [[3.0 / 11.0, -1.0 / 11.0], [-1.0 / 11.0, 4.0 / 11.0]];
        let want_x = [(3.0 * 2.0 - 2.5) / 11.0, (-2.0 + 4.0 * 2.5) / 11.0];
        for i in 0..2 {
            assert!((x[i] - want_x[i]).abs() < 1e-15, "{x:?} vs {want_x:?}");
            for j in 0..2 {
                assert!((inv[i][j] - want_inv[i][j]).abs() < 1e-15, "{inv:?}");
            }
        }
        assert_eq!(inv[0][1].to_bits(), inv[1][0].to_bits(), "one node for both triangles");
    }

    #[test]
    fn a_matrix_that_is_not_positive_definite_gives_nan() {
        for m in [[[1.0, 2.0], [2.0, 1.0]], [[0.0, 0.0], [0.0, 1.0]], [[-1.0, 0.0], [0.0, 1.0]]] {
            let (x, inv) = program(m);
            assert!(x.iter().chain(inv.iter().flatten()).any(|v| v.is_nan()), "{m:?}: {x:?}");
        }
    }
}
