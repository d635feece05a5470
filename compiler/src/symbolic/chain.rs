//! The chain in symbols: per joint its constant rotation and offset, and the motion as a
//! rotation matrix of `S_i`, `C_i` or a translation by the prismatic `q_i`.

use nalgebra::Matrix3;

use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId, Var};
use crate::model::{JointKind, Robot};

/// One joint, split as the recursions use it: previous body frame → (constant `rf`) →
/// joint frame → (motion) → body frame.
#[derive(Debug, Clone)]
pub(crate) struct SymJoint {
    pub kind: JointKind,
    /// The axis as constant expressions.
    pub k: V3,
    /// The constant rotation previous body → joint frame.
    pub rf: Matrix3<f64>,
    /// The motion's rotation joint frame → body frame (identity for prismatic joints).
    pub rm: M3,
    /// The body origin relative to the previous body's origin, in joint-frame axes
    /// (`rfᵀ · origin` plus `k d` for prismatic joints).
    pub p: V3,
    /// `qd_i` and `qdd_i`.
    pub qd: ExprId,
    pub qdd: ExprId,
}

/// Builds the symbolic chain; the joint variables enter as `S_k`, `C_k` (revolute) or
/// `q_k` (prismatic), `qd_k`, `qdd_k` of the independent joint `k`. A mimic joint has no
/// coordinate of its own: its motion is its leader's, scaled and offset (`sin`, `cos` of
/// `±θ_leader + δ` by the angle-sum identities; for another multiplier, those of its own
/// entry of [`Robot::angles`]).
pub(crate) fn chain(ar: &mut Arena, robot: &Robot) -> Vec<SymJoint> {
    let mut index = Vec::with_capacity(robot.joints.len());
    let mut k = 0u8;
    for j in &robot.joints {
        index.push(k);
        if j.mimic.is_none() {
            k += 1;
        }
    }
    // The joints' coordinates and rates come after a floating base's.
    let (first_q, first_v) = (robot.configuration_offset() as u8, robot.velocity_offset() as u8);
    // A follower with an angle of its own: its position in `Robot::angles`.
    let mut own = vec![None; robot.joints.len()];
    let mut next = k;
    for (i, j) in robot.joints.iter().enumerate() {
        if Robot::own_angle(j) {
            own[i] = Some(next);
            next += 1;
        }
    }
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let axis = j.axis.into_inner();
            let k = vector::constant(ar, &axis);
            let rf = *j.origin.rotation.matrix();
            let p0 = rf.transpose() * j.origin.translation.vector;
            // (own variable index, multiplier, extra constant offset of the coordinate)
            let (v, m, shift) = match j.mimic {
                None => (index[i], 1.0, 0.0),
                Some(mm) => (index[mm.leader], mm.multiplier, mm.offset),
            };
            let (rm, p) = match j.kind {
                JointKind::Revolute => {
                    let (s, c) = (ar.var(Var::Sin(v)), ar.var(Var::Cos(v)));
                    let (s, c) = match (j.mimic, own[i]) {
                        (None, _) => (s, c),
                        // sin and cos of m θ_l + δ, an angle of its own.
                        (Some(_), Some(a)) => (ar.var(Var::Sin(a)), ar.var(Var::Cos(a))),
                        (Some(mm), None) => {
                            // θ_f = m θ_l + δ, with θ = q + offset.
                            let delta = shift + j.offset - m * robot.joints[mm.leader].offset;
                            let (sd, cd) = crate::expr::exact_sin_cos(delta);
                            let (sd, cd) = (ar.constant(sd), ar.constant(cd));
                            let ms = if m < 0.0 { ar.neg(s) } else { s };
                            let (a, b) = (ar.mul(ms, cd), ar.mul(c, sd));
                            let sin = ar.add(a, b);
                            let (a, b) = (ar.mul(c, cd), ar.mul(ms, sd));
                            let cos = ar.sub(a, b);
                            (sin, cos)
                        }
                    };
                    (vector::axis_rotation(ar, &axis, s, c), vector::constant(ar, &p0))
                }
                JointKind::Prismatic => {
                    let q = ar.var(Var::Q(first_q + v));
                    let (mc, off) = (ar.constant(m), ar.constant(j.offset + shift));
                    let mq = ar.mul(mc, q);
                    let d = ar.add(mq, off);
                    let base = vector::constant(ar, &p0);
                    let along = vector::scale(ar, d, k);
                    (vector::cmat(ar, &Matrix3::identity()), vector::add(ar, base, along))
                }
            };
            let mc = ar.constant(m);
            let (qd, qdd) = (ar.var(Var::Qd(first_v + v)), ar.var(Var::Qdd(first_v + v)));
            SymJoint { kind: j.kind, k, rf, rm, p, qd: ar.mul(mc, qd), qdd: ar.mul(mc, qdd) }
        })
        .collect()
}

/// A force and moment at body `child`'s origin (body axes), carried to its parent's origin
/// in the parent's body axes: rotate through the motion, shift by the origin offset, then
/// rotate through the constant part.
pub(crate) fn to_parent(ar: &mut Arena, child: &SymJoint, f: V3, n: V3) -> (V3, V3) {
    let g = vector::mat_vec(ar, &child.rm, f);
    let h = vector::mat_vec(ar, &child.rm, n);
    joint_to_parent(ar, child, g, h)
}

/// A force and moment at joint `child`'s origin in its joint-frame axes (before the
/// motion), carried to the parent's origin in the parent's body axes.
pub(crate) fn joint_to_parent(ar: &mut Arena, child: &SymJoint, g: V3, h: V3) -> (V3, V3) {
    let pg = vector::cross(ar, child.p, g);
    let moment = vector::add(ar, h, pg);
    (vector::cmat_vec(ar, &child.rf, g), vector::cmat_vec(ar, &child.rf, moment))
}

/// The joint's generalised force from the force/moment at its body's origin.
pub(crate) fn project(ar: &mut Arena, joint: &SymJoint, f: V3, n: V3) -> ExprId {
    match joint.kind {
        JointKind::Revolute => vector::dot(ar, n, joint.k),
        JointKind::Prismatic => vector::dot(ar, f, joint.k),
    }
}
