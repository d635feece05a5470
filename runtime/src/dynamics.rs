//! The rigid-body model of an `N`-joint robot, as generated code provides it.

/// The dynamics and kinematics of an `N`-joint serial robot. Units are SI; joint
/// coordinates in radians or metres.
///
/// Every function takes `&self`, so a model whose parameters are known only at run time
/// (identified ones, through [`WithParameters`](crate::WithParameters)) implements it as well
/// as a fixed one. The models `symdyn build` writes ([`impl_dynamics!`](crate::impl_dynamics))
/// and the derive provide are zero-sized types whose methods ignore `self` and call
/// straight-line code: passing `&self` costs them nothing.
pub trait Dynamics<const N: usize> {
    /// Number of joints.
    const DOF: usize = N;

    /// Joint torques `M(q) qdd + C(q, qd) qd + G(q)`, motor armature included, no friction.
    fn torque(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];

    /// Gravity torques `G(q)`.
    fn gravity(&self, q: &[f64; N]) -> [f64; N];

    /// The joint-space inertia matrix `M(q)` (symmetric, armature included).
    fn inertia(&self, q: &[f64; N]) -> [[f64; N]; N];

    /// Coriolis and centripetal torques `C(q, qd) qd`.
    fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N];

    /// The manipulator Jacobian of the tool origin in world axes, rows `vx vy vz wx wy wz`.
    fn jacobian0(&self, q: &[f64; N]) -> [[f64; N]; 6];

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    fn fkine(&self, q: &[f64; N]) -> [[f64; 4]; 4];

    /// Forward dynamics `qdd = M(q)⁻¹ (tau − C(q, qd) qd − G(q))` (NaN if `M` is not
    /// positive definite). Generated models override it with their unrolled `LDLᵀ`; this
    /// default solves `inertia` by Cholesky.
    fn forward_dynamics(&self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let m = self.inertia(q);
        let h = self.torque(q, qd, &[0.0; N]);
        let b: [f64; N] = core::array::from_fn(|i| tau[i] - h[i]);
        crate::arm::solve_spd(&m, &b).unwrap_or([f64::NAN; N])
    }

    /// `M(q)⁻¹` (NaN if `M` is not positive definite). Generated models override it; this
    /// default solves `inertia` for each unit vector.
    fn inverse_inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        let m = self.inertia(q);
        let mut out = [[f64::NAN; N]; N];
        for j in 0..N {
            let e: [f64; N] = core::array::from_fn(|i| if i == j { 1.0 } else { 0.0 });
            if let Some(x) = crate::arm::solve_spd(&m, &e) {
                for (row, v) in out.iter_mut().zip(x) {
                    row[j] = v;
                }
            }
        }
        out
    }

    /// `(∂τ/∂q, ∂τ/∂qd)`, row = torque, column = variable. Generated models override it
    /// with their symbolic derivatives; this default takes central differences of `torque`
    /// (step `1e-6·max(1, |x|)`: about 1e-8 relative, not exact).
    fn torque_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N]) {
        let mut dq = [[0.0; N]; N];
        let mut dqd = [[0.0; N]; N];
        for j in 0..N {
            for (wrt, out) in [(0, &mut dq), (1, &mut dqd)] {
                let x = if wrt == 0 { q } else { qd };
                let h = 1e-6 * libm::fabs(x[j]).max(1.0);
                let (mut a, mut b) = (*x, *x);
                a[j] += h;
                b[j] -= h;
                let (ta, tb) = if wrt == 0 {
                    (self.torque(&a, qd, qdd), self.torque(&b, qd, qdd))
                } else {
                    (self.torque(q, &a, qdd), self.torque(q, &b, qdd))
                };
                for (row, (p, m)) in out.iter_mut().zip(ta.iter().zip(&tb)) {
                    row[j] = (p - m) / (2.0 * h);
                }
            }
        }
        (dq, dqd)
    }

    /// The Christoffel-form Coriolis matrix `C(q, qd)`: `C qd = coriolis`, `Ṁ = C + Cᵀ`.
    /// Generated models override it with their symbolic one; this default takes `∂M/∂q` by
    /// central differences of `inertia` (about 1e-8 relative, not exact).
    fn coriolis_matrix(&self, q: &[f64; N], qd: &[f64; N]) -> [[f64; N]; N] {
        let mut dm = [[[0.0; N]; N]; N];
        for (k, d) in dm.iter_mut().enumerate() {
            let h = 1e-6 * libm::fabs(q[k]).max(1.0);
            let (mut a, mut b) = (*q, *q);
            a[k] += h;
            b[k] -= h;
            let (ma, mb) = (self.inertia(&a), self.inertia(&b));
            for i in 0..N {
                for j in 0..N {
                    d[i][j] = (ma[i][j] - mb[i][j]) / (2.0 * h);
                }
            }
        }
        let mut c = [[0.0; N]; N];
        for i in 0..N {
            for j in 0..N {
                c[i][j] =
                    (0..N).map(|k| 0.5 * (dm[k][i][j] + dm[j][i][k] - dm[i][j][k]) * qd[k]).sum();
            }
        }
        c
    }

    /// `(∂qdd/∂q, ∂qdd/∂qd, M⁻¹)` of `forward_dynamics` at `(q, qd, tau)`: `−M⁻¹ ∂τ/∂q` and
    /// `−M⁻¹ ∂τ/∂qd` at the accelerations it gives (exact when `torque_derivatives` is).
    #[allow(clippy::type_complexity)]
    fn forward_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N], [[f64; N]; N]) {
        let qdd = self.forward_dynamics(q, qd, tau);
        let (a, b) = self.torque_derivatives(q, qd, &qdd);
        let minv = self.inverse_inertia(q);
        let product = |x: &[[f64; N]; N]| -> [[f64; N]; N] {
            core::array::from_fn(|i| {
                core::array::from_fn(|j| -(0..N).map(|k| minv[i][k] * x[k][j]).sum::<f64>())
            })
        };
        (product(&a), product(&b), minv)
    }

    /// `torque` under the name controllers use: the inverse dynamics.
    fn inverse_dynamics(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.torque(q, qd, qdd)
    }

    /// `M(q) v`: the inertia matrix applied to a vector, without forming more than `M`.
    fn inertia_times(&self, q: &[f64; N], v: &[f64; N]) -> [f64; N] {
        let m = self.inertia(q);
        let mut out = [0.0; N];
        for (o, row) in out.iter_mut().zip(m.iter()) {
            *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
        }
        out
    }

    /// The kinetic energy `½ qdᵀ M(q) qd`.
    fn kinetic_energy(&self, q: &[f64; N], qd: &[f64; N]) -> f64 {
        let mv = self.inertia_times(q, qd);
        0.5 * mv.iter().zip(qd).map(|(a, b)| a * b).sum::<f64>()
    }
}

