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

    /// One of a frame's quantities (`pick` of its `FrameKinematics`, of `shape`) at every
    /// state; `qd` and `qdd` zero where not given.
    #[allow(clippy::too_many_arguments)]
    fn frame_run<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        reference_name: &str,
        q: &Bound<'py, PyAny>,
        qd: Option<&Bound<'py, PyAny>>,
        qdd: Option<&Bound<'py, PyAny>>,
        shape: Vec<usize>,
        pick: fn(&FrameKinematics) -> Vec<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (f, r) = (self.frame_index(frame)?, reference(reference_name)?);
        let (nq, n) = (self.nq(), self.nv());
        let mut inputs = vec![("q", q, vec![nq])];
        inputs.extend(qd.map(|qd| ("qd", qd, vec![n])));
        inputs.extend(qdd.map(|qdd| ("qdd", qdd, vec![n])));
        let (has_qd, has_qdd) = (qd.is_some(), qdd.is_some());
        self.run(py, &inputs, &[shape], move |m, a| {
            let z = vec![0.0; n];
            let qd = if has_qd { a[1] } else { &z };
            let qdd = if has_qdd { a[2] } else { &z };
            let k = m.engine.frame(f, r, a[0], qd, qdd, false).map_err(|e| e.to_string())?;
            Ok(vec![pick(&k.ok_or("the engine was built without this frame")?)])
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
        let (nq, n) = (self.nq(), self.nv());
        self.run(
            py,
            &[("q", q, vec![nq]), ("qd", qd, vec![n]), ("qdd", qdd, vec![n])],
            &[vec![n]],
            |m, a| {
                let e = m.engine.evaluate(a[0], a[1], a[2]).map_err(|e| e.to_string())?;
                Ok(vec![e.torque.as_slice().to_vec()])
            },
        )
    }

    /// Gravity torques `G(q)`: (DOF,) or (B, DOF).
    fn gravity<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![n]], |m, a| {
            let z = vec![0.0; n];
            let e = m.engine.evaluate(a[0], &z, &z).map_err(|e| e.to_string())?;
            Ok(vec![e.gravity.as_slice().to_vec()])
        })
    }

    /// Coriolis and centripetal torques `C(q, qd) qd`: (DOF,) or (B, DOF).
    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq]), ("qd", qd, vec![n])], &[vec![n]], |m, a| {
            let e = m.engine.evaluate(a[0], a[1], &vec![0.0; n]).map_err(|e| e.to_string())?;
            Ok(vec![e.coriolis.as_slice().to_vec()])
        })
    }

    /// The joint-space inertia matrix `M(q)`: (DOF, DOF) or (B, DOF, DOF).
    fn inertia<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![n, n]], |m, a| {
            let z = vec![0.0; n];
            let e = m.engine.evaluate(a[0], &z, &z).map_err(|e| e.to_string())?;
            Ok(vec![rows(&e.inertia)])
        })
    }

    /// The tool frame's Jacobian in world axes, rows vx vy vz wx wy wz: (6, DOF) or (B, 6, DOF).
    fn jacobian0<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![6, n]], |m, a| {
            let z = vec![0.0; n];
            let e = m.engine.evaluate(a[0], &z, &z).map_err(|e| e.to_string())?;
            Ok(vec![rows(&e.jacobian0)])
        })
    }

    /// The world → tool transform: (4, 4) or (B, 4, 4).
    fn fkine<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![4, 4]], |m, a| {
            let z = vec![0.0; n];
            let e = m.engine.evaluate(a[0], &z, &z).map_err(|e| e.to_string())?;
            Ok(vec![e.fkine.transpose().as_slice().to_vec()])
        })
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
        let (nq, n) = (self.nq(), self.nv());
        self.run(
            py,
            &[("q", q, vec![nq]), ("qd", qd, vec![n]), ("qdd", qdd, vec![n])],
            &[vec![n, n], vec![n, n]],
            |m, a| {
                let f = m.engine.family(a[0], a[1], a[2], None).map_err(|e| e.to_string())?;
                Ok(vec![rows(&f.torque_dq), rows(&f.torque_dqd)])
            },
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
        let (nq, n) = (self.nq(), self.nv());
        self.run(
            py,
            &[("q", q, vec![nq]), ("qd", qd, vec![n]), ("tau", tau, vec![n])],
            &[vec![n]],
            |m, a| {
                let f = m
                    .engine
                    .family(a[0], a[1], &vec![0.0; n], Some(a[2]))
                    .map_err(|e| e.to_string())?;
                let forward = f
                    .forward
                    .ok_or("forward dynamics needs M⁻¹, which a kinematics-only model has not")?;
                Ok(vec![forward.qdd.as_slice().to_vec()])
            },
        )
    }

    /// `M(q)⁻¹`: (DOF, DOF) or (B, DOF, DOF).
    fn inverse_inertia<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![n, n]], |m, a| {
            let z = vec![0.0; n];
            let f = m.engine.family(a[0], &z, &z, None).map_err(|e| e.to_string())?;
            Ok(vec![rows(&f.inverse_inertia)])
        })
    }

    /// The centre of mass in the world: (3,) or (B, 3).
    fn com<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![3]], |m, a| {
            let p = m.engine.mass(a[0], &vec![0.0; n]).map_err(|e| e.to_string())?;
            Ok(vec![p.com.as_slice().to_vec()])
        })
    }

    /// The centre of mass's Jacobian in the world: (3, DOF) or (B, 3, DOF).
    fn com_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![3, n]], |m, a| {
            let p = m.engine.mass(a[0], &vec![0.0; n]).map_err(|e| e.to_string())?;
            Ok(vec![rows(&p.com_jacobian)])
        })
    }

    /// The centroidal momentum matrix `A_G` (linear then angular momentum about the centre
    /// of mass, world axes; Pinocchio's `computeCentroidalMap`): (6, DOF) or (B, 6, DOF).
    fn centroidal_map<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![6, n]], |m, a| {
            let c = m.engine.centroidal(a[0], &vec![0.0; n]).map_err(|e| e.to_string())?;
            Ok(vec![rows(&c.map)])
        })
    }

    /// `Ȧ_G qd`, the centroidal momentum's rate at zero accelerations: (6,) or (B, 6).
    fn centroidal_bias<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq]), ("qd", qd, vec![n])], &[vec![6]], |m, a| {
            let c = m.engine.centroidal(a[0], a[1]).map_err(|e| e.to_string())?;
            Ok(vec![c.bias.as_slice().to_vec()])
        })
    }

    /// A frame's pose in the world (`frame`: a name or an index in `FRAMES`): (4, 4) or
    /// (B, 4, 4).
    fn frame_pose<'py>(
        &self,
        py: Python<'py>,
        frame: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let pose = |k: &FrameKinematics| k.pose.transpose().as_slice().to_vec();
        self.frame_run(py, frame, "local", q, None, None, vec![4, 4], pose)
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
        self.frame_run(py, frame, reference, q, None, None, vec![6, n], |k| rows(&k.jacobian))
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
        let v = |k: &FrameKinematics| k.velocity.as_slice().to_vec();
        self.frame_run(py, frame, reference, q, Some(qd), None, vec![6], v)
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
        let a = |k: &FrameKinematics| k.acceleration.as_slice().to_vec();
        self.frame_run(py, frame, reference, q, Some(qd), Some(qdd), vec![6], a)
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
        let a = |k: &FrameKinematics| k.classical_acceleration.as_slice().to_vec();
        self.frame_run(py, frame, reference, q, Some(qd), Some(qdd), vec![6], a)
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
        let d = |k: &FrameKinematics| k.jdot_qd.as_slice().to_vec();
        self.frame_run(py, frame, reference, q, Some(qd), None, vec![6], d)
    }

    /// The kinetic energy `½ qdᵀ M qd`, J: a float, or (B,).
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq]), ("qd", qd, vec![n])], &[vec![]], |m, a| {
            let p = m.engine.mass(a[0], a[1]).map_err(|e| e.to_string())?;
            Ok(vec![vec![p.kinetic_energy]])
        })
    }

    /// The potential energy `−m gᵀ com`, J: a float, or (B,).
    fn potential_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (nq, n) = (self.nq(), self.nv());
        self.run(py, &[("q", q, vec![nq])], &[vec![]], |m, a| {
            let p = m.engine.mass(a[0], &vec![0.0; n]).map_err(|e| e.to_string())?;
            Ok(vec![vec![p.potential_energy]])
        })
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
