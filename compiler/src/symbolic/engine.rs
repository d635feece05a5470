//! `--engine symbolic`: the pipeline's general DAGs run by an interpreter, with the numeric
//! engine's API.

use std::sync::OnceLock;

use nalgebra::{DMatrix, DVector, Matrix4, Vector3, Vector6};

use super::SymbolicDynamics;
use crate::expr::{Tape, TapeState};
use crate::model::{FrameSelection, JointKind, Reference, Robot};
use crate::numeric::{
    CentroidalMomentum, Evaluation, Family, Forward, FrameKinematics, MassProperties,
    OperationalInertia, StateError,
};
use crate::pipeline::{CompileOptions, Compiled, Dags};

/// Evaluates a robot's symbolic DAGs: [`Compiled`] with [`Dags::General`], every function
/// one tape, forward dynamics and `M⁻¹` the `LDLᵀ` program (no linear algebra of its own).
#[derive(Debug, Clone)]
pub struct SymbolicEngine {
    compiled: Compiled,
    /// torque, gravity, coriolis, inertia, jacobian0, fkine.
    tape: Tape,
    /// `∂τ/∂q`, `∂τ/∂q̇`, the Coriolis matrix and `M⁻¹` (`crate::derivatives`, the program).
    family: Tape,
    /// `q̈`, then `∂q̈/∂q`, `∂q̈/∂q̇` (and `M⁻¹` again) at `(q, q̇, τ)`.
    forward: Tape,
    /// A floating base's `[a_base, τ_joints]` (empty on a fixed base).
    floating_torque: Tape,
    /// The centre of mass, its Jacobian and velocity, the kinetic and potential energies.
    mass: Tape,
    /// The centroidal map, its bias and the composite inertia.
    centroidal: Tape,
    /// Per frame built, its tapes.
    frames: Vec<FrameTapes>,
    /// Per name of [`SymbolicEngine::FUNCTIONS`], that function's own tape, built on its first call.
    single: [OnceLock<Tape>; SymbolicEngine::FUNCTIONS.len()],
    /// Per independent joint, whether it is revolute (its angle goes through the kernel).
    revolute: Vec<bool>,
    /// [`Compiled::has_inverse_inertia`], once (it walks the tree).
    invertible: bool,
    /// `nq` and `nv` (equal on a fixed base).
    sizes: (usize, usize),
}

/// One frame's tapes, each asked for alone: a call in one reference does not run the other
/// two, nor the task-space inertia (which holds `M⁻¹`) unless it is wanted.
#[derive(Debug, Clone)]
struct FrameTapes {
    /// Its index in `Robot::frames`.
    frame: usize,
    /// Per reference ([`Reference::ALL`]'s order): the pose, the Jacobian, then the
    /// velocity, acceleration, classical acceleration and `J̇ q̇`.
    kinematics: [Tape; 3],
    /// Per reference: `Λ`, `J̄`, then the linear task's two.
    task: [Tape; 3],
}

impl SymbolicEngine {
    /// The functions [`SymbolicEngine::function`] runs one at a time.
    pub const FUNCTIONS: [&str; 18] = [
        "torque",
        "gravity",
        "bias",
        "coriolis",
        "inertia",
        "jacobian0",
        "fkine",
        "torque_derivatives",
        "coriolis_matrix",
        "inverse_inertia",
        "forward_dynamics",
        "com",
        "com_jacobian",
        "com_velocity",
        "kinetic_energy",
        "potential_energy",
        "centroidal_map",
        "centroidal_bias",
    ];

    /// Compiles `robot` (the general recursion) and its functions into tapes, no frames.
    pub fn new(robot: &Robot) -> Result<SymbolicEngine, crate::pipeline::CompileError> {
        SymbolicEngine::with_frames(robot, &FrameSelection::Named(Vec::new()))
    }

