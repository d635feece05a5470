//! The numeric reference engine: plain recursive Newton–Euler and kinematics in `f64`,
//! written for trust rather than speed. Everything symbolic is checked against it.

mod centroidal;
mod coriolis;
mod family;
mod frames;
mod kinematics;
mod rne;

pub use centroidal::CentroidalMomentum;
pub use family::{Family, Forward};
pub use frames::{FrameKinematics, OperationalInertia};

use nalgebra::{DMatrix, DVector, Matrix3x6, Matrix4, Vector3};

use crate::model::{Pose, Robot};

/// A state whose length does not match the robot.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "{what} has {found} values, expected {expected} (one per joint; a floating base's q adds seven, its other vectors six)"
)]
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

/// The mass distribution at one state (`symdyn eval`'s `com`, `com_jacobian`,
/// `kinetic_energy`, `potential_energy`).
#[derive(Debug, Clone, PartialEq)]
pub struct MassProperties {
    /// The moving bodies' total mass (a floating base's own included), kg.
    pub total_mass: f64,
    /// Their centre of mass in the world, m.
    pub com: Vector3<f64>,
    /// 3×nv: `com_velocity = J qd`.
    pub com_jacobian: DMatrix<f64>,
    /// `J qd`, m/s.
    pub com_velocity: Vector3<f64>,
    /// `½ qdᵀ M qd`, armature included, J.
    pub kinetic_energy: f64,
    /// `−m gᵀ com`, J.
    pub potential_energy: f64,
    /// The centroidal momentum map, the momentum, its bias and the composite inertia.
    pub centroidal: CentroidalMomentum,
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
        // The configuration has `nq` entries, every other vector `nv` (equal on a fixed base).
        let expected = if what == "q" { self.robot.nq() } else { self.robot.nv() };
        if v.len() == expected {
            Ok(())
        } else {
            Err(StateError { what, found: v.len(), expected })
        }
    }

    /// Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + G(q)`, armature included. On a
    /// floating base `q` is `[x y z qx qy qz qw, joints…]` (the quaternion normalised here),
    /// `qd`, `qdd` and the result `nv` long, the base's six entries first.
    pub fn torque(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<DVector<f64>, StateError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let mut tau = self.rne(q, qd, qdd, true);
        let k = self.robot.nv() - self.robot.dof();
        let armature = &self.armature * DVector::from_column_slice(&qdd[k..]);
        let mut joints = tau.rows_mut(k, self.robot.dof());
        joints += armature;
        Ok(tau)
    }

    /// A floating base left unactuated (RobCoGen's `id`): the base acceleration that needs
    /// no force on it and the joints' torques, `[a_base, τ_joints]`, for the joints'
    /// accelerations in `qdd` (its first six entries are not read): `M_bb a = −τ₀_b` with
    /// `τ₀` the torque at zero base acceleration, solved by nalgebra's LU. `None` on a
    /// fixed base.
    pub fn floating_torque(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<Option<DVector<f64>>, StateError> {
        if self.robot.floating.is_none() {
            return Ok(None);
        }
        let mut at_rest = qdd.to_vec();
        at_rest.iter_mut().take(6).for_each(|x| *x = 0.0);
        let tau0 = self.torque(q, qd, &at_rest)?;
        let m = self.inertia(q)?;
        let a = m.fixed_view::<6, 6>(0, 0).into_owned().lu().solve(&-tau0.fixed_rows::<6>(0));
        let a = a.unwrap_or_else(|| nalgebra::Vector6::from_element(f64::NAN));
        let mut out = tau0.clone();
        out.fixed_rows_mut::<6>(0).copy_from(&a);
        let n = self.robot.nv();
        let coupling = m.view((6, 0), (n - 6, 6)) * a;
        let mut joints = out.rows_mut(6, n - 6);
        joints += coupling;
        Ok(Some(out))
    }

    /// Gravity torque `G(q)`.
    pub fn gravity(&self, q: &[f64]) -> Result<DVector<f64>, StateError> {
        self.check("q", q)?;
        let zero = vec![0.0; self.robot.nv()];
        Ok(self.rne(q, &zero, &zero, true))
    }

    /// The joint-space inertia matrix `M(q)`, armature included, one RNE per column.
    pub fn inertia(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        self.check("q", q)?;
        let n = self.robot.nv();
        let k = n - self.robot.dof();
        let zero = vec![0.0; n];
        let mut m = DMatrix::zeros(n, n);
        m.view_mut((k, k), (n - k, n - k)).copy_from(&self.armature);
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
        let zero = vec![0.0; self.robot.nv()];
        Ok(self.rne(q, qd, &zero, false))
    }

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    pub fn fkine(&self, q: &[f64]) -> Result<Matrix4<f64>, StateError> {
        self.check("q", q)?;
        let (base, q) = self.base_pose(q);
        let q = self.robot.chain_coordinates(q);
        Ok(kinematics::fkine(self.robot, &base, &q).to_homogeneous())
    }

    /// The world-frame manipulator Jacobian of the tool frame origin, 6×nv (vx vy vz wx wy
    /// wz); on a floating base its first six columns are the base's velocity (in its axes).
    pub fn jacobian0(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        self.check("q", q)?;
        let (base, joints) = self.base_pose(q);
        let j = kinematics::jacobian0(self.robot, &base, &self.robot.chain_coordinates(joints));
        let j = match &self.selection {
            Some(s) => j * s,
            None => j,
        };
        if self.robot.floating.is_none() {
            return Ok(j);
        }
        // ω_tool = R ω_b, and the tool origin's velocity from the base's.
        let r = *base.rotation.matrix();
        let at = kinematics::fkine(self.robot, &base, &self.robot.chain_coordinates(joints));
        let mut out = DMatrix::zeros(6, self.robot.nv());
        out.fixed_view_mut::<3, 6>(0, 0).copy_from(&base_columns(&base, &at.translation.vector));
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
        out.view_mut((0, 6), (6, self.robot.dof())).copy_from(&j);
        Ok(out)
    }

    /// The pose of frame 0 in the world (a floating base's from `q`, its quaternion
    /// normalised) and the joints' part of `q`.
    fn base_pose<'q>(&self, q: &'q [f64]) -> (Pose, &'q [f64]) {
        if self.robot.floating.is_none() {
            return (self.robot.base, q);
        }
        (crate::model::floating_pose(q), &q[7..])
    }

    /// The RNE of the whole tree at the state its independent coordinates give, its
    /// torques mapped back onto them (`Sᵀ τ`: a leader feels its followers' torques).
    fn rne(&self, q: &[f64], qd: &[f64], qdd: &[f64], gravity: bool) -> DVector<f64> {
        let r = self.robot;
        let (pose, q) = self.base_pose(q);
        let k = r.nv() - r.dof();
        let base = r.floating.as_ref().map(|_| rne::Base {
            rotation: *pose.rotation.matrix(),
            v: Vector3::new(qd[0], qd[1], qd[2]),
            w: Vector3::new(qd[3], qd[4], qd[5]),
            a: Vector3::new(qdd[0], qdd[1], qdd[2]),
            wd: Vector3::new(qdd[3], qdd[4], qdd[5]),
        });
        let (qd, qdd) = (&qd[k..], &qdd[k..]);
        let tau = rne::rne(
            r,
            &r.chain_coordinates(q),
            &r.chain_rates(qd),
            &r.chain_rates(qdd),
            gravity,
            base.as_ref(),
        );
        match &self.selection {
            Some(s) if k == 0 => s.tr_mul(&tau),
            Some(s) => {
                let joints = s.tr_mul(&tau.rows(k, tau.len() - k));
                let mut out = DVector::zeros(k + joints.len());
                out.rows_mut(0, k).copy_from(&tau.rows(0, k));
                out.rows_mut(k, joints.len()).copy_from(&joints);
                out
            }
            None => tau,
        }
    }

    /// The mass distribution at `(q, qd)`: the centre of mass body by body, its Jacobian
    /// from each body's point velocities, the energies from `M` and the bodies' heights.
    pub fn mass(&self, q: &[f64], qd: &[f64]) -> Result<MassProperties, StateError> {
        let (total_mass, com) = self.com(q)?;
        let com_jacobian = self.com_jacobian(q)?;
        let com_velocity = &com_jacobian * DVector::from_column_slice(qd);
        Ok(MassProperties {
            total_mass,
            com,
            com_velocity: Vector3::new(com_velocity[0], com_velocity[1], com_velocity[2]),
            com_jacobian,
            kinetic_energy: self.kinetic_energy(q, qd)?,
            potential_energy: self.potential_energy(q)?,
            centroidal: self.centroidal(q, qd)?,
        })
    }

    /// The total mass of the moving bodies and their centre of mass in the world.
    fn com(&self, q: &[f64]) -> Result<(f64, Vector3<f64>), StateError> {
        self.check("q", q)?;
        let (base, joints) = self.base_pose(q);
        let poses =
            kinematics::body_poses(self.robot, &base, &self.robot.chain_coordinates(joints));
        Ok(kinematics::com(self.robot, &base, &poses))
    }

    /// 3×nv: the centre of mass's velocity for unit rates, body by body (a floating
    /// base's columns: `R e_k`, and `R e_k × (com − p_base)` for its rotations).
    fn com_jacobian(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        self.check("q", q)?;
        let (base, joints) = self.base_pose(q);
        let poses =
            kinematics::body_poses(self.robot, &base, &self.robot.chain_coordinates(joints));
        let j = kinematics::com_jacobian(self.robot, &base, &poses);
        let j = match &self.selection {
            Some(s) => j * s,
            None => j,
        };
        if self.robot.floating.is_none() {
            return Ok(j);
        }
        let (_, c) = kinematics::com(self.robot, &base, &poses);
        let mut out = DMatrix::zeros(3, self.robot.nv());
        out.fixed_view_mut::<3, 6>(0, 0).copy_from(&base_columns(&base, &c));
        out.view_mut((0, 6), (3, self.robot.dof())).copy_from(&j);
        Ok(out)
    }

    /// `½ qdᵀ M(q) qd`, armature included.
    fn kinetic_energy(&self, q: &[f64], qd: &[f64]) -> Result<f64, StateError> {
        self.check("qd", qd)?;
        let m = self.inertia(q)?;
        let v = DVector::from_column_slice(qd);
        Ok(0.5 * v.dot(&(m * &v)))
    }

    /// `−Σ mᵢ gᵀ cᵢ` over the moving bodies.
    fn potential_energy(&self, q: &[f64]) -> Result<f64, StateError> {
        let (total, c) = self.com(q)?;
        Ok(-total * self.robot.gravity.dot(&c))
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

/// The velocity in the world of a point `x` on a floating base at pose `base`, per unit base
/// velocity coordinate: `v = R v_b + (R ω_b) × (x − p_b)`, columns `R e_k` then
/// `R e_k × (x − p_b)`.
fn base_columns(base: &Pose, x: &Vector3<f64>) -> Matrix3x6<f64> {
    let r = base.rotation.matrix();
    let d = x - base.translation.vector;
    let mut out = Matrix3x6::zeros();
    for k in 0..3 {
        let axis = r.column(k).into_owned();
        out.fixed_view_mut::<3, 1>(0, k).copy_from(&axis);
        out.fixed_view_mut::<3, 1>(0, 3 + k).copy_from(&axis.cross(&d));
    }
    out
}
