//! `symdyn significance` from the outside: the JSON contract, thresholds, errors, SVG.

mod common;

use common::{json, symdyn};

#[test]
fn the_json_has_the_contract_keys_and_the_book_findings() {
    let v = json(&[
        "significance",
        "robots/puma560.yaml",
        "--samples",
        "2000",
        "--seed",
        "3",
        "--json",
    ]);
    assert_eq!(v["samples"], 2000);
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 6);
    let mut kept5 = 0;
    let mut total = 0;
    for (i, j) in joints.iter().enumerate() {
        assert_eq!(j["joint"], i + 1);
        total += j["terms"].as_u64().unwrap();
        let top = j["top"].as_array().unwrap();
        assert_eq!(top.len(), 5);
        for t in top {
            assert!(t["term"].is_string() && t["coeff"].is_f64() && t["nominal"].is_f64());
        }
        let nominal: Vec<f64> = top.iter().map(|t| t["nominal"].as_f64().unwrap()).collect();
        assert!(nominal.windows(2).all(|w| w[0] >= w[1]), "top terms most significant first");
        let cull = j["cull"].as_array().unwrap();
        let thresholds: Vec<f64> = cull.iter().map(|c| c["threshold"].as_f64().unwrap()).collect();
        assert!(thresholds.contains(&0.05) && thresholds.contains(&0.01));
        for c in cull {
            for k in ["kept", "err_mean", "err_std", "err_max", "tau_rms"] {
                assert!(c[k].is_number(), "{k}");
            }
        }
        kept5 += cull.iter().find(|c| c["threshold"] == 0.05).unwrap()["kept"].as_u64().unwrap();
    }
    assert!(kept5 * 100 < 8 * total, "{kept5} of {total} kept at 5 %");
    let std = |j: usize, t: f64| {
        joints[j]["cull"].as_array().unwrap().iter().find(|c| c["threshold"] == t).unwrap()["err_std"].as_f64().unwrap()
    };
    assert!((0..6).all(|j| std(1, 0.05) >= std(j, 0.05)), "joint 2's 5 % error is the largest");
    assert!(std(1, 0.05) > 3.0 * std(1, 0.01));
}

#[test]
fn asked_and_command_line_thresholds_join_the_list() {
    let v = json(&[
        "significance",
        "robots/puma560.yaml",
        "--samples",
        "300",
        "--thresholds",
        "0.2,0.001",
        "--cull-joint",
        "3=0.03",
        "--top",
        "2",
        "--json",
    ]);
    let j3 = &v["joints"][2];
    let thresholds: Vec<f64> =
        j3["cull"].as_array().unwrap().iter().map(|c| c["threshold"].as_f64().unwrap()).collect();
    for t in [0.2, 0.05, 0.03, 0.01, 0.001] {
        assert!(thresholds.contains(&t), "{t} in {thresholds:?}");
    }
    assert_eq!(j3["threshold"], 0.03);
    assert_eq!(v["joints"][1]["threshold"], 0.01, "the model's own joint-2 threshold");
    assert_eq!(j3["top"].as_array().unwrap().len(), 2);
    // Kept terms fall as the threshold rises.
    let kept: Vec<u64> =
        j3["cull"].as_array().unwrap().iter().map(|c| c["kept"].as_u64().unwrap()).collect();
    assert!(kept.windows(2).all(|w| w[0] <= w[1]), "thresholds listed high to low: {kept:?}");
}

#[test]
fn the_same_seed_gives_the_same_report() {
    let a = json(&[
        "significance",
        "robots/stanford.yaml",
        "--samples",
        "500",
        "--seed",
        "9",
        "--json",
    ]);
    let b = json(&[
        "significance",
        "robots/stanford.yaml",
        "--samples",
        "500",
        "--seed",
        "9",
        "--json",
    ]);
    assert_eq!(a, b);
}

#[test]
fn missing_limits_are_a_clear_error_and_nominal_values_fix_it() {
    // arm7.urdf is a tree (a finger slides on link 5): its arm is the chain to `tool0`.
    let arm = ["robots/arm7.urdf", "--tip", "tool0"];
    let out = symdyn(&[&["significance"][..], &arm, &["--samples", "100"]].concat());
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("links[0].limits.qdd") && err.contains("--nominal-qd"), "{err}");
    let v = json(
        &[
            &["significance"][..],
            &arm,
            &["--samples", "100", "--nominal-qd", "1,1,1,1,1,1,1"],
            &["--nominal-qdd", "2,2,2,2,2,2,2", "--json"],
        ]
        .concat(),
    );
    assert_eq!(v["joints"].as_array().unwrap().len(), 7);
}

#[test]
fn the_tables_and_the_histogram() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("h.svg");
    let out = symdyn(&[
        "significance",
        "robots/puma560.yaml",
        "--samples",
        "200",
        "--histogram",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Table 2.22") && text.contains("Table 2.24") && text.contains("C2"),
        "{text}"
    );
    let svg = std::fs::read_to_string(svg).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("log10 |coefficient|") && svg.contains("<rect")
    );
}
