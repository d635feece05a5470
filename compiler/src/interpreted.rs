//! A robot model loaded at run time as a [`symdyn_runtime::Dynamics`] model: its symbolic
//! DAGs (the general ones, or the grouped ones `symdyn build` emits) run by the tape
//! interpreter (`expr::Tape`) instead of compiled; and [`dispatch`], which picks the const
//! generic `N` from the model.

use symdyn_runtime::Dynamics;

use crate::expr::{ExprId, NodeLimit, Tape, TapeState};
use crate::model::{JointKind, Robot};
use crate::pipeline::{CompileOptions, Compiled, Dags};

/// The most joints [`dispatch`] handles, a model file's most (`Interpreted::<N>::new` itself
/// takes any `N`).
pub const MAX_DISPATCH_DOF: usize = 32;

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
    /// A frame asked for that the model does not have.
    #[error(transparent)]
    Frame(#[from] crate::model::UnknownFrame),
    /// [`dispatch`] was given a floating base: it picks one length, a fixed base's.
    #[error(
        "`{robot}` has a floating base, which `dispatch` (`servo --model`, `fixate --robot`) does not take: their experiments are on fixed bases"
    )]
    FloatingDispatch {
        /// The robot's name.
        robot: String,
    },
    /// A floating base asked for as a fixed one (`Interpreted<N>`), or a fixed base as a
    /// floating one (`Interpreted<N, NQ>` with `NQ = N + 1`).
    #[error(
        "`{robot}` has {nq} configuration and {nv} velocity coordinates, expected {expected_nq} and {expected_nv} (a floating base is `Interpreted<NV, NQ>`)"
    )]
    Shape {
        /// The robot's name.
        robot: String,
        /// [`Robot::nq`].
        nq: usize,
        /// [`Robot::nv`].
        nv: usize,
        /// The `NQ` asked for.
        expected_nq: usize,
        /// The `N` asked for.
        expected_nv: usize,
    },
}

impl From<crate::pipeline::CompileError> for InterpretedError {
    fn from(e: crate::pipeline::CompileError) -> InterpretedError {
        match e {
            crate::pipeline::CompileError::NodeLimit(limit) => InterpretedError::NodeLimit(limit),
            crate::pipeline::CompileError::Regressor(e) => InterpretedError::Regressor(e),
            crate::pipeline::CompileError::Frame(e) => InterpretedError::Frame(e),
        }
    }
}

/// Most angles a model has: one per joint (a model file may have 32) and one per mimic
/// joint with an angle of its own.
const N_ANGLES: usize = 64;

