//! Recursive Newton–Euler over the tree (book eqs. 2.12–2.25, in body frames).
//!
//! Every quantity of body `i` is expressed in body `i`'s frame (the frame after joint `i`'s
//! motion). `R` and `p` are the rotation and origin of body `i` in its parent's frame.

use nalgebra::{DVector, Matrix3, Vector3};

use crate::model::{JointKind, Robot};

/// A floating base's state: its orientation (world ← base), and its velocity and
/// acceleration (linear, then angular), all in base-frame axes, as Pinocchio's free-flyer
/// takes them.
#[derive(Debug, Clone, Copy)]
pub(super) struct Base {
    pub rotation: Matrix3<f64>,
    pub v: Vector3<f64>,
    pub w: Vector3<f64>,
    pub a: Vector3<f64>,
    pub wd: Vector3<f64>,
}

/// Rigid-body joint torques (no armature, no friction), every joint of the tree at the
/// coordinates `q`, `qd`, `qdd`. With `gravity` false the base does not accelerate, giving
/// `M qdd + C qd`. A floating base (`base`, with `robot.floating` its body) moves as given,
/// and the result starts with the force and moment on it, at its origin in its axes.
pub(super) fn rne(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: bool,
    base: Option<&Base>,
) -> DVector<f64> {
    let n = robot.joints.len();
    let mut rot: Vec<Matrix3<f64>> = Vec::with_capacity(n);
    let mut pos: Vec<Vector3<f64>> = Vec::with_capacity(n);
    let mut force = vec![Vector3::zeros(); n]; // F_i = m a_c
    let mut moment = vec![Vector3::zeros(); n]; // N_i about the COM

    // Base: at rest, accelerating upwards against gravity (−R_baseᵀ g, in frame 0); a
    // floating base moving as given (its origin's acceleration a + ω × v).
    let rotation = base.map_or(*robot.base.rotation.matrix(), |b| b.rotation);
    let up = if gravity { -(rotation.transpose() * robot.gravity) } else { Vector3::zeros() };
    let root = match base {
        None => (Vector3::zeros(), Vector3::zeros(), up),
        Some(b) => (b.w, b.wd, b.a + b.w.cross(&b.v) + up),
    };
    let mut motion: Vec<(Vector3<f64>, Vector3<f64>, Vector3<f64>)> = Vec::with_capacity(n);

    for (i, joint) in robot.joints.iter().enumerate() {
        let (w, wd, vd) = joint.parent.map_or(root, |p| motion[p]);
        let t = joint.transform(q[i]);
        let r = *t.rotation.matrix();
        let p = t.translation.vector;
        let z = joint.axis.into_inner();
        let rt = r.transpose();

        // Acceleration of this body's origin, carried from its parent.
        let vd_carried = rt * (vd + wd.cross(&p) + w.cross(&w.cross(&p)));
        let w_carried = rt * w;
        let wd_carried = rt * wd;
        let (w, wd, vd) = match joint.kind {
            JointKind::Revolute => (
                w_carried + z * qd[i],
                wd_carried + z * qdd[i] + w_carried.cross(&(z * qd[i])),
                vd_carried,
            ),
            JointKind::Prismatic => (
                w_carried,
                wd_carried,
                vd_carried + w_carried.cross(&(z * qd[i])) * 2.0 + z * qdd[i],
            ),
        };
        motion.push((w, wd, vd));

        let body = &joint.body;
        let c = body.com;
        let ac = vd + wd.cross(&c) + w.cross(&w.cross(&c));
        force[i] = ac * body.mass;
        moment[i] = body.inertia * wd + w.cross(&(body.inertia * w));
        rot.push(r);
        pos.push(p);
    }

    let mut tau = DVector::zeros(n);
    // Each body's total force and moment (about its origin, in its frame), children first.
    let mut f_total = vec![Vector3::zeros(); n];
    let mut n_total = vec![Vector3::zeros(); n];
    for i in (0..n).rev() {
        // Forces and moments the children exert back, expressed in frame i.
        let (mut f_child, mut n_child, mut pf) =
            (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
        for k in (i + 1..n).filter(|&k| robot.joints[k].parent == Some(i)) {
            let fk = rot[k] * f_total[k];
            f_child += fk;
            n_child += rot[k] * n_total[k];
            pf += pos[k].cross(&fk);
        }
        let c = robot.joints[i].body.com;
        let f = f_child + force[i];
        let m = moment[i] + n_child + c.cross(&force[i]) + pf;
        let z = robot.joints[i].axis.into_inner();
        tau[i] = match robot.joints[i].kind {
            JointKind::Revolute => m.dot(&z),
            JointKind::Prismatic => f.dot(&z),
        };
        f_total[i] = f;
        n_total[i] = m;
    }
    let (Some(_), Some(body)) = (base, &robot.floating) else { return tau };
    // The floating base: its own wrench and its children's, at its origin in its axes.
    let (w, wd, vd) = root;
    let c = body.com;
    let force = (vd + wd.cross(&c) + w.cross(&w.cross(&c))) * body.mass;
    let mut f = force;
    let mut m = body.inertia * wd + w.cross(&(body.inertia * w)) + c.cross(&force);
    for k in (0..n).filter(|&k| robot.joints[k].parent.is_none()) {
        let fk = rot[k] * f_total[k];
        f += fk;
        m += rot[k] * n_total[k] + pos[k].cross(&fk);
    }
    let mut out = DVector::zeros(n + 6);
    out.fixed_rows_mut::<3>(0).copy_from(&f);
    out.fixed_rows_mut::<3>(3).copy_from(&m);
    out.rows_mut(6, n).copy_from(&tau);
    out
}
