//! The pipeline: a robot compiled once into every family that is emitted or interpreted.
//!
//! ```text
//! Robot ─► SymbolicDynamics (the general recursion: the reference, what the
//!          │                 sum-of-products analyses expand)
//!          ├─► Regressor (standard and base parameters, torque_with)      [Dags::Grouped]
//!          │     └─► group: the customised Newton–Euler, base values folded in
//!          ├─► Derivatives (∂τ/∂q, ∂τ/∂q̇ = 2C, the Coriolis matrix)
//!          └─► ForwardProgram (LDLᵀ of M, the solve, M⁻¹, ∂q̈)  ─► Compiled
//! ```
//!
//! [`Compiled::new`] is the one place that assembles a model: `symdyn build` (through
//! [`package`](crate::package)), the derive, `symdyn ops` and [`Interpreted`](crate::Interpreted)
//! all take what it built, so what is emitted, counted and interpreted is the same DAGs.

mod group;

use crate::derivatives::Derivatives;
use crate::expr::{ExprId, NodeLimit, OpCount, count_ops};
use crate::model::{FrameSelection, Robot, UnknownFrame};
use crate::regressor::{Regressor, RegressorError};
use crate::symbolic::{Elimination, ForwardProgram, SymbolicDynamics};

/// Which DAGs a [`Compiled`] model holds for `torque`, `gravity`, the bias `C q̇ + G`,
/// `coriolis` and `inertia` (and so for everything derived from them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dags {
    /// The general Newton–Euler recursion of [`SymbolicDynamics`] (what
    /// [`SymbolicEngine`](crate::SymbolicEngine) runs): built in milliseconds for any chain,
    /// no regressor.
    #[default]
    General,
    /// The grouped (customised Newton–Euler) recursion that `symdyn build` and the derive
    /// emit: base parameters folded in as constants, each function where that is cheaper
    /// (the Puma's torque 326 operations against 380), built through the regressor's
    /// base-parameter analysis.
    Grouped,
}

/// What to build beyond the robot.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CompileOptions {
    /// The DAGs of the dynamics.
    pub dags: Dags,
    /// Friction columns in the regressor and `torque_with` (`symdyn build --friction`).
    pub friction: bool,
    /// The frames whose functions are built (`symdyn build --frames`).
    pub frames: FrameSelection,
}

/// Why a robot could not be compiled.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CompileError {
    /// The expressions grew past the arena's node limit.
    #[error(transparent)]
    NodeLimit(#[from] NodeLimit),
    /// The regressor (of [`Dags::Grouped`]) refused the robot: a value that is not finite.
    #[error(transparent)]
    Regressor(RegressorError),
    /// A frame asked for that the model does not have.
    #[error(transparent)]
    Frame(#[from] UnknownFrame),
}

impl From<RegressorError> for CompileError {
    fn from(e: RegressorError) -> CompileError {
        match e {
            RegressorError::NodeLimit(limit) => CompileError::NodeLimit(limit),
            e => CompileError::Regressor(e),
        }
    }
}

/// A robot compiled: every DAG that is emitted, counted or interpreted.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The model.
    pub robot: Robot,
    /// The general recursion, in its own arena: the reference and what the sum-of-products
    /// forms (culling, the split form, term counts) expand.
    pub general: SymbolicDynamics,
    /// The regressor and base parameters ([`Dags::Grouped`] only).
    pub regressor: Option<Regressor>,
    /// The functions as emitted ([`CompileOptions::dags`]'s DAGs), with the derivative family and
    /// the forward-dynamics program in the same arena.
    pub dynamics: SymbolicDynamics,
    /// `∂τ/∂q`, `∂τ/∂q̇`, the Coriolis matrix and the bias, in `dynamics.arena`.
    pub derivatives: Derivatives,
    /// Forward dynamics, `M⁻¹` and their derivatives, in `dynamics.arena`.
    pub forward: ForwardProgram,
    /// A floating base's inverse dynamics with the base unactuated (`[a_base, τ_joints]`
    /// for the joints' accelerations), in `dynamics.arena`; `None` on a fixed base.
    pub floating_torque: Option<Vec<ExprId>>,
}

