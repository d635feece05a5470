//! `--engine symbolic`: the DAGs run by an interpreter, with the numeric engine's API.

use nalgebra::{DMatrix, DVector, Matrix4};

use super::SymbolicDynamics;
use crate::expr::{Tape, TapeState};
use crate::model::{JointKind, Robot};
use crate::numeric::{Evaluation, StateError};

/// Evaluates a robot's symbolic DAGs.
#[derive(Debug, Clone)]
pub struct SymbolicEngine {
    dynamics: SymbolicDynamics,
    tape: Tape,
    kinds: Vec<JointKind>,
}

impl SymbolicEngine {
    /// Builds the DAGs of `robot` and compiles them into one tape.
    pub fn new(robot: &Robot) -> Result<SymbolicEngine, crate::expr::NodeLimit> {
        let dynamics = SymbolicDynamics::new(robot)?;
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
            kinds: robot.independent().into_iter().map(|j| j.kind).collect(),
        })
    }

    /// The DAGs behind this engine.
    pub fn dynamics(&self) -> &SymbolicDynamics {
        &self.dynamics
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
        let state = TapeState { sin: &sin, cos: &cos, q, qd, qdd, params: &[] };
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
