//! The model as a family of functions: analytic derivatives of the torque and the
//! Christoffel-form Coriolis matrix, differentiated in the arena of [`SymbolicDynamics`].
//!
//! `∂τ/∂q` is forward mode (`expr::tangent`): one sweep over the torque's DAG per joint
//! angle, the seed being `(S_j, C_j)`, `(C_j, −S_j)`. Reverse mode would need one sweep per
//! torque instead (no fewer than the `n` angles for a square Jacobian), and each of its
//! adjoints is a sum over a node's parents that the hash-consing cannot share between
//! outputs, while the forward tangents of one variable share every node with the primal
//! they differentiate.
//!
//! `∂τ/∂q̇` is not swept at all: the torque's velocity part is `Σ_jk Γ_ijk q̇_j q̇_k` with the
//! Christoffel symbols `Γ` symmetric in `j, k`, so `∂τ/∂q̇ = 2C` for the Christoffel-form
//! Coriolis matrix `C`, which is built from the `n` sweeps of `∂M/∂q_k` anyway. On the
//! Puma this halves the pair's cost against sweeping `q̇` too. (A floating base's velocity
//! is a quasi-velocity, with no Christoffel form: it sweeps `v`, and its Coriolis matrix is
//! Pinocchio's, from `∂τ/∂v` and `M` in closed form, `Derivatives::floating`.)
//! The derivatives are then factored like everything else: they are nodes of the same
//! arena.
//!
//! Forward dynamics, the inverse inertia and their derivatives are the `LDLᵀ` program of
//! `symbolic/ldlt.rs`, built on these DAGs in the same arena.

use crate::expr::{Arena, ExprId, Var, tangent};
use crate::model::{Angle, JointKind, Robot};
use crate::symbolic::SymbolicDynamics;

/// The derivative family's DAGs, in the arena of the [`SymbolicDynamics`] they came from.
#[derive(Debug, Clone)]
pub struct Derivatives {
    /// `∂τ_i/∂q_j`, row `i`, column `j`.
    pub torque_dq: Vec<Vec<ExprId>>,
    /// `∂τ_i/∂q̇_j`.
    pub torque_dqd: Vec<Vec<ExprId>>,
    /// `C(q, q̇)` with `C q̇ = coriolis` and `Ṁ = C + Cᵀ`:
    /// `C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k` on a fixed base; on a
    /// floating one Pinocchio's `computeCoriolisMatrix` (`Ṁ − 2C` skew-symmetric).
    pub coriolis_matrix: Vec<Vec<ExprId>>,
    /// `M(q) q̈`'s complement: `C(q, q̇) q̇ + G(q)`, the bias forward dynamics subtracts.
    pub bias: Vec<ExprId>,
}

/// Variables and the rates they move at, for `expr::tangent`.
type Seeds = Vec<(Var, ExprId)>;

/// The seeds of `∂/∂q_j` for independent joint `j`: its own `S_j`, `C_j` (or `q_j`), and
/// every mimic joint's own angle `m q_j + c` that moves with it (at `m` times the rate).
pub(crate) fn angle_seeds(ar: &mut Arena, angles: &[Angle], kind: JointKind, j: usize) -> Seeds {
    let j8 = j as u8;
    let mut seeds = match kind {
        JointKind::Revolute => {
            let (s, c) = (ar.var(Var::Sin(j8)), ar.var(Var::Cos(j8)));
            let minus_s = ar.neg(s);
            vec![(Var::Sin(j8), c), (Var::Cos(j8), minus_s)]
        }
        JointKind::Prismatic => {
            let c = angles.get(j).map_or(j8, |a| a.coordinate as u8);
            vec![(Var::Q(c), ar.one())]
        }
    };
    // The followers' own angles that move with this coordinate.
    let coordinate = angles.get(j).map_or(j, |a| a.coordinate);
    for (k, a) in angles.iter().enumerate().skip(j + 1) {
        if a.coordinate == coordinate {
            let k = k as u8;
            let (s, c, m) = (ar.var(Var::Sin(k)), ar.var(Var::Cos(k)), ar.constant(a.multiplier));
            let (mc, ms) = (ar.mul(m, c), ar.mul(m, s));
            let minus_ms = ar.neg(ms);
            seeds.extend([(Var::Sin(k), mc), (Var::Cos(k), minus_ms)]);
        }
    }
    seeds
}

