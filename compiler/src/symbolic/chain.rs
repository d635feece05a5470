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

/// Builds the symbolic chain; the joint variables enter as `S_i`, `C_i` (revolute) or
/// `q_i` (prismatic), `qd_i`, `qdd_i`.
pub(crate) fn chain(ar: &mut Arena, robot: &Robot) -> Vec<SymJoint> {
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let v = i as u8;
            let axis = j.axis.into_inner();
            let k = vector::constant(ar, &axis);
            let rf = *j.origin.rotation.matrix();
            let p0 = rf.transpose() * j.origin.translation.vector;
            let (rm, p) = match j.kind {
                JointKind::Revolute => {
                    let (s, c) = (ar.var(Var::Sin(v)), ar.var(Var::Cos(v)));
                    (vector::axis_rotation(ar, &axis, s, c), vector::constant(ar, &p0))
                }
                JointKind::Prismatic => {
                    let q = ar.var(Var::Q(v));
                    let off = ar.constant(j.offset);
                    let d = ar.add(q, off);
                    let base = vector::constant(ar, &p0);
                    let along = vector::scale(ar, d, k);
                    (vector::cmat(ar, &Matrix3::identity()), vector::add(ar, base, along))
                }
            };
            SymJoint {
                kind: j.kind,
                k,
                rf,
                rm,
                p,
                qd: ar.var(Var::Qd(v)),
                qdd: ar.var(Var::Qdd(v)),
            }
        })
        .collect()
}

/// A force and moment at body `child`'s origin (body axes), carried to its parent's origin
/// in the parent's body axes: rotate through the motion, shift by the origin offset, then
/// rotate through the constant part.
pub(crate) fn to_parent(ar: &mut Arena, child: &SymJoint, f: V3, n: V3) -> (V3, V3) {
    let g = vector::mat_vec(ar, &child.rm, f);
    let h = vector::mat_vec(ar, &child.rm, n);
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
