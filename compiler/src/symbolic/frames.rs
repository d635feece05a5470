//! A named frame's kinematics in symbols: its pose, Jacobian, velocity, spatial and classical
//! accelerations and the drift `J̇ q̇`, each in the three [`Reference`]s (Pinocchio's
//! `getFrameJacobian`, `getFrameVelocity`, `getFrameAcceleration`,
//! `getFrameClassicalAcceleration`).
//!
//! Everything is built from six world-axes quantities of the frame: its rotation `R` and
//! origin `p`, the origin's velocity `ṗ` and acceleration `p̈`, the angular velocity `ω`
//! and acceleration `ω̇`. One pass from the base to the frame's body carries them
//! (Craig's outward recursion in world axes):
//!
//! ```text
//! revolute   ω = ω_k + z q̇        ω̇ = ω̇_k + ω_k × z q̇ + z q̈
//!            ṗ = ṗ_k + ω_k × d     p̈ = p̈_k + ω̇_k × d + ω_k × (ω_k × d)
//! prismatic  ṗ, p̈ as above plus z q̇ and 2 ω_k × z q̇ + z q̈;  ω, ω̇ the parent's
//! ```
//!
//! with `d = p − p_k` the offset from the parent's origin. A floating base starts it with
//! `ω = R ω_b`, `ṗ = R v_b`, `ω̇ = R ω̇_b`, `p̈ = R (a_b + ω_b × v_b)` (its velocity and its
//! spatial acceleration are in its axes). Then, per reference:
//!
//! ```text
//!                      velocity        spatial acceleration     classical (linear part)
//! LocalWorldAligned    (ṗ, ω)          (p̈ − ω × ṗ, ω̇)           p̈
//! Local                Rᵀ of LWA       Rᵀ of LWA                Rᵀ p̈
//! World                (ṗ + p × ω, ω)  (p̈ − ω × ṗ + p × ω̇, ω̇)   spatial + ω × linear velocity
//! ```
//!
//! the classical acceleration's angular part being the spatial one's. `jdot_qd` is the
//! classical acceleration at `q̈ = 0`. The Jacobian is [`World::point_jacobian`] at `p`,
//! turned the same way as the velocity, in `LocalWorldAligned` and `World`; the `Local` one
//! is built in the frame's own axes by a backward recursion over the supporting joints
//! (`local_jacobian`), which never forms the world pose (a floating foot's: 35
//! multiplications against 202 through the world).

use super::chain::SymJoint;
use super::kinematics::{World, homogeneous};
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId, Var};
use crate::model::{JointKind, Reference, Robot};

/// One frame's functions, as nodes; each array in [`Reference::ALL`]'s order.
#[derive(Debug, Clone)]
pub struct FrameDags {
    /// Its index in [`Robot::frames`].
    pub frame: usize,
    /// World ← frame, 4 × 4 homogeneous, row-major.
    pub pose: Vec<Vec<ExprId>>,
    /// 6 × nv, rows linear then angular.
    pub jacobian: [Vec<Vec<ExprId>>; 3],
    /// The spatial velocity `J q̇`, linear then angular.
    pub velocity: [Vec<ExprId>; 3],
    /// The spatial acceleration `J q̈ + J̇ q̇`.
    pub acceleration: [Vec<ExprId>; 3],
    /// The classical acceleration: the spatial one's linear part plus `ω × v`.
    pub classical_acceleration: [Vec<ExprId>; 3],
    /// The classical acceleration at `q̈ = 0`: the drift `J̇ q̇` a task-space controller
    /// subtracts.
    pub jdot_qd: [Vec<ExprId>; 3],
    /// The task-space inertia of the frame's Jacobian in each reference (empty until
    /// [`SymbolicDynamics::add_operational_inertia`](super::SymbolicDynamics::add_operational_inertia)).
    pub operational_inertia: Vec<TaskInertia>,
}

/// `Λ = (J M⁻¹ Jᵀ)⁻¹` and `J̄ = M⁻¹ Jᵀ Λ` of a frame's 6-D task and of its 3-D linear one.
#[derive(Debug, Clone)]
pub struct TaskInertia {
    /// `Λ`, 6 × 6.
    pub inertia: Vec<Vec<ExprId>>,
    /// `J̄`, nv × 6.
    pub inverse: Vec<Vec<ExprId>>,
    /// `Λ` of the linear rows, 3 × 3.
    pub linear_inertia: Vec<Vec<ExprId>>,
    /// `J̄` of the linear rows, nv × 3.
    pub linear_inverse: Vec<Vec<ExprId>>,
}

/// The world-axes motion of a point: `(ω, ṗ, ω̇, p̈)`.
type Motion = (V3, V3, V3, V3);

