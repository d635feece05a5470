//! `--engine symbolic`: the DAGs run by an interpreter, with the numeric engine's API.

use nalgebra::{DMatrix, DVector, Matrix4};

use super::SymbolicDynamics;
use crate::expr::{Tape, TapeState};
use crate::model::{JointKind, Robot};
use crate::numeric::{Evaluation, Family, Forward, StateError};

/// Evaluates a robot's symbolic DAGs.
#[derive(Debug, Clone)]
pub struct SymbolicEngine {
    dynamics: SymbolicDynamics,
    tape: Tape,
    /// `∂τ/∂q`, `∂τ/∂q̇` and the Coriolis matrix (`crate::derivatives`).
    family: Tape,
    kinds: Vec<JointKind>,
}

impl SymbolicEngine {
    /// Builds the DAGs of `robot` and compiles them into one tape.
    pub fn new(robot: &Robot) -> Result<SymbolicEngine, crate::expr::NodeLimit> {
        let mut dynamics = SymbolicDynamics::new(robot)?;
        let der = crate::derivatives::Derivatives::new(&mut dynamics, robot);
        let mut family = Vec::new();
        family.extend(der.torque_dq.iter().flatten());
        family.extend(der.torque_dqd.iter().flatten());
        family.extend(der.coriolis_matrix.iter().flatten());
        let family = Tape::new(&dynamics.arena, &family);
        let mut roots = Vec::new();
        roots.extend(&dynamics.torque);
        roots.extend(&dynamics.gravity);
        roots.extend(&dynamics.coriolis);
        roots.extend(dynamics.inertia.iter().flatten());
        roots.extend(dynamics.jacobian0.iter().flatten());
        roots.extend(dynamics.fkine.iter().flatten());
        let tape = Tape::new(&dynamics.arena, &roots);
        Ok(SymbolicEngine {
            dynamics,
            tape,
            family,
            kinds: robot.independent().into_iter().map(|j| j.kind).collect(),
        })
    }

    /// The DAGs behind this engine.
    pub fn dynamics(&self) -> &SymbolicDynamics {
        &self.dynamics
    }

    /// The derivative family at one state: `∂τ/∂q`, `∂τ/∂q̇` and `C` from their DAGs,
    /// `M⁻¹` and forward dynamics from the DAGs' `M` and bias by nalgebra, and
    /// `∂q̈/∂q = −M⁻¹ ∂τ/∂q` (likewise `q̇`) at the accelerations forward dynamics gives.
    pub fn family(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        tau: Option<&[f64]>,
    ) -> Result<Family, StateError> {
        let n = self.kinds.len();
        if let Some(t) = tau
            && t.len() != n
        {
            return Err(StateError { what: "tau", found: t.len(), expected: n });
        }
        let e = self.evaluate(q, qd, qdd)?;
        let jac = |qdd: &[f64]| -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
            let (sin, cos) = self.trig(q);
            let state = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
            let mut out = vec![0.0; self.family.outputs()];
            self.family.eval(&state, &mut Vec::new(), &mut out);
            let m = |k: usize| DMatrix::from_row_slice(n, n, &out[k * n * n..(k + 1) * n * n]);
            (m(0), m(1), m(2))
        };
        let (torque_dq, torque_dqd, coriolis_matrix) = jac(qdd);
        let inverse_inertia = e
            .inertia
            .clone()
            .try_inverse()
            .unwrap_or_else(|| DMatrix::from_element(n, n, f64::NAN));
        let forward = tau.map(|tau| {
            let b = DVector::from_column_slice(tau) - &e.coriolis - &e.gravity;
            let qdd = &inverse_inertia * b;
            let (a, v, _) = jac(qdd.as_slice());
            Forward { dq: -(&inverse_inertia * a), dqd: -(&inverse_inertia * v), qdd }
        });
        Ok(Family { torque_dq, torque_dqd, inverse_inertia, coriolis_matrix, forward })
    }

    fn trig(&self, q: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.kinds.len();
        let (mut sin, mut cos) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..n.min(q.len()) {
            if self.kinds[i] == JointKind::Revolute {
                (sin[i], cos[i]) = (q[i] + self.dynamics.offsets[i]).sin_cos();
            }
        }
        (sin, cos)
    }

    /// All six quantities at one state.
    pub fn evaluate(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Evaluation, StateError> {
        let n = self.kinds.len();
        for (what, v) in [("q", q), ("qd", qd), ("qdd", qdd)] {
            if v.len() != n {
                return Err(StateError { what, found: v.len(), expected: n });
            }
        }
        let (mut sin, mut cos) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            if self.kinds[i] == JointKind::Revolute {
                (sin[i], cos[i]) = (q[i] + self.dynamics.offsets[i]).sin_cos();
            }
        }
        let state = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
        let mut out = vec![0.0; self.tape.outputs()];
        self.tape.eval(&state, &mut Vec::new(), &mut out);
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