    /// [`SymbolicEngine::new`] with the functions of the frames `frames` too.
    pub fn with_frames(
        robot: &Robot,
        frames: &FrameSelection,
    ) -> Result<SymbolicEngine, crate::pipeline::CompileError> {
        let options =
            CompileOptions { dags: Dags::General, frames: frames.clone(), ..Default::default() };
        let mut compiled = Compiled::new(robot, &options)?;
        // The frames' task-space inertia as DAGs (emitted crates form it by loops).
        let inverse_inertia = compiled.forward.inverse_inertia.clone();
        compiled.dynamics.add_operational_inertia(&inverse_inertia)?;
        let roots = |names: &[&str]| -> Vec<_> {
            names.iter().flat_map(|name| compiled.roots(name)).collect()
        };
        let tape = Tape::new(
            &compiled.dynamics.arena,
            &roots(&["torque", "gravity", "coriolis", "inertia", "jacobian0", "fkine"]),
        );
        let family = Tape::new(
            &compiled.dynamics.arena,
            &roots(&["torque_derivatives", "coriolis_matrix", "inverse_inertia"]),
        );
        let forward = Tape::new(
            &compiled.dynamics.arena,
            &roots(&["forward_dynamics", "forward_derivatives"]),
        );
        let floating_torque = Tape::new(&compiled.dynamics.arena, &roots(&["floating_torque"]));
        let mass = Tape::new(
            &compiled.dynamics.arena,
            &roots(&["com", "com_jacobian", "com_velocity", "kinetic_energy", "potential_energy"]),
        );
        let frames = compiled
            .dynamics
            .frames
            .iter()
            .map(|f| {
                let arena = &compiled.dynamics.arena;
                let kinematics = core::array::from_fn(|k| {
                    let mut roots: Vec<_> = f.pose.iter().flatten().copied().collect();
                    roots.extend(f.jacobian[k].iter().flatten());
                    for v in [&f.velocity, &f.acceleration, &f.classical_acceleration, &f.jdot_qd] {
                        roots.extend(&v[k]);
                    }
                    Tape::new(arena, &roots)
                });
                let task = core::array::from_fn(|k| {
                    let t = &f.operational_inertia[k];
                    let roots: Vec<_> =
                        [&t.inertia, &t.inverse, &t.linear_inertia, &t.linear_inverse]
                            .into_iter()
                            .flat_map(|m| m.iter().flatten().copied())
                            .collect();
                    Tape::new(arena, &roots)
                });
                FrameTapes { frame: f.frame, kinematics, task }
            })
            .collect();
        let centroidal = Tape::new(
            &compiled.dynamics.arena,
            &roots(&["centroidal_map", "centroidal_bias", "centroidal_inertia"]),
        );
        Ok(SymbolicEngine {
            tape,
            mass,
            centroidal,
            frames,
            family,
            forward,
            floating_torque,
            single: core::array::from_fn(|_| OnceLock::new()),
            revolute: robot.independent().iter().map(|j| j.kind == JointKind::Revolute).collect(),
            invertible: compiled.has_inverse_inertia(),
            sizes: (robot.nq(), robot.nv()),
            compiled,
        })
    }

    /// The DAGs behind this engine.
    pub fn dynamics(&self) -> &SymbolicDynamics {
        &self.compiled.dynamics
    }

    /// The derivative family at one state, every part from its DAG: `∂τ/∂q`, `∂τ/∂q̇`, `C`,
    /// `M⁻¹` (NaN where `M` is not positive definite) and, with a torque, forward dynamics
    /// and `∂q̈/∂q = −M⁻¹ ∂τ/∂q` (likewise `q̇`) at the accelerations it gives.
    pub fn family(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        tau: Option<&[f64]>,
    ) -> Result<Family, StateError> {
        let n = self.sizes.1;
        check(self.sizes.0, &[("q", q)])?;
        check(n, &[("qd", qd), ("qdd", qdd)])?;
        if let Some(t) = tau {
            check(n, &[("tau", t)])?;
        }
        let out = self.run(&self.family, q, qd, qdd, &[]);
        let m = |k: usize| DMatrix::from_row_slice(n, n, &out[k * n * n..(k + 1) * n * n]);
        let forward = tau.map(|tau| {
            let out = self.run(&self.forward, q, qd, &vec![0.0; n], tau);
            let (qdd, rest) = out.split_at(n);
            let m = |k: usize| DMatrix::from_row_slice(n, n, &rest[k * n * n..(k + 1) * n * n]);
            Forward { qdd: DVector::from_column_slice(qdd), dq: m(0), dqd: m(1) }
        });
        Ok(Family {
            torque_dq: m(0),
            torque_dqd: m(1),
            coriolis_matrix: m(2),
            inverse_inertia: m(3),
            forward,
        })
    }