/// A robot's dynamics, `N` independent joints, interpreted from its DAGs: a
/// [`Dynamics<N>`] model built at run time from a [`Robot`]. A floating base is
/// `Interpreted<N, NQ>` with its `N` velocity and `NQ = N + 1` configuration coordinates (a
/// [`Dynamics<N, NQ>`](symdyn_runtime::Dynamics), which an `Arm` simulates);
/// [`dispatch`] picks `N` for fixed bases only.
///
/// Every method runs a tape of the DAGs [`Dags`] chooses (general by default; grouped as
/// `symdyn build` emits them with [`Interpreted::with_dags`]): `torque`, `gravity`,
/// `inertia` (composite rigid bodies), `coriolis` (the Newton–Euler pass without gravity
/// and accelerations), `jacobian0`, `fkine`; and the exact derivative family of
/// [`Derivatives`](crate::Derivatives), exact rather than by finite differences: `torque_derivatives`
/// (`∂τ/∂q` by forward mode through the torque's DAG, `∂τ/∂q̇ = 2C`) and `coriolis_matrix`
/// (the Christoffel-form `C` from `∂M/∂q`; a floating base's Pinocchio's); and `forward_dynamics`, `inverse_inertia` and
/// `forward_derivatives` run the pipeline's forward-dynamics program
/// ([`ForwardProgram`](crate::ForwardProgram): the unrolled `LDLᵀ` the generated crate
/// runs, NaN if `M` is not positive definite).
///
/// Sines and cosines are the ones generated code computes (the runtime's `sin_cos_array`
/// kernel, four angles at a time) of every angle of [`Robot::angles`] (`q_i + offset_i`,
/// a mimic joint's own `m q_l + c`), for revolute joints only (a prismatic joint's offset
/// is inside the DAG), as `SymbolicEngine` feeds its tape; and a tape evaluates each node once
/// in the DAG's own association, as emitted code does: with [`Dags::Grouped`] and without
/// FMA the model and the generated crate agree bit for bit (a composed `forward_derivatives`
/// is composed here the same way).
///
/// Each method runs only its own tape (one per function of
/// [`Compiled::roots`](crate::Compiled::roots)). A call evaluates into one register buffer per
/// thread (grown once to the longest tape) and the model keeps no cache, so it is
/// `Send + Sync` and threads share nothing. Any state, finite or not, is evaluated
/// without a panic: NaN in gives NaN out.
#[derive(Debug, Clone)]
pub struct Interpreted<const N: usize, const NQ: usize = N> {
    name: String,
    dags: Dags,
    /// Every angle `S_k`/`C_k` are of ([`Robot::angles`]: the independent joints', then the
    /// mimic joints' own; at most `N_ANGLES`), and whether it is a prismatic joint's (no
    /// angle: its `S`, `C` are never read, and are zero).
    angles: Vec<(crate::model::Angle, bool)>,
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
    /// `∂q̈/∂q`, `∂q̈/∂q̇`, then `M⁻¹`, as the crate computes them.
    forward_derivatives: ForwardDerivativesTape,
    /// The frames with functions ([`CompileOptions::frames`]), in the crate's `FRAMES` order.
    frames: Vec<FrameTapes>,
}

/// One frame's tapes: what [`Frames`](symdyn_runtime::Frames) asks of it.
#[derive(Debug, Clone)]
struct FrameTapes {
    name: String,
    /// World ← frame, row-major.
    pose: Tape,
    /// Per reference, in [`Reference::ALL`](crate::model::Reference::ALL)'s order.
    jacobian: [Tape; 3],
    jdot_qd: [Tape; 3],
}

/// `forward_derivatives` unrolled, or composed as the crate composes it past the size it
/// unrolls.
#[derive(Debug, Clone)]
enum ForwardDerivativesTape {
    /// `∂q̈/∂q`, `∂q̈/∂q̇`, then `M⁻¹`, row-major.
    Unrolled(Tape),
    /// `∂τ/∂q` and `∂τ/∂q̇` at forward dynamics' accelerations, then `M⁻¹`, row-major: the
    /// products `−M⁻¹ ∂τ` are formed by loops.
    Composed(Tape),
}

impl<const N: usize, const NQ: usize> Interpreted<N, NQ> {
    /// Builds `robot`'s general DAGs and their derivative family ([`Dags::General`]) and
    /// compiles one tape per function. Fails if `robot` does not have exactly `N`
    /// independent joints ([`Robot::dof`]: a mimic follower is not one) — on a floating
    /// base `N` velocity coordinates, its six and the joints', and `NQ = N + 1`
    /// configuration coordinates — or if the DAGs grow past the arena's node limit; never
    /// panics.
    pub fn new(robot: &Robot) -> Result<Interpreted<N, NQ>, InterpretedError> {
        Interpreted::with_dags(robot, Dags::General)
    }

    /// [`Interpreted::new`] with the DAGs `dags` chooses.
    pub fn with_dags(robot: &Robot, dags: Dags) -> Result<Interpreted<N, NQ>, InterpretedError> {
        Interpreted::with_options(robot, &CompileOptions { dags, ..Default::default() })
    }

