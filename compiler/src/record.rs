//! The evaluated quantities of one state as plain rows and columns, the shape
//! `symdyn eval --json` prints.

use nalgebra::DMatrix;
use serde::Serialize;

use crate::{Evaluation, Family, FrameKinematics, MassProperties, Reference, Robot};

/// One state's results as rows of numbers: every dynamic quantity, the derivative family,
/// and forward dynamics where a torque was given (`None` otherwise, left out of the JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvaluationRecord {
    /// The independent joints' names, in coordinate order (the order of every vector and
    /// of the matrices' rows and columns); a floating base first, as one entry
    /// `root_joint` (Pinocchio's name) for its seven configuration and six velocity
    /// coordinates.
    pub joints: Vec<String>,
    /// The joint whose body carries the tool: what `jacobian0` and `fkine` are of.
    pub tip: Option<String>,
    /// The tree's other leaf joints, whose kinematics no function gives yet (left out when
    /// there are none, as on every chain).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub tips_left_out: Vec<String>,
    /// τ(q, q̇, q̈).
    pub torque: Vec<f64>,
    /// G(q).
    pub gravity: Vec<f64>,
    /// M(q), by rows.
    pub inertia: Vec<Vec<f64>>,
    /// C(q, q̇) q̇.
    pub coriolis: Vec<f64>,
    /// The base-frame Jacobian, rows vx vy vz wx wy wz.
    pub jacobian0: Vec<Vec<f64>>,
    /// The tool pose, 4×4 by rows.
    pub fkine: Vec<Vec<f64>>,
    /// ∂τ/∂q, by rows.
    pub torque_dq: Vec<Vec<f64>>,
    /// ∂τ/∂q̇, by rows.
    pub torque_dqd: Vec<Vec<f64>>,
    /// M⁻¹, by rows.
    pub inverse_inertia: Vec<Vec<f64>>,
    /// The Christoffel C(q, q̇), by rows.
    pub coriolis_matrix: Vec<Vec<f64>>,
    /// q̈ at the given torque.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forward: Option<Vec<f64>>,
    /// ∂q̈/∂q at it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forward_dq: Option<Vec<Vec<f64>>>,
    /// ∂q̈/∂q̇ at it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub forward_dqd: Option<Vec<Vec<f64>>>,
    /// A floating base left unactuated: `[a_base, τ_joints]` for the joints' accelerations
    /// of `qdd` (RobCoGen's `id`); floating models only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floating_torque: Option<Vec<f64>>,
    /// The centre of mass of the moving bodies in the world.
    pub com: Vec<f64>,
    /// Its Jacobian, 3 rows (`com_velocity = J q̇`).
    pub com_jacobian: Vec<Vec<f64>>,
    /// `½ q̇ᵀ M q̇`, armature included.
    pub kinetic_energy: f64,
    /// `−m gᵀ com`.
    pub potential_energy: f64,
    /// `A_G`, 6 × nv: linear, then angular momentum about the centre of mass (world axes).
    pub centroidal_map: Vec<Vec<f64>>,
    /// `Ȧ_G q̇`.
    pub centroidal_bias: Vec<f64>,
    /// The composite inertia at the centre of mass, 6 × 6.
    pub centroidal_inertia: Vec<Vec<f64>>,
    /// One named frame's kinematics (`symdyn eval --frame`), its keys beside the others.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub frame: Option<FrameRecord>,
}

/// A frame's kinematics at one state, in one reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameRecord {
    /// The frame's name.
    pub frame: String,
    /// `local`, `world` or `local_world_aligned`: what every vector below is in.
    pub reference: String,
    /// World ← frame, 4×4 by rows.
    pub pose: Vec<Vec<f64>>,
    /// 6 × nv by rows, linear then angular.
    pub jacobian: Vec<Vec<f64>>,
    /// `J q̇`, linear then angular.
    pub velocity: Vec<f64>,
    /// The spatial acceleration `J q̈ + J̇ q̇`.
    pub acceleration: Vec<f64>,
    /// The spatial acceleration's linear part plus `ω × v`.
    pub classical_acceleration: Vec<f64>,
    /// The classical acceleration at `q̈ = 0`.
    pub jdot_qd: Vec<f64>,
    /// The task-space inertia of `jacobian` (NaN where the task is singular).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operational_inertia: Option<TaskRecord>,
}

