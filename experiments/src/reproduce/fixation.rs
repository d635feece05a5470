//! The fixation loop (chapters 6–7): the single-rate model, the nodal point, the
//! multi-rate delay, the compensators, feed-forward and Table 7.1, on the model's joint 6.

use symdyn_runtime::multirate_mean_delay;

use super::{Context, Table};
use crate::fixation::{Controller, FixationSetup, LoopModel, fixate, rms_pkpk};
use crate::{Error, num};

pub(super) fn rows(c: &Context, t: &mut Table) -> Result<(), Error> {
    let robot = c.robot;
    // The fixation loop's single-rate model (§6.4, eqs. 6.39–6.45), simulated on the
    // rasterised centroid measurement: Kp = 1.3e-4, Klens = 708, Tv/Tr = 20/14 ms.
    let camera = symdyn_runtime::Camera::BOOK;
    let lp = symdyn_runtime::SingleRate::new(camera, 1.3e-4 * 0.02 / 0.014);
    t.row(
        "fix-p-dominant-pole-hz",
        1.9,
        lp.dominant_pole_hz(),
        "Hz",
        "§6.4, Fig. 6.27",
        format!("largest root of z³ − z² + K, K = Kp·Klens·Tv/Tr = {}", num(lp.gain())),
    );
    t.row(
        "fix-p-latency-ms",
        60.0,
        lp.latency_fields().map_or(f64::NAN, |k| k as f64 * 20.0),
        "ms",
        "§6.4, Fig. 6.20",
        "fields from a target step to the first camera motion in the simulated loop: the centroid a field late and the robot's one-step integration delay (the book measured 58 ms)".into(),
    );

    // The nodal point (§6.3.2, eqs. 6.17–6.21): the measured lens gain for rotational
    // fixation from the rasterised centroid's slope over ±10 mrad of camera rotation.
    let nodal = symdyn_runtime::Camera {
        nodal: Some(symdyn_runtime::Nodal::BOOK),
        target_radius: 12.0,
        ..camera
    };
    let slope: Vec<f64> = (0..40)
        .filter_map(|k| {
            let off = k as f64 * 2.5e-4; // sub-pixel phases, averaged
            let (a, _) = nodal.measure(0.01 + off, 0.0)?;
            let (b, _) = nodal.measure(-0.01 + off, 0.0)?;
            Some((a - b) / 0.02)
        })
        .collect();
    t.row(
        "fix-nodal-klens",
        724.0,
        slope.iter().sum::<f64>() / slope.len().max(1) as f64,
        "pixel/rad",
        "§6.3.2, eqs. 6.17–6.21",
        format!(
            "centroid shift per radian of camera rotation, measured on the rasterised target through the lens geometry: αx f = 634 with the nodal point r = 86 mm in front of the rotation axis and the target l = 610 mm beyond it (the small-angle eq. 6.21, αx f (l + r)/l = {}); the book measured 724 and inferred r from it",
            num(symdyn_runtime::Nodal::BOOK.klens())
        ),
    );

    // The multi-rate sampler delay (§6.4, eqs. 6.35–6.38): vision 20 ms, setpoints 14 ms.
    let phases: Vec<f64> =
        (0..1400).map(|k| multirate_mean_delay(0.020, 0.014, k as f64 * 1e-5)).collect();
    let overall = phases.iter().sum::<f64>() / phases.len() as f64;
    let (lo, hi) =
        phases.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| (a.min(d), b.max(d)));
    t.row(
        "fix-multirate-mean-delay21-ms",
        7.0,
        overall * 1e3,
        "ms",
        "§6.4, eqs. 6.35–6.38, Figs. 6.24–6.25",
        format!(
            "mean wait from a vision result to the next robot setpoint over the 140 ms pattern, averaged over the clocks' relative phase; per phase between {} and {} ms (the book: 6 to 8)",
            num(lo * 1e3),
            num(hi * 1e3)
        ),
    );

    // The compensators of §7.3 on the standard motion of Figs. 7.5 and 7.9 (M = 0.2 rad at
    // 4.2 rad/s), simulated on the rasterised centroid.
    // Joint 6 of this model is the fixating axis.
    let pan = crate::joint_axis(robot, 5, &crate::QN)?;
    let standard = |controller, model| FixationSetup {
        controller,
        model,
        peak_velocity: 0.84,
        ..FixationSetup::default()
    };
    if let Ok(run) = fixate(&pan, &standard(Controller::Pid, LoopModel::SingleRate)) {
        let pid =
            crate::fixation::compensator(&standard(Controller::Pid, LoopModel::SingleRate), camera);
        let mut lp = symdyn_runtime::SingleRate::new(camera, 0.0);
        lp.compensator = pid?;
        let pair = lp.dominant_pole();
        t.row(
            "fix-pid-pkpk-px",
            90.0,
            rms_pkpk(&run.errors((1.0, 5.0), 708.0).0).1,
            "pixel",
            "§7.3, eqs. 7.12–7.14, Fig. 7.5",
            format!(
                "peak-to-peak image error from 1 s to 5 s of 0.2 sin(4.2 t), single-rate model; zeros at 0.3 and 0.9 as printed, the gain (lost) set for the dominant pair at real part 0.85: {} ± {}j",
                num(pair.re),
                num(pair.im.abs())
            ),
        );
    }
    let single = fixate(&pan, &standard(Controller::Poleplace, LoopModel::SingleRate));
    if let (Ok(multi), Ok(single)) =
        (fixate(&pan, &standard(Controller::Poleplace, LoopModel::MultiRate)), single)
    {
        t.row(
            "fix-poleplace-pkpk-px",
            28.0,
            rms_pkpk(&multi.errors((1.0, 5.0), 708.0).0).1,
            "pixel",
            "§7.3.4, eqs. 7.23–7.24, Fig. 7.9",
            format!(
                "peak-to-peak image error from 1 s to 5 s of 0.2 sin(4.2 t) on the multi-rate model (vision 20 ms, setpoints 14 ms, robot clock {} ms behind); single-rate model: {} px. The design is re-derived: Type-2 pole placement on Klens/(z²(z − 1)) with poles at 0.6 ± 0.4j, 0.4, 0 (rest at 0) gives exactly the printed denominator z³ − 0.6z² + 0.4z − 0.8 = (z − 1)(z + 0.2 ∓ 0.872j) and numerator ratio 7.01 : 5.65 (signs restored; as printed it is unstable on every plant normalisation)",
                num(multi.phase.unwrap_or(f64::NAN) * 1e3),
                num(rms_pkpk(&single.errors((1.0, 5.0), 708.0).0).1)
            ),
        );
    }
    // The velocity feed-forward controller of §7.5 on the standard motion at 1 rad/s peak,
    // over the 50 Hz digital axis-velocity loop, with the Kalman filter and the lens gain of
    // the book's model (Fig. 7.33: 634 pixel/rad).
    let ff = FixationSetup {
        controller: Controller::Feedforward,
        model: LoopModel::Nonlinear,
        peak_velocity: 1.0,
        klens: 634.0,
        design_klens: 634.0,
        ..standard(Controller::Feedforward, LoopModel::Nonlinear)
    };
    let rms_at = |alpha| {
        fixate(&pan, &FixationSetup { alpha, ..ff })
            .map_or(f64::NAN, |r| rms_pkpk(&r.errors((1.0, 5.0), ff.klens).0).0)
    };
    if let Ok(run) = fixate(&pan, &ff) {
        let (rms, pkpk) = rms_pkpk(&run.errors((1.0, 5.0), ff.klens).0);
        t.row(
            "fix-feedforward-rms-px",
            11.0,
            rms,
            "pixel",
            "§7.5, eq. 7.62, Fig. 7.34",
            format!(
                "RMS image error from 1 s to 5 s (initial transient excluded) of 0.238 sin(4.2 t), iKp = 0.03, iKi = 0.0042 (window 10 px; the book's is not given), Kalman filter (α = {}), joint 6 over its digital axis-velocity loop with stick–slip friction; peak-to-peak {} px. Ours is about half the book's: the book's Kalman tuning is lost (the filter here is set by the 70 ms feed-forward lag the book reports, next row), and a lower α lags more and raises the error (α = 0.4: {} px, α = 0.3: {} px)",
                num(ff.alpha),
                num(pkpk),
                num(rms_at(0.4)),
                num(rms_at(0.3))
            ),
        );
        t.row(
            "fix-feedforward-lag-ms",
            70.0,
            crate::fixation::feedforward_lag(&run.rows, 1.0) * 1e3,
            "ms",
            "§7.5.3, Fig. 7.34",
            "how far the target-velocity estimate lags the axis velocity in the same run (least-squares shift): the estimator's own lag plus the unit delay on the position data".into(),
        );
    }
    // Table 7.1: RMS error against peak target velocity for pole placement, 0 to 3 s with
    // the initial transient, on the non-linear multi-rate model (Unimate position loop on
    // the stick–slip joint-6 axis).
    for v in [0.25, 0.5, 1.0, 1.5, 2.0] {
        let setup = FixationSetup {
            peak_velocity: v,
            duration: 3.0,
            ..standard(Controller::Poleplace, LoopModel::Nonlinear)
        };
        if let Ok(run) = fixate(&pan, &setup) {
            // A lost target still counts, with an unbounded sensor's error.
            let (e, lost) = run.errors((0.0, 3.0), setup.klens);
            let fastest =
                run.rows.windows(2).map(|w| ((w[1][2] - w[0][2]) / 0.02).abs()).fold(0.0, f64::max);
            t.row(
                &format!("fix-table7.1-v{v}"),
                f64::NAN,
                rms_pkpk(&e).0,
                "pixel",
                "§7.3.4, Table 7.1",
                format!(
                    "RMS image error over 0–3 s (transient included) for peak target velocity {v} rad/s, pole placement on the non-linear model (Unimate position loop, DAC and voltage limits, stick–slip joint 6); the book's values were lost in extraction, its shape is reproduced: error grows in proportion to speed until the axis saturates, then collapses. Fastest axis motion {} rad/s{}",
                    num(fastest),
                    if lost > 0 {
                        format!(
                            " — here the target left the 512-pixel view in {lost} of the fields"
                        )
                    } else {
                        String::new()
                    }
                ),
            );
        }
    }

    Ok(())
}