    /// [`Interpreted::new`] with the DAGs and the frames (those of
    /// [`Frames`](symdyn_runtime::Frames), by default the tips) `options` chooses; its
    /// friction columns do not matter here. An unknown frame is an error.
    pub fn with_options(
        robot: &Robot,
        options: &CompileOptions,
    ) -> Result<Interpreted<N, NQ>, InterpretedError> {
        let dags = options.dags;
        let angles = robot.angles().len();
        if angles > N_ANGLES || N > N_ANGLES {
            return Err(InterpretedError::Unsupported { found: angles.max(N) });
        }
        if robot.floating.is_some() || NQ != N {
            if (robot.nq(), robot.nv()) != (NQ, N) {
                return Err(InterpretedError::Shape {
                    robot: robot.name.clone(),
                    nq: robot.nq(),
                    nv: robot.nv(),
                    expected_nq: NQ,
                    expected_nv: N,
                });
            }
        } else if robot.dof() != N {
            return Err(InterpretedError::Dof {
                robot: robot.name.clone(),
                expected: N,
                found: robot.dof(),
            });
        }
        let options = CompileOptions { friction: false, ..options.clone() };
        let compiled = Compiled::new(robot, &options)?;
        Ok(Interpreted::of(&compiled, dags))
    }

    /// The model of what the pipeline compiled (with `N` its joints, checked by the
    /// callers), one tape per function.
    fn of(compiled: &Compiled, dags: Dags) -> Interpreted<N, NQ> {
        let independent = compiled.robot.independent();
        let tape = |function: &str| Tape::new(&compiled.dynamics.arena, &compiled.roots(function));
        let prismatic =
            |k: usize| independent.get(k).is_some_and(|j| j.kind == JointKind::Prismatic);
        Interpreted {
            name: compiled.robot.name.clone(),
            dags,
            angles: compiled
                .dynamics
                .angles
                .iter()
                .enumerate()
                .map(|(k, a)| (*a, prismatic(k)))
                .collect(),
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
            forward_derivatives: if crate::emit::composes_forward_derivatives(compiled) {
                ForwardDerivativesTape::Composed(tape("forward_derivatives_parts"))
            } else {
                ForwardDerivativesTape::Unrolled(tape("forward_derivatives"))
            },
            frames: compiled
                .dynamics
                .frames
                .iter()
                .map(|f| {
                    let arena = &compiled.dynamics.arena;
                    let flat = |m: &[Vec<ExprId>]| m.iter().flatten().copied().collect::<Vec<_>>();
                    FrameTapes {
                        name: compiled.robot.frames[f.frame].name.clone(),
                        pose: Tape::new(arena, &flat(&f.pose)),
                        jacobian: core::array::from_fn(|r| Tape::new(arena, &flat(&f.jacobian[r]))),
                        jdot_qd: core::array::from_fn(|r| Tape::new(arena, &f.jdot_qd[r])),
                    }
                })
                .collect(),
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
    fn run(&self, tape: &Tape, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N], out: &mut [f64]) {
        self.eval(tape, q, qd, qdd, &[], out);
    }

    /// Runs a forward-dynamics tape at `(q, qd, tau)` into `out`.
    fn run_forward(
        &self,
        tape: &Tape,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
        out: &mut [f64],
    ) {
        self.eval(tape, q, qd, &[0.0; N], tau, out);
    }

    fn eval(
        &self,
        tape: &Tape,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
        tau: &[f64],
        out: &mut [f64],
    ) {
        // Every angle through the kernel four at a time (it computes each lane alone, so
        // these are generated code's bits); a prismatic joint's S and C are zero.
        let (mut sin, mut cos) = ([0.0; N_ANGLES], [0.0; N_ANGLES]);
        let count = self.angles.len().min(N_ANGLES);
        for (block, chunk) in self.angles[..count].chunks(4).enumerate() {
            let x: [f64; 4] = core::array::from_fn(|l| chunk.get(l).map_or(0.0, |(a, _)| a.at(q)));
            let (s4, c4) = symdyn_runtime::__private::sin_cos_array(x);
            for (l, (_, prismatic)) in chunk.iter().enumerate() {
                if !prismatic {
                    (sin[4 * block + l], cos[4 * block + l]) = (s4[l], c4[l]);
                }
            }
        }
        let (sin, cos) = (&sin[..count], &cos[..count]);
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

impl<const N: usize, const NQ: usize> Dynamics<N, NQ> for Interpreted<N, NQ> {
    fn torque(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.torque, q, qd, qdd, &mut out);
        out
    }

    fn inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.inertia, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }

    fn gravity(&self, q: &[f64; NQ]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.gravity, q, &[0.0; N], &[0.0; N], &mut out);
        out
    }

