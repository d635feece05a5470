//! A robot model loaded at run time as a [`symdyn_runtime::Dynamics`] model: its symbolic
//! DAGs (the general ones, or the grouped ones `symdyn build` emits) run by the tape
//! interpreter (`expr::Tape`) instead of compiled; and [`dispatch`], which picks the const
//! generic `N` from the model.

use symdyn_runtime::Dynamics;

use crate::expr::{NodeLimit, Tape, TapeState};
use crate::model::{JointKind, Robot};
use crate::pipeline::{CompileOptions, Compiled, Dags};

/// The most joints [`dispatch`] handles (`Interpreted::<N>::new` itself takes any `N`).
pub const MAX_DISPATCH_DOF: usize = 12;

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
    /// The regressor the grouped DAGs are built through refused the robot.
    #[error(transparent)]
    Regressor(#[from] crate::regressor::RegressorError),
    /// A floating base: its configuration and velocity differ in length, which the
    /// runtime's `Dynamics<N>` does not take yet.
    #[error(
        "{robot} has a floating base, which an interpreted model does not take yet (`symdyn eval` computes it)"
    )]
    Floating {
        /// The robot's name.
        robot: String,
    },
}

impl From<crate::pipeline::CompileError> for InterpretedError {
    fn from(e: crate::pipeline::CompileError) -> InterpretedError {
        match e {
            crate::pipeline::CompileError::NodeLimit(limit) => InterpretedError::NodeLimit(limit),
            crate::pipeline::CompileError::Regressor(e) => InterpretedError::Regressor(e),
        }
    }
}

/// Most angles a model has: one per joint (a model file may have 32) and one per mimic
/// joint with an angle of its own.
const N_ANGLES: usize = 64;

