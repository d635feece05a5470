//! Two-axis fixation (§7.5.3, Figs. 7.35–7.39): the feed-forward controller on pan and
//! tilt, the wrist coupling corrected.

use symdyn_compiler::Robot;
use symdyn_runtime::{Axis, Camera, DigitalVelocityLoop, Feedforward, PanTilt, Tracker};

use super::feedforward::filter_kind;
use super::run::{field_error, rms_pkpk};
use super::setup::{
    DESIGN_KLENS, FEEDFORWARD_ALPHA, Filter, FixationSetup, PAN_JOINT, THROW, TV, Target,
    WINDOW_START, pan_axis,
};
use crate::Error;

/// A two-axis run: the target's motion and the estimator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoAxisSetup {
    /// The pan joint, 1-based (default 6, the Puma's); the tilt joint is the one before it.
    pub pan_joint: usize,
    /// The target-velocity estimator of both axes.
    pub filter: Filter,
    /// The motion: the sine is a turntable seen from 30° above (tilt amplitude half the
    /// pan's), the parabola a ball thrown across (constant velocity in pan, constant
    /// acceleration in tilt), the step one in both (tilt half the pan's).
    pub target: Target,
    /// Peak target velocity in pan, rad/s.
    pub peak_velocity: f64,
    /// The camera's lens gain, pixel/rad (the controllers stay designed for 708).
    pub klens: f64,
    /// Simulated time, s.
    pub duration: f64,
}

impl Default for TwoAxisSetup {
    fn default() -> Self {
        TwoAxisSetup {
            pan_joint: PAN_JOINT,
            filter: Filter::Kalman,
            target: Target::Sine,
            peak_velocity: 0.5,
            klens: DESIGN_KLENS,
            duration: 5.0,
        }
    }
}

/// What a two-axis run did.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoAxisRun {
    /// Per field: t, target pan, target tilt, camera pan, camera tilt (rad), error x, error
    /// y (pixel; NaN where the target was out of view).
    pub rows: Vec<[f64; 7]>,
    /// RMS radial pixel error over the window from [`WINDOW_START`].
    pub rms_px: f64,
    /// RMS and peak-to-peak of the pan (x) error.
    pub pan_px: (f64, f64),
    /// RMS and peak-to-peak of the tilt (y) error.
    pub tilt_px: (f64, f64),
    /// Fields of the window where the target was out of view.
    pub lost_fields: usize,
    /// The wrist coupling `G[pan][tilt]` corrected for (the Puma's G65, eq. 2.38).
    pub coupling: f64,
}

/// Pan and tilt of `robot` (joints `pan_joint` and the one before, at the nominal pose)
/// under the feed-forward controller. An error if either drive is incomplete or there is no
/// joint before the pan joint.
pub fn two_axis(robot: &Robot, setup: &TwoAxisSetup) -> Result<TwoAxisRun, Error> {
    FixationSetup {
        target: setup.target,
        peak_velocity: setup.peak_velocity,
        klens: setup.klens,
        duration: setup.duration,
        ..FixationSetup::default()
    }
    .check()?;
    if setup.pan_joint < 2 {
        return Err(Error::setup(format!(
            "two-axis fixation tilts on the joint before the pan joint: pan joint {} has none",
            setup.pan_joint
        )));
    }
    let pan: Axis = pan_axis(robot, setup.pan_joint)?;
    let tilt: Axis = pan_axis(robot, setup.pan_joint - 1)?;
    let (p, t) = (setup.pan_joint - 1, setup.pan_joint - 2);
    let coupling = robot.gear_matrix()[(p, t)];
    let kind = filter_kind(setup.filter);
    let camera = Camera { klens: setup.klens, ..Camera::BOOK };
    let dvl = |a: &Axis| {
        DigitalVelocityLoop::new(TV, crate::servo::dvl_gain(&a.drive, a.inertia, TV), 0.85)
    };
    let ff = || Feedforward::book(Tracker::new(kind, TV, FEEDFORWARD_ALPHA), DESIGN_KLENS);
    let mut wrist =
        PanTilt::new(camera, (ff(), ff()), [dvl(&tilt), dvl(&pan)], [tilt, pan], coupling);
    let (v, d) = (setup.peak_velocity, setup.duration);
    let target = |t: f64| match setup.target {
        Target::Sine => (v / 4.2 * (4.2 * t).sin(), 0.5 * v / 4.2 * (4.2 * t).cos()),
        Target::Step => (v * 0.1, 0.5 * v * 0.1),
        Target::Parabola => {
            (0.2 * v * (t - 0.5 * THROW), v * t * (1.0 - t / THROW) - v * THROW / 8.0)
        }
    };
    let fields = (d / TV).round() as usize;
    let mut rows: Vec<[f64; 7]> = Vec::with_capacity(fields);
    for k in 0..fields {
        let t = k as f64 * TV;
        let (tp, tt) = target(t);
        let (cp, ct) = wrist.bearing();
        let (ex, ey) = wrist.field((tp, tt)).unwrap_or((f64::NAN, f64::NAN));
        rows.push([t, tp, tt, cp, ct, ex, ey]);
    }
    // The window's (x, y) errors; where the target was lost, an unbounded sensor's (the
    // previous field's bearing errors through the lens gain, as for one axis).
    let mut lost = 0;
    let window: Vec<(f64, f64)> = rows
        .windows(2)
        .filter(|w| w[1][0] >= WINDOW_START)
        .map(|w| {
            // Both coordinates are lost together: count the field once.
            let x = field_error(w[1][5], w[0][1] - w[0][3], setup.klens, &mut lost);
            (x, field_error(w[1][6], w[0][2] - w[0][4], setup.klens, &mut 0))
        })
        .collect();
    let radial: Vec<f64> = window.iter().map(|e| e.0.hypot(e.1)).collect();
    let pan_e: Vec<f64> = window.iter().map(|e| e.0).collect();
    let tilt_e: Vec<f64> = window.iter().map(|e| e.1).collect();
    Ok(TwoAxisRun {
        rms_px: rms_pkpk(&radial).0,
        pan_px: rms_pkpk(&pan_e),
        tilt_px: rms_pkpk(&tilt_e),
        lost_fields: lost,
        coupling,
        rows,
    })
}
