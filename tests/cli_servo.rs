//! `symdyn servo` from the outside: every loop it models runs and writes CSV, JSON and SVG.

mod common;

use common::{json, symdyn};

#[test]
fn the_velocity_loop_step_and_frequency_responses() {
    let v = json(&["servo", "--loop", "velocity", "--joint", "6", "--json"]);
    let gain = v["summary"]["gain"].as_f64().unwrap();
    // The nonlinear plant (Table 2.12 friction, link inertia) sits near the book's 12.8.
    assert!(gain > 10.0 && gain < 20.0, "{gain}");
    assert_eq!(v["columns"][0], "t_s");
    let f = json(&["servo", "--loop", "velocity", "--response", "frequency", "--json"]);
    let rows = f["rows"].as_array().unwrap();
    let db: Vec<f64> = rows.iter().map(|r| r[1].as_f64().unwrap()).collect();
    assert!(db.first().unwrap() - db.last().unwrap() > 15.0, "the loop rolls off: {db:?}");
}

#[test]
fn the_digital_velocity_loop_settles_on_its_demand() {
    let v = json(&["servo", "--loop", "digital-velocity", "--amplitude", "10", "--json"]);
    let mean = v["summary"]["mean_final_speed"].as_f64().unwrap();
    assert!((mean - 10.0).abs() < 0.1, "{mean}");
}

