//! The symdyn compiler from Python (`pip install ./python`): `symdyn.load` reads a model file
//! (DH/MDH YAML or URDF) and returns a `Model` whose methods evaluate its dynamics through
//! the interpreted engine (the compiled DAGs' tapes, no compile step) on numpy float64
//! arrays, one state or a batch with a leading axis (across threads, the GIL released);
//! `symdyn.build` writes the model's crate as `symdyn build` does.
//!
//! Every error is a `ValueError` with symdyn's message (a model file's line and column, an
//! argument's expected shape); nothing panics across the boundary.

use std::path::{Path, PathBuf};

use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyTuple};
use rayon::prelude::*;
use symdyn_compiler::{
    ChainSelection, CompileOptions, Compiled, Dags, FrameKinematics, FrameSelection,
    PackageOptions, Reference, Robot, SymbolicEngine,
};

fn error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A model file's dynamics, evaluated by symdyn's interpreted engine.
#[pyclass(frozen, module = "symdyn")]
struct Model {
    robot: Robot,
    engine: SymbolicEngine,
    /// The frames the engine was built with (indices into `robot.frames`, in its order).
    frames: Vec<usize>,
}

/// `'local'`, `'world'` or `'local_world_aligned'` (the generated packages' spelling).
fn reference(name: &str) -> PyResult<Reference> {
    Reference::ALL.into_iter().find(|r| r.name() == name).ok_or_else(|| {
        error(format!(
            "reference: expected 'local', 'world' or 'local_world_aligned', found {name:?}"
        ))
    })
}

/// `load`'s `frames`: `None` (the tips), `'tips'`, `'all'`, a comma-separated string or a
/// list of names.
fn frame_selection(frames: Option<&Bound<'_, PyAny>>) -> PyResult<FrameSelection> {
    let Some(frames) = frames else { return Ok(FrameSelection::Tips) };
    if let Ok(text) = frames.extract::<String>() {
        return Ok(FrameSelection::parse(&text));
    }
    let names: Vec<String> = frames.extract().map_err(|_| {
        error("frames: expected 'tips', 'all', a comma-separated string or a list of names")
    })?;
    Ok(FrameSelection::Named(names))
}

/// One array argument: its entries in C order and its batch size (`None`: one state).
struct Input {
    values: Vec<f64>,
    batch: Option<usize>,
}

