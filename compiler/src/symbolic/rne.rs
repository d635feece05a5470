//! The symbolic recursive Newton–Euler (book eqs. 2.12–2.25) over the tree's parent array,
//! in body frames,
//! with every product taken through the constant/motion split of each joint — the one
//! recursion of the compiler. It takes each body's inertial parameters as expressions
//! ([`Inertials`]: the model's numbers, [`Var::Param`](crate::expr::Var::Param) or the
//! base-parameter values), so the general torque, the regressor's columns, `torque_with`
//! and the customised Newton–Euler are this one function on different parameters.
//!
//! Each body's wrench about its frame origin, `f = m v̇ + ω̇ × h + ω × (ω × h)`,
//! `n = I_O ω̇ + ω × (I_O ω) + h × v̇` (`h = m c`), is linear in the ten parameters: the
//! form in which `τ = Y π` holds.

use nalgebra::Vector3;

use super::chain::{self, SymJoint};
use super::inertials::Inertials;
use super::mimic::Selection;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Robot};

/// Which inputs the pass sees: zero rates, zero accelerations or no gravity give the
/// gravity, Coriolis and bias functions from the same recursion.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Inputs {
    pub qd: bool,
    pub qdd: bool,
    pub gravity: bool,
}

impl Inputs {
    /// Everything: the torque.
    pub(crate) const ALL: Inputs = Inputs { qd: true, qdd: true, gravity: true };
    /// `q̇ = q̈ = 0`: the gravity.
    pub(crate) const GRAVITY: Inputs = Inputs { qd: false, qdd: false, gravity: true };
    /// `q̈ = 0`, no gravity: `C q̇`.
    pub(crate) const CORIOLIS: Inputs = Inputs { qd: true, qdd: false, gravity: false };
    /// `q̈ = 0`: the bias `C q̇ + G`.
    pub(crate) const BIAS: Inputs = Inputs { qd: true, qdd: false, gravity: true };
}

/// The independent joints' torques of the bodies and motors `inertials`, armature included.
pub(crate) fn torque(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    inertials: &Inertials,
    inputs: Inputs,
) -> Vec<ExprId> {
    let n = joints.len();
    let floating = super::base::floating(ar, robot, inputs.qd, inputs.qdd);
    let base = match &floating {
        None => {
            let base_acc: Vector3<f64> = if inputs.gravity {
                -(robot.base.rotation.inverse() * robot.gravity)
            } else {
                Vector3::zeros()
            };
            (vector::zero(ar), vector::zero(ar), vector::constant(ar, &base_acc))
        }
        // A floating base moves as its coordinates say; gravity enters as its origin
        // accelerating upwards, −Rᵀ g in its axes.
        Some(b) => {
            let (w, wd, mut vd) = b.motion;
            if inputs.gravity {
                let g = vector::constant(ar, &(-robot.gravity));
                let up = vector::mat_t_vec(ar, &b.rotation, g);
                vd = vector::add(ar, vd, up);
            }
            (w, wd, vd)
        }
    };
    let leaves = robot.leaves();
    // Each body's (ω, ω̇, v̇), in its own frame (or its joint frame, below).
    let mut motion: Vec<(V3, V3, V3)> = Vec::with_capacity(n);
    let mut wrench = Vec::with_capacity(n);
    // Whether body i's wrench is in its joint frame (before the motion) rather than its own.
    let mut in_joint = vec![false; n];
    for (i, (joint, body)) in joints.iter().zip(&inertials.bodies).enumerate() {
        let qd = if inputs.qd { joint.qd } else { ar.zero() };
        let qdd = if inputs.qdd { joint.qdd } else { ar.zero() };
        // A leaf body's kinematics serve only its own wrench: if the joint's rotation
        // leaves the body's parameters as they are, the wrench is the same in the joint
        // frame, which needs neither rotation through the motion.
        in_joint[i] = leaves.contains(&i) && inertials.symmetric[i];
        let parent = robot.joints[i].parent.map_or(base, |p| motion[p]);
        let (w, wd, vd) = step(ar, joint, parent, qd, qdd, in_joint[i]);
        motion.push((w, wd, vd));
        // f = m v̇ + ω̇ × h + ω × (ω × h) = m v̇ + U h
        let mv = vector::scale(ar, body.mass, vd);
        let u = vector::spin(ar, w, wd);
        let uh = vector::mat_vec(ar, &u, body.h);
        let f = vector::add(ar, mv, uh);
        // n = I ω̇ + ω × (I ω) + h × v̇
        let euler = euler(ar, &body.io, &u, w, wd);
        let hv = vector::cross(ar, body.h, vd);
        let m = vector::add(ar, euler, hv);
        wrench.push((f, m));
    }
    let mut tau = vec![ar.zero(); n];
    // Each body's total wrench (its own and its subtree's) at its origin, in its axes (or
    // its joint frame's): children come after their parents, so a backward pass meets all
    // of a body's children before the body.
    let mut total: Vec<(V3, V3)> = Vec::with_capacity(n);
    for i in (0..n).rev() {
        let mut carried: Option<(V3, V3)> = None;
        for c in (i + 1..n).filter(|&c| robot.joints[c].parent == Some(i)) {
            let (f, m) = total[n - 1 - c];
            let up = if in_joint[c] {
                chain::joint_to_parent(ar, &joints[c], f, m)
            } else {
                chain::to_parent(ar, &joints[c], f, m)
            };
            carried = Some(match carried {
                None => up,
                Some((f, m)) => (vector::add(ar, f, up.0), vector::add(ar, m, up.1)),
            });
        }
        let (fc, nc) = carried.unwrap_or_else(|| (vector::zero(ar), vector::zero(ar)));
        let f = vector::add(ar, fc, wrench[i].0);
        let m = vector::add(ar, nc, wrench[i].1);
        tau[i] = chain::project(ar, &joints[i], f, m);
        total.push((f, m));
    }
    let mut tau = Selection::new(robot).forces(ar, tau);
    if inputs.qdd {
        inertials.add_armature_torque(ar, &mut tau);
    }
    let (Some(_), Some(body)) = (floating, &inertials.base) else { return tau };
    // The floating base's wrench at its origin, in its axes: its own body's and what every
    // joint on it carries down.
    let (w, wd, vd) = base;
    let mv = vector::scale(ar, body.mass, vd);
    let u = vector::spin(ar, w, wd);
    let uh = vector::mat_vec(ar, &u, body.h);
    let mut f = vector::add(ar, mv, uh);
    let e = euler(ar, &body.io, &u, w, wd);
    let hv = vector::cross(ar, body.h, vd);
    let mut m = vector::add(ar, e, hv);
    for c in (0..n).filter(|&c| robot.joints[c].parent.is_none()) {
        let (fc, mc) = total[n - 1 - c];
        let (fc, mc) = if in_joint[c] {
            chain::joint_to_parent(ar, &joints[c], fc, mc)
        } else {
            chain::to_parent(ar, &joints[c], fc, mc)
        };
        f = vector::add(ar, f, fc);
        m = vector::add(ar, m, mc);
    }
    f.into_iter().chain(m).chain(tau).collect()
}