/// The seeds of `∂/∂δ_k` for a floating base's tangent direction `k` (Pinocchio's
/// `integrate`: a translation `R δ` in the world, a rotation `R exp([δ]×)`): the origin
/// moves along column `k` of `R`, the quaternion `q` at `½ q ⊗ (e_k, 0)`.
fn base_seeds(ar: &mut Arena, k: usize) -> Seeds {
    if k < 3 {
        let rotation = crate::symbolic::base::rotation(ar);
        return (0..3).map(|i| (Var::Q(i as u8), rotation[i][k])).collect();
    }
    let [x, y, z, w] = [3u8, 4, 5, 6].map(|i| ar.var(Var::Q(i)));
    let half = ar.constant(0.5);
    let mut h = |a: ExprId, negative: bool| {
        let t = ar.mul(half, a);
        if negative { ar.neg(t) } else { t }
    };
    // (dx, dy, dz, dw) of ½ q ⊗ (e_k, 0) = ½ (w e_k + u × e_k, −u · e_k), u = (x, y, z).
    let d = match k {
        3 => [h(w, false), h(z, false), h(y, true), h(x, true)],
        4 => [h(z, true), h(w, false), h(x, false), h(y, true)],
        _ => [h(y, false), h(x, true), h(w, false), h(z, true)],
    };
    (3u8..7).zip(d).map(|(i, r)| (Var::Q(i), r)).collect()
}

/// The seeds of `∂/∂` velocity coordinate `k` in the tangent space: with `first_v = 6` a
/// floating base's six directions first ([`base_seeds`]), then the independent joints'
/// angles ([`angle_seeds`]; `kinds` theirs).
pub(crate) fn tangent_seeds(
    ar: &mut Arena,
    angles: &[Angle],
    kinds: &[JointKind],
    first_v: usize,
    k: usize,
) -> Seeds {
    if k < first_v {
        base_seeds(ar, k)
    } else {
        angle_seeds(ar, angles, kinds[k - first_v], k - first_v)
    }
}

impl Derivatives {
    /// The family of a floating-base model, in the tangent space (as Pinocchio's
    /// `computeRNEADerivatives`): `∂τ/∂q` along the base's six directions and the joints,
    /// `∂τ/∂v` directly, and Pinocchio's Coriolis matrix from it.
    ///
    /// The base's velocity is a quasi-velocity, which the Christoffel symbols of `M` do not
    /// cover. Pinocchio's `C = Σᵢ Jᵢᵀ (Iᵢ J̇ᵢ + Bᵢ Jᵢ)` is bilinear, `C(v) x = P(v, x)`,
    /// so `½ ∂τ/∂v · x = ½ (P(v, x) + P(x, v))`; and `P(v, x) − P(x, v) = M[:, base] (v_b ×
    /// x_b)`: in each body's force the `Bᵢ` terms and the joints' brackets cancel, leaving
    /// the inertia times the base's own bracket (`v_b × x_b`, the spatial cross product of
    /// its two twists) carried to the body. Hence `C = ½ ∂τ/∂v + ½ M[:, 0..6] (v_b×)` on the
    /// base's six columns: a few hundred operations on top of `∂τ/∂v`, against a recursion
    /// per column. The numeric engine computes Pinocchio's sum itself (world frame, `J̇` by
    /// differences), which the tests hold this to; `checks/external/floating_pinocchio.py`
    /// holds it to Pinocchio's.
    fn floating(
        ar: &mut Arena,
        gravity: nalgebra::Vector3<f64>,
        torque: Vec<ExprId>,
        inertia: &[Vec<ExprId>],
        bias: Vec<ExprId>,
        kinds: &[JointKind],
        angles: &[Angle],
    ) -> Derivatives {
        let n = torque.len();
        let transpose = |cols: Vec<Vec<ExprId>>| -> Vec<Vec<ExprId>> {
            (0..n).map(|i| (0..n).map(|j| cols[j][i]).collect()).collect()
        };
        // The base's pose enters the torque only through gravity in its axes, `g_b = Rᵀ g`,
        // as the origin accelerating by `−g_b`: `∂τ/∂g_b = −M[:, 0..3]`. Its position not at
        // all (columns 0..3 zero), and turning it by `exp(δ [e_k]×)` moves `g_b` at
        // `g_b × e_k`: column `3 + k` is `−M[:, 0..3] (g_b × e_k)`, three products a row,
        // where a tangent sweep through the quaternion carries gravity down every body.
        let rotation = crate::symbolic::base::rotation(ar);
        let g = crate::symbolic::vector::constant(ar, &gravity);
        let gb = crate::symbolic::vector::mat_t_vec(ar, &rotation, g);
        let zero = ar.zero();
        let dq: Vec<Vec<ExprId>> = (0..n)
            .map(|k| match k {
                0..3 => vec![zero; n],
                3..6 => {
                    let mut e = [zero; 3];
                    e[k - 3] = ar.one();
                    let turn = crate::symbolic::vector::cross(ar, gb, e);
                    inertia
                        .iter()
                        .map(|row| {
                            let pull =
                                crate::symbolic::vector::dot(ar, [row[0], row[1], row[2]], turn);
                            ar.neg(pull)
                        })
                        .collect()
                }
                _ => {
                    let seeds = tangent_seeds(ar, angles, kinds, 6, k);
                    tangent(ar, &torque, &seeds)
                }
            })
            .collect();
        let dv: Vec<Vec<ExprId>> = (0..n)
            .map(|k| {
                let one = ar.one();
                tangent(ar, &torque, &[(Var::Qd(k as u8), one)])
            })
            .collect();
        let torque_dqd = transpose(dv);
        let half = ar.constant(0.5);
        let mut coriolis_matrix: Vec<Vec<ExprId>> =
            torque_dqd.iter().map(|row| row.iter().map(|&x| ar.mul(half, x)).collect()).collect();
        // + ½ M[i, 0..6] (v_b × e_k) for the base's columns k, v_b = (v, ω):
        // (v, ω) × (u, μ) = (ω × u + v × μ, ω × μ), and a · (w × e) = (a × w) · e.
        let v = [0u8, 1, 2].map(|k| ar.var(Var::Qd(k)));
        let w = [3u8, 4, 5].map(|k| ar.var(Var::Qd(k)));
        for (row, m) in coriolis_matrix.iter_mut().zip(inertia) {
            let (linear, angular) = ([m[0], m[1], m[2]], [m[3], m[4], m[5]]);
            let lw = crate::symbolic::vector::cross(ar, linear, w);
            let lv = crate::symbolic::vector::cross(ar, linear, v);
            let aw = crate::symbolic::vector::cross(ar, angular, w);
            let ang = crate::symbolic::vector::add(ar, lv, aw);
            for (k, &extra) in lw.iter().chain(&ang).enumerate() {
                let t = ar.mul(half, extra);
                row[k] = ar.add(row[k], t);
            }
        }
        Derivatives { torque_dq: transpose(dq), torque_dqd, coriolis_matrix, bias }
    }

