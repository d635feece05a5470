//! The book's visual loops and their design (chapters 6–8): the camera, the single- and
//! multi-rate fixation loops, every compensator of chapter 7 (pole placement, Smith's
//! predictor, state feedback, LQG), the tracking filters and feed-forward, pan/tilt, the
//! axis modes, and hybrid visual control of a major axis. Built on the servos and the
//! plant, which do not depend on it.

mod axis_mode;
mod camera;
mod compensator;
mod feedforward;
mod fixation;
mod hybrid;
mod multirate;
mod pan_tilt;
mod smith;
mod state_feedback;
mod tracking;

pub use axis_mode::{
    Actuator, AxisLinear, AxisMode, DriveAxis, LinearAxis, ModeLoop, identify, visual_plant,
};
pub use camera::{Camera, Moments, Nodal, SENSOR, disc, swept_disc};
pub use compensator::{
    Compensator, MAX_ORDER, closed_loop_poles, damping, gain_for_damping, place,
};
pub use feedforward::{Feedforward, FeedforwardLoop, FieldReport};
pub use fixation::{SingleRate, multirate_mean_delay};
pub use hybrid::Hybrid;
pub use multirate::{DelayAxis, HostAxis, MultiRate, UnimateAxis};
pub use pan_tilt::{Centroid, PanTilt};
pub use smith::{SMITH_DELAY, SMITH_PRIMARY_POLES, smith, smith_place};
pub use state_feedback::{
    FeedbackGain, LoopType, LqgWeights, Riccati, STABLE_TYPE2_POLES, StateSpace, ackermann,
    ackermann_estimator, kalman_predictor, lqg, lqr, observer_compensator, state_feedback,
};
pub use tracking::{Estimate, FilterKind, TargetMotion, Tracker, TrackingGains};
