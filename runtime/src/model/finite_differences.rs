//! [`FiniteDifferences`]: the derivative family by central differences, for a model that
//! has no exact one — chosen explicitly, never a silent default.

use super::{Derivatives, Dynamics, ForwardDerivatives, Kinematics, TorqueDerivatives};

/// A [`Dynamics`] model with [`Derivatives`] by central differences (step
/// `1e-6·max(1, |x|)`: about 1e-8 relative, not exact): `torque_derivatives` differences
/// `torque` (in `q` along the model's `integrate`: the tangent space of a floating base),
/// `coriolis_matrix` differences `inertia` (the Christoffel sums of `∂M/∂q`; on a floating
/// base differences of `coriolis` in `qd`, made Pinocchio's by [`coriolis_matrix_from`](crate::coriolis_matrix_from)),
/// and `forward_derivatives` is `−M⁻¹` times those at the forward dynamics' accelerations.
///
/// Every [`Dynamics`] and [`Kinematics`] function is the wrapped model's own. Nothing
/// allocates and nothing panics.
///
/// ```
/// use symdyn_runtime::{Derivatives, Dynamics, FiniteDifferences};
///
/// /// `τ = q̈ + 9.81 sin q`, by hand: no derivatives of its own.
/// struct Pendulum;
/// impl Dynamics<1> for Pendulum {
///     fn torque(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
///         [qdd[0] + 9.81 * libm_sin(q[0])]
///     }
///     fn inertia(&self, _q: &[f64; 1]) -> [[f64; 1]; 1] { [[1.0]] }
/// }
/// # fn libm_sin(x: f64) -> f64 { symdyn_runtime::__private::sin_cos(x).0 }
/// let approx = FiniteDifferences::new(Pendulum);
/// let d = approx.torque_derivatives(&[0.0], &[0.0], &[0.0]);
/// assert!((d.dq[0][0] - 9.81).abs() < 1e-7); // ∂τ/∂q = 9.81 cos 0
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiniteDifferences<M> {
    /// The model differenced.
    pub model: M,
}

impl<M> FiniteDifferences<M> {
    /// `q` moved by `h` along velocity coordinate `j` (`integrate(q, h e_j, 1)`).
    fn moved<const N: usize, const NQ: usize>(&self, q: &[f64; NQ], j: usize, h: f64) -> [f64; NQ]
    where
        M: Dynamics<N, NQ>,
    {
        let v: [f64; N] = core::array::from_fn(|i| if i == j { h } else { 0.0 });
        self.model.integrate(q, &v, 1.0)
    }

    /// `model` with central-difference derivatives.
    pub const fn new(model: M) -> FiniteDifferences<M> {
        FiniteDifferences { model }
    }
}

/// The central-difference step for a variable at `x`.
fn step(x: f64) -> f64 {
    1e-6 * libm::fabs(x).max(1.0)
}

impl<const N: usize, const NQ: usize, M: Dynamics<N, NQ>> Dynamics<N, NQ> for FiniteDifferences<M> {
    fn torque(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.model.torque(q, qd, qdd)
    }
    fn inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        self.model.inertia(q)
    }
    fn bias(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        self.model.bias(q, qd)
    }
    fn gravity(&self, q: &[f64; NQ]) -> [f64; N] {
        self.model.gravity(q)
    }
    fn coriolis(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        self.model.coriolis(q, qd)
    }
    fn forward_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        self.model.forward_dynamics(q, qd, tau)
    }
    fn inverse_inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        self.model.inverse_inertia(q)
    }
    fn inverse_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.model.inverse_dynamics(q, qd, qdd)
    }
    fn inertia_times(&self, q: &[f64; NQ], v: &[f64; N]) -> [f64; N] {
        self.model.inertia_times(q, v)
    }
    fn kinetic_energy(&self, q: &[f64; NQ], qd: &[f64; N]) -> f64 {
        self.model.kinetic_energy(q, qd)
    }
    fn neutral(&self) -> [f64; NQ] {
        self.model.neutral()
    }
    fn integrate(&self, q: &[f64; NQ], v: &[f64; N], dt: f64) -> [f64; NQ] {
        self.model.integrate(q, v, dt)
    }
    fn difference(&self, q0: &[f64; NQ], q1: &[f64; NQ]) -> [f64; N] {
        self.model.difference(q0, q1)
    }
}

