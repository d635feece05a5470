//! # symdyn-runtime
//!
//! The `no_std`, allocation-free side of symdyn: what code generated for a robot links
//! into. Two layers:
//!
//! - **The contract** generated code and user code share: [`Dynamics`] (required `torque`
//!   and `inertia`; `bias`, `gravity`, `coriolis`, forward dynamics provided from them
//!   exactly), [`Kinematics`], the [`Derivatives`] family (no defaults:
//!   [`FiniteDifferences`] is an explicit choice of an approximation), [`Parameterised`]
//!   (the torque as a function of the base parameters) and [`WithParameters`] (such a model
//!   with identified parameters, exact derivatives included), implemented by the derive
//!   macro of `symdyn-macros` or, for a crate written by `symdyn build`, by
//!   [`impl_dynamics!`], both on zero-sized types; the sine–cosine kernel; and one small
//!   numerics module ([`solve_spd`], [`Complex`], [`roots`], [`clamp`]).
//! - **The book's parts**, built on it: the plant ([`Friction`] — also what a model file's
//!   `friction:` is —, [`Drive`], a stick–slip [`Axis`], the rigid-body [`Arm`]), the servos
//!   ([`VelocityLoop`], [`DigitalVelocityLoop`], [`PositionLoop`], [`ComputedTorque`],
//!   [`Quintic`]), the visual loops and their design ([`Camera`], [`SingleRate`],
//!   [`MultiRate`], [`Compensator`], …) and the multi-rate simulator ([`run`]).
//!
//! Nothing allocates and nothing panics: bad numbers are clamped or reported.
//!
//! ```
//! use symdyn_runtime::{Derivatives, Dynamics, Parameterised, TorqueDerivatives, WithParameters};
//! use symdyn_runtime::__private::sin_cos;
//!
//! /// A pendulum of unit mass and length, by hand: what generated code provides.
//! struct Pendulum;
//! impl Dynamics<1> for Pendulum {
//!     fn torque(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
//!         [qdd[0] + 9.81 * sin_cos(q[0]).0]
//!     }
//!     fn inertia(&self, _q: &[f64; 1]) -> [[f64; 1]; 1] { [[1.0]] }
//! }
//! assert_eq!(<Pendulum as Dynamics<1>>::DOF, 1);
//! assert_eq!(Pendulum.inverse_dynamics(&[0.0], &[0.0], &[2.0]), [2.0]);
//! assert_eq!(Pendulum.forward_dynamics(&[0.0], &[0.0], &[2.0]), [2.0]); // provided, exact
//!
//! /// Its torque is linear in `[m l², m l g, viscous]`.
//! impl Parameterised<1, 3> for Pendulum {
//!     const BASE_VALUES: [f64; 3] = [1.0, 9.81, 0.0];
//!     const BASE_IS_FRICTION: [bool; 3] = [false, false, true];
//!     fn torque_with(&self, p: &[f64; 3], q: &[f64; 1], qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
//!         let y = self.regressor(q, qd, qdd);
//!         [y[0][0] * p[0] + y[0][1] * p[1] + y[0][2] * p[2]]
//!     }
//!     fn torque_with_derivatives(
//!         &self, p: &[f64; 3], q: &[f64; 1], _qd: &[f64; 1], _qdd: &[f64; 1],
//!     ) -> TorqueDerivatives<1> {
//!         TorqueDerivatives { dq: [[p[1] * sin_cos(q[0]).1]], dqd: [[0.0]] }
//!     }
//!     fn regressor(&self, q: &[f64; 1], qd: &[f64; 1], qdd: &[f64; 1]) -> [[f64; 3]; 1] {
//!         [[qdd[0], sin_cos(q[0]).0, qd[0]]]
//!     }
//! }
//! // Twice the mass, identified with viscous friction 0.5.
//! let heavy = WithParameters::new(Pendulum, [2.0, 2.0 * 9.81, 0.5]);
//! assert_eq!(heavy.inertia(&[0.3]), [[2.0]]);
//! assert_eq!(heavy.torque(&[0.0], &[1.0], &[1.0]), [2.0]); // the rigid body only
//! assert_eq!(heavy.friction_torque(&[0.0], &[1.0]), [0.5]);
//! assert_eq!(heavy.torque_derivatives(&[0.0], &[1.0], &[0.0]).dq, [[2.0 * 9.81]]); // exact
//! ```
#![no_std]
#![deny(missing_docs)]

// The contract generated and user code share.
mod linalg;
mod model;
mod trig;

// The book's parts, built on the contract: plant ← servo ← vision, and the simulator.
mod plant;
mod servo;
mod sim;
mod vision;

pub use linalg::{Complex, clamp, roots, solve_spd};
pub use model::{
    Derivatives, Dynamics, FiniteDifferences, ForwardDerivatives, Frames, Kinematics,
    Parameterised, ReferenceFrame, TorqueDerivatives, WithParameters, configuration,
    coriolis_matrix_from,
};
pub use plant::{Arm, ArmState, Axis, Directional, Drive, Friction, TwoInertia};
pub use servo::{
    ComputedTorque, DigitalVelocityLoop, OperationalSpace, PositionLoop, Quintic, T_SERVO,
    VelocityLoop, dvl_gain_for_real_pole, dvl_poles, dvl_response,
};
pub use sim::{Block, Plant, Report, run};
pub use vision::{
    Actuator, AxisLinear, AxisMode, Camera, Centroid, Compensator, DelayAxis, DriveAxis, Estimate,
    FeedbackGain, Feedforward, FeedforwardLoop, FieldReport, FilterKind, HostAxis, Hybrid,
    LinearAxis, LoopType, LqgWeights, MAX_ORDER, ModeLoop, Moments, MultiRate, Nodal, PanTilt,
    Riccati, SENSOR, SMITH_DELAY, SMITH_PRIMARY_POLES, STABLE_TYPE2_POLES, SingleRate, StateSpace,
    TargetMotion, Tracker, TrackingGains, UnimateAxis, ackermann, ackermann_estimator,
    closed_loop_poles, damping, disc, gain_for_damping, identify, kalman_predictor, lqg, lqr,
    multirate_mean_delay, observer_compensator, place, smith, smith_place, state_feedback,
    swept_disc, visual_plant,
};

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

    /// `1 / d` for a positive pivot `d`, NaN otherwise (the `LDLᵀ` of forward dynamics):
    /// branch-free, as a generated crate's `recip`.
    #[inline(always)]
    pub fn recip(d: f64) -> f64 {
        core::hint::select_unpredictable(d > 0.0, 1.0 / d, f64::NAN)
    }
}