/// `name` as a float64 array of `shape` or a batch of them.
fn input(name: &str, obj: &Bound<'_, PyAny>, shape: &[usize]) -> PyResult<Input> {
    let spell = |s: &[usize]| match s {
        [n] => format!("({n},)"),
        _ => format!("({})", s.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")),
    };
    let expected = || {
        let inner = shape.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ");
        format!("a numpy float64 array of shape {} or (B, {inner})", spell(shape))
    };
    let array = obj.cast::<PyArrayDyn<f64>>().map_err(|_| {
        let kind = obj.get_type().name().map(|n| n.to_string()).unwrap_or_default();
        let found = match (obj.getattr("dtype"), obj.getattr("shape")) {
            (Ok(d), Ok(s)) => format!("a {kind} of dtype {d} and shape {s}"),
            _ => format!("a {kind}"),
        };
        PyValueError::new_err(format!("{name}: expected {}, found {found}", expected()))
    })?;
    let ro = array.try_readonly().map_err(|e| error(format!("{name}: {e}")))?;
    let dims = ro.shape();
    let batch = if dims == shape {
        None
    } else if dims.len() == shape.len() + 1 && dims[1..] == *shape {
        Some(dims[0])
    } else {
        return Err(PyValueError::new_err(format!(
            "{name}: expected {}, found shape {}",
            expected(),
            spell(dims)
        )));
    };
    Ok(Input { values: ro.as_array().iter().copied().collect(), batch })
}

/// The batch size the arguments agree on.
fn batch(args: &[(&str, &Input)]) -> PyResult<Option<usize>> {
    let first = args.iter().find_map(|(n, a)| a.batch.map(|b| (*n, b)));
    for (name, a) in args {
        match (a.batch, first) {
            (Some(b), Some((n0, b0))) if b != b0 => {
                return Err(error(format!(
                    "{name}: a batch of {b} states, but {n0} is a batch of {b0}"
                )));
            }
            (None, Some((n0, b0))) => {
                return Err(error(format!(
                    "{name}: one state, but {n0} is a batch of {b0}: pass every array as a batch or none"
                )));
            }
            _ => {}
        }
    }
    Ok(first.map(|(_, b)| b))
}

/// What a function of one state returns: its outputs' entries, row-major.
type Outputs = Vec<Vec<f64>>;

impl Model {
    /// A frame argument: its name, or its index in `FRAMES`.
    fn frame_index(&self, frame: &Bound<'_, PyAny>) -> PyResult<usize> {
        let names = || self.frame_names().join(", ");
        if let Ok(name) = frame.extract::<String>() {
            return self.robot.frame(&name).filter(|f| self.frames.contains(f)).ok_or_else(|| {
                error(format!("no frame {name:?} among this model's FRAMES ({}); `symdyn.load(…, frames=…)` chooses them", names()))
            });
        }
        let i: usize = frame.extract().map_err(|_| {
            error("frame: expected a frame's name (str) or its index in FRAMES (int)")
        })?;
        self.frames.get(i).copied().ok_or_else(|| {
            error(format!("frame {i}: the model has {} FRAMES ({})", self.frames.len(), names()))
        })
    }

    fn frame_names(&self) -> Vec<String> {
        self.frames.iter().map(|&f| self.robot.frames[f].name.clone()).collect()
    }

    /// A frame's quantities (`pick` of its `FrameKinematics`: one flat array per entry of
    /// `shapes`) at every state; `qd` and `qdd` zero where not given; with `task`, the
    /// task-space inertia computed too (an error for a kinematics-only model).
    #[allow(clippy::too_many_arguments)]
    fn frame_run<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        reference_name: &str,
        q: &Bound<'py, PyAny>,
        qd: Option<&Bound<'py, PyAny>>,
        qdd: Option<&Bound<'py, PyAny>>,
        shapes: &[Vec<usize>],
        task: bool,
        pick: fn(&FrameKinematics) -> Outputs,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (f, r) = (self.frame_index(frame)?, reference(reference_name)?);
        let (nq, n) = (self.nq(), self.nv());
        let mut inputs = vec![("q", q, vec![nq])];
        inputs.extend(qd.map(|qd| ("qd", qd, vec![n])));
        inputs.extend(qdd.map(|qdd| ("qdd", qdd, vec![n])));
        let (has_qd, has_qdd) = (qd.is_some(), qdd.is_some());
        if task && !self.engine.has_inverse_inertia() {
            return Err(error(
                "the task-space inertia needs M⁻¹, which a kinematics-only model has not",
            ));
        }
        self.run(py, &inputs, shapes, move |m, a| {
            let z = vec![0.0; n];
            let qd = if has_qd { a[1] } else { &z };
            let qdd = if has_qdd { a[2] } else { &z };
            let k = m.engine.frame(f, r, a[0], qd, qdd, task).map_err(|e| e.to_string())?;
            Ok(pick(&k.ok_or("the engine was built without this frame")?))
        })
    }

    /// Function `name` of the engine ([`SymbolicEngine::function`], its own tape) at every
    /// state, its flat outputs cut into arrays of `shapes`; `qd`, `qdd` and `tau` zero where
    /// not given.
    fn function_run<'py>(
        &self,
        py: Python<'py>,
        name: &'static str,
        inputs: [(&'static str, Option<&Bound<'py, PyAny>>); 4],
        shapes: &[Vec<usize>],
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        let given: Vec<usize> = (0..4).filter(|&k| inputs[k].1.is_some()).collect();
        let read: Vec<_> = given
            .iter()
            .map(|&k| (inputs[k].0, inputs[k].1.expect("given"), vec![if k == 0 { nq } else { n }]))
            .collect();
        let sizes: Vec<usize> = shapes.iter().map(|s| s.iter().product()).collect();
        if !self.engine.provides(name) {
            return Err(error(if self.engine.has_inverse_inertia() {
                format!("internal error: the engine has no function {name:?}")
            } else {
                format!("{name} needs M⁻¹, which a kinematics-only model has not")
            }));
        }
        self.run(py, &read, shapes, move |m, a| {
            let z = vec![0.0; n];
            let mut state: [&[f64]; 4] = [&z, &z, &z, &z];
            for (slot, value) in given.iter().zip(a) {
                state[*slot] = value;
            }
            let [q, qd, qdd, tau] = state;
            let out =
                m.engine.function(name, q, qd, qdd, tau).map_err(|e| e.to_string())?.ok_or_else(
                    || format!("internal error: the engine has no function {name:?}"),
                )?;
            let mut rest = &out[..];
            Ok(sizes
                .iter()
                .map(|&k| {
                    let (head, tail) = rest.split_at(k);
                    rest = tail;
                    head.to_vec()
                })
                .collect())
        })
    }

    /// Evaluates `f` at every state of the inputs (`lens`: each input's length per state)
    /// and returns arrays of `shapes` (a tuple when there are several; a float for a scalar
    /// of one state).
    fn run<'py>(
        &self,
        py: Python<'py>,
        inputs: &[(&str, &Bound<'py, PyAny>, Vec<usize>)],
        shapes: &[Vec<usize>],
        f: impl Fn(&Model, &[&[f64]]) -> Result<Outputs, String> + Sync,
    ) -> PyResult<Bound<'py, PyAny>> {
        let read: Vec<Input> =
            inputs.iter().map(|(n, o, s)| input(n, o, s)).collect::<PyResult<_>>()?;
        let named: Vec<(&str, &Input)> = inputs.iter().map(|i| i.0).zip(&read).collect();
        let b = batch(&named)?;
        let lens: Vec<usize> = inputs.iter().map(|i| i.2.iter().product()).collect();
        let n = b.unwrap_or(1);
        let states: Vec<Result<Outputs, String>> = py.detach(|| {
            (0..n)
                .into_par_iter()
                .map(|k| {
                    let args: Vec<&[f64]> = read
                        .iter()
                        .zip(&lens)
                        .map(|(i, &l)| &i.values[k * l..(k + 1) * l])
                        .collect();
                    f(self, &args)
                })
                .collect()
        });
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); shapes.len()];
        for s in states {
            for (c, o) in columns.iter_mut().zip(s.map_err(error)?) {
                c.extend(o);
            }
        }
        let arrays: Vec<Bound<'py, PyAny>> = columns
            .into_iter()
            .zip(shapes)
            .map(|(values, shape)| {
                if shape.is_empty() && b.is_none() {
                    return Ok(PyFloat::new(py, values[0]).into_any());
                }
                let dims: Vec<usize> = b.into_iter().chain(shape.iter().copied()).collect();
                Ok(numpy::PyArray1::from_vec(py, values).reshape(dims)?.into_any())
            })
            .collect::<PyResult<_>>()?;
        if arrays.len() == 1 {
            Ok(arrays.into_iter().next().expect("one array"))
        } else {
            Ok(PyTuple::new(py, arrays)?.into_any())
        }
    }

    fn nq(&self) -> usize {
        self.robot.nq()
    }

    fn nv(&self) -> usize {
        self.robot.nv()
    }
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    m.row_iter().flat_map(|r| r.iter().copied().collect::<Vec<_>>()).collect()
}

