//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the `symdyn` binary in the workspace root.
pub fn symdyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_symdyn")).args(args).current_dir(root()).output().unwrap()
}

/// Runs `symdyn`, expects success, and parses its standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = symdyn(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// A JSON array of numbers.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

/// Every entry of `got` is `want`'s to `tol` relative to the larger of 1 and `want`'s
/// largest entry.
pub fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    let scale = want.iter().fold(1.0_f64, |m, w| m.max(w.abs()));
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol * scale, "{what}: {g} vs {w} (scale {scale})");
    }
}

/// Compares `actual` with the golden file at `path` (relative to the root); with
/// `SYMDYN_BLESS=1` rewrites the file instead. Fails with a line diff.
pub fn assert_golden(path: &str, actual: &str) {
    let file = root().join(path);
    if std::env::var_os("SYMDYN_BLESS").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(file.parent().unwrap_or(Path::new("."))).unwrap();
        std::fs::write(&file, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&file).unwrap_or_default();
    if expected != actual {
        let mut diff = String::new();
        let (e, a): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
        for i in 0..e.len().max(a.len()) {
            match (e.get(i), a.get(i)) {
                (Some(x), Some(y)) if x == y => {}
                (x, y) => {
                    if let Some(x) = x {
                        diff += &format!("{:>5} - {x}\n", i + 1);
                    }
                    if let Some(y) = y {
                        diff += &format!("{:>5} + {y}\n", i + 1);
                    }
                }
            }
        }
        panic!("{path} is stale (rerun with SYMDYN_BLESS=1 to accept):\n{diff}");
    }
}

/// Joint 1's drive (puma560.yaml / Table 2.12).
pub fn j1_drive() -> symdyn_runtime::Drive {
    symdyn_runtime::Drive {
        jm: 200e-6,
        gear: -62.6111,
        km: 0.22,
        rm: 4.5,
        ki: -0.883,
        imax: 8.83,
        vmax: 38.9,
        encoder: 1000.0,
        friction: symdyn_runtime::Friction {
            viscous: symdyn_runtime::Directional::new(1.46e-3, 1.49e-3),
            coulomb: symdyn_runtime::Directional::new(0.435, -0.395),
            stiction: symdyn_runtime::Directional::new(0.569, -0.588),
        },
    }
}

/// The motors' friction as the joints feel it, `Gᵀ τ_f(G qd)`, written from the model's
/// motor-side values: motor velocities `w = G qd` (the joints' rates), `B w + Tc` by the
/// direction of `w` (nothing at rest), back through `Gᵀ`. Every motor of the robots it is
/// used on has a gear.
pub fn motor_friction(robot: &symdyn_compiler::Robot, rates: &[f64]) -> Vec<f64> {
    let g = robot.gear_matrix();
    let joints = robot.independent();
    let n = rates.len();
    let motor: Vec<f64> = (0..n)
        .map(|k| {
            let w: f64 = (0..n).map(|j| g[(k, j)] * rates[j]).sum();
            match joints[k].friction {
                Some(f) if w > 0.0 => f.viscous.pos * w + f.coulomb.pos,
                Some(f) if w < 0.0 => f.viscous.neg * w + f.coulomb.neg,
                _ => 0.0,
            }
        })
        .collect();
    (0..n).map(|j| (0..n).map(|k| g[(k, j)] * motor[k]).sum()).collect()
}
