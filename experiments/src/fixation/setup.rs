//! What a fixation run is (the loop, the compensator, the target) and the pan axis it
//! turns.

use symdyn_compiler::Robot;
use symdyn_runtime::Axis;

use crate::plant::{joint_axis, nominal_pose};
use crate::{Error, require};

/// The visual-feedback compensator (§7.3, §7.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Controller {
    /// Proportional (§6.4), or for ζ = 0.7 under an axis mode (§7.4).
    Proportional,
    /// The PID of eqs. 7.12–7.14.
    Pid,
    /// Type-2 pole placement (eq. 7.23).
    Poleplace,
    /// Smith's predictor (eqs. 7.15–7.16).
    Smith,
    /// State feedback with a predictive estimator (eqs. 7.20–7.22).
    Statefeedback,
    /// LQG (eqs. 7.25–7.26).
    Lqg,
    /// Target-velocity feed-forward (eq. 7.62) over the digital axis-velocity loop.
    Feedforward,
}

/// The loop model (§6.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum LoopModel {
    /// The single-rate linear model: vision and robot on the 20 ms field.
    SingleRate,
    /// Vision every 20 ms, setpoints every 14 ms on the robot's own clock (eq. 6.32's delay).
    MultiRate,
    /// The multi-rate loop over the Unimate position loop on the stick–slip axis.
    Nonlinear,
}

/// The axis control mode under the visual loop (§7.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum AxisMode {
    /// The demand is a torque.
    Torque,
    /// The demand is a velocity.
    Velocity,
    /// The demand is a position.
    Position,
    /// A position behind an integrator.
    PositionIntegral,
}

/// The feed-forward controller's target-velocity estimator (§7.5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Filter {
    /// α–β, critically damped.
    AbCd,
    /// α–β, Benedict–Bordner.
    AbBb,
    /// α–β–γ.
    Abg,
    /// Kalman (constant velocity).
    Kalman,
}

/// The target's motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Target {
    /// The standard `M sin(4.2 t)` (eq. 7.10), `M = V / 4.2`.
    Sine,
    /// A step of `V · 0.1 s`.
    Step,
    /// Thrown across the view: out at the peak velocity, decelerating uniformly, back at
    /// minus it after [`THROW`] s.
    Parabola,
}

/// The lens gain the controllers are designed for, pixel/rad (§6.3.2's measured 708).
pub const DESIGN_KLENS: f64 = 708.0;
/// The field period, s (§6.4).
pub const TV: f64 = 0.02;
/// The robot's setpoint period of the original loop, s (§6.4).
pub const TR: f64 = 0.014;
/// The start of the RMS window, s: the initial transient is excluded (eq. 7.9).
pub const WINDOW_START: f64 = 1.0;
/// The proportional gain of §6.4 (rad/s per pixel, at the 14 ms setpoint rate).
pub const KP: f64 = 1.3e-4;
/// The parabolic throw's flight time, s.
pub const THROW: f64 = 5.0;
/// The fixating joint of the Puma: joint 6, the wrist's pan axis (§6.3.1), 1-based.
pub const PAN_JOINT: usize = 6;

/// The tracking filters' gain α for the feed-forward controller. The book's value is lost;
/// it says the velocity feed-forward lags the axis velocity by about 70 ms on the standard
/// motion, "due to lag in the velocity estimator ... and also the unit delay on position
/// data": a field (20 ms) of delay leaves 50 ms to the filter, which the α–β and Kalman
/// filters have at α ≈ 0.5 at 4.2 rad/s (their velocity transfer function
/// `(β/T) z(z − 1)/(z² + (α + β − 2) z + 1 − α)` against `jω`). The simulation then shows
/// the lag as [`feedforward_lag`](crate::fixation::feedforward_lag) measures it (row
/// `fix-feedforward-lag-ms`).
pub const FEEDFORWARD_ALPHA: f64 = 0.5;

