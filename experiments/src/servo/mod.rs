//! The servo experiments of chapters 2, 7 and 8: a joint's analog velocity loop, current
//! mode, the Unimate position loop, the 50 Hz digital axis-velocity loop, computed torque
//! on the whole arm and hybrid visual control of joint 1; and operational-space control of
//! a frame.

mod computed_torque;
mod digital;
mod frequency;
mod hybrid;
mod operational_space;
mod position;
mod request;
mod velocity;

pub use computed_torque::{
    ComputedTorqueSetup, Joints, Tracking, computed_torque, puma_swing, track,
};
pub(crate) use digital::frequency_at;
pub use digital::{
    DigitalFrequencySetup, DigitalStepSetup, digital_velocity_frequency, digital_velocity_step,
    dvl_gain,
};
pub use hybrid::{HybridRun, HybridSetup, hybrid, hybrid_gains, hybrid_spectral_radius};
pub use operational_space::{
    OperationalSpaceSetup, TaskTracking, operational_space, puma_reach, reach,
};
pub use position::{
    PositionFrequencySetup, UnimateMove, UnimateMoveSetup, position_frequency, position_move,
    unimate_move,
};
pub use request::{Loop, Request, Response, run, targets};
pub use velocity::{
    CurrentStepSetup, VelocityFrequencySetup, VelocityStepSetup, current_step, step_response,
    velocity_frequency, velocity_step,
};

use crate::Error;

/// The longest simulated time a servo experiment runs, s: its runs are seconds of servo
/// time, and every loop steps at 10–100 µs.
pub const MAX_DURATION: f64 = 60.0;
/// The shortest, s: a few of the slowest loop's (20 ms) periods.
pub const MIN_DURATION: f64 = 0.05;

/// `duration` checked against [`MIN_DURATION`] and [`MAX_DURATION`].
pub(crate) fn check_duration(duration: f64) -> Result<(), Error> {
    let ok = (MIN_DURATION..=MAX_DURATION).contains(&duration);
    crate::require(ok, "duration", format_args!("{MIN_DURATION} to {MAX_DURATION} s"), duration)
}

/// `value` checked finite and at most 1000 in size (and, if `positive`, above zero).
pub(crate) fn check_amplitude(what: &'static str, value: f64, positive: bool) -> Result<(), Error> {
    let above = if positive { ", above 0" } else { "" };
    let ok = value.abs() <= 1e3 && (!positive || value > 0.0);
    crate::require(ok, what, format_args!("a finite value of at most 1000 in size{above}"), value)
}
