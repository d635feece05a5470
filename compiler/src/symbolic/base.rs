//! A floating base in symbols (Pinocchio's free-flyer): its pose from the configuration's
//! first seven coordinates — the origin `x y z` and the quaternion `qx qy qz qw`, world ←
//! base —, its velocity and acceleration from the first six velocity coordinates (linear,
//! then angular, in its own axes). Its own body is one of the [`Inertials`](super::inertials::Inertials).
//!
//! The rotation is the quaternion's homogeneous form divided by its squared norm, so any
//! non-zero quaternion gives a rotation (as the numeric engine normalises) and a zero one
//! NaN ([`Arena::recip`]). The dynamics read the base's pose only through gravity, `Rᵀ g`;
//! the kinematics through its pose.

use super::vector::{M3, V3};
use crate::expr::{Arena, ExprId, Var};
use crate::model::Robot;

/// The floating base's symbols.
#[derive(Debug, Clone)]
pub(crate) struct FloatingBase {
    /// World ← base.
    pub rotation: M3,
    /// The base origin in the world.
    pub position: V3,
    /// `(ω, ω̇, v̇)` of the base in its axes, `v̇` the origin's acceleration `a + ω × v`.
    pub motion: (V3, V3, V3),
}

/// The floating base of `robot`, or `None` on a fixed base; `rates` and `accelerations`
/// false leave its velocity or acceleration out (gravity, Coriolis and bias passes).
pub(crate) fn floating(
    ar: &mut Arena,
    robot: &Robot,
    rates: bool,
    accelerations: bool,
) -> Option<FloatingBase> {
    robot.floating.as_ref()?;
    // (The quaternion's nodes first: the order the emitted locals follow.)
    let [x, y, z, w] = [3, 4, 5, 6].map(|k| ar.var(Var::Q(k)));
    let position = [0, 1, 2].map(|k| ar.var(Var::Q(k)));
    let rotation = rotation_of(ar, [x, y, z, w]);
    let zero = ar.zero();
    let rate = |ar: &mut Arena, k: u8| if rates { ar.var(Var::Qd(k)) } else { zero };
    let acc = |ar: &mut Arena, k: u8| if accelerations { ar.var(Var::Qdd(k)) } else { zero };
    let v = [0, 1, 2].map(|k| rate(ar, k));
    let omega = [3, 4, 5].map(|k| rate(ar, k));
    let a = [0, 1, 2].map(|k| acc(ar, k));
    let omega_dot = [3, 4, 5].map(|k| acc(ar, k));
    let wv = super::vector::cross(ar, omega, v);
    let vd = super::vector::add(ar, a, wv);
    Some(FloatingBase { rotation, position, motion: (omega, omega_dot, vd) })
}

/// World ← base: the rotation of the quaternion `Q(3..7)` (`qx qy qz qw`), its homogeneous
/// form divided by its squared norm.
pub(crate) fn rotation(ar: &mut Arena) -> M3 {
    let quaternion = [3, 4, 5, 6].map(|k| ar.var(Var::Q(k)));
    rotation_of(ar, quaternion)
}

/// The rotation of the quaternion `[x, y, z, w]`.
fn rotation_of(ar: &mut Arena, [x, y, z, w]: [ExprId; 4]) -> M3 {
    let sq = |ar: &mut Arena, a: ExprId| ar.mul(a, a);
    let [xx, yy, zz, ww] = [x, y, z, w].map(|a| sq(ar, a));
    let norm = ar.sum([xx, yy, zz, ww]);
    let r = ar.recip(norm);
    let two = ar.constant(2.0);
    // 2 (a b ± c d) / |q|², and (±a² ± b² ± c² ± d²) / |q|².
    let cross = |ar: &mut Arena, a: ExprId, b: ExprId, c: ExprId, d: ExprId, plus: bool| {
        let (ab, cd) = (ar.mul(a, b), ar.mul(c, d));
        let s = if plus { ar.add(ab, cd) } else { ar.sub(ab, cd) };
        let t = ar.mul(two, s);
        ar.mul(t, r)
    };
    let diagonal = |ar: &mut Arena, plus: [bool; 3]| {
        let mut acc = ww;
        for (term, p) in [xx, yy, zz].into_iter().zip(plus) {
            acc = if p { ar.add(acc, term) } else { ar.sub(acc, term) };
        }
        ar.mul(acc, r)
    };
    [
        [
            diagonal(ar, [true, false, false]),
            cross(ar, x, y, z, w, false),
            cross(ar, x, z, y, w, true),
        ],
        [
            cross(ar, x, y, z, w, true),
            diagonal(ar, [false, true, false]),
            cross(ar, y, z, x, w, false),
        ],
        [
            cross(ar, x, z, y, w, false),
            cross(ar, y, z, x, w, true),
            diagonal(ar, [false, false, true]),
        ],
    ]
}

/// Inverse dynamics with an unactuated floating base (RobCoGen's `id`): for the joints'
/// accelerations (the base's six of `Var::Qdd` ignored) the base acceleration that needs
/// no force on the base, then the joints' torques — `[a_base, τ_joints]`. With `τ₀` the
/// torque at zero base acceleration: `M_bb a = −τ₀_b` (a 6 × 6 `L D Lᵀ`), `τ = τ₀_j + M_jb a`.
pub(crate) fn floating_torque(
    ar: &mut Arena,
    torque: &[ExprId],
    inertia: &[Vec<ExprId>],
) -> Vec<ExprId> {
    let zero = ar.zero();
    let at_rest = crate::expr::substitute(ar, torque, &mut |_, v| match v {
        Var::Qdd(k) if k < 6 => Some(zero),
        _ => None,
    });
    let block: Vec<Vec<ExprId>> = inertia[..6].iter().map(|row| row[..6].to_vec()).collect();
    let f = super::ldlt::factor(ar, &block);
    let minus: Vec<ExprId> = at_rest[..6].iter().map(|&t| ar.neg(t)).collect();
    let a = super::ldlt::solve(ar, &f, &minus);
    let mut out = a.clone();
    for (j, &t0) in at_rest.iter().enumerate().skip(6) {
        let mut acc = t0;
        for (k, &ak) in a.iter().enumerate() {
            let t = ar.mul(inertia[j][k], ak);
            acc = ar.add(acc, t);
        }
        out.push(acc);
    }
    out
}