/// One fixation run: the loop, the compensator and the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixationSetup {
    /// The compensator.
    pub controller: Controller,
    /// The loop model (the feed-forward controller runs on [`LoopModel::Nonlinear`] only).
    pub model: LoopModel,
    /// The feed-forward controller's estimator.
    pub filter: Filter,
    /// The axis control mode of §7.4, if one is chosen (proportional or pole placement, on
    /// the single-rate or non-linear model).
    pub axis: Option<AxisMode>,
    /// The tracking filter's α (the feed-forward controller only).
    pub alpha: f64,
    /// The target's motion.
    pub target: Target,
    /// Peak target velocity, rad/s.
    pub peak_velocity: f64,
    /// The camera's lens gain, pixel/rad.
    pub klens: f64,
    /// The lens gain the compensator (or the feed-forward controller's target estimate)
    /// is designed for, pixel/rad.
    pub design_klens: f64,
    /// The proportional gain, rad/s per pixel at the 14 ms setpoint rate (applied per field
    /// as `Kp·Tv/Tr`).
    pub kp: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// Exposure interval, s, ending at each field (multi-rate and non-linear feedback).
    pub exposure: f64,
    /// The robot clock's phase against the camera's comes from this (multi-rate models).
    pub seed: u64,
}

impl Default for FixationSetup {
    /// §6.4's loop: proportional control (Kp 1.3e-4) on the single-rate model, Klens 708,
    /// the standard sine at 0.5 rad/s peak ("0.5 sin 4.2t", Fig. 7.11), 5 s, a 2 ms exposure
    /// (§6.4.5), Kalman filtering at α = 0.5 for the feed-forward controller.
    fn default() -> Self {
        FixationSetup {
            controller: Controller::Proportional,
            model: LoopModel::SingleRate,
            filter: Filter::Kalman,
            axis: None,
            alpha: FEEDFORWARD_ALPHA,
            target: Target::Sine,
            peak_velocity: 0.5,
            klens: DESIGN_KLENS,
            design_klens: DESIGN_KLENS,
            kp: KP,
            duration: 5.0,
            exposure: 2e-3,
            seed: 1,
        }
    }
}

impl FixationSetup {
    /// The target bearing at `t`, rad.
    pub fn target_at(&self, t: f64) -> f64 {
        let v = self.peak_velocity;
        match self.target {
            Target::Sine => v / 4.2 * (4.2 * t).sin(),
            Target::Step => v * 0.1,
            // Thrown across the view: out at speed V, decelerating uniformly, back at −V.
            Target::Parabola => v * t * (1.0 - t / THROW),
        }
    }

    /// Its values checked: every one finite and in range, so a run's work stays bounded;
    /// an [`Error::Field`] naming the first that is not.
    pub(crate) fn check(&self) -> Result<(), Error> {
        let (klens, kp, v, e) = (self.klens, self.kp, self.peak_velocity, self.exposure);
        require(
            klens > 0.0 && klens <= 1e5,
            "klens",
            "more than 0 and at most 1e5 pixel/rad",
            klens,
        )?;
        let design = self.design_klens;
        require(
            design > 0.0 && design <= 1e5,
            "design_klens",
            "more than 0 and at most 1e5 pixel/rad",
            design,
        )?;
        require(kp.abs() <= 1.0, "kp", "at most 1 in size", kp)?;
        require(v.abs() <= 100.0, "peak_velocity", "at most 100 rad/s in size", v)?;
        require((0.0..=TV).contains(&e), "exposure", "0 to 0.02 s (a field)", e)?;
        require((0.0..=1.0).contains(&self.alpha), "alpha", "0 to 1", self.alpha)?;
        check_duration(self.duration)
    }
}

/// The shortest fixation run, s: the RMS window from [`WINDOW_START`] holds five fields.
pub const MIN_DURATION: f64 = WINDOW_START + 0.1;
/// The longest, s.
pub const MAX_DURATION: f64 = 600.0;

/// `duration` checked against [`MIN_DURATION`] and [`MAX_DURATION`].
pub(crate) fn check_duration(duration: f64) -> Result<(), Error> {
    require(
        (MIN_DURATION..=MAX_DURATION).contains(&duration),
        "duration",
        format_args!(
            "at least {MIN_DURATION} s (the RMS window starts at {WINDOW_START} s) and at most {MAX_DURATION} s"
        ),
        duration,
    )
}

/// Joint `joint` (1-based) of `robot` as the fixation loop's pan axis: its drive and the
/// inertia its motor sees at the robot's nominal pose (the Puma's qn). An error naming the
/// drive's missing fields when the model lacks them.
pub fn pan_axis(robot: &Robot, joint: usize) -> Result<Axis, Error> {
    let n = robot.dof();
    if joint == 0 || joint > n {
        return Err(Error::field("pan_joint", format!("expected 1 to {n}, found {joint}")));
    }
    joint_axis(robot, joint - 1, &nominal_pose(robot))
}