impl<const N: usize, const NQ: usize, M: Kinematics<N, NQ>> Kinematics<N, NQ>
    for FiniteDifferences<M>
{
    fn jacobian0(&self, q: &[f64; NQ]) -> [[f64; N]; 6] {
        self.model.jacobian0(q)
    }
    fn fkine(&self, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        self.model.fkine(q)
    }
}

impl<const N: usize, const NQ: usize, M: Dynamics<N, NQ>> Derivatives<N, NQ>
    for FiniteDifferences<M>
{
    fn torque_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N> {
        let mut dq = [[0.0; N]; N];
        let mut dqd = [[0.0; N]; N];
        for j in 0..N {
            // In q along `integrate` (`q ± h e_j` on a fixed base, the tangent space of a
            // floating one).
            // The step's scale: the coordinate velocity j moves (none for a floating base's
            // six, whose tangent directions start at zero).
            let coordinate = if NQ == N { Some(j) } else { j.checked_sub(6).map(|k| k + 7) };
            let h = step(coordinate.and_then(|c| q.get(c)).copied().unwrap_or(0.0));
            let (a, b) = (self.moved(q, j, h), self.moved(q, j, -h));
            let (ta, tb) = (self.model.torque(&a, qd, qdd), self.model.torque(&b, qd, qdd));
            for (row, (p, m)) in dq.iter_mut().zip(ta.iter().zip(&tb)) {
                row[j] = (p - m) / (2.0 * h);
            }
            let h = step(qd[j]);
            let (mut a, mut b) = (*qd, *qd);
            a[j] += h;
            b[j] -= h;
            let (ta, tb) = (self.model.torque(q, &a, qdd), self.model.torque(q, &b, qdd));
            for (row, (p, m)) in dqd.iter_mut().zip(ta.iter().zip(&tb)) {
                row[j] = (p - m) / (2.0 * h);
            }
        }
        TorqueDerivatives { dq, dqd }
    }

    fn coriolis_matrix(&self, q: &[f64; NQ], qd: &[f64; N]) -> [[f64; N]; N] {
        let mut c = [[0.0; N]; N];
        if NQ != N {
            // A floating base's velocity is a quasi-velocity: from ∂(C qd)/∂qd and M.
            let mut dqd = [[0.0; N]; N];
            for j in 0..N {
                let h = step(qd[j]);
                let (mut a, mut b) = (*qd, *qd);
                a[j] += h;
                b[j] -= h;
                let (ca, cb) = (self.model.coriolis(q, &a), self.model.coriolis(q, &b));
                for i in 0..N {
                    dqd[i][j] = (ca[i] - cb[i]) / (2.0 * h);
                }
            }
            return super::coriolis_matrix_from::<N, NQ>(&dqd, || self.model.inertia(q), qd);
        }
        let mut dm = [[[0.0; N]; N]; N];
        for (k, d) in dm.iter_mut().enumerate() {
            let h = step(q[k]);
            let (ma, mb) = (
                self.model.inertia(&self.moved(q, k, h)),
                self.model.inertia(&self.moved(q, k, -h)),
            );
            for i in 0..N {
                for j in 0..N {
                    d[i][j] = (ma[i][j] - mb[i][j]) / (2.0 * h);
                }
            }
        }
        for i in 0..N {
            for j in 0..N {
                c[i][j] =
                    (0..N).map(|k| 0.5 * (dm[k][i][j] + dm[j][i][k] - dm[i][j][k]) * qd[k]).sum();
            }
        }
        c
    }

    fn forward_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ForwardDerivatives<N> {
        let qdd = self.model.forward_dynamics(q, qd, tau);
        let torque = self.torque_derivatives(q, qd, &qdd);
        ForwardDerivatives::from_torque(self.model.inverse_inertia(q), &torque)
    }
}
