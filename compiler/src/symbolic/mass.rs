//! The mass distribution in symbols: every body's frame in the world, the centre of mass of
//! the whole robot, its Jacobian, and the energies (Pinocchio's `centerOfMass`,
//! `jacobianCenterOfMass`, `computeKineticEnergy`, `computePotentialEnergy`).
//!
//! The centre of mass is `Σᵢ (mᵢ/m) (pᵢ + Rᵢ cᵢ)` over the moving bodies (on a floating
//! base its own body too; on a fixed one the ground, which does not move, is not counted,
//! as Pinocchio leaves out its universe). Its Jacobian is one cross product per joint:
//! joint `j` moves its subtree's centre, `z_j × (Σ_sub (mᵢ/m) xᵢ − (m_sub/m) o_j)` (or
//! `(m_sub/m) z_j` sliding), the subtree sums built once from the leaves; a floating base's
//! columns `R e_k` and `R e_k × (c − p_base)`. So `J v` is the centre's velocity (the tests
//! hold it to central differences of `com` along `integrate`); on HyQ 795 operations,
//! where the centre's tangent along each coordinate took 2 563. The potential energy is `−m gᵀ c`, the kinetic `½ vᵀ M v` with the
//! armature's rotors in `M` (what a simulation conserves with `dE/dt = vᵀ τ`).

use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId, Var};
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

/// The mass distribution of `robot` (its bodies placed in `world`, its inertia matrix
/// `inertia`). On a floating base the centre and its Jacobian are built in the base's frame
/// ([`World::in_base_frame`](super::kinematics::World::in_base_frame)) and placed by the
/// base's pose at the end, `c = p + R c_b`, each column `R` of its own: no body's pose
/// carries the base's (HyQ's `com` 322 → 210 multiplications, its Jacobian 448 → 376).
pub(crate) fn mass_distribution(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[super::chain::SymJoint],
    world: &super::kinematics::World,
    inertia: &[Vec<ExprId>],
) -> MassDistribution {
    let placed = world.base;
    let moved;
    let world = if robot.floating.is_some() {
        moved = super::kinematics::World::in_base_frame(ar, robot, joints);
        &moved
    } else {
        world
    };
    let (base, frames) = (world.base, &world.bodies);
    let nv = robot.nv();
    let total: f64 =
        robot.floating.iter().chain(robot.joints.iter().map(|j| &j.body)).map(|b| b.mass).sum();
    // Per body `(mᵢ/m)(pᵢ + Rᵢ cᵢ)` (none for a massless one).
    let weighted = |ar: &mut Arena, body: &crate::model::Inertial, r: &M3, p: V3| {
        if body.mass == 0.0 || total == 0.0 {
            return None;
        }
        let c = vector::constant(ar, &body.com);
        let rc = vector::mat_vec(ar, r, c);
        let at = vector::add(ar, p, rc);
        let w = ar.constant(body.mass / total);
        Some(at.map(|x| ar.mul(w, x)))
    };
    let own: Vec<Option<V3>> = robot
        .joints
        .iter()
        .zip(frames)
        .map(|(j, (r, p, _))| weighted(ar, &j.body, r, *p))
        .collect();
    // Each subtree's share `Σ (mᵢ/m) xᵢ` and mass, leaves first (children after parents).
    let n = robot.joints.len();
    let mut share: Vec<V3> = own.iter().map(|o| o.unwrap_or_else(|| vector::zero(ar))).collect();
    let mut mass: Vec<f64> = robot.joints.iter().map(|j| j.body.mass).collect();
    for i in (0..n).rev() {
        if let Some(p) = robot.joints[i].parent {
            share[p] = vector::add(ar, share[p], share[i]);
            mass[p] += mass[i];
        }
    }
    let mut com = vector::zero(ar);
    if let Some(b) = &robot.floating
        && let Some(x) = weighted(ar, b, &base.0, base.1)
    {
        com = x;
    }
    for i in (0..n).filter(|&i| robot.joints[i].parent.is_none()) {
        com = vector::add(ar, com, share[i]);
    }
    // On a floating base: `com` so far is the base frame's; the world's is `p + R c_b`.
    let turned = robot.floating.is_some().then(|| vector::mat_vec(ar, &placed.0, com));
    if let Some(rc) = turned {
        com = vector::add(ar, placed.1, rc);
    }
    let g = vector::constant(ar, &robot.gravity);
    let gc = vector::dot(ar, g, com);
    let minus_m = ar.constant(-total);
    let potential_energy = ar.mul(minus_m, gc);

    // Column of joint j: the subtree's centre moving about (or along) the joint's axis,
    // `z × (Σ (mᵢ/m) xᵢ − (m_sub/m) o)` or `(m_sub/m) z`, then the followers onto their
    // leaders (`J S`) and a floating base's six in front.
    let chain: Vec<V3> = (0..n)
        .map(|j| {
            let (_, o, z) = frames[j];
            let w = if total == 0.0 { 0.0 } else { mass[j] / total };
            let w = ar.constant(w);
            match robot.joints[j].kind {
                JointKind::Revolute => {
                    let wo = o.map(|x| ar.mul(w, x));
                    let no = wo.map(|x| ar.neg(x));
                    let d = vector::add(ar, share[j], no);
                    vector::cross(ar, z, d)
                }
                JointKind::Prismatic => z.map(|x| ar.mul(w, x)),
            }
        })
        .collect();
    let rows: Vec<Vec<ExprId>> = (0..3).map(|r| chain.iter().map(|c| c[r]).collect()).collect();
    let rows = super::mimic::Selection::new(robot).jacobian(ar, rows);
    let com_jacobian: Vec<Vec<ExprId>> = match turned {
        // The whole robot moves with the base: `R e_k` and `R e_k × R c_b`; each joint's
        // column turned by `R`.
        Some(rc) => {
            let r = placed.0;
            let origin = vector::zero(ar);
            let mut out = super::kinematics::base_columns(ar, (r, origin), rc);
            out.truncate(3);
            for row in &mut out {
                row.resize(nv, ar.zero());
            }
            for c in 0..nv - 6 {
                let column = vector::mat_vec(ar, &r, [rows[0][c], rows[1][c], rows[2][c]]);
                for row in 0..3 {
                    out[row][6 + c] = column[row];
                }
            }
            out
        }
        None => rows,
    };
    let rates: Vec<ExprId> = (0..nv).map(|k| ar.var(Var::Qd(k as u8))).collect();
    let com_velocity = com_jacobian.iter().map(|row| vector_dot(ar, row, &rates)).collect();
    let kinetic_energy = kinetic_energy(ar, inertia);
    MassDistribution {
        total,
        com: com.to_vec(),
        com_jacobian,
        com_velocity,
        kinetic_energy,
        potential_energy,
    }
}

/// `½ qdᵀ M qd` for the inertia matrix `inertia`.
pub(crate) fn kinetic_energy(ar: &mut Arena, inertia: &[Vec<ExprId>]) -> ExprId {
    let rates: Vec<ExprId> = (0..inertia.len()).map(|k| ar.var(Var::Qd(k as u8))).collect();
    let mv: Vec<ExprId> = inertia.iter().map(|row| vector_dot(ar, row, &rates)).collect();
    let vmv = vector_dot(ar, &rates, &mv);
    let half = ar.constant(0.5);
    ar.mul(half, vmv)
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
