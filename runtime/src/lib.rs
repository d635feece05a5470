//! # symdyn-runtime
//!
//! The `no_std`, allocation-free side of symdyn: what code generated for a robot links
//! into. The [`Dynamics`] trait (methods on `&self`) is implemented by the derive macro of
//! `symdyn-macros` or, for a crate written by `symdyn build`, by [`impl_dynamics!`], both on
//! zero-sized types; both also implement [`Parameterised`] (the torque as a function of the
//! base parameters), and [`WithParameters`] turns such a model with identified parameters
//! back into a [`Dynamics`] model. The models of the Puma's drive and servo system (book
//! chapter 2, §7.5.1, §8.1) build on it: [`Friction`], [`Drive`], a stick–slip [`Axis`],
//! the rigid-body [`Arm`] plant, the [`VelocityLoop`] and [`DigitalVelocityLoop`] servos and
//! the [`Quintic`] trajectory. Nothing allocates and nothing panics: bad numbers are clamped
//! or reported.
//!
//! ```
//! use symdyn_runtime::{Dynamics, Parameterised, WithParameters};
//!
//! /// A pendulum of unit mass and length, by hand: what generated code provides.
//! struct Pendulum;
//! impl Dynamics<1> for Pendulum {
//!     fn torque(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
//!         [qdd[0] + 9.81 * symdyn_runtime::__private::sin_cos(q[0]).0]
//!     }
//!     fn gravity(&self, q: &[f64; 1]) -> [f64; 1] { self.torque(q, &[0.0], &[0.0]) }
//!     fn inertia(&self, _q: &[f64; 1]) -> [[f64; 1]; 1] { [[1.0]] }
//!     fn coriolis(&self, _q: &[f64; 1], _qd: &[f64; 1]) -> [f64; 1] { [0.0] }
//!     fn jacobian0(&self, q: &[f64; 1]) -> [[f64; 1]; 6] {
//!         let (s, c) = symdyn_runtime::__private::sin_cos(q[0]);
//!         [[c], [0.0], [s], [0.0], [-1.0], [0.0]]
//!     }
//!     fn fkine(&self, q: &[f64; 1]) -> [[f64; 4]; 4] {
//!         let (s, c) = symdyn_runtime::__private::sin_cos(q[0]);
//!         [[c, 0.0, s, s], [0.0, 1.0, 0.0, 0.0], [-s, 0.0, c, -c], [0.0, 0.0, 0.0, 1.0]]
//!     }
//! }
//! assert_eq!(<Pendulum as Dynamics<1>>::DOF, 1);
//! let tau = Pendulum.inverse_dynamics(&[0.0], &[0.0], &[2.0]);
//! assert_eq!(tau, [2.0]);
//!
//! /// Its torque is linear in `[m l², m l g, viscous]`.
//! impl Parameterised<1, 3> for Pendulum {
//!     const PARAMETERS: [f64; 3] = [1.0, 9.81, 0.0];
//!     const FRICTION: [bool; 3] = [false, false, true];
//!     fn torque_with(&self, p: &[f64; 3], q: &[f64; 1], qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
//!         let y = self.regressor(q, qd, qdd);
//!         [y[0][0] * p[0] + y[0][1] * p[1] + y[0][2] * p[2]]
//!     }
//!     fn regressor(&self, q: &[f64; 1], qd: &[f64; 1], qdd: &[f64; 1]) -> [[f64; 3]; 1] {
//!         [[qdd[0], symdyn_runtime::__private::sin_cos(q[0]).0, qd[0]]]
//!     }
//! }
//! // Twice the mass, identified with viscous friction 0.5.
//! let heavy = WithParameters::new(Pendulum, [2.0, 2.0 * 9.81, 0.5]);
//! assert_eq!(heavy.inertia(&[0.3]), [[2.0]]);
//! assert_eq!(heavy.torque(&[0.0], &[1.0], &[1.0]), [2.0]); // the rigid body only
//! assert_eq!(heavy.friction_torque(&[0.0], &[1.0]), [0.5]);
//! ```
#![no_std]
#![deny(missing_docs)]

mod arm;
mod axis;
mod axis_mode;
mod compensator;
mod computed_torque;
mod drive;
mod dynamics;
mod feedforward;
mod fixation;
mod friction;
mod hybrid;
mod multirate;
mod pan_tilt;
mod parameters;
mod roots;
mod servo;
mod sim;
mod smith;
mod state_feedback;
mod tracking;
mod trajectory;
mod trig;
mod two_inertia;
mod unimate;
mod vision;