#[pymethods]
impl Model {
    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.robot.name.clone()
    }

    /// Velocity coordinates (the length of qd, qdd and the torques).
    #[getter(DOF)]
    fn dof(&self) -> usize {
        self.nv()
    }

    /// Configuration coordinates (the length of q): a floating base's seven first.
    #[getter(NQ)]
    fn nq_(&self) -> usize {
        self.nq()
    }

    /// Whether the base floats.
    #[getter(FLOATING)]
    fn floating(&self) -> bool {
        self.robot.floating.is_some()
    }

    /// The joints' names in coordinate order (a floating base first as `root_joint`).
    #[getter(JOINT_NAMES)]
    fn joint_names(&self) -> Vec<String> {
        let mut names: Vec<String> =
            self.robot.independent().iter().map(|j| j.name.clone()).collect();
        if self.robot.floating.is_some() {
            names.insert(0, "root_joint".into());
        }
        names
    }

    /// The frames this model has functions for, in the model's order (`load`'s `frames`).
    #[getter(FRAMES)]
    fn frames_(&self) -> Vec<String> {
        self.frame_names()
    }

    fn __repr__(&self) -> String {
        format!("symdyn.Model({:?}, DOF={}, NQ={})", self.robot.name, self.nv(), self.nq())
    }

    /// Joint torques `M qdd + C qd + G`, armature included, no friction. q: (NQ,), qd and
    /// qdd: (DOF,), or batches (B, …); returns (DOF,) or (B, DOF).
    fn torque<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "torque",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", Some(qdd)), ("tau", None)],
            &[vec![n]],
        )
    }

    /// Gravity torques `G(q)`: (DOF,) or (B, DOF).
    fn gravity<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "gravity",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![n]],
        )
    }

    /// Coriolis and centripetal torques `C(q, qd) qd`: (DOF,) or (B, DOF).
    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "coriolis",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", None), ("tau", None)],
            &[vec![n]],
        )
    }

    /// The joint-space inertia matrix `M(q)`: (DOF, DOF) or (B, DOF, DOF).
    fn inertia<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "inertia",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![n, n]],
        )
    }

    /// The tool frame's Jacobian in world axes, rows vx vy vz wx wy wz: (6, DOF) or (B, 6, DOF).
    fn jacobian0<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "jacobian0",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![6, n]],
        )
    }

    /// The world → tool transform: (4, 4) or (B, 4, 4).
    fn fkine<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.function_run(
            py,
            "fkine",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![4, 4]],
        )
    }

    /// `(∂τ/∂q, ∂τ/∂qd)` of `torque`, row = torque, column = variable (in the tangent space
    /// of a floating base): two (DOF, DOF), or (B, DOF, DOF).
    fn torque_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "torque_derivatives",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", Some(qdd)), ("tau", None)],
            &[vec![n, n], vec![n, n]],
        )
    }

    /// Forward dynamics `qdd = M⁻¹ (tau − C qd − G)`: (DOF,) or (B, DOF).
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "forward_dynamics",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", None), ("tau", Some(tau))],
            &[vec![n]],
        )
    }

    /// `M(q)⁻¹`: (DOF, DOF) or (B, DOF, DOF).
    fn inverse_inertia<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "inverse_inertia",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![n, n]],
        )
    }

    /// The centre of mass in the world: (3,) or (B, 3).
    fn com<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.function_run(
            py,
            "com",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![3]],
        )
    }

    /// The centre of mass's Jacobian in the world: (3, DOF) or (B, 3, DOF).
    fn com_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "com_jacobian",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![3, n]],
        )
    }

    /// The centroidal momentum matrix `A_G` (linear then angular momentum about the centre
    /// of mass, world axes; Pinocchio's `computeCentroidalMap`): (6, DOF) or (B, 6, DOF).
    fn centroidal_map<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.function_run(
            py,
            "centroidal_map",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![6, n]],
        )
    }

    /// `Ȧ_G qd`, the centroidal momentum's rate at zero accelerations: (6,) or (B, 6).
    fn centroidal_bias<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.function_run(
            py,
            "centroidal_bias",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", None), ("tau", None)],
            &[vec![6]],
        )
    }

    /// A frame's pose in the world (`frame`: a name or an index in `FRAMES`): (4, 4) or
    /// (B, 4, 4).
    fn frame_pose<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let pose = |k: &FrameKinematics| vec![k.pose.transpose().as_slice().to_vec()];
        self.frame_run(py, frame, "local", q, None, None, &[vec![4, 4]], false, pose)
    }

    /// A frame's Jacobian in `reference` (`'local'`, `'world'`, `'local_world_aligned'`:
    /// Pinocchio's meanings), rows vx vy vz wx wy wz: (6, DOF) or (B, 6, DOF).
    #[pyo3(signature = (frame, q, reference = "local_world_aligned"))]
    fn frame_jacobian<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        reference: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        self.frame_run(py, frame, reference, q, None, None, &[vec![6, n]], false, |k| {
            vec![rows(&k.jacobian)]
        })
    }

    /// A frame's spatial velocity `J qd` in `reference`: (6,) or (B, 6).
    #[pyo3(signature = (frame, q, qd, reference = "local_world_aligned"))]
    fn frame_velocity<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        reference: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = |k: &FrameKinematics| vec![k.velocity.as_slice().to_vec()];
        self.frame_run(py, frame, reference, q, Some(qd), None, &[vec![6]], false, v)
    }

    /// A frame's spatial acceleration `J qdd + J̇ qd` in `reference`: (6,) or (B, 6).
    #[pyo3(signature = (frame, q, qd, qdd, reference = "local_world_aligned"))]
    fn frame_acceleration<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        reference: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = |k: &FrameKinematics| vec![k.acceleration.as_slice().to_vec()];
        self.frame_run(py, frame, reference, q, Some(qd), Some(qdd), &[vec![6]], false, a)
    }

    /// A frame's classical acceleration (its origin's acceleration, and the angular one) in
    /// `reference`: (6,) or (B, 6).
    #[pyo3(signature = (frame, q, qd, qdd, reference = "local_world_aligned"))]
    fn frame_classical_acceleration<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        reference: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = |k: &FrameKinematics| vec![k.classical_acceleration.as_slice().to_vec()];
        self.frame_run(py, frame, reference, q, Some(qd), Some(qdd), &[vec![6]], false, a)
    }

    /// The classical drift `J̇ qd` (the classical acceleration at zero `qdd`) in
    /// `reference`: (6,) or (B, 6).
    #[pyo3(signature = (frame, q, qd, reference = "local_world_aligned"))]
    fn frame_jdot_qd<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        reference: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let d = |k: &FrameKinematics| vec![k.jdot_qd.as_slice().to_vec()];
        self.frame_run(py, frame, reference, q, Some(qd), None, &[vec![6]], false, d)
    }

    /// A frame's task-space (operational-space) inertia in `reference`: `(Λ, J̄)`, with
    /// `Λ = (J M⁻¹ Jᵀ)⁻¹` (6, 6) and the dynamically consistent inverse `J̄ = M⁻¹ Jᵀ Λ`
    /// (DOF, 6); with `linear=True`, of the Jacobian's three linear rows: (3, 3) and (DOF, 3).
    /// Where the task is singular (fewer than its rows of independent motion), `Λ`'s entries
    /// in the directions whose `L D Lᵀ` pivots are not positive are NaN, and `J̄`'s that
    /// depend on them (check any entry), as in a generated crate; a ValueError for a
    /// kinematics-only model. Batches: (B, …).
    #[pyo3(signature = (frame, q, reference = "local_world_aligned", linear = false))]
    fn frame_operational_inertia<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        reference: &str,
        linear: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = self.nv();
        let task = |k: &FrameKinematics| {
            let t = k.operational_inertia.as_ref().expect("asked for");
            vec![rows(&t.inertia), rows(&t.inverse)]
        };
        let linear_task = |k: &FrameKinematics| {
            let t = k.operational_inertia.as_ref().expect("asked for");
            vec![rows(&t.linear_inertia), rows(&t.linear_inverse)]
        };
        let (shapes, pick): (_, fn(&FrameKinematics) -> Outputs) = if linear {
            ([vec![3, 3], vec![n, 3]], linear_task)
        } else {
            ([vec![6, 6], vec![n, 6]], task)
        };
        self.frame_run(py, frame, reference, q, None, None, &shapes, true, pick)
    }

    /// The kinetic energy `½ qdᵀ M qd`, J: a float, or (B,).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.function_run(
            py,
            "kinetic_energy",
            [("q", Some(q)), ("qd", Some(qd)), ("qdd", None), ("tau", None)],
            &[vec![]],
        )
    }

    /// The potential energy `−m gᵀ com`, J: a float, or (B,).
    fn potential_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.function_run(
            py,
            "potential_energy",
            [("q", Some(q)), ("qd", None), ("qdd", None), ("tau", None)],
            &[vec![]],
        )
    }
}