    /// One function of [`SymbolicEngine::FUNCTIONS`] by name at one state, from a tape of
    /// that function alone (built on its first call): its outputs flat, matrices row-major as
    /// [`Compiled::roots`] orders them (`torque_derivatives`: `∂τ/∂q` then `∂τ/∂q̇`). The
    /// state is `(q, q̇, q̈)`, and `τ` for `forward_dynamics` (which reads no `q̈`); what a
    /// function does not read makes no difference (zeros will do). `None` for another name,
    /// or for what needs `M⁻¹` on a kinematics-only model (`inverse_inertia`,
    /// `forward_dynamics`).
    pub fn function(
        &self,
        name: &str,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        tau: &[f64],
    ) -> Result<Option<Vec<f64>>, StateError> {
        check(self.sizes.0, &[("q", q)])?;
        check(self.sizes.1, &[("qd", qd), ("qdd", qdd), ("tau", tau)])?;
        if !self.provides(name) {
            return Ok(None);
        }
        let Some(i) = SymbolicEngine::FUNCTIONS.iter().position(|s| *s == name) else {
            return Ok(None);
        };
        let tape = self.single[i]
            .get_or_init(|| Tape::new(&self.compiled.dynamics.arena, &self.compiled.roots(name)));
        Ok(Some(self.run(tape, q, qd, qdd, tau)))
    }

    /// Whether the model has `M⁻¹` (not a kinematics-only model): what `inverse_inertia`,
    /// forward dynamics and the task-space inertia need.
    pub fn has_inverse_inertia(&self) -> bool {
        self.invertible
    }

    /// Whether [`SymbolicEngine::function`] computes `name` for this model: one of
    /// [`SymbolicEngine::FUNCTIONS`], and for `inverse_inertia` and `forward_dynamics` a
    /// model with `M⁻¹`. The one place that says so (Python asks it before any state).
    pub fn provides(&self, name: &str) -> bool {
        SymbolicEngine::FUNCTIONS.contains(&name)
            && (self.has_inverse_inertia()
                || !matches!(name, "inverse_inertia" | "forward_dynamics"))
    }

