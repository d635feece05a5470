//! Models linear in their base parameters, and [`WithParameters`]: such a model with
//! parameters chosen at run time (identified ones, a payload) as a model.

use super::{
    Derivatives, Dynamics, ForwardDerivatives, Frames, Kinematics, ReferenceFrame,
    TorqueDerivatives,
};

/// A model whose torque is linear in base parameters: what `symdyn build` crates and the
/// derive provide. `N` velocity coordinates, `P` base parameters, `NQ` configuration
/// coordinates (`N + 1` on a floating base, whose ten own parameters come first).
pub trait Parameterised<const N: usize, const P: usize, const NQ: usize = N> {
    /// The model file's base parameters.
    const BASE_VALUES: [f64; P];
    /// Which base parameters are friction coefficients (the rigid-body functions ignore them).
    const BASE_IS_FRICTION: [bool; P];
    /// Joint torques for base parameters `p` (friction included when the model was built with it).
    fn torque_with(&self, p: &[f64; P], q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];
    /// `∂/∂q` and `∂/∂qd` of `torque_with`'s rigid-body part at `p` (the friction entries
    /// of `p` are ignored): the exact derivatives of `torque_with` for a `p` whose friction
    /// entries are zero.
    fn torque_with_derivatives(
        &self,
        p: &[f64; P],
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N>;
    /// The base regressor: `torque_with(p, ..) = Y p`, row = joint, column = parameter.
    fn regressor(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [[f64; P]; N];
}

/// A [`Parameterised`] model run with base parameters `params` instead of its own: a
/// [`Dynamics`] model (so an [`Arm`](crate::Arm) or a
/// [`ComputedTorque`](crate::ComputedTorque) can use identified parameters) built from
/// `torque_with` alone, with exact [`Derivatives`] from `torque_with_derivatives`.
///
/// The rigid-body functions use `params` with the friction entries
/// ([`Parameterised::BASE_IS_FRICTION`]) zeroed, on the fly (no copy is kept, so changing `params`
/// takes effect at once); [`friction_torque`](WithParameters::friction_torque) is what the
/// friction entries add. What each function costs, in calls of `torque_with`:
///
/// | function | calls |
/// |---|---|
/// | `torque`, `bias`, `gravity` | 1 |
/// | `coriolis` | 2: `bias − gravity` |
/// | `inertia` | `N + 1`: column `j` is `torque_with(p, q, 0, e_j) − gravity` |
/// | `forward_dynamics`, `inverse_inertia` | `N + 2`, `N + 1`: Cholesky of `inertia` |
/// | `friction_torque` | 2 |
///
/// and `torque_derivatives` one call of `torque_with_derivatives`, `coriolis_matrix` one
/// (`C = ½ ∂τ/∂qd`, exact: the torque's velocity part is a quadratic form whose
/// Christoffel symbols are symmetric; on a floating base plus `inertia` for Pinocchio's
/// form, [`coriolis_matrix_from`](crate::coriolis_matrix_from)), `forward_derivatives` one
/// plus the forward dynamics and `M⁻¹`.
///
/// `jacobian0` and `fkine` are the wrapped model's: kinematics do not depend on inertial
/// parameters. Nothing allocates and nothing panics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WithParameters<M, const P: usize> {
    /// The model: its `torque_with` and kinematics are used, its own parameters are not.
    pub model: M,
    /// The base parameters, in the model's order (friction entries included).
    pub params: [f64; P],
}

impl<M, const P: usize> WithParameters<M, P> {
    /// `model` with base parameters `params`.
    pub const fn new(model: M, params: [f64; P]) -> WithParameters<M, P> {
        WithParameters { model, params }
    }

    /// `params` with the friction entries zeroed.
    fn rigid<const N: usize, const NQ: usize>(&self) -> [f64; P]
    where
        M: Parameterised<N, P, NQ>,
    {
        let mut p = self.params;
        for (v, friction) in p.iter_mut().zip(M::BASE_IS_FRICTION) {
            if friction {
                *v = 0.0;
            }
        }
        p
    }

