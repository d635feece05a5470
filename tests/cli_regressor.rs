//! `symdyn regressor` and `symdyn build --friction` from the outside: the JSON contract,
//! the regressor at given states, and the errors.

mod common;

use common::{json, symdyn};

#[test]
fn the_json_lists_standard_and_base_parameters_with_their_groupings() {
    let v = json(&["regressor", "robots/puma560.yaml", "--json"]);
    assert_eq!(v["dof"], 6);
    assert_eq!(v["params"], 40);
    assert_eq!(v["standard"].as_array().unwrap().len(), 66);
    let base = v["base"].as_array().unwrap();
    assert_eq!(base.len(), 40);
    let zzr1 = base.iter().find(|b| b["name"] == "ZZR1").expect("ZZR1");
    assert!(zzr1["expression"].as_str().unwrap().starts_with("ZZ1 + Ia1 + YY2 + YY3"));
    assert!(zzr1["value"].as_f64().unwrap() > 0.0);
    assert_eq!(v["grouping"], "symbolic");
    // Friction by direction, as the Puma's Table 2.12 has it: four per joint.
    let f = json(&["regressor", "robots/puma560.yaml", "--json", "--friction"]);
    assert_eq!(f["params"], 64);
    assert!(f["base"].as_array().unwrap().iter().any(|b| b["name"] == "FCn3"));
}

#[test]
fn the_regressor_at_states_times_the_values_is_the_torque() {
    let dir = std::env::temp_dir().join(format!("symdyn-cli-regressor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let states = dir.join("s.json");
    let state = serde_json::json!([{"q": [0.1, 0.7, -2.2, 0.4, 0.9, -1.3],
        "qd": [0.8, -0.5, 1.1, 2.0, -1.7, 3.0], "qdd": [1.5, -2.0, 3.0, -4.0, 5.0, -6.0]}]);
    std::fs::write(&states, state.to_string()).unwrap();
    let s = states.to_string_lossy().into_owned();
    let v = json(&["regressor", "robots/puma560.yaml", "--json", "--states", &s]);
    let e = json(&["eval", "robots/puma560.yaml", "--states", &s, "--json"]);
    let values: Vec<f64> =
        v["base"].as_array().unwrap().iter().map(|b| b["value"].as_f64().unwrap()).collect();
    let y = v["at"][0]["regressor"].as_array().unwrap();
    for (row, tau) in y.iter().zip(e[0]["torque"].as_array().unwrap()) {
        let yp: f64 =
            row.as_array().unwrap().iter().zip(&values).map(|(a, b)| a.as_f64().unwrap() * b).sum();
        let tau = tau.as_f64().unwrap();
        assert!((yp - tau).abs() < 1e-9 * tau.abs().max(1.0), "{yp} vs {tau}");
    }
    // A state of the wrong length, and --states without --json, are errors that say so.
    std::fs::write(&states, r#"[{"q": [0.1, 0.2]}]"#).unwrap();
    let out = symdyn(&["regressor", "robots/puma560.yaml", "--json", "--states", &s]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("state 1: expected 6 values of q, found 2"), "{err}");
    let out = symdyn(&["regressor", "robots/puma560.yaml", "--states", &s]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("add --json"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_table_names_the_groupings() {
    let out = symdyn(&["regressor", "robots/puma560.yaml"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("66 standard parameters, 40 base parameters"), "{text}");
    assert!(
        text.contains("MXR2")
            && text.contains("MX2 + 0.4318 M3 + 0.4318 M4 + 0.4318 M5 + 0.4318 M6")
    );
    assert!(text.contains("no effect on the torque: XX1"), "{text}");
}

#[test]
fn build_with_friction_emits_the_friction_columns_and_says_so() {
    let dir = std::env::temp_dir().join(format!("symdyn-cli-friction-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.join("puma");
    let o = out.to_string_lossy().into_owned();
    let run = symdyn(&["build", "robots/puma560.yaml", "--friction", "--out", &o]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let lib = std::fs::read_to_string(out.join("src/lib.rs")).unwrap();
    assert!(lib.contains("symdyn build robots/puma560.yaml --friction"), "the header's command");
    assert!(lib.contains("\"FVp1\"") && lib.contains("let u0 = qd1;"));
    let plain =
        std::fs::read_to_string(common::root().join("generated/puma560/src/lib.rs")).unwrap();
    assert!(!plain.contains("\"FVp1\""), "without --friction there are no friction columns");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A floating base (`--floating`): the base's ten parameters first and all kept, `10 + 7`
/// per revolute body plus the armatures, grouped on samples, and at a state of `nq`
/// coordinates `Y · values` is `eval`'s torque.
#[test]
fn a_floating_base_has_a_regressor() {
    let v = json(&["regressor", "robots/hand3.urdf", "--floating", "--json"]);
    assert_eq!(v["dof"], 12);
    assert_eq!(v["params"], 65);
    assert_eq!(v["grouping"], "sampled");
    let standard = v["standard"].as_array().unwrap();
    assert_eq!(standard[0], "XX0");
    assert_eq!(standard[9], "M0");
    let dir = tempfile::tempdir().unwrap();
    let states = dir.path().join("s.json");
    let (w, x) = (0.8f64, 0.6f64);
    let q: Vec<f64> = [0.1, -0.2, 0.3, x, 0.0, 0.0, w].into_iter().chain([0.3; 6]).collect();
    let rates: Vec<f64> = (0..12).map(|k| 0.1 * k as f64 - 0.4).collect();
    let state = serde_json::json!([{"q": q, "qd": rates, "qdd": rates}]);
    std::fs::write(&states, state.to_string()).unwrap();
    let s = states.to_string_lossy().into_owned();
    let v = json(&["regressor", "robots/hand3.urdf", "--floating", "--json", "--states", &s]);
    let e = json(&["eval", "robots/hand3.urdf", "--floating", "--states", &s, "--json"]);
    let values: Vec<f64> =
        v["base"].as_array().unwrap().iter().map(|b| b["value"].as_f64().unwrap()).collect();
    let y = v["at"][0]["regressor"].as_array().unwrap();
    assert_eq!(y.len(), 12);
    for (row, tau) in y.iter().zip(e[0]["torque"].as_array().unwrap()) {
        let yp: f64 =
            row.as_array().unwrap().iter().zip(&values).map(|(a, b)| a.as_f64().unwrap() * b).sum();
        let tau = tau.as_f64().unwrap();
        assert!((yp - tau).abs() < 1e-9 * tau.abs().max(1.0), "{yp} vs {tau}");
    }
    // A quaternion far from unit norm is a mistake, not a rotation: refused, as `eval` does.
    let zero: Vec<f64> = [0.1, -0.2, 0.3, 0.0, 0.0, 0.0, 0.0].into_iter().chain([0.3; 6]).collect();
    std::fs::write(&states, serde_json::json!([{"q": zero, "qd": rates}]).to_string()).unwrap();
    let out = symdyn(&["regressor", "robots/hand3.urdf", "--floating", "--json", "--states", &s]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("state 1: q[3..7]") && err.contains("expected a unit quaternion"),
        "{err}"
    );
    let table = symdyn(&["regressor", "robots/hand3.urdf", "--floating"]);
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(text.contains("6 joints and a floating base"), "{text}");
    assert!(text.contains("the floating base's ten as link 0"), "{text}");
}
