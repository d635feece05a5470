//! [`Derivatives`]: the derivative family, and the named results it returns.

use super::Dynamics;

/// `∂τ/∂q` and `∂τ/∂qd` of the inverse dynamics at `(q, qd, qdd)` (`∂τ/∂qdd` is `M`):
/// row = joint torque, column = variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueDerivatives<const N: usize> {
    /// `∂τ/∂q`.
    pub dq: [[f64; N]; N],
    /// `∂τ/∂qd`.
    pub dqd: [[f64; N]; N],
}

/// The derivatives of the forward dynamics `qdd(q, qd, tau)` at a state: row = joint
/// acceleration, column = variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardDerivatives<const N: usize> {
    /// `∂qdd/∂q = −M⁻¹ ∂τ/∂q` at the accelerations the forward dynamics gives.
    pub dq: [[f64; N]; N],
    /// `∂qdd/∂qd = −M⁻¹ ∂τ/∂qd`.
    pub dqd: [[f64; N]; N],
    /// `∂qdd/∂tau = M⁻¹`.
    pub inverse_inertia: [[f64; N]; N],
}

impl<const N: usize> ForwardDerivatives<N> {
    /// The forward derivatives from `M⁻¹` and the torque derivatives at the accelerations
    /// the forward dynamics gives: `(−M⁻¹ ∂τ/∂q, −M⁻¹ ∂τ/∂qd, M⁻¹)` (exact when `torque`
    /// is).
    pub fn from_torque(
        inverse_inertia: [[f64; N]; N],
        torque: &TorqueDerivatives<N>,
    ) -> ForwardDerivatives<N> {
        let minv = &inverse_inertia;
        let product = |x: &[[f64; N]; N]| -> [[f64; N]; N] {
            core::array::from_fn(|i| {
                core::array::from_fn(|j| -(0..N).map(|k| minv[i][k] * x[k][j]).sum::<f64>())
            })
        };
        ForwardDerivatives { dq: product(&torque.dq), dqd: product(&torque.dqd), inverse_inertia }
    }
}

/// The Coriolis matrix from `∂τ/∂qd` and `M`, what [`Derivatives::coriolis_matrix`] means:
/// `½ ∂τ/∂qd` on a fixed base (the Christoffel form: the torque's velocity part is a
/// quadratic form with symmetric symbols); on a floating base (`NQ = N + 1`, the base's
/// velocity `v_b = (v, ω)` first) Pinocchio's `computeCoriolisMatrix`,
/// `½ ∂τ/∂qd + ½ M[:, 0..6] (v_b×)` in the base's six columns (`(v, ω) × (u, μ) = (ω × u
/// + v × μ, ω × μ)`; the derivation is in the compiler's `derivatives/mod.rs`), the form a
/// generated model emits. `inertia` is called only for a floating base.
pub fn coriolis_matrix_from<const N: usize, const NQ: usize>(
    dqd: &[[f64; N]; N],
    inertia: impl FnOnce() -> [[f64; N]; N],
    qd: &[f64; N],
) -> [[f64; N]; N] {
    let mut c = dqd.map(|row| row.map(|x| 0.5 * x));
    if NQ == N {
        return c;
    }
    let inertia = inertia();
    let at = |x: &[f64; N], k: usize| x.get(k).copied().unwrap_or(0.0);
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    };
    let (v, w) = ([0, 1, 2].map(|k| at(qd, k)), [3, 4, 5].map(|k| at(qd, k)));
    for (row, m) in c.iter_mut().zip(&inertia) {
        let (linear, angular) = ([0, 1, 2].map(|k| at(m, k)), [3, 4, 5].map(|k| at(m, k)));
        let (lw, lv, aw) = (cross(linear, w), cross(linear, v), cross(angular, w));
        let extra = [lw[0], lw[1], lw[2], lv[0] + aw[0], lv[1] + aw[1], lv[2] + aw[2]];
        for (x, e) in row.iter_mut().zip(extra) {
            *x += 0.5 * e;
        }
    }
    c
}

/// The derivative family of a [`Dynamics`] model. Nothing here is provided: a model states
/// how it differentiates — generated models symbolically, [`WithParameters`](crate::WithParameters)
/// through the generated `torque_with_derivatives`, and any model by central differences
/// when wrapped in [`FiniteDifferences`](crate::FiniteDifferences), the user's explicit
/// choice of an approximation. A wrapper that does not forward these does not compile.
pub trait Derivatives<const N: usize, const NQ: usize = N>: Dynamics<N, NQ> {
    /// `∂τ/∂q` and `∂τ/∂qd` of [`torque`](Dynamics::torque) at `(q, qd, qdd)`; on a floating
    /// base `∂τ/∂q` is in the tangent space, along [`Dynamics::integrate`] (Pinocchio's
    /// `computeRNEADerivatives`), `N × N` like the rest.
    fn torque_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N>;

    /// The Christoffel-form Coriolis matrix `C(q, qd)`: `C qd = coriolis`, `Ṁ = C + Cᵀ`
    /// (so `Ṁ − 2C` is skew-symmetric). A floating base's velocity is a quasi-velocity,
    /// which has no Christoffel form: there it is Pinocchio's `computeCoriolisMatrix`
    /// (`C qd = coriolis`, `Ṁ − 2C` skew-symmetric), in every model of this crate
    /// ([`coriolis_matrix_from`]).
    fn coriolis_matrix(&self, q: &[f64; NQ], qd: &[f64; N]) -> [[f64; N]; N];

    /// The derivatives of [`forward_dynamics`](Dynamics::forward_dynamics) at
    /// `(q, qd, tau)` ([`ForwardDerivatives::from_torque`] builds them from the torque's).
    fn forward_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ForwardDerivatives<N>;
}