fn selection(
    base: Option<String>,
    tip: Option<Vec<String>>,
    floating: bool,
    allow_nonphysical: bool,
) -> ChainSelection {
    ChainSelection { base, tips: tip.unwrap_or_default(), allow_nonphysical, floating }
}

/// Loads a model file (DH/MDH YAML or URDF; `base`, `tip` links and `floating` as the CLI's
/// `--base`, `--tip`, `--floating`; `frames` as `--frames`: `'tips'` by default, `'all'`, or
/// names) as a `Model` evaluated by the interpreted engine.
#[pyfunction]
#[pyo3(signature = (path, base = None, tip = None, floating = false, allow_nonphysical = false, frames = None))]
fn load(
    py: Python<'_>,
    path: PathBuf,
    base: Option<String>,
    tip: Option<Vec<String>>,
    floating: bool,
    allow_nonphysical: bool,
    frames: Option<&Bound<'_, PyAny>>,
) -> PyResult<Model> {
    let chosen = selection(base, tip, floating, allow_nonphysical);
    let frames = frame_selection(frames)?;
    py.detach(|| {
        let robot = symdyn_compiler::load(&path, &chosen).map_err(|e| e.to_string())?;
        let indices = frames.resolve(&robot).map_err(|e| format!("{}: {e}", path.display()))?;
        let engine = SymbolicEngine::with_frames(&robot, &frames)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok::<_, String>(Model { robot, engine, frames: indices })
    })
    .map_err(error)
}

