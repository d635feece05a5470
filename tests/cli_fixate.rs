//! `symdyn fixate` from the outside: the contract's keys, and results that move the way
//! the single-rate model says they must.

mod common;

use common::{json, symdyn};

#[test]
fn the_json_has_the_contract_keys_and_the_book_values() {
    let v = json(&["fixate", "--json"]);
    for k in ["rms_px", "pkpk_px", "latency_ms", "dominant_pole_hz"] {
        assert!(v[k].is_number(), "{k}");
    }
    assert_eq!(v["latency_ms"], 60.0);
    assert!((v["dominant_pole_hz"].as_f64().unwrap() - 1.9).abs() < 0.05);
    assert_eq!(v["window_s"][0], 1.0);
}

#[test]
fn results_move_as_the_model_predicts() {
    let rms = |args: &[&str]| {
        let mut a = vec!["fixate", "--json"];
        a.extend_from_slice(args);
        json(&a)["rms_px"].as_f64().unwrap()
    };
    // The error is proportional to the target's speed (a linear loop)...
    let (slow, fast) = (rms(&["--peak-velocity", "0.25"]), rms(&["--peak-velocity", "0.5"]));
    assert!((fast / slow - 2.0).abs() < 0.05, "{slow} -> {fast}");
    // ...and a lower lens gain lowers the loop gain K: slower poles, larger error.
    let pole = |klens: &str| {
        json(&["fixate", "--json", "--klens", klens])["dominant_pole_hz"].as_f64().unwrap()
    };
    assert!(pole("400") < pole("708"));
    // The compensators stay designed for Klens = 708: another lens gain scales their loop
    // gain. Pole placement's loop slows with less, and with 1.7 times the gain it is past
    // its gain margin of about 1.4 (worked separately from eq. 7.23's design, S/R =
    // (7.01 − 5.65 z⁻¹)/708 / (1 − 0.6 z⁻¹ + 0.4 z⁻² − 0.8 z⁻³): the closed loop
    // (1 − z⁻¹)R + Klens z⁻³ S has its largest pole at |z| = 0.856 for 500, 0.721 for 708,
    // 0.998 for 1000 and 1.116 for 1200), so the error grows without bound.
    let run =
        |klens: &str| json(&["fixate", "--json", "--controller", "poleplace", "--klens", klens]);
    let (low, nominal, high) = (run("500"), run("708"), run("1200"));
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    assert!(f(&low, "dominant_pole_hz") < f(&nominal, "dominant_pole_hz"), "{low} {nominal}");
    assert!(f(&high, "rms_px") > 10.0 * f(&nominal, "rms_px"), "{high} {nominal}");
    // The reported moduli are those worked out separately above.
    for (v, want) in [(&low, 0.8562), (&nominal, 0.7211), (&high, 1.1158)] {
        assert!((f(v, "dominant_pole_abs") - want).abs() < 1e-3, "{v}");
        assert_eq!(v["linear_model_stable"], want < 1.0, "{v}");
    }
}

#[test]
fn every_compensator_runs_on_every_model_and_ranks_as_the_book_says() {
    let pkpk = |c: &str, m: &str| {
        let v =
            json(&["fixate", "--json", "--controller", c, "--model", m, "--peak-velocity", "0.84"]);
        assert!(v["rms_px"].is_number() && v["latency_ms"].is_number(), "{c} {m}: {v}");
        assert_eq!(v["dominant_pole_hz"].is_number(), m == "single-rate", "{c} {m}: {v}");
        v["pkpk_px"].as_f64().unwrap()
    };
    for m in ["single-rate", "multi-rate", "nonlinear"] {
        let p: Vec<f64> = ["proportional", "pid", "poleplace", "smith", "statefeedback", "lqg"]
            .iter()
            .map(|c| pkpk(c, m))
            .collect();
        // Fig. 7.11: proportional worst, then PID; pole placement best of the feedback designs.
        assert!(p[0] > p[1] && p[1] > p[2], "{m}: {p:?}");
        for (i, x) in p.iter().enumerate().skip(3) {
            assert!(*x > p[2] && *x < p[1], "{m}, design {i}: {p:?}");
        }
    }
}

