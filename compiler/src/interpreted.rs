//! A robot model loaded at run time as a [`symdyn_runtime::Dynamics`] model: its symbolic
//! DAGs (the general ones, or the grouped ones `symdyn build` emits) run by the tape
//! interpreter (`expr::Tape`) instead of compiled; and [`dispatch`], which picks the const
//! generic `N` from the model.

use symdyn_runtime::Dynamics;

use crate::derivatives::Derivatives;
use crate::expr::{ExprId, NodeLimit, Tape, TapeState};
use crate::model::{JointKind, Robot};
use crate::regressor::{Regressor, group};
use crate::symbolic::SymbolicDynamics;

/// The most joints [`dispatch`] handles (`Interpreted::<N>::new` itself takes any `N`).
pub const MAX_DISPATCH_DOF: usize = 12;

/// Which DAGs an [`Interpreted`] model runs for `torque`, `gravity`, the bias `C q̇ + G` and
/// `∂τ/∂q` (the others are the same either way: `inertia` by composite rigid bodies,
/// `coriolis` from the general Newton–Euler pass, `jacobian0`, `fkine`, and the
/// Christoffel-form `C` with `∂τ/∂q̇ = 2C` from `∂M/∂q`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dags {
    /// The general Newton–Euler recursion of [`SymbolicDynamics`] (what
    /// [`SymbolicEngine`](crate::SymbolicEngine) runs): built in milliseconds for any chain.
    #[default]
    General,
    /// The grouped (customised Newton–Euler) recursion that `symdyn build` and the derive
    /// emit ([`regressor::group`](crate::regressor::group): base parameters folded in as
    /// constants, each function where that is cheaper): fewer operations (the Puma's torque
    /// 373 against 484) and the emitted crate's values bit for bit. It is built through the
    /// regressor's base-parameter analysis, as `symdyn build` is, and that grows about
    /// fourfold a joint (chains of 7, 8, 9, 10 revolute joints: 0.4 s, 1.6 s, 8 s, and 29 s
    /// in 3.3 GB; 12 joints ran out of 24 GB).
    Grouped,
}

/// Why a robot cannot be interpreted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InterpretedError {
    /// The robot's number of independent joints is not the `N` asked for.
    #[error(
        "`{robot}` has {found} independent joints (mimic followers not counted), expected {expected}"
    )]
    Dof {
        /// The robot's name.
        robot: String,
        /// The `N` of `Interpreted<N>`.
        expected: usize,
        /// [`Robot::dof`].
        found: usize,
    },
    /// [`dispatch`] was given a robot outside `1..=MAX_DISPATCH_DOF` joints.
    #[error("expected 1 to {MAX_DISPATCH_DOF} joints, found {found}")]
    Unsupported {
        /// [`Robot::dof`].
        found: usize,
    },
    /// Building the DAGs (or the regressor they are grouped through) ran past the node limit.
    #[error(transparent)]
    NodeLimit(#[from] NodeLimit),
}

/// A robot's dynamics, `N` independent joints, interpreted from its DAGs: a
/// [`Dynamics<N>`] model built at run time from a [`Robot`].
///
/// Every method runs a tape of the DAGs [`Dags`] chooses (general by default; grouped as
/// `symdyn build` emits them with [`Interpreted::with_dags`]): `torque`, `gravity`,
/// `inertia` (composite rigid bodies), `coriolis` (the Newton–Euler pass without gravity
/// and accelerations), `jacobian0`, `fkine`; and the exact derivative family of
/// [`Derivatives`] rather than the trait's finite differences: `torque_derivatives`
/// (`∂τ/∂q` by forward mode through the torque's DAG, `∂τ/∂q̇ = 2C`) and `coriolis_matrix`
/// (the Christoffel-form `C` from `∂M/∂q`). `forward_dynamics` solves the interpreted `M`
/// and bias `C q̇ + G` (one tape) by Cholesky ([`symdyn_runtime::solve_spd`]; NaN if `M` is
/// not positive definite, where generated code runs an unrolled `LDLᵀ`);
/// `inverse_inertia` and `forward_derivatives` are the trait's defaults on top of those.
///
/// Sines and cosines are the ones generated code computes (the runtime's `sin_cos_array`
/// kernel) of `q_i + offset_i`, for revolute joints only (a prismatic joint's offset is
/// inside the DAG), as `SymbolicEngine` feeds its tape; and a tape evaluates each node once
/// in the DAG's own association, as emitted code does: with [`Dags::Grouped`] and without
/// FMA the model and the generated crate agree bit for bit.
///
/// Each method runs only its own tape (one per function: torque; gravity; inertia;
/// coriolis; jacobian0; fkine; `∂τ/∂q` with `∂τ/∂q̇`; the Coriolis matrix; `M` with the
/// bias). A call allocates one scratch vector the length of its tape (the node values;
/// `forward_dynamics` a second for `M` and the bias) and keeps no cache, so the model is
/// `Send + Sync` and threads share nothing. Any state, finite or not, is evaluated
/// without a panic: NaN in gives NaN out.
#[derive(Debug, Clone)]
pub struct Interpreted<const N: usize> {
    name: String,
    dags: Dags,
    /// `true` where the independent joint is revolute (its `S`, `C` are inputs).
    revolute: [bool; N],
    /// Each independent joint's angle offset (`S_i = sin(q_i + offset_i)`).
    offsets: [f64; N],
    torque: Tape,
    gravity: Tape,
    /// `M` row-major, every entry (the two triangles are the same nodes).
    inertia: Tape,
    coriolis: Tape,
    jacobian0: Tape,
    fkine: Tape,
    /// `∂τ/∂q` then `∂τ/∂q̇`, row-major.
    torque_derivatives: Tape,
    coriolis_matrix: Tape,
    /// `M` row-major, then the bias `C q̇ + G`.
    mass_and_bias: Tape,
}