/// `Λ = (J M⁻¹ Jᵀ)⁻¹` and `J̄ = M⁻¹ Jᵀ Λ`, of the 6-D task and the 3-D linear one, by rows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskRecord {
    /// `Λ`, 6 × 6.
    pub inertia: Vec<Vec<f64>>,
    /// `J̄`, nv × 6.
    pub inverse: Vec<Vec<f64>>,
    /// `Λ` of the linear rows, 3 × 3.
    pub linear_inertia: Vec<Vec<f64>>,
    /// `J̄` of the linear rows, nv × 3.
    pub linear_inverse: Vec<Vec<f64>>,
}

impl FrameRecord {
    /// The record of frame `f` of `robot` in `reference`.
    pub fn new(robot: &Robot, f: usize, reference: Reference, k: &FrameKinematics) -> FrameRecord {
        let v = |x: &nalgebra::Vector6<f64>| x.iter().copied().collect();
        FrameRecord {
            frame: robot.frames[f].name.clone(),
            reference: reference.name().to_string(),
            pose: k.pose.row_iter().map(|r| r.iter().copied().collect()).collect(),
            jacobian: rows(&k.jacobian),
            velocity: v(&k.velocity),
            acceleration: v(&k.acceleration),
            classical_acceleration: v(&k.classical_acceleration),
            jdot_qd: v(&k.jdot_qd),
            operational_inertia: k.operational_inertia.as_ref().map(|t| TaskRecord {
                inertia: rows(&t.inertia),
                inverse: rows(&t.inverse),
                linear_inertia: rows(&t.linear_inertia),
                linear_inverse: rows(&t.linear_inverse),
            }),
        }
    }
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

impl EvaluationRecord {
    /// The record of an evaluation of `robot` and its derivative family.
    pub fn new(
        robot: &Robot,
        e: &Evaluation,
        f: &Family,
        floating_torque: Option<&nalgebra::DVector<f64>>,
        mass: &MassProperties,
    ) -> EvaluationRecord {
        let name = |i: usize| robot.joints[i].name.clone();
        EvaluationRecord {
            joints: robot
                .floating
                .as_ref()
                .map(|_| "root_joint".to_string())
                .into_iter()
                .chain(robot.independent().iter().map(|j| j.name.clone()))
                .collect(),
            tip: robot.tip().map(name),
            tips_left_out: robot.other_tips().into_iter().map(name).collect(),
            torque_dq: rows(&f.torque_dq),
            torque_dqd: rows(&f.torque_dqd),
            inverse_inertia: rows(&f.inverse_inertia),
            coriolis_matrix: rows(&f.coriolis_matrix),
            forward: f.forward.as_ref().map(|x| x.qdd.iter().copied().collect()),
            forward_dq: f.forward.as_ref().map(|x| rows(&x.dq)),
            forward_dqd: f.forward.as_ref().map(|x| rows(&x.dqd)),
            torque: e.torque.iter().copied().collect(),
            gravity: e.gravity.iter().copied().collect(),
            inertia: rows(&e.inertia),
            coriolis: e.coriolis.iter().copied().collect(),
            jacobian0: rows(&e.jacobian0),
            fkine: e.fkine.row_iter().map(|r| r.iter().copied().collect()).collect(),
            floating_torque: floating_torque.map(|t| t.iter().copied().collect()),
            com: mass.com.iter().copied().collect(),
            com_jacobian: rows(&mass.com_jacobian),
            kinetic_energy: mass.kinetic_energy,
            potential_energy: mass.potential_energy,
            centroidal_map: rows(&mass.centroidal.map),
            centroidal_bias: mass.centroidal.bias.iter().copied().collect(),
            centroidal_inertia: mass
                .centroidal
                .inertia
                .row_iter()
                .map(|r| r.iter().copied().collect())
                .collect(),
            frame: None,
        }
    }
}