/// The functions of frame `f` of `robot`.
pub(crate) fn frame(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    world: &World,
    f: usize,
) -> FrameDags {
    let at = &robot.frames[f];
    let (r, p) = world.frame(ar, at.body, &at.placement);
    let lwa = world.point_jacobian(ar, robot, joints, at.body, p);
    let jacobian = Reference::ALL.map(|reference| {
        if reference == Reference::Local {
            return local_jacobian(ar, robot, joints, at);
        }
        let columns = lwa[0].len();
        let mut out = vec![vec![ar.zero(); columns]; 6];
        for c in 0..columns {
            let v = [lwa[0][c], lwa[1][c], lwa[2][c]];
            let w = [lwa[3][c], lwa[4][c], lwa[5][c]];
            let (v, w) = twist(ar, reference, &r, p, v, w);
            for k in 0..3 {
                out[k][c] = v[k];
                out[3 + k][c] = w[k];
            }
        }
        out
    });
    let with = motion(ar, robot, joints, world, at.body, p, true);
    let drift = motion(ar, robot, joints, world, at.body, p, false);
    let velocity = Reference::ALL.map(|reference| {
        let (v, w) = twist(ar, reference, &r, p, with.1, with.0);
        concat(v, w)
    });
    let spatial = |ar: &mut Arena, m: &Motion, reference| {
        let (w, v, wd, a) = *m;
        // LWA: (p̈ − ω × ṗ, ω̇); the other two turn it as a twist.
        let wv = vector::cross(ar, w, v);
        let nwv = wv.map(|x| ar.neg(x));
        let lin = vector::add(ar, a, nwv);
        twist(ar, reference, &r, p, lin, wd)
    };
    let classical = |ar: &mut Arena, m: &Motion, reference| {
        let (w, v, wd, a) = *m;
        match reference {
            Reference::LocalWorldAligned => concat(a, wd),
            Reference::Local => {
                let (a, wd) = (vector::mat_t_vec(ar, &r, a), vector::mat_t_vec(ar, &r, wd));
                concat(a, wd)
            }
            Reference::World => {
                let (lin, ang) = spatial(ar, m, reference);
                let (vel, _) = twist(ar, reference, &r, p, v, w);
                let turn = vector::cross(ar, w, vel);
                concat(vector::add(ar, lin, turn), ang)
            }
        }
    };
    let acceleration = Reference::ALL.map(|reference| {
        let (lin, ang) = spatial(ar, &with, reference);
        concat(lin, ang)
    });
    let classical_acceleration = Reference::ALL.map(|reference| classical(ar, &with, reference));
    let jdot_qd = Reference::ALL.map(|reference| classical(ar, &drift, reference));
    FrameDags {
        frame: f,
        pose: homogeneous(ar, (r, p)),
        jacobian,
        velocity,
        acceleration,
        classical_acceleration,
        jdot_qd,
        operational_inertia: Vec::new(),
    }
}

/// The frame's Jacobian in its own axes (`Local`), by the backward recursion from the frame
/// to the root: `(R, p)`, the body of each supporting joint in the frame's axes (its
/// rotation and origin), starts at the placement's inverse and steps to the parent by
/// `R ← R R_mᵀ R_fᵀ`, `p ← p − R R_f p_j`; a revolute joint's column is `(p × R k, R k)`, a
/// prismatic one's `(R k, 0)`, a floating base's as a revolute joint per axis at its
/// origin and a prismatic one. Nothing of the world enters: the base's pose does not.
fn local_jacobian(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    at: &crate::model::Frame,
) -> Vec<Vec<ExprId>> {
    let n = joints.len();
    let mut chain = vec![vec![ar.zero(); n]; 6];
    let placement_t = at.placement.rotation.matrix().transpose();
    let mut r = vector::cmat(ar, &placement_t);
    let mut p = vector::constant(ar, &(-(placement_t * at.placement.translation.vector)));
    let mut body = at.body;
    while let Some(i) = body {
        let j = &joints[i];
        let axis = vector::mat_vec(ar, &r, j.k);
        let (v, w) = match j.kind {
            JointKind::Revolute => (vector::cross(ar, p, axis), axis),
            JointKind::Prismatic => (axis, vector::zero(ar)),
        };
        for row in 0..3 {
            chain[row][i] = v[row];
            chain[row + 3][i] = w[row];
        }
        // The parent's body in the frame's axes: its frame ← body `R_f R_m`, origin `R_f p_j`.
        let rm_t: M3 = core::array::from_fn(|a| core::array::from_fn(|b| j.rm[b][a]));
        let turned = vector::mat_mat(ar, &r, &rm_t);
        let rf_t = vector::cmat(ar, &j.rf.transpose());
        r = vector::mat_mat(ar, &turned, &rf_t);
        let offset = vector::cmat_vec(ar, &j.rf, j.p);
        let offset = vector::mat_vec(ar, &r, offset);
        let back = offset.map(|c| ar.neg(c));
        p = vector::add(ar, p, back);
        body = robot.joints[i].parent;
    }
    let chain = super::mimic::Selection::new(robot).jacobian(ar, chain);
    if robot.floating.is_none() {
        return chain;
    }
    // The frame's origin is its own axes' zero.
    let origin = vector::zero(ar);
    let mut out = super::kinematics::base_columns(ar, (r, p), origin);
    for (o, c) in out.iter_mut().zip(chain) {
        o.extend(c);
    }
    out
}