impl<const N: usize> Interpreted<N> {
    /// Builds `robot`'s general DAGs and their derivative family ([`Dags::General`]) and
    /// compiles one tape per function. Fails if `robot` does not have exactly `N`
    /// independent joints ([`Robot::dof`]: a mimic follower is not one) or if the DAGs grow
    /// past the arena's node limit; never panics.
    pub fn new(robot: &Robot) -> Result<Interpreted<N>, InterpretedError> {
        Interpreted::with_dags(robot, Dags::General)
    }

    /// [`Interpreted::new`] with the DAGs `dags` chooses.
    pub fn with_dags(robot: &Robot, dags: Dags) -> Result<Interpreted<N>, InterpretedError> {
        let independent = robot.independent();
        if robot.dof() != N || independent.len() != N {
            return Err(InterpretedError::Dof {
                robot: robot.name.clone(),
                expected: N,
                found: robot.dof(),
            });
        }
        let mut d = SymbolicDynamics::new(robot)?;
        if dags == Dags::Grouped {
            d = group(&d, &Regressor::new(robot, false)?);
        }
        let der = Derivatives::new(&mut d, robot);
        // Grouping and differentiating grew the arena: past its limit it returned zeros.
        d.arena.check()?;
        let flat = |m: &[Vec<ExprId>]| m.iter().flatten().copied().collect::<Vec<ExprId>>();
        let tape = |roots: &[ExprId]| Tape::new(&d.arena, roots);
        let inertia = flat(&d.inertia);
        let mut derivatives = flat(&der.torque_dq);
        derivatives.extend(der.torque_dqd.iter().flatten());
        let mut mass_and_bias = inertia.clone();
        mass_and_bias.extend(&d.bias);
        Ok(Interpreted {
            name: robot.name.clone(),
            dags,
            revolute: core::array::from_fn(|i| independent[i].kind == JointKind::Revolute),
            offsets: core::array::from_fn(|i| independent[i].offset),
            torque: tape(&d.torque),
            gravity: tape(&d.gravity),
            inertia: tape(&inertia),
            coriolis: tape(&d.coriolis),
            jacobian0: tape(&flat(&d.jacobian0)),
            fkine: tape(&flat(&d.fkine)),
            torque_derivatives: tape(&derivatives),
            coriolis_matrix: tape(&flat(&der.coriolis_matrix)),
            mass_and_bias: tape(&mass_and_bias),
        })
    }

    /// The robot's name (from its model file).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The DAGs this model runs.
    pub fn dags(&self) -> Dags {
        self.dags
    }

    /// Runs `tape` at `(q, qd, qdd)` into `out` (the tape's outputs, in root order).
    fn run(&self, tape: &Tape, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N], out: &mut [f64]) {
        let angles: [f64; N] = core::array::from_fn(|i| q[i] + self.offsets[i]);
        let (mut sin, mut cos) = symdyn_runtime::__private::sin_cos_array(angles);
        // A prismatic joint has no angle: its `q` enters the DAG, its S and C never do.
        for i in 0..N {
            if !self.revolute[i] {
                (sin[i], cos[i]) = (0.0, 0.0);
            }
        }
        let state = TapeState { sin: &sin, cos: &cos, q, qd, qdd, params: &[] };
        tape.eval(&state, &mut Vec::new(), out);
    }
}

impl<const N: usize> Dynamics<N> for Interpreted<N> {
    fn torque(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.torque, q, qd, qdd, &mut out);
        out
    }

    fn inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.inertia, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }

    fn gravity(&self, q: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.gravity, q, &[0.0; N], &[0.0; N], &mut out);
        out
    }

    fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.coriolis, q, qd, &[0.0; N], &mut out);
        out
    }

    fn forward_dynamics(&self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        // `M` (N² entries, row-major) then the bias `C q̇ + G` (N), from one tape.
        let mut out = vec![0.0; N * N + N];
        self.run(&self.mass_and_bias, q, qd, &[0.0; N], &mut out);
        let (m, bias) = out.split_at(N * N);
        let m: [[f64; N]; N] = core::array::from_fn(|i| core::array::from_fn(|j| m[i * N + j]));
        let b: [f64; N] = core::array::from_fn(|i| tau[i] - bias[i]);
        symdyn_runtime::solve_spd(&m, &b).unwrap_or([f64::NAN; N])
    }
}

