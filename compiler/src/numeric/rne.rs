//! Recursive Newton–Euler on the general chain (book eqs. 2.12–2.25, in body frames).
//!
//! Every quantity of body `i` is expressed in body `i`'s frame (the frame after joint `i`'s
//! motion). `R` and `p` are the rotation and origin of body `i` in body `i−1`'s frame.

use nalgebra::{DVector, Matrix3, Vector3};

use crate::model::{JointKind, Robot};

/// Rigid-body joint torques (no armature, no friction). With `gravity` false the base
/// does not accelerate, giving `M qdd + C qd`.
pub(super) fn rne(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: bool,
) -> DVector<f64> {
    let n = robot.joints.len();
    let mut rot: Vec<Matrix3<f64>> = Vec::with_capacity(n);
    let mut pos: Vec<Vector3<f64>> = Vec::with_capacity(n);
    let mut force = vec![Vector3::zeros(); n]; // F_i = m a_c
    let mut moment = vec![Vector3::zeros(); n]; // N_i about the COM

    // Base: at rest, accelerating upwards against gravity (−R_baseᵀ g, in frame 0).
    let mut w = Vector3::zeros();
    let mut wd = Vector3::zeros();
    let mut vd =
        if gravity { -(robot.base.rotation.inverse() * robot.gravity) } else { Vector3::zeros() };

    for (i, joint) in robot.joints.iter().enumerate() {
        let t = joint.transform(q[i]);
        let r = *t.rotation.matrix();
        let p = t.translation.vector;
        let z = joint.axis.into_inner();
        let rt = r.transpose();

        // Acceleration of this body's origin, carried from the previous body.
        let vd_carried = rt * (vd + wd.cross(&p) + w.cross(&w.cross(&p)));
        let w_carried = rt * w;
        let wd_carried = rt * wd;
        match joint.kind {
            JointKind::Revolute => {
                w = w_carried + z * qd[i];
                wd = wd_carried + z * qdd[i] + w_carried.cross(&(z * qd[i]));
                vd = vd_carried;
            }
            JointKind::Prismatic => {
                w = w_carried;
                wd = wd_carried;
                vd = vd_carried + w.cross(&(z * qd[i])) * 2.0 + z * qdd[i];
            }
        }

        let body = &joint.body;
        let c = body.com;
        let ac = vd + wd.cross(&c) + w.cross(&w.cross(&c));
        force[i] = ac * body.mass;
        moment[i] = body.inertia * wd + w.cross(&(body.inertia * w));
        rot.push(r);
        pos.push(p);
    }

    let mut tau = DVector::zeros(n);
    let mut f_next = Vector3::zeros();
    let mut n_next = Vector3::zeros();
    for i in (0..n).rev() {
        // Force and moment that body i+1 exerts back, expressed in frame i.
        let (f_child, n_child, p_child) = if i + 1 < n {
            (rot[i + 1] * f_next, rot[i + 1] * n_next, pos[i + 1])
        } else {
            (Vector3::zeros(), Vector3::zeros(), Vector3::zeros())
        };
        let c = robot.joints[i].body.com;
        let f = f_child + force[i];
        let m = moment[i] + n_child + c.cross(&force[i]) + p_child.cross(&f_child);
        let z = robot.joints[i].axis.into_inner();
        tau[i] = match robot.joints[i].kind {
            JointKind::Revolute => m.dot(&z),
            JointKind::Prismatic => f.dot(&z),
        };
        f_next = f;
        n_next = m;
    }
    tau
}