/// Euler's `I ω̇ + ω × (I ω)` through the entries of `U = [ω̇]× + ω ωᵀ − |ω|² I` (Khalil's
/// form): with the products `ωᵢ ωⱼ` and `U` built once per body for its first moment and its
/// child's origin, each component is five products of an inertia entry —
/// `n_x = XX ω̇x − XY U₂₀ + XZ U₁₀ + YZ (U₁₁ − U₂₂) + (ZZ − YY) ωy ωz`, and cyclically —
/// where `I ω`, its cross product and `I ω̇` take 24.
fn euler(ar: &mut Arena, io: &M3, u: &M3, w: V3, wd: V3) -> V3 {
    let [[xx, xy, xz], [_, yy, yz], [_, _, zz]] = *io;
    let product = |ar: &mut Arena, a: usize, b: usize| ar.mul(w[a], w[b]);
    let (wyz, wxz, wxy) = (product(ar, 1, 2), product(ar, 0, 2), product(ar, 0, 1));
    let term = |ar: &mut Arena, terms: [(ExprId, ExprId); 5]| {
        let products = terms.map(|(c, x)| ar.mul(c, x));
        ar.sum(products)
    };
    let (u00, u11, u22) = (u[0][0], u[1][1], u[2][2]);
    let x = {
        let squares = ar.sub(u11, u22);
        let moments = ar.sub(zz, yy);
        let minus = ar.neg(u[2][0]);
        term(ar, [(xx, wd[0]), (xy, minus), (xz, u[1][0]), (yz, squares), (moments, wyz)])
    };
    let y = {
        let squares = ar.sub(u22, u00);
        let moments = ar.sub(xx, zz);
        let minus = ar.neg(u[0][1]);
        term(ar, [(xy, u[2][1]), (yy, wd[1]), (yz, minus), (xz, squares), (moments, wxz)])
    };
    let z = {
        let squares = ar.sub(u00, u11);
        let moments = ar.sub(yy, xx);
        let minus = ar.neg(u[1][2]);
        term(ar, [(xz, minus), (yz, u[0][2]), (zz, wd[2]), (xy, squares), (moments, wxy)])
    };
    [x, y, z]
}

