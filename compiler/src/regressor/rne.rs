//! Newton–Euler with the inertial parameters as expressions: each body's wrench about its
//! frame origin, `f = m v̇ + ω̇ × mc + ω × (ω × mc)`, `n = I_O ω̇ + ω × (I_O ω) + mc × v̇`,
//! which is linear in `(I_O, mc, m)` — the form in which `τ = Y π` holds.
//!
//! The forward pass is the one `symbolic::rne` runs (the same chain, the same products), so
//! in one arena the two share their kinematics.

use nalgebra::Vector3;

use crate::expr::{Arena, ExprId, Var};
use crate::model::Robot;
use crate::symbolic::chain::{self, SymJoint};
use crate::symbolic::mimic::Selection;
use crate::symbolic::rne;
use crate::symbolic::vector::{self, M3, V3};

/// One link's ten parameters in [`super::params::INERTIAL`] order.
pub(crate) type LinkParams = [ExprId; 10];

/// Joint torques of the independent joints for the given parameter expressions: per chain
/// link its ten, per independent joint its armature (`r_k (r_k · qdd)` times `Ia_k`).
pub(crate) fn torque(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    links: &[LinkParams],
    armature: &[ExprId],
    rows: &[Vec<f64>],
) -> Vec<ExprId> {
    let n = joints.len();
    let base_acc: Vector3<f64> = -(robot.base.rotation.inverse() * robot.gravity);
    let mut w = vector::zero(ar);
    let mut wd = vector::zero(ar);
    let mut vd = vector::constant(ar, &base_acc);
    let mut wrench = Vec::with_capacity(n);
    for (joint, p) in joints.iter().zip(links) {
        (w, wd, vd) = rne::step(ar, joint, (w, wd, vd), joint.qd, joint.qdd);
        let inertia: M3 = [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]];
        let mc: V3 = [p[6], p[7], p[8]];
        let m = p[9];
        // f = m v̇ + ω̇ × mc + ω × (ω × mc) = m v̇ + U mc
        let mv = vector::scale(ar, m, vd);
        let u = vector::spin(ar, w, wd);
        let umc = vector::mat_vec(ar, &u, mc);
        let f = vector::add(ar, mv, umc);
        // n = I ω̇ + ω × (I ω) + mc × v̇
        let iwd = vector::mat_vec(ar, &inertia, wd);
        let iw = vector::mat_vec(ar, &inertia, w);
        let gyro = vector::cross(ar, w, iw);
        let mcv = vector::cross(ar, mc, vd);
        let t = vector::add(ar, iwd, gyro);
        let nm = vector::add(ar, t, mcv);
        wrench.push((f, nm));
    }
    let mut tau = vec![ar.zero(); n];
    let mut carried: Option<(V3, V3)> = None;
    for i in (0..n).rev() {
        let (fc, nc) = match carried {
            Some((f, m)) => chain::to_parent(ar, &joints[i + 1], f, m),
            None => (vector::zero(ar), vector::zero(ar)),
        };
        let f = vector::add(ar, fc, wrench[i].0);
        let m = vector::add(ar, nc, wrench[i].1);
        tau[i] = chain::project(ar, &joints[i], f, m);
        carried = Some((f, m));
    }
    let mut tau = Selection::new(robot).forces(ar, tau);
    // Armature: Σ_k Ia_k r_k (r_k · qdd).
    for (&ia, r) in armature.iter().zip(rows) {
        let mut dot = ar.zero();
        for (j, &rj) in r.iter().enumerate() {
            let c = ar.constant(rj);
            let qdd = ar.var(Var::Qdd(j as u8));
            let t = ar.mul(c, qdd);
            dot = ar.add(dot, t);
        }
        let scaled = ar.mul(ia, dot);
        for (i, &ri) in r.iter().enumerate() {
            let c = ar.constant(ri);
            let t = ar.mul(c, scaled);
            tau[i] = ar.add(tau[i], t);
        }
    }
    tau
}