/// A robot's dynamics, `N` independent joints, interpreted from its DAGs: a
/// [`Dynamics<N>`] model built at run time from a [`Robot`].
///
/// Every method runs a tape of the DAGs [`Dags`] chooses (general by default; grouped as
/// `symdyn build` emits them with [`Interpreted::with_dags`]): `torque`, `gravity`,
/// `inertia` (composite rigid bodies), `coriolis` (the Newton–Euler pass without gravity
/// and accelerations), `jacobian0`, `fkine`; and the exact derivative family of
/// [`Derivatives`](crate::Derivatives), exact rather than by finite differences: `torque_derivatives`
/// (`∂τ/∂q` by forward mode through the torque's DAG, `∂τ/∂q̇ = 2C`) and `coriolis_matrix`
/// (the Christoffel-form `C` from `∂M/∂q`); and `forward_dynamics`, `inverse_inertia` and
/// `forward_derivatives` run the pipeline's forward-dynamics program
/// ([`ForwardProgram`](crate::ForwardProgram): the unrolled `LDLᵀ` the generated crate
/// runs, NaN if `M` is not positive definite).
///
/// Sines and cosines are the ones generated code computes (the runtime's `sin_cos_array`
/// kernel) of `q_i + offset_i`, for revolute joints only (a prismatic joint's offset is
/// inside the DAG), as `SymbolicEngine` feeds its tape; and a tape evaluates each node once
/// in the DAG's own association, as emitted code does: with [`Dags::Grouped`] and without
/// FMA the model and the generated crate agree bit for bit.
///
/// Each method runs only its own tape (one per function of
/// [`Compiled::roots`](crate::Compiled::roots)). A call evaluates into one register buffer per
/// thread (grown once to the longest tape) and the model keeps no cache, so it is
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
    /// The mimic joints' own angles ([`Robot::angles`] past the first `N`; all the angles
    /// at most `N_ANGLES`).
    extra: Vec<crate::model::Angle>,
    torque: Tape,
    gravity: Tape,
    /// `M` row-major, every entry (the two triangles are the same nodes).
    inertia: Tape,
    coriolis: Tape,
    /// `C q̇ + G`, one pass.
    bias: Tape,
    jacobian0: Tape,
    fkine: Tape,
    /// `∂τ/∂q` then `∂τ/∂q̇`, row-major.
    torque_derivatives: Tape,
    coriolis_matrix: Tape,
    /// The `LDLᵀ` program: `q̈` at `(q, q̇, τ)`.
    forward_dynamics: Tape,
    /// `M⁻¹` row-major, from the same factors.
    inverse_inertia: Tape,
    /// `∂q̈/∂q`, `∂q̈/∂q̇`, then `M⁻¹`, row-major.
    forward_derivatives: Tape,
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
        if robot.floating.is_some() {
            return Err(InterpretedError::Floating { robot: format!("`{}`", robot.name) });
        }
        let angles = robot.angles().len();
        if angles > N_ANGLES || N > N_ANGLES {
            return Err(InterpretedError::Unsupported { found: angles.max(N) });
        }
        let independent = robot.independent();
        if robot.dof() != N || independent.len() != N {
            return Err(InterpretedError::Dof {
                robot: robot.name.clone(),
                expected: N,
                found: robot.dof(),
            });
        }
        let compiled = Compiled::new(robot, &CompileOptions { dags, friction: false })?;
        Ok(Interpreted::of(&compiled, dags))
    }

    /// The model of what the pipeline compiled (with `N` its joints, checked by the
    /// callers), one tape per function.
    fn of(compiled: &Compiled, dags: Dags) -> Interpreted<N> {
        let independent = compiled.robot.independent();
        let tape = |function: &str| Tape::new(&compiled.dynamics.arena, &compiled.roots(function));
        Interpreted {
            name: compiled.robot.name.clone(),
            dags,
            revolute: core::array::from_fn(|i| independent[i].kind == JointKind::Revolute),
            offsets: core::array::from_fn(|i| independent[i].offset),
            extra: compiled.dynamics.angles.iter().skip(N).copied().collect(),
            torque: tape("torque"),
            gravity: tape("gravity"),
            inertia: tape("inertia"),
            coriolis: tape("coriolis"),
            bias: tape("bias"),
            jacobian0: tape("jacobian0"),
            fkine: tape("fkine"),
            torque_derivatives: tape("torque_derivatives"),
            coriolis_matrix: tape("coriolis_matrix"),
            forward_dynamics: tape("forward_dynamics"),
            inverse_inertia: tape("inverse_inertia"),
            forward_derivatives: tape("forward_derivatives"),
        }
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
        self.eval(tape, q, qd, qdd, &[], out);
    }

    /// Runs a forward-dynamics tape at `(q, qd, tau)` into `out`.
    fn run_forward(
        &self,
        tape: &Tape,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
        out: &mut [f64],
    ) {
        self.eval(tape, q, qd, &[0.0; N], tau, out);
    }

    fn eval(
        &self,
        tape: &Tape,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
        tau: &[f64],
        out: &mut [f64],
    ) {
        let angles: [f64; N] = core::array::from_fn(|i| q[i] + self.offsets[i]);
        let (mut sin, mut cos) = symdyn_runtime::__private::sin_cos_array(angles);
        // A prismatic joint has no angle: its `q` enters the DAG, its S and C never do.
        for i in 0..N {
            if !self.revolute[i] {
                (sin[i], cos[i]) = (0.0, 0.0);
            }
        }
        // The mimic joints' own angles after the joints' (the kernel is the same lane by
        // lane, so one angle at a time gives generated code's bits).
        let (mut all_sin, mut all_cos) = ([0.0; N_ANGLES], [0.0; N_ANGLES]);
        let (sin, cos): (&[f64], &[f64]) = if self.extra.is_empty() {
            (&sin, &cos)
        } else {
            all_sin[..N].copy_from_slice(&sin);
            all_cos[..N].copy_from_slice(&cos);
            for (k, a) in self.extra.iter().enumerate().take(N_ANGLES - N) {
                (all_sin[N + k], all_cos[N + k]) = symdyn_runtime::__private::sin_cos(a.at(q));
            }
            (&all_sin[..N + self.extra.len()], &all_cos[..N + self.extra.len()])
        };
        let state = TapeState { sin, cos, q, qd, qdd, tau, params: &[] };
        // The tape's registers: one buffer per thread, grown to the largest tape once, so a
        // simulation step allocates nothing.
        thread_local! {
            static REGISTERS: core::cell::RefCell<Vec<f64>> = const { core::cell::RefCell::new(Vec::new()) };
        }
        REGISTERS.with(|r| match r.try_borrow_mut() {
            Ok(mut registers) => tape.eval(&state, &mut registers, out),
            // Re-entered on this thread (a tape cannot call back, but never panic for it).
            Err(_) => tape.eval(&state, &mut Vec::new(), out),
        });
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

    fn bias(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.bias, q, qd, &[0.0; N], &mut out);
        out
    }

    fn forward_dynamics(&self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run_forward(&self.forward_dynamics, q, qd, tau, &mut out);
        out
    }

    fn inverse_inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.inverse_inertia, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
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

    /// The forward-dynamics program's `−M⁻¹ ∂τ/∂q`, `−M⁻¹ ∂τ/∂qd` and `M⁻¹` (one tape, the
    /// crate's nodes).
    fn forward_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> symdyn_runtime::ForwardDerivatives<N> {
        let mut out = [[[0.0; N]; N]; 3];
        self.run_forward(
            &self.forward_derivatives,
            q,
            qd,
            tau,
            out.as_flattened_mut().as_flattened_mut(),
        );
        let [dq, dqd, inverse_inertia] = out;
        symdyn_runtime::ForwardDerivatives { dq, dqd, inverse_inertia }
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
