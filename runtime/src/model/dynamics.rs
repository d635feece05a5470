//! [`Dynamics`]: the rigid-body model of a robot with `N` velocity coordinates (and `NQ`
//! configuration coordinates, `N` on a fixed base), as generated code provides it.

use crate::linalg::{inverse_spd, solve_spd};

/// The rigid-body dynamics of a robot with `N` velocity coordinates: `N` joints on a fixed
/// base, or on a floating base (Pinocchio's free-flyer) its six and the joints', with `q`
/// of `NQ = N + 1` coordinates (`[x, y, z, qx, qy, qz, qw, joints…]`; see
/// [`configuration`](crate::configuration)). Units are SI; joint coordinates in radians or
/// metres.
///
/// Two functions are required: [`torque`](Dynamics::torque) (the inverse dynamics) and
/// [`inertia`](Dynamics::inertia). Everything else is provided from them *exactly* — the
/// provided functions differ from a generated model's own only in cost and in rounding,
/// never in what they compute — so a wrapper that forgets to forward one gets slower, not
/// approximate. Generated models override them with their own straight-line code:
///
/// | function | provided as |
/// |---|---|
/// | `bias` | `torque(q, qd, 0)` |
/// | `gravity` | `torque(q, 0, 0)` |
/// | `coriolis` | `bias − gravity` |
/// | `forward_dynamics` | Cholesky of `inertia`, right-hand side `tau − bias` |
/// | `inverse_inertia` | Cholesky of `inertia`, one unit vector per column |
///
/// Kinematics are [`Kinematics`](crate::Kinematics); the derivative family, which has no
/// exact default, is [`Derivatives`](crate::Derivatives).
///
/// Every function takes `&self`, so a model whose parameters are known only at run time
/// (identified ones, through [`WithParameters`](crate::WithParameters)) implements it as well
/// as a fixed one. The models `symdyn build` writes ([`impl_dynamics!`](crate::impl_dynamics))
/// and the derive provide are zero-sized types whose methods ignore `self` and call
/// straight-line code: passing `&self` costs them nothing.
pub trait Dynamics<const N: usize, const NQ: usize = N> {
    /// Number of velocity coordinates (joints on a fixed base).
    const DOF: usize = N;

    /// Joint torques `M(q) qdd + C(q, qd) qd + G(q)`, motor armature included, no friction.
    fn torque(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];

    /// The joint-space inertia matrix `M(q)` (symmetric, armature included).
    fn inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N];

    /// The bias torques `C(q, qd) qd + G(q)`: the torque at zero acceleration (Pinocchio's
    /// `nonLinearEffects`). Provided as `torque(q, qd, 0)`.
    fn bias(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        self.torque(q, qd, &[0.0; N])
    }

    /// Gravity torques `G(q)`. Provided as `torque(q, 0, 0)`.
    fn gravity(&self, q: &[f64; NQ]) -> [f64; N] {
        self.torque(q, &[0.0; N], &[0.0; N])
    }

    /// Coriolis and centripetal torques `C(q, qd) qd`. Provided as `bias − gravity`.
    fn coriolis(&self, q: &[f64; NQ], qd: &[f64; N]) -> [f64; N] {
        let b = self.bias(q, qd);
        let g = self.gravity(q);
        core::array::from_fn(|i| b[i] - g[i])
    }

    /// Forward dynamics `qdd = M(q)⁻¹ (tau − C(q, qd) qd − G(q))` (NaN if `M` is not
    /// positive definite). Provided by Cholesky of `inertia` with `bias`; generated models
    /// override it with their unrolled `LDLᵀ`.
    fn forward_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], tau: &[f64; N]) -> [f64; N] {
        let m = self.inertia(q);
        let h = self.bias(q, qd);
        let b: [f64; N] = core::array::from_fn(|i| tau[i] - h[i]);
        solve_spd(&m, &b).unwrap_or([f64::NAN; N])
    }

    /// `M(q)⁻¹` (NaN if `M` is not positive definite). Provided by Cholesky of `inertia`,
    /// one unit vector per column; generated models override it.
    fn inverse_inertia(&self, q: &[f64; NQ]) -> [[f64; N]; N] {
        inverse_spd(&self.inertia(q))
    }

    /// `torque` under the name controllers use: the inverse dynamics.
    fn inverse_dynamics(&self, q: &[f64; NQ], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.torque(q, qd, qdd)
    }

    /// `M(q) v`: the inertia matrix applied to a vector, without forming more than `M`.
    fn inertia_times(&self, q: &[f64; NQ], v: &[f64; N]) -> [f64; N] {
        crate::linalg::mat_vec(&self.inertia(q), v)
    }

    /// The reference configuration ([`configuration::neutral`](crate::configuration::neutral)).
    fn neutral(&self) -> [f64; NQ] {
        crate::configuration::neutral::<NQ, N>()
    }

    /// `q` moved along the velocity `v` for `dt`
    /// ([`configuration::integrate`](crate::configuration::integrate)).
    fn integrate(&self, q: &[f64; NQ], v: &[f64; N], dt: f64) -> [f64; NQ] {
        crate::configuration::integrate(q, v, dt)
    }

    /// The velocity that takes `q0` to `q1` in unit time
    /// ([`configuration::difference`](crate::configuration::difference)).
    fn difference(&self, q0: &[f64; NQ], q1: &[f64; NQ]) -> [f64; N] {
        crate::configuration::difference(q0, q1)
    }

    /// The kinetic energy `½ qdᵀ M(q) qd`.
    fn kinetic_energy(&self, q: &[f64; NQ], qd: &[f64; N]) -> f64 {
        0.5 * crate::linalg::dot(&self.inertia_times(q, qd), qd)
    }
}