    /// Differentiates the torque and the inertia of `d` (built from `robot`) in `d`'s arena.
    pub fn new(d: &mut SymbolicDynamics, robot: &Robot) -> Derivatives {
        let n = d.dof();
        let kinds: Vec<JointKind> = robot.independent().iter().map(|j| j.kind).collect();
        let angles = d.angles.clone();
        let ar = &mut d.arena;
        if robot.floating.is_some() {
            return Derivatives::floating(
                ar,
                robot.gravity,
                d.torque.clone(),
                &d.inertia,
                d.bias.clone(),
                &kinds,
                &angles,
            );
        }
        let columns =
            |ar: &mut Arena, roots: &[ExprId], seeds: &dyn Fn(&mut Arena, usize) -> Seeds| {
                // Column j of the Jacobian of `roots`, transposed into rows at the end.
                let cols: Vec<Vec<ExprId>> = (0..n)
                    .map(|j| {
                        let s = seeds(ar, j);
                        tangent(ar, roots, &s)
                    })
                    .collect();
                (0..roots.len())
                    .map(|i| (0..n).map(|j| cols[j][i]).collect())
                    .collect::<Vec<Vec<ExprId>>>()
            };
        let torque = d.torque.clone();
        // ∂M/∂q_k over the upper triangle.
        let upper: Vec<ExprId> = (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .map(|(i, j)| d.inertia[i][j])
            .collect();
        let index = |i: usize, j: usize| {
            let (a, b) = if i <= j { (i, j) } else { (j, i) };
            a * n - a * (a + 1) / 2 + b
        };
        let dm: Vec<Vec<ExprId>> = (0..n)
            .map(|k| {
                let s = angle_seeds(ar, &angles, kinds[k], k);
                tangent(ar, &upper, &s)
            })
            .collect();
        // C_ij = ½ Σ_k Γ_ijk q̇_k with Γ symmetric in j, k; since τ's velocity part is
        // Σ_jk Γ_ijk q̇_j q̇_k, ∂τ/∂q̇ = 2C exactly: the sums below are both.
        let half = ar.constant(0.5);
        let mut coriolis_matrix = vec![vec![ar.zero(); n]; n];
        let mut torque_dqd = vec![vec![ar.zero(); n]; n];
        for i in 0..n {
            for j in 0..n {
                let mut acc = ar.zero();
                for k in 0..n {
                    let a = ar.add(dm[k][index(i, j)], dm[j][index(i, k)]);
                    let g = ar.sub(a, dm[i][index(j, k)]);
                    let qd = ar.var(Var::Qd(k as u8));
                    let t = ar.mul(g, qd);
                    acc = ar.add(acc, t);
                }
                torque_dqd[i][j] = acc;
                coriolis_matrix[i][j] = ar.mul(half, acc);
            }
        }
        let torque_dq = columns(ar, &torque, &|ar, j| angle_seeds(ar, &angles, kinds[j], j));
        let bias = d.bias.clone();
        Derivatives { torque_dq, torque_dqd, coriolis_matrix, bias }
    }
}
