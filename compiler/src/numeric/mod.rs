//! The numeric reference engine: plain recursive Newton–Euler and kinematics in `f64`,
//! written for trust rather than speed. Everything symbolic is checked against it.

mod family;
mod kinematics;
mod rne;

pub use family::{Family, Forward};

use nalgebra::{DMatrix, DVector, Matrix4};

use crate::model::Robot;

/// A state whose length does not match the robot.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what} has {found} values, expected {expected} (one per joint)")]
pub struct StateError {
    /// Which vector (`q`, `qd`, `qdd` or `tau`).
    pub what: &'static str,
    /// Its length.
    pub found: usize,
    /// The robot's number of joints.
    pub expected: usize,
}

/// Every quantity `symdyn eval` reports for one state.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// `M qdd + C qd + G`, armature included, no friction.
    pub torque: DVector<f64>,
    /// `G(q)`.
    pub gravity: DVector<f64>,
    /// `M(q)`, n×n, armature included.
    pub inertia: DMatrix<f64>,
    /// `C(q, qd) qd`.
    pub coriolis: DVector<f64>,
    /// The world-frame Jacobian of the tool frame, 6×n, rows vx vy vz wx wy wz.
    pub jacobian0: DMatrix<f64>,
    /// World → tool transform.
    pub fkine: Matrix4<f64>,
}

/// The reference engine for one robot.
#[derive(Debug, Clone)]
pub struct NumericEngine<'r> {
    robot: &'r Robot,
    armature: DMatrix<f64>,
    /// Chain joints × independent joints; `None` without mimic joints (the identity).
    selection: Option<DMatrix<f64>>,
}

impl<'r> NumericEngine<'r> {
    /// Prepares the engine (the armature matrix is computed once).
    pub fn new(robot: &'r Robot) -> NumericEngine<'r> {
        let mimic = robot.joints.iter().any(|j| j.mimic.is_some());
        NumericEngine {
            robot,
            armature: robot.armature(),
            selection: mimic.then(|| robot.selection()),
        }
    }

    /// The robot this engine evaluates.
    pub fn robot(&self) -> &'r Robot {
        self.robot
    }

    fn check(&self, what: &'static str, v: &[f64]) -> Result<(), StateError> {
        let expected = self.robot.dof();
        if v.len() == expected {
            Ok(())
        } else {
            Err(StateError { what, found: v.len(), expected })
        }
    }

    /// Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + G(q)`, armature included.
    pub fn torque(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<DVector<f64>, StateError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let rigid = self.rne(q, qd, qdd, true);
        Ok(rigid + &self.armature * DVector::from_column_slice(qdd))
    }

    /// Gravity torque `G(q)`.
    pub fn gravity(&self, q: &[f64]) -> Result<DVector<f64>, StateError> {
        self.check("q", q)?;
        let zero = vec![0.0; q.len()];
        Ok(self.rne(q, &zero, &zero, true))
    }

    /// The joint-space inertia matrix `M(q)`, armature included, one RNE per column.
    pub fn inertia(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        self.check("q", q)?;
        let n = q.len();
        let zero = vec![0.0; n];
        let mut m = self.armature.clone();
        let mut e = vec![0.0; n];
        for j in 0..n {
            e[j] = 1.0;
            let column = self.rne(q, &zero, &e, false);
            for i in 0..n {
                m[(i, j)] += column[i];
            }
            e[j] = 0.0;
        }
        Ok(m)
    }

    /// The Coriolis and centripetal torque `C(q, qd) qd`.
    pub fn coriolis(&self, q: &[f64], qd: &[f64]) -> Result<DVector<f64>, StateError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        let zero = vec![0.0; q.len()];
        Ok(self.rne(q, qd, &zero, false))
    }

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    pub fn fkine(&self, q: &[f64]) -> Result<Matrix4<f64>, StateError> {
        self.check("q", q)?;
        let q = self.robot.chain_coordinates(q);
        Ok(kinematics::fkine(self.robot, &q).to_homogeneous())
    }

    /// The world-frame manipulator Jacobian of the tool frame origin, 6×n (vx vy vz wx wy wz).
    pub fn jacobian0(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        self.check("q", q)?;
        let j = kinematics::jacobian0(self.robot, &self.robot.chain_coordinates(q));
        Ok(match &self.selection {
            Some(s) => j * s,
            None => j,
        })
    }

    /// The RNE of the whole chain at the state its independent coordinates give, its
    /// torques mapped back onto them (`Sᵀ τ`: a leader feels its followers' torques).
    fn rne(&self, q: &[f64], qd: &[f64], qdd: &[f64], gravity: bool) -> DVector<f64> {
        let r = self.robot;
        let tau =
            rne::rne(r, &r.chain_coordinates(q), &r.chain_rates(qd), &r.chain_rates(qdd), gravity);
        match &self.selection {
            Some(s) => s.tr_mul(&tau),
            None => tau,
        }
    }

    /// All six quantities at one state.
    pub fn evaluate(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Evaluation, StateError> {
        Ok(Evaluation {
            torque: self.torque(q, qd, qdd)?,
            gravity: self.gravity(q)?,
            inertia: self.inertia(q)?,
            coriolis: self.coriolis(q, qd)?,
            jacobian0: self.jacobian0(q)?,
            fkine: self.fkine(q)?,
        })
    }
}
