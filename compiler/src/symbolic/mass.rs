//! The mass distribution in symbols: every body's frame in the world, the centre of mass of
//! the whole robot, its Jacobian, and the energies (Pinocchio's `centerOfMass`,
//! `jacobianCenterOfMass`, `computeKineticEnergy`, `computePotentialEnergy`).
//!
//! The centre of mass is `Σᵢ (mᵢ/m) (pᵢ + Rᵢ cᵢ)` over the moving bodies (on a floating
//! base its own body too; on a fixed one the ground, which does not move, is not counted,
//! as Pinocchio leaves out its universe). Its Jacobian is the centre's tangent along each
//! velocity coordinate (the joints' angles, a floating base's `integrate` directions), so
//! `J v` is its velocity. The potential energy is `−m gᵀ c`, the kinetic `½ vᵀ M v` with the
//! armature's rotors in `M` (what a simulation conserves with `dE/dt = vᵀ τ`).

use super::chain::SymJoint;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId, Var, tangent};
use crate::model::{JointKind, Robot};

/// The robot's mass distribution, as nodes.
#[derive(Debug, Clone)]
pub struct MassDistribution {
    /// The total mass, kg: the moving bodies' (a floating base's own included).
    pub total: f64,
    /// The centre of mass in the world, m (zero if nothing has mass).
    pub com: Vec<ExprId>,
    /// 3 × nv: `∂com/∂v`, so that `com_velocity = J v`.
    pub com_jacobian: Vec<Vec<ExprId>>,
    /// `J v`.
    pub com_velocity: Vec<ExprId>,
    /// `½ vᵀ M v`, J.
    pub kinetic_energy: ExprId,
    /// `−m gᵀ com`, J (zero with the centre of mass at the world's origin).
    pub potential_energy: ExprId,
}

/// World ← body for every body (joint order), from the base frame and the parents.
pub(crate) fn body_frames(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    base: (M3, V3),
) -> Vec<(M3, V3)> {
    let mut frames: Vec<(M3, V3)> = Vec::with_capacity(joints.len());
    for (i, j) in joints.iter().enumerate() {
        let (r, p) = robot.joints[i].parent.map_or(base, |k| frames[k]);
        let rf = vector::cmat(ar, &j.rf);
        let a = vector::mat_mat(ar, &r, &rf); // world ← joint frame
        let offset = vector::mat_vec(ar, &a, j.p);
        let p = vector::add(ar, p, offset);
        let r = vector::mat_mat(ar, &a, &j.rm);
        frames.push((r, p));
    }
    frames
}

/// The mass distribution of `robot` (its joints `joints`, its inertia matrix `inertia`).
pub(crate) fn mass_distribution(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    inertia: &[Vec<ExprId>],
) -> MassDistribution {
    let angles = robot.angles();
    let floating = super::base::floating(ar, robot, false, false);
    let base = match &floating {
        None => (
            vector::cmat(ar, robot.base.rotation.matrix()),
            vector::constant(ar, &robot.base.translation.vector),
        ),
        Some(b) => (b.rotation, b.position),
    };
    let frames = body_frames(ar, robot, joints, base);
    let mut bodies: Vec<(&crate::model::Inertial, (M3, V3))> =
        robot.joints.iter().map(|j| &j.body).zip(frames).collect();
    if let Some(b) = &robot.floating {
        bodies.insert(0, (b, base));
    }
    let total: f64 = bodies.iter().map(|(b, _)| b.mass).sum();
    let mut com = vector::zero(ar);
    for (body, (r, p)) in bodies {
        if body.mass == 0.0 || total == 0.0 {
            continue;
        }
        let c = vector::constant(ar, &body.com);
        let rc = vector::mat_vec(ar, &r, c);
        let at = vector::add(ar, p, rc);
        let w = ar.constant(body.mass / total);
        for (acc, x) in com.iter_mut().zip(at) {
            let t = ar.mul(w, x);
            *acc = ar.add(*acc, t);
        }
    }
    let g = vector::constant(ar, &robot.gravity);
    let gc = vector::dot(ar, g, com);
    let minus_m = ar.constant(-total);
    let potential_energy = ar.mul(minus_m, gc);

    let nv = robot.nv();
    let first_v = robot.velocity_offset();
    let kinds: Vec<JointKind> = robot.independent().iter().map(|j| j.kind).collect();
    let columns: Vec<Vec<ExprId>> = (0..nv)
        .map(|k| {
            let seeds = crate::derivatives::tangent_seeds(ar, &angles, &kinds, first_v, k);
            tangent(ar, &com, &seeds)
        })
        .collect();
    let com_jacobian: Vec<Vec<ExprId>> =
        (0..3).map(|r| (0..nv).map(|k| columns[k][r]).collect()).collect();
    let rates: Vec<ExprId> = (0..nv).map(|k| ar.var(Var::Qd(k as u8))).collect();
    let com_velocity = com_jacobian.iter().map(|row| vector_dot(ar, row, &rates)).collect();
    let mv: Vec<ExprId> = inertia.iter().map(|row| vector_dot(ar, row, &rates)).collect();
    let vmv = vector_dot(ar, &rates, &mv);
    let half = ar.constant(0.5);
    let kinetic_energy = ar.mul(half, vmv);
    MassDistribution {
        total,
        com: com.to_vec(),
        com_jacobian,
        com_velocity,
        kinetic_energy,
        potential_energy,
    }
}

/// `Σ aᵢ bᵢ`, left to right.
fn vector_dot(ar: &mut Arena, a: &[ExprId], b: &[ExprId]) -> ExprId {
    let mut acc = ar.zero();
    for (&x, &y) in a.iter().zip(b) {
        let t = ar.mul(x, y);
        acc = ar.add(acc, t);
    }
    acc
}
