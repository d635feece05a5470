//! `symdyn excite` and `symdyn identify` from the outside: an excitation for the Puma, torques
//! from the generated crate along it, the base parameters back.

mod common;

use std::path::Path;

use common::{floats, json, symdyn};
/// Reads the excitation CSV and appends `tau1..tau6` from `puma560::torque`; with
/// `keep_rates` false the qd/qdd columns are dropped (identify then derives them).
fn with_torques(csv: &Path, out: &Path, keep_rates: bool) -> usize {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut expected = vec!["t".to_string()];
    for p in ["q", "qd", "qdd"] {
        expected.extend((1..=6).map(|j| format!("{p}{j}")));
    }
    assert_eq!(header, expected);
    let keep: Vec<usize> = if keep_rates { (0..19).collect() } else { (0..7).collect() };
    let mut s = keep.iter().map(|&k| header[k]).collect::<Vec<_>>().join(",");
    s += ",tau1,tau2,tau3,tau4,tau5,tau6\n";
    let mut rows = 0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        let arr = |k: usize| -> [f64; 6] { std::array::from_fn(|j| v[1 + 6 * k + j]) };
        let tau = puma560::torque(&arr(0), &arr(1), &arr(2));
        let cells: Vec<String> =
            keep.iter().map(|&k| v[k].to_string()).chain(tau.iter().map(f64::to_string)).collect();
        s += &cells.join(",");
        s.push('\n');
        rows += 1;
    }
    std::fs::write(out, s).unwrap();
    rows
}

