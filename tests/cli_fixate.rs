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
}

#[test]
fn what_is_not_built_yet_says_so_and_files_are_written() {
    let pid = json(&["fixate", "--controller", "pid", "--peak-velocity", "0.84", "--json"]);
    let pkpk = pid["pkpk_px"].as_f64().unwrap();
    assert!(
        (pkpk - 90.0).abs() < 10.0,
        "PID on the standard motion: {pkpk} px (the book: about 90)"
    );
    let out = symdyn(&["fixate", "--controller", "lqg"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("not implemented yet"));
    let dir = tempfile::tempdir().unwrap();
    let (csv, svg) = (dir.path().join("f.csv"), dir.path().join("f.svg"));
    let out = symdyn(&["fixate", "--csv", csv.to_str().unwrap(), "--plot", svg.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(
        std::fs::read_to_string(csv).unwrap().starts_with("t_s,target_rad,camera_rad,error_px")
    );
    assert!(std::fs::read_to_string(svg).unwrap().starts_with("<svg"));
}
