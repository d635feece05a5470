//! The multi-rate fixation loop (§6.4): the clocks' timing worked out by hand, the
//! synchronous case against its difference equation, and the non-linear axis against the
//! linear model for small motions.

use symdyn_runtime::{Camera, Compensator, DelayAxis, HostAxis, MultiRate};

mod common;
use common::j6_drive;

const DT: f64 = 1e-4;

/// Seconds from a target step at the first field to the camera's first motion.
fn latency(phase: f64) -> f64 {
    let c = Compensator::proportional(1e-4);
    let mut lp = MultiRate::new(Camera::BOOK, c, DelayAxis::new(0.014), (0.02, phase), DT);
    while !lp.field_due() {
        lp.step(0.0);
    }
    let start = lp.time();
    while lp.axis.angle() == 0.0 && lp.time() < start + 1.0 {
        lp.step(0.01);
    }
    lp.time() - DT - start
}

#[test]
fn the_latency_is_a_field_the_wait_for_a_setpoint_and_two_setpoint_periods() {
    // Exposure at the field, the centroid a field (20 ms) later; the robot reads it at its
    // next tick (ticks at 0, 14, 28, … ms), integrates it at the following tick (eq. 6.31)
    // and the position-controlled axis reaches that setpoint one tick later (eq. 6.32).
    for (phase_ms, wait_ms) in [(3.0, 5.0), (7.9, 0.1), (0.5, 7.5), (13.0, 9.0)] {
        // Field at p, result at p + 20; next tick at or after it.
        let want = 20.0 + wait_ms + 14.0 + 14.0;
        let got = latency(phase_ms * 1e-3) * 1e3;
        assert!((got - want).abs() < 0.15, "phase {phase_ms} ms: {got} vs {want} ms");
    }
}

#[test]
fn with_both_clocks_at_20_ms_the_loop_is_its_difference_equation() {
    // Vision just after the robot's tick: the demand computed at field k is integrated at
    // the tick of field k + 2 and reached at field k + 3, so on an ideal measurement
    // xr[k+1] = xr[k] + u[k−2], u = g·Klens·(xt − xr) one field late.
    let g = 0.08 / 708.0;
    let camera = Camera { target_radius: 40.0, ..Camera::BOOK };
    let mut lp =
        MultiRate::new(camera, Compensator::proportional(g), DelayAxis::new(0.02), (0.02, DT), DT);
    // An instantaneous exposure: the test's target only changes at field instants.
    lp.exposure = 0.0;
    let xt = |k: usize| 0.05 * (4.2 * 0.02 * k as f64).sin();
    let (mut xr, mut u) = (vec![0.0f64; 1], vec![0.0f64; 0]);
    let mut worst = 0.0f64;
    let mut k = 0;
    let mut exposed = Vec::new();
    while k < 250 {
        let field = lp.field_due();
        // The sample time of field k is k·20 ms + DT.
        lp.step(xt(k));
        if field {
            // The ideal loop: the error exposed at field k − 1 is reported at k.
            exposed.push(708.0 * (xt(k) - xr[k]));
            let reported = if k >= 1 { exposed[k - 1] } else { 0.0 };
            u.push(g * reported);
            let next = xr[k] + if k >= 2 { u[k - 2] } else { 0.0 };
            xr.push(next);
            worst = worst.max((lp.axis.angle() - xr[k]).abs());
            k += 1;
        }
    }
    assert!(worst * 708.0 < 0.5, "within half a pixel: {} px", worst * 708.0);
}

#[test]
fn the_unimate_axis_follows_the_linear_model_for_small_slow_motions() {
    use symdyn_runtime::{Axis, Friction, PositionLoop, UnimateAxis};
    // Joint 6's drive without friction, so only the servo dynamics differ from the pure
    // delay.
    let d = j6_drive(Friction::NONE);
    let axis = UnimateAxis::new(Axis::new(40e-6, d), PositionLoop::new(16, true));
    let c = Compensator::proportional(0.08 / 708.0);
    let camera = Camera { target_radius: 40.0, ..Camera::BOOK };
    let mut fine = MultiRate::new(camera, c, axis, (0.02, 0.003), 1e-5);
    let mut linear =
        MultiRate::new(camera, c, DelayAxis::new(fine.axis.period()), (0.02, 0.003), 1e-5);
    let mut worst = 0.0f64;
    for s in 0..300_000 {
        let t = s as f64 * 1e-5;
        let xt = 0.02 * (2.0 * t).sin();
        fine.step(xt);
        linear.step(xt);
        worst = worst.max((fine.axis.angle() - linear.axis.angle()).abs());
    }
    assert!(worst * 708.0 < 3.0, "within 3 pixels: {} px", worst * 708.0);
    assert!(worst > 0.0);
}

#[test]
fn a_long_exposure_smears_the_target_and_its_centroid_lags() {
    use symdyn_runtime::swept_disc;
    // Fig. 6.29: the camera turning at 1.5 rad/s during a 20 ms exposure smears a target of
    // radius r over L = 1.5 · 0.02 · 708 = 21.2 pixels: area πr² + 2rL (a capsule), the
    // centroid at the middle of the sweep.
    let (r, l) = (10.0, 1.5 * 0.02 * 708.0);
    let m = swept_disc((200.0, 256.3), (200.0 + l, 256.3), r);
    let want = std::f64::consts::PI * r * r + 2.0 * r * l;
    assert!((m.m00 - want).abs() < 0.03 * want, "area {} vs {want}", m.m00);
    let (x, _) = m.centroid().unwrap();
    assert!((x - (200.0 + l / 2.0)).abs() < 0.2, "centroid {x}");
    // In the loop: a step response with a 20 ms exposure overshoots more than with 2 ms
    // (the lagging centroid adds latency, Fig. 6.30).
    let overshoot = |exposure: f64| {
        let c = Compensator::proportional(1.3e-4 * 0.02 / 0.014);
        let mut lp = MultiRate::new(Camera::BOOK, c, DelayAxis::new(0.014), (0.02, 0.003), DT);
        lp.exposure = exposure;
        let mut peak = 0.0f64;
        for _ in 0..(2.0 / DT) as usize {
            lp.step(0.1);
            peak = peak.max(lp.axis.angle());
        }
        peak / 0.1 - 1.0
    };
    let (short, long) = (overshoot(0.002), overshoot(0.02));
    assert!(long > short, "overshoot {short} (2 ms) vs {long} (20 ms)");
}