impl Compiled {
    /// Builds every family of `robot`. Fails when an arena runs past its node limit, or
    /// when the regressor finds values that are not finite (a `Robot` built in code with
    /// magnitudes the front ends refuse).
    pub fn new(robot: &Robot, options: &CompileOptions) -> Result<Compiled, CompileError> {
        let frames = options.frames.resolve(robot)?;
        let general = SymbolicDynamics::new(robot)?;
        let mut dynamics = general.clone();
        let regressor = match options.dags {
            Dags::General => None,
            Dags::Grouped => {
                let regressor = Regressor::new(robot, options.friction)?;
                group::group(&mut dynamics, robot, &regressor);
                // The kinetic energy on the grouped `M` too (its general one stays unread).
                dynamics.mass.kinetic_energy =
                    crate::symbolic::kinetic_energy(&mut dynamics.arena, &dynamics.inertia);
                Some(regressor)
            }
        };
        let derivatives = Derivatives::new(&mut dynamics, robot);
        let forward = ForwardProgram::new(
            &mut dynamics.arena,
            Elimination::of(robot),
            &dynamics.inertia,
            &derivatives.bias,
            &derivatives.torque_dq,
            &derivatives.torque_dqd,
        );
        dynamics.add_frames(robot, &frames)?;
        // It solves for the base's acceleration through M: none where M is singular.
        let invertible = robot.massless_joints().is_empty();
        let floating_torque = (robot.floating.is_some() && invertible).then(|| {
            let (torque, inertia) = (dynamics.torque.clone(), dynamics.inertia.clone());
            crate::symbolic::base::floating_torque(&mut dynamics.arena, &torque, &inertia)
        });
        // Grouping, differentiating and factoring grew the arena: past its limit it
        // returned zeros.
        dynamics.arena.check()?;
        Ok(Compiled {
            robot: robot.clone(),
            general,
            regressor,
            dynamics,
            derivatives,
            forward,
            floating_torque,
        })
    }

    /// The length of the torque: the independent joints, and a floating base's six.
    pub fn dof(&self) -> usize {
        self.dynamics.dof()
    }

    /// Whether `M` can be inverted: no independent joint moves nothing
    /// ([`Robot::massless_joints`]). A kinematics-only model's crate leaves out what needs
    /// `M⁻¹` (its DAGs here are NaN).
    pub fn has_inverse_inertia(&self) -> bool {
        self.robot.massless_joints().is_empty()
    }

    /// The roots of one emitted function by name, one of [`FAMILY`]
    /// (matrices row-major; `inertia` and `inverse_inertia` whole); empty for another name.
    pub fn roots(&self, function: &str) -> Vec<ExprId> {
        let flat = |m: &[Vec<ExprId>]| m.iter().flatten().copied().collect::<Vec<_>>();
        let d = &self.dynamics;
        let (der, fwd) = (&self.derivatives, &self.forward);
        match function {
            "torque" => d.torque.clone(),
            "gravity" => d.gravity.clone(),
            "bias" => d.bias.clone(),
            "coriolis" => d.coriolis.clone(),
            "inertia" => flat(&d.inertia),
            "jacobian0" => flat(&d.jacobian0),
            "com" | "com_jacobian" | "com_velocity" | "kinetic_energy" | "potential_energy"
            | "centroidal_map" | "centroidal_bias" | "centroidal_inertia" => d.roots(function),
            "fkine" => flat(&d.fkine),
            "torque_derivatives" => {
                let mut r = flat(&der.torque_dq);
                r.extend(flat(&der.torque_dqd));
                r
            }
            "coriolis_matrix" => flat(&der.coriolis_matrix),
            "forward_dynamics" => fwd.forward_dynamics.clone(),
            "inverse_inertia" => flat(&fwd.inverse_inertia),
            "forward_derivatives" => fwd.forward_derivatives.iter().flat_map(|m| flat(m)).collect(),
            "forward_derivatives_parts" => {
                fwd.forward_derivatives_parts.iter().flat_map(|m| flat(m)).collect()
            }
            "floating_torque" => self.floating_torque.clone().unwrap_or_default(),
            _ => Vec::new(),
        }
    }

    /// The operation count of one function evaluated on its own (shared nodes once).
    pub fn ops(&self, function: &str) -> OpCount {
        count_ops(&self.dynamics.arena, &self.roots(function))
    }
}

/// Every function [`Compiled`] holds DAGs of, in reporting order.
pub const FAMILY: [&str; 12] = [
    "torque",
    "gravity",
    "inertia",
    "coriolis",
    "jacobian0",
    "fkine",
    "bias",
    "torque_derivatives",
    "coriolis_matrix",
    "forward_dynamics",
    "inverse_inertia",
    "forward_derivatives",
];
