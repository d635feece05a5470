//! `symdyn eval` from the outside: the JSON contract, the states file, the errors.

mod common;

use common::{floats, json, symdyn};
#[test]
fn json_has_every_key_with_the_right_shape() {
    let v = json(&["eval", "robots/puma560.yaml", "--q", "0,45deg,-180deg,0,pi/4,0", "--json"]);
    let states = v.as_array().unwrap();
    assert_eq!(states.len(), 1);
    let s = &states[0];
    for (key, rows, cols) in [
        ("torque", 6, 0),
        ("gravity", 6, 0),
        ("coriolis", 6, 0),
        ("inertia", 6, 6),
        ("jacobian0", 6, 6),
        ("fkine", 4, 4),
    ] {
        let a = s[key].as_array().unwrap_or_else(|| panic!("{key} missing"));
        assert_eq!(a.len(), rows, "{key}");
        if cols > 0 {
            assert!(a.iter().all(|r| r.as_array().unwrap().len() == cols), "{key}");
        }
    }
    // The spec's reference: gravity at qn.
    let g = floats(&s["gravity"]);
    for (got, want) in g.iter().zip([0.0, 31.6399, 6.0351, 0.0, 0.028253, 0.0]) {
        assert!((got - want).abs() < 6e-5, "{got} vs {want}");
    }
    // fkine's last row is [0 0 0 1].
    assert_eq!(floats(&s["fkine"][3]), [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn a_states_file_gives_one_object_per_state_and_zeros_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("states.json");
    let q = [0.1, -0.4, 0.7, 0.2, -0.3, 1.1];
    let (zeros, halves) = (vec![0.0; 6], vec![0.5; 6]);
    let states = serde_json::json!([
        {"q": q},
        {"q": q, "qd": zeros, "qdd": zeros},
        {"q": q, "qd": [1.0, -1.0, 0.5, 0.2, 0.0, 0.3], "qdd": halves},
    ]);
    std::fs::write(&file, states.to_string()).unwrap();
    let v = json(&["eval", "robots/puma560.yaml", "--states", file.to_str().unwrap(), "--json"]);
    let out = v.as_array().unwrap();
    assert_eq!(out.len(), 3);
    assert_eq!(out[0], out[1], "missing qd/qdd mean zeros");
    assert_eq!(out[0]["torque"], out[0]["gravity"]);
    // torque = M qdd + C qd + G, recomputed from the reported pieces.
    let m: Vec<Vec<f64>> = out[2]["inertia"].as_array().unwrap().iter().map(floats).collect();
    let (c, g, tau) =
        (floats(&out[2]["coriolis"]), floats(&out[2]["gravity"]), floats(&out[2]["torque"]));
    for i in 0..6 {
        let want = m[i].iter().map(|mij| mij * 0.5).sum::<f64>() + c[i] + g[i];
        assert!((tau[i] - want).abs() < 1e-10 * (1.0 + want.abs()));
    }
}

#[test]
fn the_command_line_state_matches_the_states_file() {
    let a = json(&[
        "eval",
        "robots/stanford.yaml",
        "--q",
        "0.1,0.2,0.5,0.4,0.5,0.6",
        "--qd",
        "1,2,0.3,4,5,6",
        "--qdd",
        "-1,0,1,0,1,0",
        "--json",
    ]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.json");
    std::fs::write(
        &file,
        r#"[{"q": [0.1,0.2,0.5,0.4,0.5,0.6], "qd": [1,2,0.3,4,5,6], "qdd": [-1,0,1,0,1,0]}]"#,
    )
    .unwrap();
    let b = json(&["eval", "robots/stanford.yaml", "--states", file.to_str().unwrap(), "--json"]);
    assert_eq!(a, b);
}

#[test]
fn ten_thousand_states_evaluate() {
    // The contract says under a second in a release build; tests check correctness only.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("many.json");
    let states: Vec<serde_json::Value> = (0..10_000)
        .map(|k| {
            let x = k as f64 * 1e-4;
            serde_json::json!({"q": [x, -x, 2.0 * x, 0.1, 0.2, 0.3], "qd": vec![x; 6]})
        })
        .collect();
    std::fs::write(&file, serde_json::Value::from(states).to_string()).unwrap();
    let v = json(&["eval", "robots/puma560.yaml", "--states", file.to_str().unwrap(), "--json"]);
    assert_eq!(v.as_array().unwrap().len(), 10_000);
}

#[test]
fn urdf_chains_take_base_and_tip() {
    let v = json(&[
        "eval",
        "robots/arm7.urdf",
        "--base",
        "pedestal",
        "--tip",
        "link3",
        "--q",
        "0.1,0.2,0.3",
        "--json",
    ]);
    assert_eq!(v[0]["torque"].as_array().unwrap().len(), 3);
    // --tip repeats: the hand's wrist, index finger and thumb (which follows the index
    // finger's base), the middle finger locked: four independent joints.
    let hand = ["eval", "robots/hand3.urdf", "--tip", "f1_tip", "--tip", "f3_tip"];
    let v = json(&[&hand[..], &["--q", "0.1,0.2,0.3,0.4", "--json"]].concat());
    assert_eq!(v[0]["torque"].as_array().unwrap().len(), 4);
    // A base below a moving joint is refused, naming the joint.
    fails_with(
        &["eval", "robots/arm7.urdf", "--base", "link3", "--q", "0,0,0,0"],
        &["--base", "fixed joints only", "\"a3\""],
    );
}

#[test]
fn a_nonphysical_urdf_inertia_needs_the_flag_and_a_dh_one_warns() {
    let args = ["eval", "robots/puma560.urdf", "--q", "0,0,0,0,0,0"];
    fails_with(
        &args,
        &["robots/puma560.urdf:30:7", "link[@name=\"link3\"]", "triangle", "--allow-nonphysical"],
    );
    let mut flagged = args.to_vec();
    flagged.push("--allow-nonphysical");
    let out = symdyn(&flagged);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // The DH table is used as written, with a warning at the entry (and none for link 1,
    // whose only moment is about its joint axis).
    let out = symdyn(&["eval", "robots/puma560.yaml", "--q", "0,0,0,0,0,0"]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("warning: robots/puma560.yaml:47:14: links[2].inertia"), "{err}");
    assert_eq!(err.matches("warning:").count(), 1, "{err}");
}

#[test]
fn the_table_is_readable() {
    let out = symdyn(&["eval", "robots/puma560.yaml", "--q", "0,45deg,-180deg,0,45deg,0"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("shoulder") && text.contains("31.6399"), "{text}");
    assert!(text.contains("inertia M(q)") && text.contains("jacobian0") && text.contains("fkine"));
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let out = symdyn(args);
    assert!(!out.status.success(), "should fail: {args:?}");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} not in {err:?}");
    }
}

#[test]
fn a_state_of_the_wrong_length_names_the_state_and_the_length() {
    fails_with(&["eval", "robots/puma560.yaml", "--q", "0,0,0"], &["q has 3 values, expected 6"]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.json");
    std::fs::write(&file, r#"[{"q": [0,0,0,0,0,0]}, {"q": [0,0,0,0,0,0], "qd": [1, 2]}]"#).unwrap();
    fails_with(
        &["eval", "robots/puma560.yaml", "--states", file.to_str().unwrap()],
        &["state 1", "qd has 2 values, expected 6"],
    );
}

#[test]
fn bad_inputs_are_clear_errors() {
    fails_with(&["eval", "robots/nope.yaml", "--q", "0"], &["robots/nope.yaml", "readable"]);
    fails_with(&["eval", "robots/puma560.yaml", "--q", "0,x,0,0,0,0"], &["--q", "\"x\""]);
    fails_with(&["eval", "robots/puma560.yaml", "--q", "0,0,0,0,0,0", "--tip", "link3"], &["URDF"]);
    fails_with(&["eval", "robots/arm7.urdf", "--q", "0", "--tip", "nope"], &["--tip", "\"nope\""]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("broken.json");
    std::fs::write(&file, "[{\"q\": [0,0,0,0,0,0]},\n {\"q\": oops}]").unwrap();
    fails_with(
        &["eval", "robots/puma560.yaml", "--states", file.to_str().unwrap()],
        &["broken.json:2:"],
    );
    fails_with(&["eval", "robots/puma560.yaml"], &["--q"]);
    // Forward dynamics is only in the JSON: a torque for the table is refused, not dropped.
    fails_with(
        &["eval", "robots/puma560.yaml", "--q", "0,0,0,0,0,0", "--tau", "1,2,3,4,5,6"],
        &["--json"],
    );
}

fn matrix(v: &serde_json::Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(floats).collect()
}

#[test]
fn the_derivative_family_agrees_between_the_engines_and_forward_inverts_torque() {
    // The numeric engine differentiates by central differences, the symbolic one
    // analytically: they agree to the differences' accuracy. Forward dynamics at the
    // torque of a state gives that state's accelerations back.
    let dir = std::env::temp_dir().join(format!("symdyn-eval-family-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (model, n) in [
        ("robots/puma560.yaml", 6),
        ("robots/cylindrical3.yaml", 3),
        ("robots/puma560_mdh.yaml", 6),
        ("robots/gripper_mimic.urdf", 3),
    ] {
        let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.2 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.3 * i as f64).collect();
        let qdd: Vec<f64> = (0..n).map(|i| 1.0 - 0.4 * i as f64).collect();
        let csv = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
        let first = json(&[
            "eval",
            model,
            "--q",
            &csv(&q),
            "--qd",
            &csv(&qd),
            "--qdd",
            &csv(&qdd),
            "--json",
        ]);
        let tau = floats(&first[0]["torque"]);
        let states = dir.join("s.json");
        std::fs::write(
            &states,
            serde_json::json!([{"q": q, "qd": qd, "qdd": qdd, "tau": tau}]).to_string(),
        )
        .unwrap();
        let s = states.to_string_lossy().into_owned();
        let num = json(&["eval", model, "--states", &s, "--json"]);
        let sym = json(&["eval", model, "--states", &s, "--json", "--engine", "symbolic"]);
        for key in [
            "torque_dq",
            "torque_dqd",
            "inverse_inertia",
            "coriolis_matrix",
            "forward_dq",
            "forward_dqd",
        ] {
            let (a, b) = (matrix(&num[0][key]), matrix(&sym[0][key]));
            assert_eq!((a.len(), a[0].len()), (n, n), "{model}: {key}");
            let scale = a.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
            for (ra, rb) in a.iter().zip(&b) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((x - y).abs() <= 1e-6 * scale, "{model}: {key}: {x} vs {y}");
                }
            }
        }
        for engine in [&num, &sym] {
            for (got, want) in floats(&engine[0]["forward"]).iter().zip(&qdd) {
                assert!(
                    (got - want).abs() < 1e-9 * want.abs().max(1.0),
                    "{model}: forward {got} vs {want}"
                );
            }
        }
        // Without a torque there is no forward dynamics to report.
        assert!(first[0].get("forward").is_none());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_floating_base_is_evaluated_by_the_numeric_engine_with_pinocchios_coordinates() {
    // hand3: six independent joints; q = [x y z qx qy qz qw, joints], v six longer.
    let q = "0.1,0.2,0.3,0,0,0.6,0.8,0.1,0.2,0.3,0.4,0.5,0.6";
    let v = json(&["eval", "robots/hand3.urdf", "--floating", "--json", "--q", q]);
    let r = &v[0];
    let joints: Vec<&str> =
        r["joints"].as_array().unwrap().iter().map(|j| j.as_str().unwrap()).collect();
    assert_eq!(joints[0], "root_joint");
    assert_eq!(joints.len(), 7);
    assert_eq!(floats(&r["torque"]).len(), 12);
    // Left unactuated at rest, the whole hand falls freely: the base accelerates at g (in
    // its axes, which this quaternion turns about the vertical only) and does not turn.
    let rest = "0.1,0.2,0.3,0,0,0.6,0.8,0,0,0,0,0,0";
    let id = floats(
        &json(&["eval", "robots/hand3.urdf", "--floating", "--json", "--q", rest])[0]["floating_torque"],
    );
    common::close("free fall", &id[..6], &[0.0, 0.0, -9.81, 0.0, 0.0, 0.0], 1e-9);
    // The fixed hand's tip is the thumb's last joint; the other fingers' are named.
    let fixed = &json(&["eval", "robots/hand3.urdf", "--json", "--q", "0,0,0,0,0,0"])[0];
    assert_eq!(fixed["tip"], "f3_j2");
    assert_eq!(fixed["tips_left_out"], serde_json::json!(["f1_j2", "f2_j2"]));
    assert!(fixed.get("floating_torque").is_none());
    let table = symdyn(&["eval", "robots/hand3.urdf", "--q", "0,0,0,0,0,0"]);
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(text.contains("the tip's, `f3_j2`'s; the other tips' (f1_j2, f2_j2)"), "{text}");
    assert_eq!(r["inertia"].as_array().unwrap().len(), 12);
    // At rest the base holds the whole weight: |f| = m g, whatever the orientation.
    let f = floats(&r["gravity"]);
    let weight = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    assert!(weight > 1.0, "{weight}");
    // A quaternion far from unit norm, the symbolic engine, the table and other commands:
    // clear errors.
    let far = "0,0,0,0,0,0,2,0,0,0,0,0,0";
    fails_with(
        &["eval", "robots/hand3.urdf", "--floating", "--json", "--q", far],
        &["unit quaternion", "norm 2"],
    );
    // The table: the base's pose above it, its six velocity coordinates first, the joints'
    // coordinates after the base's seven.
    let table = symdyn(&["eval", "robots/hand3.urdf", "--floating", "--q", q]);
    assert!(table.status.success(), "{}", String::from_utf8_lossy(&table.stderr));
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(
        text.contains("6 joints on a floating base")
            && text.contains("base pose (x y z qx qy qz qw):"),
        "{text}"
    );
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .take(12)
        .collect();
    assert!(
        rows[0].contains("base vx") && rows[5].contains("base wz") && rows[6].contains("wrist"),
        "{text}"
    );
    fails_with(
        &["significance", "robots/hand3.urdf", "--floating"],
        &["only `symdyn eval`, `build`, `ops` and `regressor`"],
    );
    // Both engines agree (the symbolic one exact, the numeric one's family by differences).
    let tau = "1,2,3,0.1,0.2,0.3,0.5,0.4,0.3,0.2,0.1,0.05";
    let args = |engine| {
        let floating = ["eval", "robots/hand3.urdf", "--floating", "--json", "--q", q];
        let mut a: Vec<&str> = floating.to_vec();
        a.extend(["--qd", tau, "--tau", tau, "--engine", engine]);
        json(&a)
    };
    let (a, b) = (&args("numeric")[0], &args("symbolic")[0]);
    for (key, tol) in [
        ("torque", 1e-12),
        ("inertia", 1e-12),
        ("fkine", 1e-12),
        ("jacobian0", 1e-12),
        ("forward", 1e-10),
        ("inverse_inertia", 1e-10),
        ("torque_dq", 1e-6),
        ("torque_dqd", 1e-6),
        // Central differences of a solve at the light hand's large accelerations.
        ("forward_dq", 1e-4),
        ("forward_dqd", 1e-4),
    ] {
        fn flat(v: &serde_json::Value, out: &mut Vec<f64>) {
            match v {
                serde_json::Value::Array(a) => a.iter().for_each(|x| flat(x, out)),
                x => out.push(x.as_f64().expect("a number")),
            }
        }
        let (mut x, mut y) = (Vec::new(), Vec::new());
        flat(&a[key], &mut x);
        flat(&b[key], &mut y);
        common::close(key, &y, &x, tol);
    }
    fails_with(
        &["eval", "robots/puma560.yaml", "--floating", "--json", "--q", q],
        &["--floating only with a URDF"],
    );
}