pub use arm::{Arm, ArmState, solve_spd};
pub use axis::Axis;
pub use axis_mode::{
    Actuator, AxisLinear, AxisMode, DriveAxis, LinearAxis, ModeLoop, identify, visual_plant,
};
pub use compensator::{
    Compensator, MAX_ORDER, closed_loop_poles, damping, gain_for_damping, place,
};
pub use computed_torque::ComputedTorque;
pub use drive::Drive;
pub use dynamics::Dynamics;
pub use feedforward::{Feedforward, FeedforwardLoop, FieldReport};
pub use fixation::{SingleRate, multirate_mean_delay};
pub use friction::Friction;
pub use hybrid::Hybrid;
pub use multirate::{DelayAxis, HostAxis, MultiRate, UnimateAxis};
pub use pan_tilt::{Centroid, PanTilt};
pub use parameters::{Parameterised, WithParameters};
pub use roots::{Complex, roots};
pub use servo::{
    DigitalVelocityLoop, VelocityLoop, dvl_gain_for_real_pole, dvl_poles, dvl_response,
};
pub use sim::{Block, Plant, Report, run};
pub use smith::{SMITH_DELAY, SMITH_PRIMARY_POLES, smith, smith_place};
pub use state_feedback::{
    FeedbackGain, LoopType, LqgWeights, Riccati, STABLE_TYPE2_POLES, StateSpace, ackermann,
    ackermann_estimator, kalman_predictor, lqg, lqr, observer_compensator, state_feedback,
};
pub use tracking::{Estimate, FilterKind, TargetMotion, Tracker, TrackingGains};
pub use trajectory::Quintic;
pub use two_inertia::TwoInertia;
pub use unimate::{PositionLoop, T_SERVO};
pub use vision::{Camera, Moments, Nodal, SENSOR, disc, swept_disc};

/// `x` limited to `[lo, hi]`; NaN becomes 0 (so a bad value never propagates).
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// Not public API: what generated code calls.
#[doc(hidden)]
pub mod __private {
    pub use crate::trig::sin_cos_array;

    /// `(sin x, cos x)` by [`sin_cos_array`] (what generated code computes).
    #[inline(always)]
    pub fn sin_cos(x: f64) -> (f64, f64) {
        let ([s], [c]) = sin_cos_array([x]);
        (s, c)
    }

    /// `a * b + c`. Not fused: `core` has no `mul_add` (a crate from `symdyn build`, with
    /// `std`, fuses it where the target has FMA).
    #[inline(always)]
    pub fn fma(a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }

    /// `1 / d` for a positive pivot `d`, NaN otherwise (the `LDLᵀ` of forward dynamics).
    #[inline(always)]
    pub fn recip(d: f64) -> f64 {
        if d > 0.0 { 1.0 / d } else { f64::NAN }
    }
}

/// Implements [`Dynamics`] and [`Parameterised`] for `$ty` (a zero-sized type, whose
/// methods ignore `self`) by calling the free functions of a crate written by `symdyn build`
/// (named `$krate`), so the generated crate needs no dependency on this one.
///
/// ```ignore
/// struct Puma;
/// symdyn_runtime::impl_dynamics!(Puma, puma560);
/// let g = Puma.gravity(&[0.0; 6]);
/// let identified = symdyn_runtime::WithParameters::new(Puma, puma560::PARAMETERS);
/// ```
#[macro_export]
macro_rules! impl_dynamics {
    ($ty:ty, $krate:ident) => {
        impl $crate::Dynamics<{ $krate::DOF }> for $ty {
            fn torque(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::torque(q, qd, qdd)
            }
            fn gravity(&self, q: &[f64; $krate::DOF]) -> [f64; $krate::DOF] {
                $krate::gravity(q)
            }
            fn inertia(&self, q: &[f64; $krate::DOF]) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::inertia(q)
            }
            fn coriolis(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::coriolis(q, qd)
            }
            fn jacobian0(&self, q: &[f64; $krate::DOF]) -> [[f64; $krate::DOF]; 6] {
                $krate::jacobian0(q)
            }
            fn fkine(&self, q: &[f64; $krate::DOF]) -> [[f64; 4]; 4] {
                $krate::fkine(q)
            }
            fn forward_dynamics(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                tau: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::forward_dynamics(q, qd, tau)
            }
            fn inverse_inertia(&self, q: &[f64; $krate::DOF]) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::inverse_inertia(q)
            }
            fn torque_derivatives(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> ([[f64; $krate::DOF]; $krate::DOF], [[f64; $krate::DOF]; $krate::DOF]) {
                $krate::torque_derivatives(q, qd, qdd)
            }
            fn coriolis_matrix(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
            ) -> [[f64; $krate::DOF]; $krate::DOF] {
                $krate::coriolis_matrix(q, qd)
            }
            #[allow(clippy::type_complexity)]
            fn forward_derivatives(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                tau: &[f64; $krate::DOF],
            ) -> (
                [[f64; $krate::DOF]; $krate::DOF],
                [[f64; $krate::DOF]; $krate::DOF],
                [[f64; $krate::DOF]; $krate::DOF],
            ) {
                $krate::forward_derivatives(q, qd, tau)
            }
        }
        impl $crate::Parameterised<{ $krate::DOF }, { $krate::PARAMS }> for $ty {
            const PARAMETERS: [f64; $krate::PARAMS] = $krate::PARAMETERS;
            const FRICTION: [bool; $krate::PARAMS] = $krate::PARAM_IS_FRICTION;
            fn torque_with(
                &self,
                p: &[f64; $krate::PARAMS],
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [f64; $krate::DOF] {
                $krate::torque_with(p, q, qd, qdd)
            }
            fn regressor(
                &self,
                q: &[f64; $krate::DOF],
                qd: &[f64; $krate::DOF],
                qdd: &[f64; $krate::DOF],
            ) -> [[f64; $krate::PARAMS]; $krate::DOF] {
                $krate::regressor(q, qd, qdd)
            }
        }
    };
}
