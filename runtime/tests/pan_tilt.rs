//! Two-axis fixation on pan and tilt (§6.3.1, §7.5.3): the wrist coupling correction and
//! the thrown ball.

use symdyn_runtime::{Axis, Camera, Drive, Feedforward, FilterKind, PanTilt, Tracker};

mod common;
use common::{J6_VISCOUS, dvl, j6_drive};

fn wrist(kind: FilterKind) -> PanTilt {
    let d6 = j6_drive(J6_VISCOUS);
    // Joint 5's gear on joint 6's motor.
    let d5 = Drive { gear: 71.923, ..d6 };
    let j = 4e-5;
    let camera = Camera { target_radius: 15.0, ..Camera::BOOK };
    let ff = || Feedforward::book(Tracker::book(kind, 0.02), camera.klens);
    PanTilt::new(
        camera,
        (ff(), ff()),
        [dvl(&d5, j), dvl(&d6, j)],
        [Axis::new(j, d5), Axis::new(j, d6)],
        -0.1805 * 76.686,
    )
}

#[test]
fn tilting_alone_leaves_pan_still_only_when_the_coupling_is_corrected() {
    // A target moving in tilt only: joint 5 swings; motor 6 must follow it by G65 θ5 or
    // the pan axis turns (eq. 2.38).
    let run = |correct: bool| {
        let mut w = wrist(FilterKind::Kalman);
        w.correct_coupling = correct;
        let mut worst_pan = 0.0f64;
        for k in 0..200 {
            let t = k as f64 * 0.02;
            if let Some((x, _)) = w.field((0.0, 0.1 * (4.2 * t).sin()))
                && t > 1.0
            {
                worst_pan = worst_pan.max(x.abs());
            }
        }
        (worst_pan, w.joints())
    };
    let (corrected, _) = run(true);
    let (uncorrected, _) = run(false);
    assert!(corrected < 1.5, "corrected: pan error {corrected} px");
    assert!(uncorrected > 3.0 * corrected.max(0.5), "uncorrected: {uncorrected} px");
}

#[test]
fn a_thrown_ball_is_tracked_with_the_constant_acceleration_filter() {
    // Constant velocity across (pan), constant acceleration up and down (tilt): the
    // constant-acceleration Kalman filter's tilt-velocity estimate has no steady lag; the
    // constant-velocity one lags by a·T(α/β − ½) (the book's "approximately constant" error).
    let throw = |t: f64| (-0.1 + 0.1 * t, 0.5 * t * (1.0 - t / 2.0) - 0.05);
    let tilt_rate = |t: f64| 0.5 - 0.5 * t;
    let lag = |kind| {
        let mut w = wrist(kind);
        let (mut sum, mut n, mut worst_px) = (0.0, 0.0, 0.0f64);
        for k in 0..100 {
            let t = k as f64 * 0.02;
            if let Some((x, y)) = w.field(throw(t))
                && t > 1.0
            {
                // The estimate is of the bearing exposed a field ago.
                sum += w.tilt.target_velocity() - tilt_rate(t - 0.02);
                n += 1.0;
                worst_px = worst_px.max(x.hypot(y));
            }
        }
        (sum / n, worst_px)
    };
    let (ca, ca_px) = lag(FilterKind::KalmanAcceleration);
    let (cv, cv_px) = lag(FilterKind::Kalman);
    assert!(ca.abs() < 0.01, "constant acceleration: mean velocity error {ca} rad/s");
    assert!(cv.abs() > 3.0 * ca.abs(), "constant velocity lags: {cv} vs {ca} rad/s");
    // Both keep the ball in view and near the centre.
    assert!(ca_px < 20.0 && cv_px < 20.0, "{ca_px} {cv_px}");
}
