//! `symdyn ops` and `symdyn eval --engine symbolic` from the outside.

mod common;

use common::{assert_golden, symdyn};

fn stdout(args: &[&str]) -> String {
    let out = symdyn(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn the_two_link_arm_operation_counts_are_golden() {
    let v: serde_json::Value =
        serde_json::from_str(&stdout(&["ops", "robots/planar2.yaml", "--json"])).unwrap();
    assert_golden(
        "tests/golden/planar2.ops.json",
        &(serde_json::to_string_pretty(&v).unwrap() + "\n"),
    );
}

#[test]
fn ops_json_has_the_contract_keys_and_the_puma_meets_its_target() {
    let v: serde_json::Value =
        serde_json::from_str(&stdout(&["ops", "robots/puma560.yaml", "--json"])).unwrap();
    for f in ["torque", "gravity", "inertia", "coriolis", "jacobian0", "fkine"] {
        for k in ["mul", "add", "trig"] {
            assert!(v["functions"][f][k].is_u64(), "functions.{f}.{k}");
        }
    }
    assert_eq!(v["terms"].as_array().unwrap().len(), 6);
    assert_eq!(v["reference"]["rne_general"]["mul"], 852);
    assert_eq!(v["reference"]["rne_general"]["add"], 738);
    let t = &v["functions"]["torque"];
    let total = t["mul"].as_u64().unwrap() + t["add"].as_u64().unwrap();
    assert!(total <= 600, "Puma torque needs {total} operations");
}

#[test]
fn the_ops_table_sets_the_general_rne_beside_ours() {
    let text = stdout(&["ops", "robots/puma560.yaml"]);
    assert!(text.contains("torque") && text.contains("852") && text.contains("738"), "{text}");
}

#[test]
fn the_symbolic_engine_gives_the_numeric_engine_results() {
    // arm7.urdf is a tree (a finger slides on link 5): its arm is the chain to `tool0`.
    for model in ["robots/puma560.yaml", "robots/stanford.yaml", "robots/arm7.urdf"] {
        let n = if model.ends_with("urdf") { 7 } else { 6 };
        let tip: &[&str] = if model.ends_with("urdf") { &["--tip", "tool0"] } else { &[] };
        let q: Vec<String> = (0..n).map(|i| format!("{}", 0.3 * i as f64 - 0.7)).collect();
        let qd: Vec<String> = (0..n).map(|i| format!("{}", 0.5 - 0.2 * i as f64)).collect();
        let (q, qd) = (q.join(","), qd.join(","));
        let args = |engine: &'static str| {
            let mut a = vec![
                "eval".to_string(),
                model.into(),
                "--q".into(),
                q.clone(),
                "--qd".into(),
                qd.clone(),
                "--qdd".into(),
                qd.clone(),
                "--engine".into(),
                engine.into(),
                "--json".into(),
            ];
            a.extend(tip.iter().map(|s| s.to_string()));
            a
        };
        let run = |engine| {
            let a = args(engine);
            let a: Vec<&str> = a.iter().map(String::as_str).collect();
            let v: serde_json::Value = serde_json::from_str(&stdout(&a)).unwrap();
            v
        };
        let (s, num) = (run("symbolic"), run("numeric"));
        for key in ["torque", "gravity", "coriolis", "inertia", "jacobian0", "fkine"] {
            let flat = |v: &serde_json::Value| -> Vec<f64> {
                let a = &v[0][key];
                a.as_array()
                    .unwrap()
                    .iter()
                    .flat_map(|x| match x.as_array() {
                        Some(r) => r.iter().map(|y| y.as_f64().unwrap()).collect::<Vec<_>>(),
                        None => vec![x.as_f64().unwrap()],
                    })
                    .collect()
            };
            for (a, b) in flat(&s).iter().zip(flat(&num)) {
                assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{model} {key}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn a_broken_pipe_is_not_an_error() {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["ops", "robots/puma560.yaml"])
        .current_dir(common::root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
}

/// A floating base's counts: every function, `floating_torque` and the identification
/// family among them, the grouped recursion no dearer than the general one, and why there
/// are no sum-of-products terms.
#[test]
fn ops_counts_a_floating_base() {
    let out = symdyn(&["ops", "robots/hand3.urdf", "--floating"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("6 joints and a floating base"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("floating_torque ")), "{text}");
    for f in ["regressor ", "torque_with ", "torque_with_derivatives "] {
        assert!(text.lines().any(|l| l.starts_with(f)), "{f}: {text}");
    }
    assert!(text.contains("no sum of products"), "{text}");
    // The emitted torque, folded at the base parameters, is cheaper than the general one.
    let row = |name: &str| -> Option<usize> {
        let line = text.lines().find(|l| l.starts_with(name))?;
        line[name.len()..].split_whitespace().nth(2)?.parse().ok()
    };
    let (grouped, general) = (row("torque ").unwrap(), row("torque (general)").unwrap());
    assert!(grouped < general, "{grouped} vs {general}: {text}");
}