#[test]
fn an_excitation_and_the_generated_torques_give_the_crates_parameters_back() {
    let dir = tempfile::tempdir().unwrap();
    let traj = dir.path().join("x.csv");
    let traj_s = traj.to_str().unwrap();
    let e = json(&[
        "excite",
        "robots/puma560.yaml",
        "--out",
        traj_s,
        "--json",
        "--evaluations",
        "200",
        "--seed",
        "5",
    ]);
    for key in [
        "model",
        "joints",
        "parameters",
        "friction",
        "harmonics",
        "period",
        "omega",
        "seed",
        "rate",
        "samples",
        "evaluations",
        "condition",
        "condition_initial",
        "condition_unscaled",
        "condition_initial_unscaled",
        "coefficients",
        "limits",
        "peaks",
        "out",
    ] {
        assert!(e.get(key).is_some(), "excite --json has no {key:?}: {e}");
    }
    assert_eq!(e["joints"], 6);
    assert_eq!(e["harmonics"], 5);
    assert_eq!(e["samples"], 1000);
    assert_eq!(e["parameters"].as_u64(), Some(puma560::BASE_COUNT as u64));
    let (after, before) =
        (e["condition"].as_f64().unwrap(), e["condition_initial"].as_f64().unwrap());
    assert!(after.is_finite() && after >= 1.0 && after < before, "{before} -> {after}");
    let c = e["coefficients"].as_array().unwrap();
    assert_eq!(c.len(), 6);
    assert_eq!(floats(&c[0]["a"]).len(), 5);
    assert_eq!(c[0]["name"], "waist");
    // The peaks the summary reports keep the model's limits (Table 2.21's speeds).
    for (p, l) in e["peaks"].as_array().unwrap().iter().zip(e["limits"].as_array().unwrap()) {
        assert!(p["qd"].as_f64().unwrap() <= 0.95 * l["qd"].as_f64().unwrap() * 1.002, "{p} {l}");
        let (q, range) = (floats(&p["q"]), floats(&l["q"]));
        assert!(q[0] >= range[0] && q[1] <= range[1], "{p} {l}");
    }

    let data = dir.path().join("data.csv");
    assert_eq!(with_torques(&traj, &data, true), 1000);
    let params = dir.path().join("params.json");
    let v = json(&[
        "identify",
        "robots/puma560.yaml",
        "--data",
        data.to_str().unwrap(),
        "--json",
        "--out",
        params.to_str().unwrap(),
    ]);
    for key in [
        "parameters",
        "condition",
        "residual_rms",
        "sigma",
        "samples",
        "trimmed",
        "derived",
        "cutoff",
        "friction",
    ] {
        assert!(v.get(key).is_some(), "identify --json has no {key:?}: {v}");
    }
    assert_eq!(v["samples"], 1000);
    assert_eq!(v["trimmed"], 0);
    assert_eq!(v["derived"], serde_json::json!({"qd": false, "qdd": false}));
    assert_eq!(floats(&v["residual_rms"]).len(), 6);
    assert!(v["condition"].as_f64().unwrap() >= 1.0);
    let parameters = v["parameters"].as_array().unwrap();
    assert_eq!(parameters.len(), puma560::BASE_COUNT);
    let largest = puma560::BASE_VALUES.iter().fold(0.0f64, |m, p| m.max(p.abs()));
    for (k, p) in parameters.iter().enumerate() {
        let mut keys: Vec<&str> = p.as_object().unwrap().keys().map(String::as_str).collect();
        keys.sort_unstable();
        assert_eq!(keys, ["estimate", "model", "name", "std"]);
        assert_eq!(p["name"], puma560::BASE_NAMES[k]);
        let want = puma560::BASE_VALUES[k];
        let model = p["model"].as_f64().unwrap();
        assert!(
            (model - want).abs() <= 1e-12 * want.abs().max(1e-6 * largest),
            "{model} vs {want}"
        );
        // The generated torque is the numeric engine's to rounding: the estimates are the
        // crate's parameters to 1e-8 (of the value, or 1e-6 of the largest for zeros).
        let got = p["estimate"].as_f64().unwrap();
        let err = (got - want).abs() / want.abs().max(1e-6 * largest);
        assert!(err < 1e-8, "{}: {got} vs {want} ({err:e})", puma560::BASE_NAMES[k]);
        assert!(p["std"].as_f64().unwrap() >= 0.0);
    }
    // --out: names and values, in torque_with's order; they give the crate's torque back.
    let out: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&params).unwrap()).unwrap();
    let names: Vec<&str> =
        out["names"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(names, puma560::BASE_NAMES);
    let values: [f64; puma560::BASE_COUNT] = floats(&out["values"]).try_into().unwrap();
    let (q, qd, qdd) = (
        [0.1, -0.4, 0.7, 0.2, -0.3, 1.1],
        [0.5, -1.0, 0.3, 0.2, 0.0, -0.7],
        [1.0, 0.5, -0.5, 2.0, 1.0, 0.3],
    );
    let (a, b) = (puma560::torque_with(&values, &q, &qd, &qdd), puma560::torque(&q, &qd, &qdd));
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-7 * y.abs().max(1.0), "{x} vs {y}");
    }

    // With friction columns: the crate's torque has none, so the friction estimates vanish
    // and the rigid-body ones stay.
    let f = json(&[
        "identify",
        "robots/puma560.yaml",
        "--data",
        data.to_str().unwrap(),
        "--json",
        "--friction",
    ]);
    assert_eq!(f["friction"], true);
    let mut rigid = 0;
    for p in f["parameters"].as_array().unwrap() {
        let name = p["name"].as_str().unwrap();
        let got = p["estimate"].as_f64().unwrap();
        match puma560::BASE_NAMES.iter().position(|n| *n == name) {
            Some(k) => {
                let want = puma560::BASE_VALUES[k];
                assert!(
                    (got - want).abs() < 1e-8 * want.abs().max(1e-6 * largest),
                    "{name}: {got} vs {want}"
                );
                rigid += 1;
            }
            None => {
                assert!(name.starts_with("FV") || name.starts_with("FC"), "{name}");
                assert!(got.abs() < 1e-8, "{name}: {got}");
                assert_ne!(p["model"].as_f64().unwrap(), 0.0, "{name}: the model has friction");
            }
        }
    }
    assert_eq!(rigid, puma560::BASE_COUNT);

    // Positions only: qd and qdd derived (and the filter's ends left out).
    let positions = dir.path().join("positions.csv");
    with_torques(&traj, &positions, false);
    let d =
        json(&["identify", "robots/puma560.yaml", "--data", positions.to_str().unwrap(), "--json"]);
    assert_eq!(d["derived"], serde_json::json!({"qd": true, "qdd": true}));
    assert_eq!(d["cutoff"], 10.0);
    assert_eq!(d["trimmed"], 20);
    assert_eq!(d["samples"], 960);
    for (k, p) in d["parameters"].as_array().unwrap().iter().enumerate() {
        let want = puma560::BASE_VALUES[k];
        if want.abs() > 0.01 * largest {
            let got = p["estimate"].as_f64().unwrap();
            assert!(
                (got - want).abs() < 1e-3 * want.abs(),
                "{}: {got} vs {want}",
                puma560::BASE_NAMES[k]
            );
        }
    }

    // The table.
    let out = symdyn(&["identify", "robots/puma560.yaml", "--data", data.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("puma560: 40 base parameters from 1000 samples"), "{text}");
    assert!(
        text.contains("parameter") && text.contains("estimate") && text.contains("std %"),
        "{text}"
    );
    let zz = text.lines().find(|l| l.starts_with("ZZR1 ")).unwrap_or_else(|| panic!("{text}"));
    assert!(zz.contains("3.93757"), "{zz}");
}

