//! The evaluated quantities of one state as plain rows and columns, the shape
//! `symdyn eval --json` prints.

use nalgebra::DMatrix;
use serde::Serialize;

use crate::{Evaluation, Family};

/// One state's results as rows of numbers: every dynamic quantity, the derivative family,
/// and forward dynamics where a torque was given (`None` otherwise, left out of the JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvaluationRecord {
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
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

impl EvaluationRecord {
    /// The record of an evaluation and its derivative family.
    pub fn new(e: &Evaluation, f: &Family) -> EvaluationRecord {
        EvaluationRecord {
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
        }
    }
}
