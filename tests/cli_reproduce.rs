//! `symdyn reproduce`: the row contract, and rows that must sit near the book.

mod common;

use common::symdyn;

fn rows(args: &[&str]) -> Vec<serde_json::Value> {
    let out = symdyn(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap().as_array().unwrap().clone()
}

#[test]
fn every_row_has_the_contract_fields() {
    let all = rows(&["reproduce", "--json"]);
    assert!(all.len() >= 15);
    for r in &all {
        for k in ["id", "unit", "source", "note"] {
            assert!(r[k].is_string(), "{k} in {r}");
        }
        assert!(r["ours"].is_number(), "{r}");
        // A book value lost in the text extraction is null, and the note says so.
        assert!(r["book"].is_number() || r["note"].as_str().unwrap().contains("lost"), "{r}");
    }
}

#[test]
fn the_json_rows_are_the_librarys() {
    // The numbers against the book are checked in experiments/tests/reproduce.rs; the CLI
    // prints the library's rows, every field, `book` null where it was lost.
    let all = rows(&["reproduce", "--json"]);
    let lib = symdyn_experiments::reproduce::reproduce(&Default::default()).unwrap();
    assert_eq!(all.len(), lib.len());
    for (r, l) in all.iter().zip(&lib) {
        assert_eq!(r["id"], l.id.as_str());
        // serde_json's reader (without `float_roundtrip`) may land an ulp away.
        let same = |json: &serde_json::Value, x: f64| match json.as_f64() {
            Some(v) => (v - x).abs() <= 4.0 * f64::EPSILON * x.abs(),
            None => json.is_null() && !x.is_finite(),
        };
        assert!(same(&r["ours"], l.ours) && same(&r["book"], l.book), "{r} vs {l:?}");
        assert_eq!((r["unit"].as_str(), r["source"].as_str()), (Some(l.unit), Some(l.source)));
        assert_eq!(r["note"], l.note.as_str());
    }
}

#[test]
fn the_fixation_rows_reproduce_the_book_and_table_7_1_collapses() {
    let all = rows(&["reproduce", "--json", "--only", "fix-"]);
    let get = |id: &str| {
        all.iter().find(|r| r["id"] == id).unwrap_or_else(|| panic!("row {id}"))["ours"]
            .as_f64()
            .unwrap()
    };
    assert!((get("fix-poleplace-pkpk-px") - 28.0).abs() < 28.0 * 0.15);
    assert!((get("fix-pid-pkpk-px") - 90.0).abs() < 9.0);
    // Table 7.1's shape: proportional to the target's speed while the axis keeps up...
    let (a, b, c) = (get("fix-table7.1-v0.25"), get("fix-table7.1-v0.5"), get("fix-table7.1-v1"));
    assert!((b / a - 2.0).abs() < 0.2 && (c / b - 2.0).abs() < 0.3, "{a} {b} {c}");
    // ...then a collapse once the actuator saturates (the book: "very large error").
    assert!(get("fix-table7.1-v2") > 10.0 * c, "{}", get("fix-table7.1-v2"));
}

#[test]
fn only_filters_by_prefix_and_the_table_reads() {
    let some = rows(&["reproduce", "--json", "--only", "j6-dvl"]);
    assert_eq!(some.len(), 2);
    let out = symdyn(&["reproduce"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("book") && text.contains("ours") && text.contains("gravity-qn-j2"));
}

#[test]
fn the_rows_move_with_the_model_parameters() {
    // A larger joint-6 torque constant raises the velocity loop's gain and pole (eq. 2.77).
    let text = std::fs::read_to_string(common::root().join("robots/puma560.yaml")).unwrap();
    let changed = text.replace(
        "Km: 0.0534, Rm: 5.1, Lm: 0.83e-3, Ki: -0.449",
        "Km: 0.060, Rm: 5.1, Lm: 0.83e-3, Ki: -0.449",
    );
    assert_ne!(text, changed);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("puma.yaml");
    std::fs::write(&file, changed).unwrap();
    let pole = |args: &[&str]| {
        let all = rows(args);
        all.iter().find(|r| r["id"] == "j6-velocity-loop-pole").unwrap()["ours"].as_f64().unwrap()
    };
    let (a, b) = (
        pole(&["reproduce", "--json"]),
        pole(&["reproduce", "--json", "--model", file.to_str().unwrap()]),
    );
    assert!(b > a * 1.05, "{a} -> {b}");
    // The gravity row is the same physics through the numeric engine.
    let g =
        rows(&["reproduce", "--json", "--model", "robots/puma560.yaml", "--only", "gravity-qn-j2"]);
    assert!((g[0]["ours"].as_f64().unwrap() - 31.6399).abs() < 1e-4);
}

#[test]
fn the_fixation_rows_run_on_the_models_joint_6() {
    // Four times joint 6's Coulomb and breakaway friction: the feed-forward loop's digital
    // velocity loop fights more stick–slip, and its error grows (the rows follow --model).
    let text = std::fs::read_to_string(common::root().join("robots/puma560.yaml")).unwrap();
    let changed = text
        .replace(
            "coulomb:  {pos: 3.96e-3, neg: -10.5e-3}",
            "coulomb:  {pos: 15.84e-3, neg: -42e-3}",
        )
        .replace(
            "stiction: {pos: 5.44e-3, neg: -9.21e-3}",
            "stiction: {pos: 21.76e-3, neg: -36.84e-3}",
        );
    assert!(changed.contains("pos: 15.84e-3") && changed.contains("pos: 21.76e-3"), "replaced");
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("puma.yaml");
    std::fs::write(&file, changed).unwrap();
    let rms = |extra: &[&str]| {
        let mut args = vec!["reproduce", "--json", "--only", "fix-feedforward-rms"];
        args.extend_from_slice(extra);
        rows(&args)[0]["ours"].as_f64().unwrap()
    };
    let (a, b) = (rms(&[]), rms(&["--model", file.to_str().unwrap()]));
    assert!(b > 1.5 * a, "{a} -> {b}");
}