/// Writes the model's crate into `out` as `symdyn build` does (without `torque_culled`,
/// which the CLI ranks from the model's limits), with its C interface (`c`) and Python
/// package (`python`); returns the files written, relative to `out`.
#[pyfunction]
#[pyo3(signature = (path, out, python = false, c = false, name = None, friction = false, base = None, tip = None, floating = false, allow_nonphysical = false))]
#[allow(clippy::too_many_arguments)]
fn build(
    py: Python<'_>,
    path: PathBuf,
    out: PathBuf,
    python: bool,
    c: bool,
    name: Option<String>,
    friction: bool,
    base: Option<String>,
    tip: Option<Vec<String>>,
    floating: bool,
    allow_nonphysical: bool,
) -> PyResult<Vec<String>> {
    let chosen = selection(base, tip, floating, allow_nonphysical);
    py.detach(|| {
        let robot = symdyn_compiler::load(&path, &chosen).map_err(|e| e.to_string())?;
        let name = name.unwrap_or_else(|| robot.name.clone());
        if !symdyn_compiler::valid_package_name(&name) {
            return Err(format!(
                "name: expected a package name matching [a-z][a-z0-9_]*, found {name:?}"
            ));
        }
        if symdyn_compiler::target(&out) == symdyn_compiler::Target::Foreign {
            return Err(format!(
                "{}: the directory exists and was not generated by symdyn",
                out.display()
            ));
        }
        let options =
            CompileOptions { dags: Dags::Grouped, friction, frames: FrameSelection::Tips };
        let compiled =
            Compiled::new(&robot, &options).map_err(|e| format!("{}: {e}", path.display()))?;
        let source = path.display().to_string();
        let opts = PackageOptions {
            command: format!("symdyn.build({source:?}, …)"),
            source,
            name,
            culling: None,
            friction,
            c,
            python,
        };
        let krate = symdyn_compiler::package(&compiled, &opts)?;
        symdyn_compiler::write_crate(Path::new(&out), &krate.files, None)?;
        Ok(krate.files.into_iter().map(|(p, _)| p).collect())
    })
    .map_err(error)
}

/// The symdyn compiler from Python.
#[pymodule]
fn symdyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(build, m)?)?;
    Ok(())
}
