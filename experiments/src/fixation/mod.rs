//! The fixation visual loop of chapters 6–7 on a moving target, on a robot's joint drive
//! (the Puma's joint 6 by default).
//!
//! The measurement is really computed everywhere (the target rasterised on the sensor, its
//! centroid from moments). Feedback compensators (proportional, PID, pole placement, Smith,
//! state feedback, LQG) run on the single-rate model, the linear multi-rate model (vision
//! 20 ms, setpoints 14 ms, the robot clock's phase from the seed) or the non-linear one
//! (the Unimate position loop on the stick–slip pan axis); the feed-forward controller runs
//! over the 50 Hz digital axis-velocity loop; [`AxisMode`] gives the §7.4 variants;
//! [`two_axis`] fixates on pan and tilt.

mod axis_mode;
mod compensators;
mod feedback;
mod feedforward;
mod report;
mod run;
mod setup;
mod two_axis;

pub use compensators::{compensator, pid, poleplace};
pub use feedforward::feedforward_lag;
pub use report::{Report, TwoAxisReport};
pub use run::{Merits, Run, rms_pkpk};
pub use setup::{
    AxisMode, Controller, DESIGN_KLENS, FEEDFORWARD_ALPHA, Filter, FixationSetup, KP, LoopModel,
    MAX_DURATION, MIN_DURATION, PAN_JOINT, THROW, TR, TV, Target, WINDOW_START, pan_axis,
};
pub use two_axis::{TwoAxisRun, TwoAxisSetup, two_axis};

use symdyn_runtime::{Axis, Camera};

use crate::Error;

/// Runs `setup` with `pan` (from [`pan_axis`]) as the fixating axis.
pub fn fixate(pan: &Axis, setup: &FixationSetup) -> Result<Run, Error> {
    setup.check()?;
    let camera = Camera { klens: setup.klens, ..Camera::BOOK };
    if setup.controller == Controller::Feedforward {
        if setup.model != LoopModel::Nonlinear {
            return Err(Error::setup(
                "the feed-forward controller runs over the digital axis-velocity loop of the non-linear axis",
            ));
        }
        return feedforward::feedforward(pan, setup, camera);
    }
    if let Some(mode) = setup.axis {
        if !matches!(setup.controller, Controller::Proportional | Controller::Poleplace)
            || setup.model == LoopModel::MultiRate
        {
            return Err(Error::setup(
                "the §7.4 axis modes run proportional or pole-placement control on the single-rate or non-linear model",
            ));
        }
        return axis_mode::axis_mode(pan, setup, camera, mode);
    }
    feedback::feedback(pan, setup)
}