    /// One tape at one state.
    fn run(&self, tape: &Tape, q: &[f64], qd: &[f64], qdd: &[f64], tau: &[f64]) -> Vec<f64> {
        let (sin, cos) = crate::model::trig(&self.compiled.dynamics.angles, &self.revolute, q);
        let state = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau, params: &[] };
        let mut out = vec![0.0; tape.outputs()];
        tape.eval(&state, &mut Vec::new(), &mut out);
        out
    }

    /// A floating base left unactuated (RobCoGen's `id`): the base acceleration that needs
    /// no force on it and the joints' torques, `[a_base, τ_joints]`, for the joints'
    /// accelerations in `qdd` (its first six entries are not read). `None` on a fixed base.
    pub fn floating_torque(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<Option<DVector<f64>>, StateError> {
        check(self.sizes.0, &[("q", q)])?;
        check(self.sizes.1, &[("qd", qd), ("qdd", qdd)])?;
        if self.compiled.floating_torque.is_none() {
            return Ok(None);
        }
        Ok(Some(DVector::from_vec(self.run(&self.floating_torque, q, qd, qdd, &[]))))
    }

    /// The mass distribution at `(q, qd)`, from its DAGs.
    pub fn mass(&self, q: &[f64], qd: &[f64]) -> Result<MassProperties, StateError> {
        let n = self.sizes.1;
        check(self.sizes.0, &[("q", q)])?;
        check(n, &[("qd", qd)])?;
        let out = self.run(&self.mass, q, qd, &vec![0.0; n], &[]);
        let (com, rest) = out.split_at(3);
        let (jac, rest) = rest.split_at(3 * n);
        Ok(MassProperties {
            total_mass: self.compiled.dynamics.mass.total,
            com: Vector3::from_column_slice(com),
            com_jacobian: DMatrix::from_row_slice(3, n, jac),
            com_velocity: Vector3::from_column_slice(&rest[..3]),
            kinetic_energy: rest[3],
            potential_energy: rest[4],
            centroidal: self.centroidal(q, qd)?,
        })
    }

    /// The centroidal momentum at `(q, qd)`, from its DAGs.
    pub fn centroidal(&self, q: &[f64], qd: &[f64]) -> Result<CentroidalMomentum, StateError> {
        let n = self.sizes.1;
        check(self.sizes.0, &[("q", q)])?;
        check(n, &[("qd", qd)])?;
        let out = self.run(&self.centroidal, q, qd, &vec![0.0; n], &[]);
        let map = DMatrix::from_row_slice(6, n, &out[..6 * n]);
        let momentum = &map * DVector::from_column_slice(qd);
        Ok(CentroidalMomentum {
            momentum: Vector6::from_column_slice(momentum.as_slice()),
            bias: Vector6::from_column_slice(&out[6 * n..6 * n + 6]),
            inertia: nalgebra::Matrix6::from_row_slice(&out[6 * n + 6..6 * n + 42]),
            map,
        })
    }

    /// Frame `f` (an index into [`Robot::frames`]) at `(q, qd, qdd)` in `reference`, from
    /// its DAGs; with `task`, its operational-space inertia too (as
    /// [`NumericEngine::frame`](crate::NumericEngine::frame)). `None` for a frame the engine
    /// was not built with.
    pub fn frame(
        &self,
        f: usize,
        reference: Reference,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        task: bool,
    ) -> Result<Option<FrameKinematics>, StateError> {
        let n = self.sizes.1;
        check(self.sizes.0, &[("q", q)])?;
        check(n, &[("qd", qd), ("qdd", qdd)])?;
        let Some(tapes) = self.frames.iter().find(|t| t.frame == f) else { return Ok(None) };
        let k = reference.index();
        let out = self.run(&tapes.kinematics[k], q, qd, qdd, &[]);
        let v = |i: usize| Vector6::from_column_slice(&out[16 + 6 * n + 6 * i..][..6]);
        let operational_inertia = task.then(|| {
            let t = self.run(&tapes.task[k], q, qd, qdd, &[]);
            let m = |from: usize, r: usize, c: usize| {
                DMatrix::from_row_slice(r, c, &t[from..from + r * c])
            };
            OperationalInertia {
                inertia: m(0, 6, 6),
                inverse: m(36, n, 6),
                linear_inertia: m(36 + 6 * n, 3, 3),
                linear_inverse: m(45 + 6 * n, n, 3),
            }
        });
        Ok(Some(FrameKinematics {
            pose: Matrix4::from_row_slice(&out[..16]),
            jacobian: DMatrix::from_row_slice(6, n, &out[16..16 + 6 * n]),
            velocity: v(0),
            acceleration: v(1),
            classical_acceleration: v(2),
            jdot_qd: v(3),
            operational_inertia,
        }))
    }

    /// All six quantities at one state.
    pub fn evaluate(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Evaluation, StateError> {
        let n = self.sizes.1;
        check(self.sizes.0, &[("q", q)])?;
        check(n, &[("qd", qd), ("qdd", qdd)])?;
        let out = self.run(&self.tape, q, qd, qdd, &[]);
        let (torque, rest) = out.split_at(n);
        let (gravity, rest) = rest.split_at(n);
        let (coriolis, rest) = rest.split_at(n);
        let (inertia, rest) = rest.split_at(n * n);
        let (jac, fk) = rest.split_at(6 * n);
        Ok(Evaluation {
            torque: DVector::from_column_slice(torque),
            gravity: DVector::from_column_slice(gravity),
            coriolis: DVector::from_column_slice(coriolis),
            inertia: DMatrix::from_row_slice(n, n, inertia),
            jacobian0: DMatrix::from_row_slice(6, n, jac),
            fkine: Matrix4::from_row_slice(fk),
        })
    }
}

/// Each named vector has `n` entries.
fn check(n: usize, vectors: &[(&'static str, &[f64])]) -> Result<(), StateError> {
    match vectors.iter().find(|(_, v)| v.len() != n) {
        Some(&(what, v)) => Err(StateError { what, found: v.len(), expected: n }),
        None => Ok(()),
    }
}