/// A twist `(v, ω)` given in world axes at the frame's origin `p` (LWA), in `reference`:
/// `Rᵀ` of both (local), or the linear part moved to the world's origin, `v + p × ω`.
fn twist(ar: &mut Arena, reference: Reference, r: &M3, p: V3, v: V3, w: V3) -> (V3, V3) {
    match reference {
        Reference::LocalWorldAligned => (v, w),
        Reference::Local => (vector::mat_t_vec(ar, r, v), vector::mat_t_vec(ar, r, w)),
        Reference::World => {
            let pw = vector::cross(ar, p, w);
            (vector::add(ar, v, pw), w)
        }
    }
}

fn concat(a: V3, b: V3) -> Vec<ExprId> {
    a.into_iter().chain(b).collect()
}

/// `(ω, ṗ, ω̇, p̈)` of the point `x` (world) fixed to `body`, in world axes, by the outward
/// recursion from the base; `accelerations` false sets `q̈ = 0` (the drift).
pub(crate) fn motion(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    world: &World,
    body: Option<usize>,
    x: V3,
    accelerations: bool,
) -> Motion {
    let zero = vector::zero(ar);
    let (r0, p0) = world.base;
    let mut m: Motion = match robot.floating {
        None => (zero, zero, zero, zero),
        Some(_) => {
            let var = |ar: &mut Arena, f: fn(u8) -> Var, k: [u8; 3]| k.map(|i| ar.var(f(i)));
            let (v, w) = (var(ar, Var::Qd, [0, 1, 2]), var(ar, Var::Qd, [3, 4, 5]));
            let (a, wd) = if accelerations {
                (var(ar, Var::Qdd, [0, 1, 2]), var(ar, Var::Qdd, [3, 4, 5]))
            } else {
                (zero, zero)
            };
            let wv = vector::cross(ar, w, v);
            let acc = vector::add(ar, a, wv);
            (
                vector::mat_vec(ar, &r0, w),
                vector::mat_vec(ar, &r0, v),
                vector::mat_vec(ar, &r0, wd),
                vector::mat_vec(ar, &r0, acc),
            )
        }
    };
    let mut path: Vec<usize> = std::iter::successors(body, |&i| robot.joints[i].parent).collect();
    path.reverse();
    let mut origin = p0;
    for i in path {
        let (_, p, z) = world.bodies[i];
        m = carry(ar, m, origin, p);
        let j = &joints[i];
        let qdd = if accelerations { j.qdd } else { ar.zero() };
        let (w, v, wd, a) = m;
        let zq = vector::scale(ar, j.qd, z);
        let zqq = vector::scale(ar, qdd, z);
        let wzq = vector::cross(ar, w, zq);
        m = match j.kind {
            JointKind::Revolute => {
                let wd = vector::add(ar, wd, wzq);
                (vector::add(ar, w, zq), v, vector::add(ar, wd, zqq), a)
            }
            JointKind::Prismatic => {
                let two = vector::scale_const(ar, 2.0, wzq);
                let a = vector::add(ar, a, two);
                (w, vector::add(ar, v, zq), wd, vector::add(ar, a, zqq))
            }
        };
        origin = p;
    }
    carry(ar, m, origin, x)
}

/// The motion of the point `to` rigidly attached to the point `from` (their rotation the
/// same): `ṗ + ω × d`, `p̈ + ω̇ × d + ω × (ω × d)`, `d = to − from`.
fn carry(ar: &mut Arena, (w, v, wd, a): Motion, from: V3, to: V3) -> Motion {
    let nf = from.map(|c| ar.neg(c));
    let d = vector::add(ar, to, nf);
    let wd_d = vector::cross(ar, wd, d);
    let w_d = vector::cross(ar, w, d);
    let w_w_d = vector::cross(ar, w, w_d);
    let a = vector::add(ar, a, wd_d);
    (w, vector::add(ar, v, w_d), wd, vector::add(ar, a, w_w_d))
}