    fn coriolis(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.coriolis, q, qd, &[0.0; N], &mut out);
        out
    }

    fn bias(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run(&self.bias, q, qd, &[0.0; N], &mut out);
        out
    }

    fn forward_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        self.run_forward(&self.forward_dynamics, q, qd, tau, &mut out);
        out
    }

    fn inverse_inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.inverse_inertia, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }
}

impl<const N: usize, const NQ: usize> symdyn_runtime::Kinematics<N, NQ> for Interpreted<N, NQ> {
    fn jacobian0(&self, q: &[f64; NQ]) -> [[f64; N]; 6] {
        let mut out = [[0.0; N]; 6];
        self.run(&self.jacobian0, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }

    fn fkine(&self, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        let mut out = [[0.0; 4]; 4];
        self.run(&self.fkine, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        out
    }
}

/// Where the three references' tapes are.
fn reference_index(reference: symdyn_runtime::ReferenceFrame) -> usize {
    use crate::model::Reference;
    match reference {
        symdyn_runtime::ReferenceFrame::Local => Reference::Local,
        symdyn_runtime::ReferenceFrame::World => Reference::World,
        symdyn_runtime::ReferenceFrame::LocalWorldAligned => Reference::LocalWorldAligned,
    }
    .index()
}

/// The frames of [`CompileOptions::frames`] (the tips unless
/// [`Interpreted::with_options`] chose others), each function its DAG's tape.
impl<const N: usize, const NQ: usize> symdyn_runtime::Frames<N, NQ> for Interpreted<N, NQ> {
    fn frame_count(&self) -> usize {
        self.frames.len()
    }

    fn frame_name(&self, frame: usize) -> Option<&str> {
        self.frames.get(frame).map(|f| f.name.as_str())
    }

    fn frame_pose(&self, frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        let mut out = [[f64::NAN; 4]; 4];
        if let Some(f) = self.frames.get(frame) {
            self.run(&f.pose, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        }
        out
    }

    fn frame_jacobian(
        &self,
        frame: usize,
        q: &[f64; NQ],
        reference: symdyn_runtime::ReferenceFrame,
    ) -> [[f64; N]; 6] {
        let mut out = [[f64::NAN; N]; 6];
        if let Some(f) = self.frames.get(frame) {
            let tape = &f.jacobian[reference_index(reference)];
            self.run(tape, q, &[0.0; N], &[0.0; N], out.as_flattened_mut());
        }
        out
    }

    fn frame_jdot_qd(
        &self,
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; N],
        reference: symdyn_runtime::ReferenceFrame,
    ) -> [f64; 6] {
        let mut out = [f64::NAN; 6];
        if let Some(f) = self.frames.get(frame) {
            self.run(&f.jdot_qd[reference_index(reference)], q, qd, &[0.0; N], &mut out);
        }
        out
    }
}

impl<const N: usize, const NQ: usize> symdyn_runtime::Derivatives<N, NQ> for Interpreted<N, NQ> {
    fn torque_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> symdyn_runtime::TorqueDerivatives<N> {
        let mut out = [[[0.0; N]; N]; 2];
        self.run(&self.torque_derivatives, q, qd, qdd, out.as_flattened_mut().as_flattened_mut());
        let [dq, dqd] = out;
        symdyn_runtime::TorqueDerivatives { dq, dqd }
    }

    fn coriolis_matrix(&self, q: &[f64; NQ], qd: &[f64; N]) -> [[f64; N]; N] {
        let mut out = [[0.0; N]; N];
        self.run(&self.coriolis_matrix, q, qd, &[0.0; N], out.as_flattened_mut());
        out
    }

    /// The forward-dynamics program's `−M⁻¹ ∂τ/∂q`, `−M⁻¹ ∂τ/∂qd` and `M⁻¹` (one tape, the
    /// crate's nodes); past the size the crate unrolls, as the crate composes them: one
    /// tape for `∂τ` at the accelerations and `M⁻¹`, then the two products in the crate's
    /// order (the same bits).
    fn forward_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> symdyn_runtime::ForwardDerivatives<N> {
        let mut out = [[[0.0; N]; N]; 3];
        let flat = out.as_flattened_mut().as_flattened_mut();
        let tape = match &self.forward_derivatives {
            ForwardDerivativesTape::Unrolled(tape) => tape,
            ForwardDerivativesTape::Composed(parts) => {
                self.run_forward(parts, q, qd, tau, flat);
                let [dq, dqd, minv] = out;
                let product = |x: &[[f64; N]; N]| {
                    minv.map(|row| {
                        let mut out = [0.0; N];
                        for (m, xk) in row.iter().zip(x) {
                            for (o, v) in out.iter_mut().zip(xk) {
                                *o -= m * v;
                            }
                        }
                        out
                    })
                };
                let (dq, dqd) = (product(&dq), product(&dqd));
                return symdyn_runtime::ForwardDerivatives { dq, dqd, inverse_inertia: minv };
            }
        };
        self.run_forward(tape, q, qd, tau, flat);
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
/// 32 joints, found 33"), or if the DAGs grow past the node limit.
pub fn dispatch<V: WithDof>(robot: &Robot, visitor: V) -> Result<V::Output, InterpretedError> {
    dispatch_with(robot, &CompileOptions::default(), visitor)
}

/// [`dispatch`] with the DAGs and frames `options` chooses ([`Interpreted::with_options`]).
pub fn dispatch_with<V: WithDof>(
    robot: &Robot,
    options: &CompileOptions,
    visitor: V,
) -> Result<V::Output, InterpretedError> {
    fn go<const N: usize, V: WithDof>(
        robot: &Robot,
        options: &CompileOptions,
        visitor: V,
    ) -> Result<V::Output, InterpretedError> {
        Ok(visitor.run(Interpreted::<N>::with_options(robot, options)?))
    }
    if robot.floating.is_some() {
        return Err(InterpretedError::FloatingDispatch { robot: robot.name.clone() });
    }
    match robot.dof() {
        1 => go::<1, V>(robot, options, visitor),
        2 => go::<2, V>(robot, options, visitor),
        3 => go::<3, V>(robot, options, visitor),
        4 => go::<4, V>(robot, options, visitor),
        5 => go::<5, V>(robot, options, visitor),
        6 => go::<6, V>(robot, options, visitor),
        7 => go::<7, V>(robot, options, visitor),
        8 => go::<8, V>(robot, options, visitor),
        9 => go::<9, V>(robot, options, visitor),
        10 => go::<10, V>(robot, options, visitor),
        11 => go::<11, V>(robot, options, visitor),
        12 => go::<12, V>(robot, options, visitor),
        13 => go::<13, V>(robot, options, visitor),
        14 => go::<14, V>(robot, options, visitor),
        15 => go::<15, V>(robot, options, visitor),
        16 => go::<16, V>(robot, options, visitor),
        17 => go::<17, V>(robot, options, visitor),
        18 => go::<18, V>(robot, options, visitor),
        19 => go::<19, V>(robot, options, visitor),
        20 => go::<20, V>(robot, options, visitor),
        21 => go::<21, V>(robot, options, visitor),
        22 => go::<22, V>(robot, options, visitor),
        23 => go::<23, V>(robot, options, visitor),
        24 => go::<24, V>(robot, options, visitor),
        25 => go::<25, V>(robot, options, visitor),
        26 => go::<26, V>(robot, options, visitor),
        27 => go::<27, V>(robot, options, visitor),
        28 => go::<28, V>(robot, options, visitor),
        29 => go::<29, V>(robot, options, visitor),
        30 => go::<30, V>(robot, options, visitor),
        31 => go::<31, V>(robot, options, visitor),
        32 => go::<32, V>(robot, options, visitor),
        found => Err(InterpretedError::Unsupported { found }),
    }
}