#[test]
fn the_computed_torque_swing_writes_csv_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("s.csv"), dir.path().join("s.svg"));
    let v = json(&[
        "servo",
        "--loop",
        "computed-torque",
        "--joint",
        "1",
        "--response",
        "swing",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert!(v["summary"]["peak_error"].as_f64().unwrap() < 5e-3);
    let text = std::fs::read_to_string(csv).unwrap();
    assert!(text.starts_with("t_s,q_demand_rad,q_rad"), "{}", &text[..60]);
    assert!(text.lines().count() > 100);
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg"));
}

#[test]
fn the_unimate_position_loop_steps_and_swings() {
    let v = json(&[
        "servo",
        "--loop",
        "position",
        "--joint",
        "1",
        "--response",
        "step",
        "--amplitude",
        "1",
        "--json",
    ]);
    assert!(v["summary"]["final_error"].as_f64().unwrap().abs() <= 1.0, "settles within a count");
    let s = json(&["servo", "--loop", "position", "--joint", "1", "--response", "swing", "--json"]);
    let peak = s["summary"]["peak_speed"].as_f64().unwrap();
    assert!(peak < -1.0 && peak > -2.5, "the swing saturates near the book's -1.6 rad/s: {peak}");
}

#[test]
fn current_mode_runs_into_voltage_saturation() {
    // At the current limit the motor speeds up until the amplifier's voltage runs out and the
    // current falls: the final speed is the voltage-saturated one (Table 2.21: 120 radm/s).
    let v = json(&[
        "servo",
        "--loop",
        "current",
        "--joint",
        "1",
        "--amplitude",
        "8.83",
        "--duration",
        "3",
        "--json",
    ]);
    let speed = v["summary"]["final_speed"].as_f64().unwrap();
    let current = v["summary"]["final_current"].as_f64().unwrap();
    assert!(speed > 100.0 && speed < 125.0, "{speed}");
    assert!(current < 8.83, "the current has fallen from its limit: {current}");
}

#[test]
fn computed_torque_runs_any_model_file() {
    // The Stanford arm and the Panda URDF as published, interpreted, and two fixed-base
    // trees (the two-arm torso, the whole hand with its thumb following the index finger
    // on another branch): one error column per joint, every joint to its default target.
    for (model, extra, n) in [
        ("robots/stanford.yaml", &[][..], 6),
        ("robots/external/panda.urdf", &["--tip", "panda_hand_tcp"][..], 7),
        ("robots/torso2.yaml", &[][..], 7),
        ("robots/hand3.urdf", &[][..], 6),
    ] {
        let mut a = vec!["servo", "--loop", "computed-torque", "--joint", "all", "--json"];
        a.extend(["--model", model]);
        a.extend(extra);
        let v = json(&a);
        let columns: Vec<&str> =
            v["columns"].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
        let errors: Vec<String> = (1..=n).map(|j| format!("error{j}_rad")).collect();
        assert_eq!(columns[0], "t_s");
        assert_eq!(columns[1..=n], errors[..], "{model}");
        assert!(v["rows"].as_array().unwrap().len() > 100, "{model}");
        let peak = v["summary"]["peak_error"].as_f64().unwrap();
        assert!(peak > 0.0 && peak < 5e-3, "{model}: {peak}");
        assert!(v["summary"][format!("final_error{n}")].is_number(), "{model}");
    }
    // One joint to a target of its own (the Stanford arm's prismatic joint 3, in metres).
    let one = [
        "servo",
        "--loop",
        "computed-torque",
        "--model",
        "robots/stanford.yaml",
        "--joint",
        "3",
        "--to",
        "0.9",
        "--json",
    ];
    let v = json(&one);
    assert!(v["summary"]["final_error"].as_f64().unwrap().abs() < 1e-3);
    let fails = |args: &[&str], says: &str| {
        let out = symdyn(args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{args:?}: {err}");
    };
    let stanford = ["servo", "--loop", "computed-torque", "--model", "robots/stanford.yaml"];
    fails(&[&stanford[..], &["--amplitude", "10"]].concat(), "give the targets with --to");
    fails(&[&stanford[..], &["--to", "1,2"]].concat(), "--to: expected 6");
    fails(&["servo", "--loop", "computed-torque", "--tip", "x"], "--model");
    // --tip is repeatable and every one reaches the loader. (Without --tip the Panda once
    // failed here, its deepest leaf ambiguous; the default is now the whole tree.)
    let panda = ["servo", "--loop", "computed-torque", "--model", "robots/external/panda.urdf"];
    fails(&[&panda[..], &["--tip", "panda_hand_tcp", "--tip", "nope"]].concat(), "\"nope\"");
}

#[test]
fn hybrid_visual_control_takes_over_and_settles_on_the_target() {
    let summary = |extra: &[&str]| {
        let mut a =
            vec!["servo", "--loop", "hybrid", "--joint", "1", "--response", "swing", "--json"];
        a.extend_from_slice(extra);
        json(&a)["summary"].clone()
    };
    let v = summary(&[]);
    let f = |k: &str| v[k].as_f64().unwrap();
    // Control passes to vision four reported fields after the first sighting (the centroid
    // is reported a field after its exposure).
    assert!((f("switched_at") - f("seen_at") - 0.1).abs() < 1e-9, "{v}");
    // Settles within a pixel well inside the second after the start (the book: 0.6 s) and
    // rests over the target: the arm ends near −0.0884 rad, where the target was put.
    assert!(f("settled_within_1px_at") < 1.0, "{v}");
    assert!((f("final_angle") + 0.0884).abs() < 0.002, "{v}");
    // A target further past the swing's end is reached later and at a larger angle.
    let far = summary(&["--amplitude=-80"]);
    assert!(far["final_angle"].as_f64().unwrap() < f("final_angle"));
    let out = symdyn(&["servo", "--loop", "hybrid", "--joint", "2", "--response", "swing"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("joint 1"));
}

#[test]
fn the_position_and_digital_velocity_loops_have_frequency_responses() {
    for (lp, lo_hz) in [("position", 17.0), ("digital-velocity", 5.0)] {
        let v = json(&["servo", "--loop", lp, "--response", "frequency", "--json"]);
        let rows = v["rows"].as_array().unwrap();
        let db: Vec<f64> = rows.iter().map(|r| r[1].as_f64().unwrap()).collect();
        // Unity gain at low frequency (both loops follow their demand)...
        assert!(db[0].abs() < 1.0, "{lp}: {db:?}");
        // ...rolling off past the loop's bandwidth.
        assert!(*db.last().unwrap() < -3.0, "{lp}: {db:?}");
        let corner = v["summary"]["minus_3dB"].as_f64().unwrap();
        assert!(corner > lo_hz * 0.5 && corner < 40.0, "{lp}: {corner} Hz");
    }
}

#[test]
fn out_of_range_durations_and_amplitudes_are_refused() {
    for bad in [
        &["--duration", "inf"][..],
        &["--duration=1e12"],
        &["--duration=-1"],
        &["--duration", "nan"],
        &["--amplitude", "0"],
        &["--amplitude", "1e9"],
        &["--response", "frequency", "--amplitude=-0.1"],
        &["--response", "frequency", "--duration", "2"],
        &["--duration", "0.001"],
    ] {
        let out = symdyn(&[&["servo"][..], bad].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && !err.contains("panicked"), "{bad:?}: {err}");
        assert!(err.contains("--duration") || err.contains("--amplitude"), "{bad:?}: {err}");
    }
    let out = symdyn(&["servo", "--loop", "digital-velocity", "--response", "swing"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("--loop digital-velocity"));
}

#[test]
fn a_step_that_stiction_holds_has_no_time_constant() {
    // 1 V on joint 1's velocity loop does not overcome its breakaway torque.
    let v = json(&["servo", "--joint", "1", "--json"]);
    assert_eq!(v["summary"]["final_speed"].as_f64(), Some(0.0), "{v}");
    assert!(v["summary"]["time_constant"].is_null(), "{v}");
    assert!(v["title"].as_str().unwrap().contains("never moved"));
    // 20 V asks past the ±10 V demand limit: the gain is per volt actually demanded.
    let v = json(&["servo", "--joint", "1", "--amplitude", "20", "--json"]);
    let (speed, gain) =
        (v["summary"]["final_speed"].as_f64().unwrap(), v["summary"]["gain"].as_f64().unwrap());
    assert!(speed > 10.0 && (gain - speed / 10.0).abs() < 1e-9, "{v}");
}

#[test]
fn the_digital_velocity_frequency_response_reports_its_loop_parameters() {
    // The numbers are checked against the loop's discrete linear model in
    // experiments/tests/servo.rs; the CLI gives the parameters that model needs.
    let v = json(&["servo", "--loop", "digital-velocity", "--response", "frequency", "--json"]);
    for k in ["minus_3dB", "phase_lag_at_0.67_Hz", "kv", "inertia", "viscous", "km"] {
        assert!(v["summary"][k].is_number(), "{k}: {v}");
    }
    assert_eq!(v["columns"], serde_json::json!(["f_Hz", "gain_dB", "phase_deg"]));
}

#[test]
fn only_a_puma_models_joint_1_is_trimmed_to_table_2_20() {
    let peak = |model: Option<&str>| {
        let mut args = vec!["servo", "--joint", "1", "--loop", "position", "--response", "swing"];
        if let Some(m) = model {
            args.extend(["--model", m]);
        }
        args.push("--json");
        json(&args)["summary"]["peak_speed"].as_f64().unwrap()
    };
    // The compiled-in Puma and its file: the velocity loop's 1.42 rad/s limit binds.
    let puma = peak(None);
    assert!((puma + 1.42).abs() < 0.03, "{puma}");
    let file = common::root().join("robots/puma560.yaml");
    assert_eq!(peak(Some(file.to_str().unwrap())), puma);
    // The same drives under another name keep joint 6's gains: the amplifier's voltage
    // limit (Table 2.21's 1.92 rad/s, less the load) binds instead.
    let text = std::fs::read_to_string(&file).unwrap().replacen("name: puma560", "name: arm6", 1);
    let dir = tempfile::tempdir().unwrap();
    let other = dir.path().join("arm6.yaml");
    std::fs::write(&other, text).unwrap();
    let untrimmed = peak(Some(other.to_str().unwrap()));
    assert!(untrimmed < -1.7 && untrimmed > -1.92, "{untrimmed}");
}

#[test]
fn computed_torque_moves_every_joint_or_one_to_its_target() {
    let run = |extra: &[&str]| {
        let mut a = vec!["servo", "--loop", "computed-torque", "--json"];
        a.extend_from_slice(extra);
        json(&a)
    };
    // --joint all: one error column per joint, then the torques; the summary per joint.
    let all = run(&["--joint", "all", "--amplitude", "5"]);
    let columns: Vec<String> = all["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap().to_string())
        .collect();
    let mut want = vec!["t_s".to_string()];
    want.extend((1..=6).map(|j| format!("error{j}_rad")));
    want.extend((1..=6).map(|j| format!("torque{j}_Nm")));
    assert_eq!(columns, want);
    for j in 1..=6 {
        assert!(all["summary"][format!("peak_error{j}")].is_number(), "{all}");
    }
    assert_eq!(all["rows"][0].as_array().unwrap().len(), 13);
    // --to: one joint's absolute target in degrees, the same run as the swing that ends there
    // (qn's joint 2 is at 45°).
    let to = run(&["--joint", "2", "--to", "55"]);
    let swing = run(&["--joint", "2", "--amplitude", "10"]);
    assert_eq!(to["summary"], swing["summary"]);
    // Refusals that say which flag.
    for (bad, says) in [
        (&["servo", "--loop", "computed-torque", "--to", "1,2"][..], "--to: expected 6"),
        (&["servo", "--loop", "computed-torque", "--to", "10", "--amplitude", "5"], "--to"),
        (&["servo", "--to", "10"], "--to"),
        (&["servo", "--joint", "all"], "--joint all"),
        (&["servo", "--joint", "x"], "--joint"),
    ] {
        let out = symdyn(bad);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && !err.contains("panicked") && err.contains(says),
            "{bad:?}: {err}"
        );
    }
}

#[test]
fn operational_space_moves_a_frame_to_a_cartesian_target() {
    // The committed Puma's tool to a point, with CSV and SVG; the Panda's hand, interpreted,
    // to another. The CSV's last row has where the origin ended (the library's tests check
    // the controller's law itself).
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("o.csv"), dir.path().join("o.svg"));
    let v = json(&[
        "servo",
        "--loop",
        "operational-space",
        "--to",
        "0.3,-0.3,0.6",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert!(v["summary"]["final_error"].as_f64().unwrap() < 1e-3, "{}", v["summary"]);
    assert!(v["summary"]["peak_torque6"].is_number());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("t_s,x_demand_m,y_demand_m,z_demand_m,x_m,y_m,z_m,error_m,torque1_Nm")
    );
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    for (got, want) in last[4..7].iter().zip([0.3, -0.3, 0.6]) {
        assert!((got - want).abs() < 1e-3, "{got} vs {want}");
    }
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg"));
    let panda = json(&[
        "servo",
        "--loop",
        "operational-space",
        "--model",
        "robots/external/panda.urdf",
        "--tip",
        "panda_hand_tcp",
        "--frame",
        "panda_hand_tcp",
        "--to",
        "0.4,0.3,0.4",
        "--json",
    ]);
    let s = &panda["summary"];
    assert!(s["final_error"].as_f64().unwrap() < 1e-3, "{s}");
    assert!(s["distance"].as_f64().unwrap() > 0.2, "{s}");
    assert_eq!(panda["columns"].as_array().unwrap().len(), 1 + 7 + 7);
    let fails = |args: &[&str], says: &str| {
        let out = symdyn(args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says) && !err.contains("panicked"), "{args:?}: {err}");
    };
    let osc = ["servo", "--loop", "operational-space"];
    fails(&[&osc[..], &["--to", "1,2"]].concat(), "--to: expected the target's x, y, z");
    fails(&[&osc[..], &["--frame", "elbow"]].concat(), "built with the frames tool only");
    fails(&[&osc[..], &["--amplitude", "3"]].concat(), "--amplitude");
    fails(
        &[&osc[..], &["--model", "robots/puma560.yaml", "--frame", "nope"]].concat(),
        "no frame `nope`",
    );
    fails(&[&osc[..], &["--model", "robots/planar2.yaml"]].concat(), "singular");
    fails(&["servo", "--loop", "computed-torque", "--frame", "tool"], "--frame");
}