    /// The joint torques the friction entries of `params` add at `(q, qd)`:
    /// `torque_with(params, q, qd, 0) − torque_with(rigid, q, qd, 0)` (zero when the model
    /// has no friction columns).
    pub fn friction_torque<const N: usize, const NQ: usize>(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
    ) -> [f64; N]
    where
        M: Parameterised<N, P, NQ>,
    {
        if !M::BASE_IS_FRICTION.iter().any(|f| *f) {
            return [0.0; N];
        }
        let zero = [0.0; N];
        let all = self.model.torque_with(&self.params, q, qd, &zero);
        let rigid = self.model.torque_with(&self.rigid(), q, qd, &zero);
        core::array::from_fn(|i| all[i] - rigid[i])
    }
}

impl<const N: usize, const P: usize, const NQ: usize, M> Dynamics<N, NQ> for WithParameters<M, P>
where
    M: Parameterised<N, P, NQ>,
{
    fn torque(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.model.torque_with(&self.rigid(), q, qd, qdd)
    }

    /// `N + 1` calls of `torque_with`: gravity, then one unit acceleration per column.
    fn inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        let p = self.rigid();
        let zero = [0.0; N];
        let g = self.model.torque_with(&p, q, &zero, &zero);
        let mut m = [[0.0; N]; N];
        for j in 0..N {
            let mut e = [0.0; N];
            if let Some(ej) = e.get_mut(j) {
                *ej = 1.0;
            }
            let column = self.model.torque_with(&p, q, &zero, &e);
            for (row, (c, gi)) in m.iter_mut().zip(column.iter().zip(&g)) {
                if let Some(mij) = row.get_mut(j) {
                    *mij = c - gi;
                }
            }
        }
        m
    }
}

impl<const N: usize, const P: usize, const NQ: usize, M> Kinematics<N, NQ> for WithParameters<M, P>
where
    M: Kinematics<N, NQ>,
{
    fn jacobian0(&self, q: &[f64; NQ]) -> [[f64; N]; 6] {
        self.model.jacobian0(q)
    }

    fn fkine(&self, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        self.model.fkine(q)
    }
}

impl<const N: usize, const P: usize, const NQ: usize, M> Frames<N, NQ> for WithParameters<M, P>
where
    M: Frames<N, NQ>,
{
    fn frame_count(&self) -> usize {
        self.model.frame_count()
    }

    fn frame_name(&self, frame: usize) -> Option<&str> {
        self.model.frame_name(frame)
    }

    fn frame_index(&self, name: &str) -> Option<usize> {
        self.model.frame_index(name)
    }

    fn frame_pose(&self, frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        self.model.frame_pose(frame, q)
    }

    fn frame_jacobian(
        &self,
        frame: usize,
        q: &[f64; NQ],
        reference: ReferenceFrame,
    ) -> [[f64; N]; 6] {
        self.model.frame_jacobian(frame, q, reference)
    }

    fn frame_jdot_qd(
        &self,
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; N],
        reference: ReferenceFrame,
    ) -> [f64; 6] {
        self.model.frame_jdot_qd(frame, q, qd, reference)
    }
}

impl<const N: usize, const P: usize, const NQ: usize, M> Derivatives<N, NQ> for WithParameters<M, P>
where
    M: Parameterised<N, P, NQ>,
{
    fn torque_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> TorqueDerivatives<N> {
        self.model.torque_with_derivatives(&self.rigid(), q, qd, qdd)
    }

    /// From `∂τ/∂qd` (at any acceleration: `τ` is affine in it), and on a floating base
    /// `inertia` ([`coriolis_matrix_from`](crate::coriolis_matrix_from)).
    fn coriolis_matrix(&self, q: &[f64; NQ], qd: &[f64; N]) -> [[f64; N]; N] {
        let d = self.model.torque_with_derivatives(&self.rigid(), q, qd, &[0.0; N]);
        super::coriolis_matrix_from::<N, NQ>(&d.dqd, || self.inertia(q), qd)
    }

    fn forward_derivatives(
        &self,
        q: &[f64; NQ],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> ForwardDerivatives<N> {
        let qdd = self.forward_dynamics(q, qd, tau);
        let torque = self.torque_derivatives(q, qd, &qdd);
        ForwardDerivatives::from_torque(self.inverse_inertia(q), &torque)
    }
}