#[test]
fn the_excitation_summary_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let traj = dir.path().join("x.csv");
    let out = symdyn(&[
        "excite",
        "robots/stanford.yaml",
        "--out",
        traj.to_str().unwrap(),
        "--evaluations",
        "60",
        "--rate",
        "20",
        "--periods",
        "2",
        "--harmonics",
        "3",
        "--period",
        "6",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("3 harmonics, period 6 s"), "{text}");
    assert!(text.contains("columns scaled to unit norm"), "{text}");
    assert!(text.contains("random coefficients") && text.contains("optimised"), "{text}");
    assert!(text.contains("wrote 240 samples at 20 Hz"), "{text}");
    let csv = std::fs::read_to_string(&traj).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 241);
    assert!(rows[0].starts_with("t,q1,q2,q3,q4,q5,q6,qd1,"));
    // Two periods: the second repeats the first.
    assert_eq!(rows[1].split(',').count(), 19);
    let (a, b): (Vec<f64>, Vec<f64>) = (
        rows[5].split(',').skip(1).map(|c| c.parse().unwrap()).collect(),
        rows[125].split(',').skip(1).map(|c| c.parse().unwrap()).collect(),
    );
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-9, "{x} vs {y}");
    }
}

#[test]
fn bad_inputs_fail_with_a_message_that_names_them() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("bad.csv");
    let d = data.to_str().unwrap();
    let fails = |args: &[&str], want: &str| {
        let out = symdyn(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{args:?}:\n{err}\nwants {want:?}");
    };
    let header = "t,q1,q2,q3,q4,q5,q6,tau1,tau2,tau3,tau4,tau5,tau6";
    std::fs::write(
        &data,
        format!("{header}\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0,0,0,0,0,0\n"),
    )
    .unwrap();
    fails(
        &["identify", "robots/puma560.yaml", "--data", d],
        &format!("error: {d}:3: expected 13 comma-separated values"),
    );
    std::fs::write(&data, format!("{header}\n0,0,0,x,0,0,0,0,0,0,0,0,0\n")).unwrap();
    fails(
        &["identify", "robots/puma560.yaml", "--data", d],
        &format!("error: {d}:2:7: expected a finite number in column \"q3\", found \"x\""),
    );
    std::fs::write(&data, "t,q1,q2,q3,q4,q5,q6,tau1\n0,0,0,0,0,0,0,0\n").unwrap();
    fails(&["identify", "robots/puma560.yaml", "--data", d], "column tau2 is required");
    let mut rows = format!("{header}\n");
    for k in 0..50 {
        rows += &format!("{},0,0,0,0,0,0,0,0,0,0,0,0\n", k as f64 * 0.01);
    }
    std::fs::write(&data, format!("t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,tau1,tau2,tau3,tau4,tau5,tau6\n{}\n", ["0"; 25].join(","))).unwrap();
    fails(
        &["identify", "robots/puma560.yaml", "--data", d],
        "1 samples give 6 equations for 40 base parameters of 6 joints: identification needs at least 8 samples",
    );
    std::fs::write(&data, rows).unwrap();
    fails(
        &["identify", "robots/puma560.yaml", "--data", d, "--cutoff", "60"],
        "--cutoff: the cut-off must lie between 0 and the Nyquist frequency 50 Hz",
    );
    fails(
        &["identify", "robots/puma560.yaml", "--data", "/nonexistent/d.csv"],
        "/nonexistent/d.csv: cannot read the data file",
    );
    fails(
        &["excite", "robots/puma560.yaml", "--harmonics", "1"],
        "--harmonics: expected at least 2",
    );
    fails(&["excite", "robots/puma560.yaml", "--harmonics", "101"], "and at most 100, found 101");
    fails(&["excite", "robots/puma560.yaml", "--margin", "1"], "--margin: expected a fraction");
    fails(
        &["excite", "robots/puma560.yaml", "--period=-1"],
        "--period: expected a positive number of seconds",
    );
    fails(&["excite", "robots/puma560.yaml", "--rate", "0"], "--rate: expected a positive number");
    // Refused before any optimising: the work and the output would not be finite.
    fails(&["excite", "robots/puma560.yaml", "--rate", "1e12"], "at most 1e7");
    fails(&["excite", "robots/puma560.yaml", "--periods", "5000"], "--periods: expected at most");
    fails(
        &["excite", "robots/puma560.yaml", "--evaluations", "1000000000"],
        "--evaluations: expected at most",
    );
}
