//! A named frame's kinematics from spatial motion vectors, body by body in each body's own
//! axes (Featherstone's recursion; Pinocchio's `forwardKinematics` and frame getters):
//!
//! ```text
//! v_i = X_i v_parent + s_i q̇_i        a_i = X_i a_parent + s_i q̈_i + v_i × s_i q̇_i
//! ```
//!
//! `X_i` the motion transform parent → body, `s_i` the joint's axis as a twist, a floating
//! base's `v`, `a` its six coordinates (a fixed base at rest). The frame's twist and spatial
//! acceleration are its body's moved by its placement; the reference then turns them
//! (`Local` as they are, `LocalWorldAligned` rotated into the world's axes, `World` moved to
//! the world's origin); the classical acceleration adds `ω × v` to the linear part, in that
//! reference. A Jacobian column is the twist at one unit rate. Nothing here is shared with
//! the symbolic frames, which carry world-axes point velocities (`symbolic/frames.rs`).

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use super::{NumericEngine, StateError, kinematics};
use crate::model::{JointKind, Pose, Reference};

/// One frame's kinematics at one state, in one reference.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameKinematics {
    /// World ← frame, homogeneous.
    pub pose: nalgebra::Matrix4<f64>,
    /// 6 × nv, linear rows then angular: `velocity = J q̇`.
    pub jacobian: DMatrix<f64>,
    /// The twist, linear then angular.
    pub velocity: Vector6<f64>,
    /// The spatial acceleration `J q̈ + J̇ q̇`.
    pub acceleration: Vector6<f64>,
    /// The spatial acceleration's linear part plus `ω × v`, the angular part unchanged.
    pub classical_acceleration: Vector6<f64>,
    /// The classical acceleration at `q̈ = 0`.
    pub jdot_qd: Vector6<f64>,
    /// The task-space inertia of `jacobian` (`None` where not asked for).
    pub operational_inertia: Option<OperationalInertia>,
}

/// `Λ = (J M⁻¹ Jᵀ)⁻¹` and `J̄ = M⁻¹ Jᵀ Λ` of a frame's 6-D task and of its linear 3-D one;
/// NaN where `M` or the task is singular.
#[derive(Debug, Clone, PartialEq)]
pub struct OperationalInertia {
    /// `Λ`, 6 × 6.
    pub inertia: DMatrix<f64>,
    /// `J̄`, nv × 6.
    pub inverse: DMatrix<f64>,
    /// `Λ` of the linear rows, 3 × 3.
    pub linear_inertia: DMatrix<f64>,
    /// `J̄` of the linear rows, nv × 3.
    pub linear_inverse: DMatrix<f64>,
}

/// `(Λ, J̄)` of the task `j` with `M = m`, by Cholesky factorisations (nalgebra's).
fn task(m: &DMatrix<f64>, j: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let nan = |r, c| DMatrix::from_element(r, c, f64::NAN);
    let (k, n) = j.shape();
    let Some(mc) = m.clone().cholesky() else { return (nan(k, k), nan(n, k)) };
    let b = mc.solve(&j.transpose());
    let a = j * &b;
    let Some(ac) = a.cholesky() else { return (nan(k, k), nan(n, k)) };
    let lambda = ac.inverse();
    let bar = b * &lambda;
    (lambda, bar)
}

/// A twist (or spatial acceleration) `(linear, angular)`.
pub(super) type Twist = (Vector3<f64>, Vector3<f64>);

/// `m` (given in frame `b`'s axes at its origin) in frame `a`'s, where `a_T_b` is `t`.
fn into(t: &Pose, (v, w): Twist) -> Twist {
    let r = t.rotation.matrix();
    let wa = r * w;
    (r * v + t.translation.vector.cross(&wa), wa)
}

/// `m` (in `b`'s axes) in frame `c`'s, where `b_T_c` is `t`: the inverse of [`into`].
fn onto(t: &Pose, (v, w): Twist) -> Twist {
    let rt: Matrix3<f64> = t.rotation.matrix().transpose();
    (rt * (v + w.cross(&t.translation.vector)), rt * w)
}

/// The motion cross product `v × m`.
fn cross((v, w): Twist, (mv, mw): Twist) -> Twist {
    (w.cross(&mv) + v.cross(&mw), w.cross(&mw))
}

fn add(a: Twist, b: Twist) -> Twist {
    (a.0 + b.0, a.1 + b.1)
}