#[test]
fn the_feedforward_controller_runs_with_every_filter_and_slows_with_speed() {
    let run = |args: &[&str]| {
        let mut a = vec!["fixate", "--json", "--controller", "feedforward"];
        a.extend_from_slice(args);
        json(&a)
    };
    for f in ["ab-cd", "ab-bb", "abg", "kalman"] {
        let v = run(&["--filter", f, "--peak-velocity", "1"]);
        assert_eq!(v["filter"], f);
        assert_eq!(v["model"], "nonlinear");
        let rms = v["rms_px"].as_f64().unwrap();
        // Far better than any feedback design at this speed (pole placement: ~10 px at 1 rad/s),
        // and never losing the target.
        assert!(rms < 15.0 && v["lost_fields"] == 0, "{f}: {v}");
    }
    let slow = run(&["--peak-velocity", "0.5"])["rms_px"].as_f64().unwrap();
    let fast = run(&["--peak-velocity", "1.5"])["rms_px"].as_f64().unwrap();
    assert!(fast > slow, "{slow} -> {fast}");
    // Refusals that say what to do.
    for bad in [
        &["fixate", "--controller", "feedforward", "--model", "single-rate"][..],
        &["fixate", "--filter", "kalman"][..],
    ] {
        let out = symdyn(bad);
        assert!(!out.status.success());
        assert!(String::from_utf8_lossy(&out.stderr).contains("--"), "{bad:?}");
    }
}

#[test]
fn the_pid_reproduces_fig_7_5_and_files_are_written() {
    let pid = json(&["fixate", "--controller", "pid", "--peak-velocity", "0.84", "--json"]);
    let pkpk = pid["pkpk_px"].as_f64().unwrap();
    assert!(
        (pkpk - 90.0).abs() < 10.0,
        "PID on the standard motion: {pkpk} px (the book: about 90)"
    );
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("f.csv"), dir.path().join("f.svg"));
    let out = symdyn(&["fixate", "--csv", csv.to_str().unwrap(), "--plot", svg.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(
        std::fs::read_to_string(csv).unwrap().starts_with("t_s,target_rad,camera_rad,error_px")
    );
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg"));
}

#[test]
fn the_axis_modes_behave_as_section_7_4_says() {
    let dir = tempfile::tempdir().unwrap();
    // Fig. 7.18: proportional control for ζ = 0.7 on the linear models, a step target.
    let step = |axis: &str| {
        let csv = dir.path().join(format!("{axis}.csv"));
        json(&[
            "fixate",
            "--json",
            "--axis",
            axis,
            "--target",
            "step",
            "--peak-velocity",
            "0.1",
            "--duration",
            "3",
            "--csv",
            csv.to_str().unwrap(),
        ]);
        let text = std::fs::read_to_string(&csv).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap_or(f64::NAN)).collect())
            .collect();
        let goal = rows[0][1];
        let rise = rows.iter().find(|r| r[2] >= 0.9 * goal).map_or(f64::INFINITY, |r| r[0]);
        let last = rows.last().unwrap()[2] / goal;
        // How far along the step the camera is at 0.4 s.
        let early = rows.iter().find(|r| r[0] >= 0.4).map_or(f64::NAN, |r| r[2] / goal);
        (rise, last, early)
    };
    let (_, t_end, torque) = step("torque");
    let (velocity, v_end, v_early) = step("velocity");
    let (_, p_end, _) = step("position");
    let (integral, i_end, _) = step("position-integral");
    assert!(
        velocity < 0.4 && v_early > 0.9 && torque < 0.9 && torque > 0.0 && t_end > 0.5,
        "velocity mode is faster: at 0.4 s {v_early} of the step (90 % at {velocity} s) against torque mode's {torque}, which ends at {t_end}"
    );
    assert!(integral < 2.0 * velocity && (v_end - 1.0).abs() < 0.02 && (i_end - 1.0).abs() < 0.02);
    // Type 0: a large steady-state error.
    assert!((p_end - 1.0).abs() > 0.2, "position mode ends at {p_end} of the step");
    // §7.4.5: Type-2 pole placement on the non-linear drive: velocity mode close to its
    // linear model, torque mode much worse (stick–slip friction with integral action).
    let rms = |axis: &str, model: &str| {
        json(&[
            "fixate",
            "--json",
            "--axis",
            axis,
            "--controller",
            "poleplace",
            "--model",
            model,
            "--peak-velocity",
            "1",
        ])["rms_px"]
            .as_f64()
            .unwrap()
    };
    let t = rms("torque", "nonlinear") / rms("torque", "single-rate");
    let v = rms("velocity", "nonlinear") / rms("velocity", "single-rate");
    assert!(t > 1.5 && v < 1.3, "non-linear / linear RMS: torque {t}, velocity {v}");
    let out = symdyn(&["fixate", "--axis", "torque", "--controller", "pid"]);
    assert!(!out.status.success());
}