/// A borrowed model is a model: every method, the defaulted ones (the derivative family,
/// forward dynamics) included, is `D`'s own, so an `Arm` (which owns its model) runs a
/// caller's model without a copy and without falling back to the finite-difference
/// defaults.
impl<const N: usize, D: Dynamics<N> + ?Sized> Dynamics<N> for &D {
    fn torque(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        (**self).torque(q, qd, qdd)
    }
    fn gravity(&self, q: &[f64; N]) -> [f64; N] {
        (**self).gravity(q)
    }
    fn inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        (**self).inertia(q)
    }
    fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N] {
        (**self).coriolis(q, qd)
    }
    fn jacobian0(&self, q: &[f64; N]) -> [[f64; N]; 6] {
        (**self).jacobian0(q)
    }
    fn fkine(&self, q: &[f64; N]) -> [[f64; 4]; 4] {
        (**self).fkine(q)
    }
    fn forward_dynamics(&self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        (**self).forward_dynamics(q, qd, tau)
    }
    fn inverse_inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        (**self).inverse_inertia(q)
    }
    fn torque_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N]) {
        (**self).torque_derivatives(q, qd, qdd)
    }
    fn coriolis_matrix(&self, q: &[f64; N], qd: &[f64; N]) -> [[f64; N]; N] {
        (**self).coriolis_matrix(q, qd)
    }
    #[allow(clippy::type_complexity)]
    fn forward_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N], [[f64; N]; N]) {
        (**self).forward_derivatives(q, qd, tau)
    }
    fn inverse_dynamics(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        (**self).inverse_dynamics(q, qd, qdd)
    }
    fn inertia_times(&self, q: &[f64; N], v: &[f64; N]) -> [f64; N] {
        (**self).inertia_times(q, v)
    }
    fn kinetic_energy(&self, q: &[f64; N], qd: &[f64; N]) -> f64 {
        (**self).kinetic_energy(q, qd)
    }
}
