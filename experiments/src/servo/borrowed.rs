//! A borrowed model as a `Dynamics<N>` model, so an experiment can put a caller's model
//! into an `Arm` (which owns its model) without cloning it.

use symdyn_runtime::Dynamics;

/// `&D` as a model: every method, the derivative family included, is `D`'s own.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Borrowed<'a, D>(pub(crate) &'a D);

type Pair<const N: usize> = ([[f64; N]; N], [[f64; N]; N]);

impl<const N: usize, D: Dynamics<N>> Dynamics<N> for Borrowed<'_, D> {
    fn torque(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.0.torque(q, qd, qdd)
    }
    fn gravity(&self, q: &[f64; N]) -> [f64; N] {
        self.0.gravity(q)
    }
    fn inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        self.0.inertia(q)
    }
    fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N] {
        self.0.coriolis(q, qd)
    }
    fn jacobian0(&self, q: &[f64; N]) -> [[f64; N]; 6] {
        self.0.jacobian0(q)
    }
    fn fkine(&self, q: &[f64; N]) -> [[f64; 4]; 4] {
        self.0.fkine(q)
    }
    fn forward_dynamics(&self, q: &[f64; N], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        self.0.forward_dynamics(q, qd, tau)
    }
    fn inverse_inertia(&self, q: &[f64; N]) -> [[f64; N]; N] {
        self.0.inverse_inertia(q)
    }
    fn torque_derivatives(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> Pair<N> {
        self.0.torque_derivatives(q, qd, qdd)
    }
    fn coriolis_matrix(&self, q: &[f64; N], qd: &[f64; N]) -> [[f64; N]; N] {
        self.0.coriolis_matrix(q, qd)
    }
    #[allow(clippy::type_complexity)]
    fn forward_derivatives(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ([[f64; N]; N], [[f64; N]; N], [[f64; N]; N]) {
        self.0.forward_derivatives(q, qd, tau)
    }
    fn inverse_dynamics(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.0.inverse_dynamics(q, qd, qdd)
    }
    fn inertia_times(&self, q: &[f64; N], v: &[f64; N]) -> [f64; N] {
        self.0.inertia_times(q, v)
    }
    fn kinetic_energy(&self, q: &[f64; N], qd: &[f64; N]) -> f64 {
        self.0.kinetic_energy(q, qd)
    }
}