#[test]
fn two_axis_fixation_tracks_the_turntable_and_the_thrown_ball() {
    let run = |target: &str| {
        json(&[
            "fixate",
            "--json",
            "--controller",
            "feedforward",
            "--two-axis",
            "--target",
            target,
            "--peak-velocity",
            "1",
        ])
    };
    let turntable = run("sine");
    assert_eq!(turntable["two_axis"], true);
    let (pan, tilt) =
        (turntable["rms_pan_px"].as_f64().unwrap(), turntable["rms_tilt_px"].as_f64().unwrap());
    // The tilt motion is half the pan's: so is its error, roughly; both well under the
    // feedback designs' tens of pixels.
    assert!(pan < 12.0 && tilt < pan * 1.2, "{turntable}");
    let ball = run("parabola");
    assert!(ball["rms_px"].as_f64().unwrap() < 30.0, "{ball}");
    assert!(turntable["lost_fields"] == 0 && ball["lost_fields"] == 0, "{turntable} {ball}");
    let out = symdyn(&["fixate", "--two-axis"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--controller feedforward"));
}

#[test]
fn a_lost_target_raises_the_error_and_is_reported() {
    // Kp 60 times the book's: the loop diverges and the target leaves the view.
    let v = json(&["fixate", "--json", "--kp", "8e-3"]);
    let lost = v["lost_fields"].as_u64().unwrap();
    assert!(lost > 100, "{v}");
    // The error is an unbounded sensor's there: far beyond the 256 pixels to the edge.
    assert!(v["rms_px"].as_f64().unwrap() > 256.0, "{v}");
    assert_eq!(json(&["fixate", "--json"])["lost_fields"], 0);
}

#[test]
fn flags_a_run_would_ignore_are_refused() {
    for bad in [
        &["--controller", "pid", "--kp", "1e-4"][..],
        &["--axis", "velocity", "--kp", "1e-4"],
        &["--controller", "feedforward", "--exposure", "5"],
        &["--exposure", "5"],
        &["--duration", "1.01"],
    ] {
        let out = symdyn(&[&["fixate"][..], bad].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && !err.contains("panicked"), "{bad:?}: {err}");
        assert!(err.contains(bad[bad.len() - 2]), "{bad:?}: {err}");
    }
    // Values out of range: the library's field errors, named as the flags.
    for (bad, says) in [
        (["--peak-velocity", "1e3"], "error: --peak-velocity: expected at most 100 rad/s"),
        (["--klens", "0"], "error: --klens: expected more than 0"),
        (["--duration", "1e9"], "error: --duration: expected at least 1.1 s"),
    ] {
        let out = symdyn(&[&["fixate"][..], &bad].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.starts_with(says), "{bad:?}: {err}");
    }
}

#[test]
fn the_pan_axis_comes_from_robot_and_pan_joint() {
    // The feed-forward loop runs on the pan joint's drive model: the default is the
    // compiled-in Puma's joint 6, the same as the file's.
    let run = |extra: &[&str]| {
        let mut a = vec!["fixate", "--json", "--controller", "feedforward"];
        a.extend_from_slice(extra);
        json(&a)
    };
    let default = run(&[]);
    assert_eq!(run(&["--robot", "robots/puma560.yaml", "--pan-joint", "6"]), default);
    // Joint 4's drive (another gear, the forearm's inertia) is another loop.
    let j4 = run(&["--robot", "robots/puma560.yaml", "--pan-joint", "4"]);
    assert_ne!(j4["rms_px"], default["rms_px"]);
    // The Stanford arm's file gives its motors' inertia and gear only: a clear error naming
    // the fields the drive needs.
    let out = symdyn(&["fixate", "--robot", "robots/stanford.yaml", "--pan-joint", "6"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && !err.contains("panicked"), "{err}");
    assert!(err.contains("joint 6's motor gives no Km, Rm, Ki, imax or vmax"), "{err}");
    for bad in [&["--pan-joint", "7"][..], &["--pan-joint", "0"]] {
        let out = symdyn(&[&["fixate"][..], bad].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains("--pan-joint: expected 1 to 6"), "{err}");
    }
    // Two axes tilt on the joint before the pan joint.
    let two = run(&["--two-axis", "--pan-joint", "6"]);
    assert_eq!(two, run(&["--two-axis"]));
    let out = symdyn(&["fixate", "--controller", "feedforward", "--two-axis", "--pan-joint", "1"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("pan joint 1 has none"));
}