/// The body's `(ω, ω̇, v̇)` from its parent's, across one joint moving at `qd`, `qdd` (book
/// eqs. 2.12–2.16 in the chain's constant/motion split): into the joint frame (constant
/// rotation), the origin's acceleration, then through the motion — in the body's frame, or
/// with `in_joint` (revolute joints) in the joint frame, the motion's rotation left out.
fn step(
    ar: &mut Arena,
    joint: &SymJoint,
    (w, wd, vd): (V3, V3, V3),
    qd: ExprId,
    qdd: ExprId,
    in_joint: bool,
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
        JointKind::Revolute if in_joint => {
            let coriolis = vector::cross(ar, wj, kqd);
            let w = vector::add(ar, wj, kqd);
            let t = vector::add(ar, wdj, kqdd);
            let wd = vector::add(ar, t, coriolis);
            (w, wd, aj)
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Tape, TapeState};
    use crate::symbolic::chain;

    fn puma() -> Robot {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/puma560.yaml");
        crate::frontend::load(&path, &Default::default()).expect("the committed Puma loads")
    }

    /// The torque of `inertials` at `count` pseudo-random states.
    fn torques(robot: &Robot, inertials: impl Fn(&mut Arena) -> Inertials) -> Vec<Vec<f64>> {
        let mut ar = Arena::default();
        let joints = chain::chain(&mut ar, robot);
        let inertials = inertials(&mut ar);
        let tau = torque(&mut ar, robot, &joints, &inertials, Inputs::ALL);
        let tape = Tape::new(&ar, &tau);
        crate::regressor::random_states(robot, 500, 7)
            .iter()
            .map(|(q, qd, qdd)| {
                let (sin, cos): (Vec<f64>, Vec<f64>) = q
                    .iter()
                    .zip(&robot.independent())
                    .map(|(q, j)| (q + j.offset).sin_cos())
                    .unzip();
                let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
                let mut out = vec![0.0; tau.len()];
                tape.eval(&st, &mut Vec::new(), &mut out);
                out
            })
            .collect()
    }

    #[test]
    fn a_last_body_symmetric_about_its_axis_gives_the_same_torque_in_its_joint_frame() {
        let robot = puma();
        let mut probe = Arena::default();
        let model = Inertials::model(&mut probe, &robot);
        // Links 1, 4, 5 and 6 of the Puma are symmetric about their axes (only the last,
        // which has no child, is computed in its joint frame); links 2 and 3 are not.
        assert_eq!(model.symmetric, [true, false, false, true, true, true]);
        let joint_frame = torques(&robot, |ar| Inertials::model(ar, &robot));
        let body_frame = torques(&robot, |ar| {
            let mut i = Inertials::model(ar, &robot);
            i.symmetric.fill(false);
            i
        });
        for (a, b) in joint_frame.iter().zip(&body_frame) {
            for (x, y) in a.iter().zip(b) {
                assert!((x - y).abs() <= 1e-12 * (1.0 + y.abs()), "{x} against {y}");
            }
        }
    }

    /// Whether the torque of `inertials` depends on the last joint's angle.
    fn reads_last_angle(robot: &Robot, symmetric: bool) -> bool {
        let mut ar = Arena::default();
        let joints = chain::chain(&mut ar, robot);
        let mut inertials = Inertials::model(&mut ar, robot);
        inertials.symmetric.fill(symmetric);
        let last = robot.dof() as u8 - 1;
        let (s, c) = (ar.var(crate::expr::Var::Sin(last)), ar.var(crate::expr::Var::Cos(last)));
        let tau = torque(&mut ar, robot, &joints, &inertials, Inputs::ALL);
        let (reach, _) = crate::expr::reach(&ar, &tau);
        reach[s.index()] || reach[c.index()]
    }

    #[test]
    fn in_its_joint_frame_the_symmetric_last_body_needs_no_last_angle() {
        let robot = puma();
        // Only the frame makes the difference: in its own frame the flange's wrench is
        // rotated through q6 and back.
        assert!(reads_last_angle(&robot, false));
        assert!(!reads_last_angle(&robot, true));
    }

    #[test]
    fn a_body_off_its_axis_is_not_symmetric() {
        let mut robot = puma();
        let mut ar = Arena::default();
        for change in 0..3 {
            let body = &mut robot.joints[5].body;
            match change {
                0 => body.com.x = 1e-3,
                1 => body.inertia[(0, 1)] = 1e-9,
                _ => body.inertia[(1, 1)] += 1e-9,
            }
            let i = Inertials::model(&mut ar, &robot);
            assert!(!i.symmetric[5], "change {change}");
            robot = puma();
        }
        // Symbols that stay free are never symmetric.
        let standard = crate::regressor::standard(&robot, false);
        assert!(Inertials::symbols(&mut ar, &robot, &standard).symmetric.iter().all(|s| !s));
    }
}