fn scale(k: f64, (v, w): Twist) -> Twist {
    (k * v, k * w)
}

fn six((v, w): Twist) -> Vector6<f64> {
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// Frame 0's and every body's twist and spatial acceleration in its own axes at its origin,
/// at the chain coordinates `coordinates` and the velocity `qd`, acceleration `qdd` (a
/// floating base's six first).
pub(super) fn body_motions(
    r: &crate::model::Robot,
    coordinates: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> ((Twist, Twist), Vec<(Twist, Twist)>) {
    let k = r.velocity_offset();
    let zero = Vector3::zeros();
    let start = if r.floating.is_some() {
        let part = |x: &[f64], at: usize| Vector3::new(x[at], x[at + 1], x[at + 2]);
        ((part(qd, 0), part(qd, 3)), (part(qdd, 0), part(qdd, 3)))
    } else {
        ((zero, zero), (zero, zero))
    };
    let (rates, accelerations) = (r.chain_rates(&qd[k..]), r.chain_rates(&qdd[k..]));
    let mut out: Vec<(Twist, Twist)> = Vec::with_capacity(r.joints.len());
    for (i, j) in r.joints.iter().enumerate() {
        let (vp, ap) = j.parent.map_or(start, |p| out[p]);
        let t = j.transform(coordinates[i]);
        let axis = j.axis.into_inner();
        let s = match j.kind {
            JointKind::Revolute => (zero, axis),
            JointKind::Prismatic => (axis, zero),
        };
        let vi = add(onto(&t, vp), scale(rates[i], s));
        let ai = add(add(onto(&t, ap), scale(accelerations[i], s)), cross(vi, scale(rates[i], s)));
        out.push((vi, ai));
    }
    (start, out)
}

impl NumericEngine<'_> {
    /// Frame `f` (an index into [`Robot::frames`](crate::Robot::frames)) at `(q, qd, qdd)`,
    /// in `reference`; with `task`, its operational-space inertia too (from `M`, one RNE per
    /// column).
    pub fn frame(
        &self,
        f: usize,
        reference: Reference,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        with_task: bool,
    ) -> Result<FrameKinematics, StateError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let r = self.robot;
        let (base, joints) = self.base_pose(q);
        let coordinates = r.chain_coordinates(joints);
        let poses = kinematics::body_poses(r, &base, &coordinates);
        let pose = r.frame_pose(f, &base, &poses);
        let express = |(v, w): Twist| match reference {
            Reference::Local => (v, w),
            Reference::LocalWorldAligned => (pose.rotation * v, pose.rotation * w),
            Reference::World => into(&pose, (v, w)),
        };
        // The frame's local twist and spatial acceleration.
        let local = |qd: &[f64], qdd: &[f64]| -> (Twist, Twist) {
            let (start, bodies) = body_motions(r, &coordinates, qd, qdd);
            let frame = &r.frames[f];
            let (vb, ab) = frame.body.map_or(start, |b| bodies[b]);
            (onto(&frame.placement, vb), onto(&frame.placement, ab))
        };
        let classical = |(v, a): (Twist, Twist)| {
            let (v, a) = (express(v), express(a));
            six((a.0 + v.1.cross(&v.0), a.1))
        };
        let zero = vec![0.0; r.nv()];
        let (v, a) = local(qd, qdd);
        let n = r.nv();
        let mut jacobian = DMatrix::zeros(6, n);
        let mut e = vec![0.0; n];
        for c in 0..n {
            e[c] = 1.0;
            jacobian.set_column(c, &six(express(local(&e, &zero).0)));
            e[c] = 0.0;
        }
        let operational_inertia = with_task.then(|| -> Result<_, StateError> {
            let m = self.inertia(q)?;
            let (inertia, inverse) = task(&m, &jacobian);
            let (linear_inertia, linear_inverse) = task(&m, &jacobian.rows(0, 3).into_owned());
            Ok(OperationalInertia { inertia, inverse, linear_inertia, linear_inverse })
        });
        Ok(FrameKinematics {
            operational_inertia: operational_inertia.transpose()?,
            pose: pose.to_homogeneous(),
            jacobian,
            velocity: six(express(v)),
            acceleration: six(express(a)),
            classical_acceleration: classical((v, a)),
            jdot_qd: classical(local(qd, &zero)),
        })
    }
}
