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
        assert!(r["book"].is_number() && r["ours"].is_number(), "{r}");
    }
}

#[test]
fn the_rows_this_session_supplies_are_close_to_the_book() {
    let all = rows(&["reproduce", "--json"]);
    let get = |id: &str| {
        all.iter().find(|r| r["id"] == id).unwrap_or_else(|| panic!("row {id}"))["ours"]
            .as_f64()
            .unwrap()
    };
    let within = |id: &str, want: f64, rel: f64| {
        let got = get(id);
        assert!((got - want).abs() <= rel * want.abs(), "{id}: {got} vs {want}");
    };
    within("gravity-qn-j2", 31.6399, 1e-5);
    within("j6-velocity-loop-dc-gain", 12.8, 0.02);
    within("j6-velocity-loop-pole", 137.0, 0.08);
    within("dac-usable-range", 0.88, 0.01);
    for (j, v) in [120.0, 163.0, 129.0, 406.0, 366.0, 440.0].iter().enumerate() {
        within(&format!("j{}-vsat-speed", j + 1), *v, 0.01);
    }
    within("j6-dvl-pole-real", 0.384, 1e-6);
    within("j6-dvl-pole-complex-abs", 0.564, 0.01);
}

#[test]
fn only_filters_by_prefix_and_the_table_reads() {
    let some = rows(&["reproduce", "--json", "--only", "j6-dvl"]);
    assert_eq!(some.len(), 2);
    let out = symdyn(&["reproduce"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("book") && text.contains("ours") && text.contains("gravity-qn-j2"));
}