impl<const N: usize> symdyn_runtime::Kinematics<N> for Interpreted<N> {
    fn jacobian0(&self, q: &[f64; N]) -> [[f64; N]; 6] {
        let mut out = [[0.0; N]; 6];
        self.run(&self.jacobian0, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }

    fn fkine(&self, q: &[f64; N]) -> [[f64; 4]; 4] {
        let mut out = [[0.0; 4]; 4];
        self.run(&self.fkine, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }
}

impl<const N: usize> symdyn_runtime::Derivatives<N> for Interpreted<N> {
    fn torque_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> symdyn_runtime::TorqueDerivatives<N> {
        let mut out = [[[0.0; N]; N]; 2];
        self.run(&self.torque_derivatives, q, qd, qdd, out.as_flattened_mut().as_flattened_mut());
        let [dq, dqd] = out;
        symdyn_runtime::TorqueDerivatives { dq, dqd }
    }

    fn coriolis_matrix(&self, q: &[f64; N], qd: &[f64; N]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.coriolis_matrix, q, qd, &[0.0; N], out.as_flattened_mut());
        out
    }

    /// `−M⁻¹ ∂τ/∂q`, `−M⁻¹ ∂τ/∂qd` at the forward dynamics' accelerations, and `M⁻¹` by
    /// Cholesky of the interpreted `M`.
    fn forward_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> symdyn_runtime::ForwardDerivatives<N> {
        let qdd = self.forward_dynamics(q, qd, tau);
        let torque = self.torque_derivatives(q, qd, &qdd);
        symdyn_runtime::ForwardDerivatives::from_torque(self.inverse_inertia(q), &torque)
    }
}

/// What to do with a model whose number of joints is known only at run time: [`dispatch`]
/// (or [`dispatch_with`]) builds the [`Interpreted<N>`] for the robot's `N` and calls
/// [`WithDof::run`] with it.
///
/// `run` is instantiated for every `N` in `1..=MAX_DISPATCH_DOF`, so keep it small (a
/// simulation loop generic over `N`, say) and put what does not depend on `N` outside it.
///
/// ```
/// use symdyn_compiler::{Interpreted, WithDof, dispatch, load_str};
/// use symdyn_runtime::Dynamics;
///
/// /// The gravity torque at the zero pose, as a vector of any length.
/// struct ZeroPoseGravity;
/// impl WithDof for ZeroPoseGravity {
///     type Output = Vec<f64>;
///     fn run<const N: usize>(self, model: Interpreted<N>) -> Vec<f64> {
///         model.gravity(&[0.0; N]).to_vec()
///     }
/// }
///
/// let robot = load_str(
///     "name: pendulum\nconvention: standard\ngravity: [0, -9.81, 0]\nlinks:\n  - {joint: revolute, a: 1.0, mass: 2.0, com: [0, 0, 0]}\n",
///     "pendulum.yaml",
/// )?;
/// let g = dispatch(&robot, ZeroPoseGravity)?;
/// assert_eq!(g.len(), 1);
/// assert!((g[0] - 2.0 * 9.81).abs() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub trait WithDof {
    /// What [`WithDof::run`] returns (the same for every `N`).
    type Output;

    /// Called once by [`dispatch`] or [`dispatch_with`], with the robot's model at its number of joints.
    fn run<const N: usize>(self, model: Interpreted<N>) -> Self::Output;
}

/// Builds `robot`'s [`Interpreted<N>`] (general DAGs) for `N = robot.dof()` and runs
/// `visitor` on it. Fails for no joints or more than [`MAX_DISPATCH_DOF`] ("expected 1 to
/// 12 joints, found 14"), or if the DAGs grow past the node limit.
pub fn dispatch<V: WithDof>(robot: &Robot, visitor: V) -> Result<V::Output, InterpretedError> {
    dispatch_with(robot, Dags::General, visitor)
}

/// [`dispatch`] with the DAGs `dags` chooses.
pub fn dispatch_with<V: WithDof>(
    robot: &Robot,
    dags: Dags,
    visitor: V,
) -> Result<V::Output, InterpretedError> {
    fn go<const N: usize, V: WithDof>(
        robot: &Robot,
        dags: Dags,
        visitor: V,
    ) -> Result<V::Output, InterpretedError> {
        Ok(visitor.run(Interpreted::<N>::with_dags(robot, dags)?))
    }
    match robot.dof() {
        1 => go::<1, V>(robot, dags, visitor),
        2 => go::<2, V>(robot, dags, visitor),
        3 => go::<3, V>(robot, dags, visitor),
        4 => go::<4, V>(robot, dags, visitor),
        5 => go::<5, V>(robot, dags, visitor),
        6 => go::<6, V>(robot, dags, visitor),
        7 => go::<7, V>(robot, dags, visitor),
        8 => go::<8, V>(robot, dags, visitor),
        9 => go::<9, V>(robot, dags, visitor),
        10 => go::<10, V>(robot, dags, visitor),
        11 => go::<11, V>(robot, dags, visitor),
        12 => go::<12, V>(robot, dags, visitor),
        found => Err(InterpretedError::Unsupported { found }),
    }
}
