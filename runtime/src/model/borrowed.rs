//! A borrowed model is a model: `&D` implements every model trait `D` does, each function
//! `D`'s own, so an [`Arm`](crate::Arm) (which owns its model) runs a caller's model without
//! a copy. The provided functions are forwarded too (only for their cost: the defaults
//! are exact), and the derivative family has no defaults to fall back to.

use super::{
    Derivatives, Dynamics, ForwardDerivatives, Frames, Kinematics, Parameterised, ReferenceFrame,
    TorqueDerivatives,
};

impl<const N: usize, const NQ: usize, D: Dynamics<N, NQ> + ?Sized> Dynamics<N, NQ> for &D {
    fn torque(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        (**self).torque(q, qd, qdd)
    }
    fn inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        (**self).inertia(q)
    }
    fn bias(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        (**self).bias(q, qd)
    }
    fn gravity(&self, q: &[f64; NQ]) -> [f64; N] {
        (**self).gravity(q)
    }
    fn coriolis(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        (**self).coriolis(q, qd)
    }
    fn forward_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        (**self).forward_dynamics(q, qd, tau)
    }
    fn inverse_inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        (**self).inverse_inertia(q)
    }
    fn inverse_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        (**self).inverse_dynamics(q, qd, qdd)
    }
    fn inertia_times(&self, q: &[f64; NQ], v: &[f64; N]) -> [f64; N] {
        (**self).inertia_times(q, v)
    }
    fn kinetic_energy(&self, q: &[f64; NQ], qd: &[f64; N]) -> f64 {
        (**self).kinetic_energy(q, qd)
    }
    fn neutral(&self) -> [f64; NQ] {
        (**self).neutral()
    }
    fn integrate(&self, q: &[f64; NQ], v: &[f64; N], dt: f64) -> [f64; NQ] {
        (**self).integrate(q, v, dt)
    }
    fn difference(&self, q0: &[f64; NQ], q1: &[f64; NQ]) -> [f64; N] {
        (**self).difference(q0, q1)
    }
}

impl<const N: usize, const NQ: usize, D: Kinematics<N, NQ> + ?Sized> Kinematics<N, NQ> for &D {
    fn jacobian0(&self, q: &[f64; NQ]) -> [[f64; N]; 6] {
        (**self).jacobian0(q)
    }
    fn fkine(&self, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        (**self).fkine(q)
    }
}

impl<const N: usize, const NQ: usize, D: Frames<N, NQ> + ?Sized> Frames<N, NQ> for &D {
    fn frame_count(&self) -> usize {
        (**self).frame_count()
    }
    fn frame_name(&self, frame: usize) -> Option<&str> {
        (**self).frame_name(frame)
    }
    fn frame_index(&self, name: &str) -> Option<usize> {
        (**self).frame_index(name)
    }
    fn frame_pose(&self, frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        (**self).frame_pose(frame, q)
    }
    fn frame_jacobian(
        &self,
        frame: usize,
        q: &[f64; NQ],
        reference: ReferenceFrame,
    ) -> [[f64; N]; 6] {
        (**self).frame_jacobian(frame, q, reference)
    }
    fn frame_jdot_qd(
        &self,
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; N],
        reference: ReferenceFrame,
    ) -> [f64; 6] {
        (**self).frame_jdot_qd(frame, q, qd, reference)
    }
}

impl<const N: usize, const NQ: usize, D: Derivatives<N, NQ> + ?Sized> Derivatives<N, NQ> for &D {
    fn torque_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N> {
        (**self).torque_derivatives(q, qd, qdd)
    }
    fn coriolis_matrix(&self, q: &[f64; NQ], qd: &[f64; N]) -> [[f64; N]; N] {
        (**self).coriolis_matrix(q, qd)
    }
    fn forward_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ForwardDerivatives<N> {
        (**self).forward_derivatives(q, qd, tau)
    }
}

impl<const N: usize, const P: usize, const NQ: usize, D> Parameterised<N, P, NQ> for &D
where
    D: Parameterised<N, P, NQ> + ?Sized,
{
    const BASE_VALUES: [f64; P] = D::BASE_VALUES;
    const BASE_IS_FRICTION: [bool; P] = D::BASE_IS_FRICTION;
    fn torque_with(&self, p: &[f64; P], q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        (**self).torque_with(p, q, qd, qdd)
    }
    fn torque_with_derivatives(
        &self,
        p: &[f64; P],
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N> {
        (**self).torque_with_derivatives(p, q, qd, qdd)
    }
    fn regressor(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [[f64; P]; N] {
        (**self).regressor(q, qd, qdd)
    }
}
