//! Symbolic recursive Newton–Euler (book eqs. 2.12–2.25) on the general chain, in body
//! frames, with every product taken through the constant/motion split of each joint.

use nalgebra::Vector3;

use super::chain::{self, SymJoint};
use super::vector::{self, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Robot};

/// Which inputs the pass sees: zero rates, zero accelerations or no gravity give the
/// gravity and Coriolis functions from the same recursion.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Inputs {
    pub qd: bool,
    pub qdd: bool,
    pub gravity: bool,
}

/// Rigid-body joint torques (no armature).
pub(crate) fn rne(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    inputs: Inputs,
) -> Vec<ExprId> {
    let n = joints.len();
    let base_acc: Vector3<f64> = if inputs.gravity {
        -(robot.base.rotation.inverse() * robot.gravity)
    } else {
        Vector3::zeros()
    };
    let mut w = vector::zero(ar);
    let mut wd = vector::zero(ar);
    let mut vd = vector::constant(ar, &base_acc);
    let mut force = Vec::with_capacity(n);
    let mut moment = Vec::with_capacity(n);

    for (joint, link) in joints.iter().zip(&robot.joints) {
        let qd = if inputs.qd { joint.qd } else { ar.zero() };
        let qdd = if inputs.qdd { joint.qdd } else { ar.zero() };
        (w, wd, vd) = step(ar, joint, (w, wd, vd), qd, qdd);
        let body = &link.body;
        let c = vector::constant(ar, &body.com);
        let u = vector::spin(ar, w, wd);
        let uc = vector::mat_vec(ar, &u, c);
        let ac = vector::add(ar, vd, uc);
        force.push(vector::scale_const(ar, body.mass, ac));
        let iw = vector::cmat_vec(ar, &body.inertia, w);
        let iwd = vector::cmat_vec(ar, &body.inertia, wd);
        let gyro = vector::cross(ar, w, iw);
        moment.push(vector::add(ar, iwd, gyro));
    }

    let mut tau = vec![ar.zero(); n];
    let mut carried: Option<(V3, V3)> = None; // (f, n) of body i+1 in body i+1's frame
    for i in (0..n).rev() {
        let (fc, nc) = match carried {
            Some((f, m)) => chain::to_parent(ar, &joints[i + 1], f, m),
            None => (vector::zero(ar), vector::zero(ar)),
        };
        let c = vector::constant(ar, &robot.joints[i].body.com);
        let f = vector::add(ar, fc, force[i]);
        let cf = vector::cross(ar, c, force[i]);
        let t = vector::add(ar, moment[i], nc);
        let m = vector::add(ar, t, cf);
        tau[i] = chain::project(ar, &joints[i], f, m);
        carried = Some((f, m));
    }
    tau
}

/// The body's `(ω, ω̇, v̇)` in its frame from its parent's, across one joint moving at
/// `qd`, `qdd` (book eqs. 2.12–2.16 in the chain's constant/motion split): into the joint
/// frame (constant rotation), the origin's acceleration, then through the motion.
pub(crate) fn step(
    ar: &mut Arena,
    joint: &SymJoint,
    (w, wd, vd): (V3, V3, V3),
    qd: ExprId,
    qdd: ExprId,
) -> (V3, V3, V3) {
    let rft = joint.rf.transpose();
    let wj = vector::cmat_vec(ar, &rft, w);
    let wdj = vector::cmat_vec(ar, &rft, wd);
    // The joint origin's acceleration, p seen from the parent's frame: R_fᵀ (v̇ + U R_f p).
    let u = vector::spin(ar, w, wd);
    let pp = vector::cmat_vec(ar, &joint.rf, joint.p);
    let up = vector::mat_vec(ar, &u, pp);
    let t = vector::add(ar, vd, up);
    let aj = vector::cmat_vec(ar, &rft, t);
    let kqd = vector::scale(ar, qd, joint.k);
    let kqdd = vector::scale(ar, qdd, joint.k);
    match joint.kind {
        JointKind::Revolute => {
            let wb = vector::mat_t_vec(ar, &joint.rm, wj);
            let wdb = vector::mat_t_vec(ar, &joint.rm, wdj);
            let coriolis = vector::cross(ar, wb, kqd);
            let w = vector::add(ar, wb, kqd);
            let t = vector::add(ar, wdb, kqdd);
            let wd = vector::add(ar, t, coriolis);
            (w, wd, vector::mat_t_vec(ar, &joint.rm, aj))
        }
        JointKind::Prismatic => {
            let c = vector::cross(ar, wj, kqd);
            let c2 = vector::scale_const(ar, 2.0, c);
            let t = vector::add(ar, aj, c2);
            (wj, wdj, vector::add(ar, t, kqdd))
        }
    }
}
