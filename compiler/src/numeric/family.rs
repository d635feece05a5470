//! The derivative family by the plainest means, as the reference the compiled functions are
//! checked against: central differences of this engine's own torque and inertia (step
//! `1e-6 · max(1, |x|)`, so about 1e-8 relative, checked to 1e-6), nalgebra's inverse and
//! Cholesky solve. Nothing here shares code with `derivatives/` or the emitters.

use nalgebra::{DMatrix, DVector};

use super::{NumericEngine, StateError};

/// The derivative family at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    /// `∂τ/∂q`, row = torque, column = variable.
    pub torque_dq: DMatrix<f64>,
    /// `∂τ/∂q̇`.
    pub torque_dqd: DMatrix<f64>,
    /// `M(q)⁻¹` (NaN if `M` is singular).
    pub inverse_inertia: DMatrix<f64>,
    /// The Christoffel-form `C(q, q̇)`: `C q̇ = coriolis`, `Ṁ = C + Cᵀ` (on a floating base
    /// Pinocchio's `computeCoriolisMatrix`, which has both too).
    pub coriolis_matrix: DMatrix<f64>,
    /// Forward dynamics and its derivatives, when a torque was given.
    pub forward: Option<Forward>,
}

/// `q̈ = M⁻¹ (τ − C q̇ − G)` and its derivatives at one `(q, q̇, τ)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Forward {
    /// `q̈`.
    pub qdd: DVector<f64>,
    /// `∂q̈/∂q`.
    pub dq: DMatrix<f64>,
    /// `∂q̈/∂q̇`.
    pub dqd: DMatrix<f64>,
}

/// The relative step of the central differences.
pub const STEP: f64 = 1e-6;

/// A vector function of one of the state's vectors.
type VectorFn<'a> = &'a dyn Fn(&[f64]) -> Result<DVector<f64>, StateError>;

/// Central differences of `f` at `x`, one column per entry of `x`.
fn jacobian(x: &[f64], f: VectorFn<'_>) -> Result<DMatrix<f64>, StateError> {
    let mut columns = Vec::with_capacity(x.len());
    for j in 0..x.len() {
        let h = STEP * x[j].abs().max(1.0);
        let (mut a, mut b) = (x.to_vec(), x.to_vec());
        a[j] += h;
        b[j] -= h;
        columns.push((f(&a)? - f(&b)?) / (2.0 * h));
    }
    Ok(DMatrix::from_columns(&columns))
}

impl NumericEngine<'_> {
    /// Central differences of `f` at `q` in the tangent space: one column per velocity
    /// coordinate.
    fn tangent_jacobian(&self, q: &[f64], f: VectorFn<'_>) -> Result<DMatrix<f64>, StateError> {
        let n = self.robot().nv();
        let floating = self.robot().floating.is_some();
        let mut columns = Vec::with_capacity(n);
        for k in 0..n {
            let x = if floating { if k < 6 { 0.0 } else { q[k + 1] } } else { q[k] };
            let h = STEP * x.abs().max(1.0);
            // Along Pinocchio's `integrate` (on a fixed base `q_k ± h`).
            let along = |h: f64| {
                let mut v = vec![0.0; n];
                v[k] = h;
                self.robot().integrate(q, &v)
            };
            columns.push((f(&along(h)?)? - f(&along(-h)?)?) / (2.0 * h));
        }
        Ok(DMatrix::from_columns(&columns))
    }

    /// Forward dynamics `M(q)⁻¹ (τ − C q̇ − G)`, armature included, friction not (NaN if `M`
    /// is not positive definite).
    pub fn forward_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, StateError> {
        self.check("tau", tau)?;
        let n = self.robot().nv();
        let m = self.inertia(q)?;
        let h = self.torque(q, qd, &vec![0.0; n])?;
        let b = DVector::from_column_slice(tau) - h;
        Ok(m.cholesky().map_or_else(|| DVector::from_element(n, f64::NAN), |c| c.solve(&b)))
    }

    /// The whole family at one state (`forward` when `tau` is given).
    pub fn family(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        tau: Option<&[f64]>,
    ) -> Result<Family, StateError> {
        let n = self.robot().nv();
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        let torque_dq = self.tangent_jacobian(q, &|x| self.torque(x, qd, qdd))?;
        let torque_dqd = jacobian(qd, &|x| self.torque(q, x, qdd))?;
        let m = self.inertia(q)?;
        let inverse_inertia =
            m.clone().try_inverse().unwrap_or_else(|| DMatrix::from_element(n, n, f64::NAN));
        let coriolis_matrix = if self.robot().floating.is_some() {
            // The base's velocity is a quasi-velocity, which the Christoffel symbols of M do
            // not cover: Pinocchio's construction, `coriolis.rs`.
            self.spatial_coriolis(q, qd)?
        } else {
            // ∂M/∂q_k by central differences, then the Christoffel sums.
            let mut dm = Vec::with_capacity(n);
            for k in 0..n {
                let h = STEP * q[k].abs().max(1.0);
                let (mut a, mut b) = (q.to_vec(), q.to_vec());
                a[k] += h;
                b[k] -= h;
                dm.push((self.inertia(&a)? - self.inertia(&b)?) / (2.0 * h));
            }
            DMatrix::from_fn(n, n, |i, j| {
                (0..n).map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k]).sum()
            })
        };
        let forward = match tau {
            None => None,
            Some(tau) => {
                let qdd = self.forward_dynamics(q, qd, tau)?;
                let dq = self.tangent_jacobian(q, &|x| self.forward_dynamics(x, qd, tau))?;
                let dqd = jacobian(qd, &|x| self.forward_dynamics(q, x, tau))?;
                Some(Forward { qdd, dq, dqd })
            }
        };
        Ok(Family { torque_dq, torque_dqd, inverse_inertia, coriolis_matrix, forward })
    }
}
