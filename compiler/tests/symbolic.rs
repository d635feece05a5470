//! The symbolic DAGs against the numeric reference engine, every robot in `robots/`.

use std::f64::consts::PI;
use std::path::PathBuf;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, JointKind, NumericEngine, Robot, SymbolicEngine, load};

fn robots() -> Vec<(String, Robot)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let mut out = Vec::new();
    let mut entries: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for path in entries {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext == "yaml" || ext == "urdf" {
            let r = load(&path, &ChainSelection::default()).unwrap_or_else(|e| panic!("{e}"));
            out.push((path.file_name().unwrap().to_string_lossy().into_owned(), r));
        }
    }
    assert!(out.len() >= 6);
    out
}

/// `|a − b| <= tol · max(1, |b|)` elementwise: relative, or absolute near zero.
fn assert_close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * y.abs().max(1.0), "{what}: {x} vs {y} (diff {:e})", x - y);
    }
}

#[test]
fn symbolic_equals_numeric_on_ten_thousand_states_per_robot() {
    for (name, robot) in robots() {
        let num = NumericEngine::new(&robot);
        let sym = SymbolicEngine::new(&robot).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        for _ in 0..10_000 {
            let q: Vec<f64> = robot
                .joints
                .iter()
                .map(|j| {
                    let (lo, hi) = j.limits.q.unwrap_or(match j.kind {
                        JointKind::Revolute => (-PI, PI),
                        JointKind::Prismatic => (-0.5, 0.5),
                    });
                    rng.random_range(lo..=hi)
                })
                .collect();
            let qd: Vec<f64> = (0..robot.dof()).map(|_| rng.random_range(-3.0..3.0)).collect();
            let qdd: Vec<f64> = (0..robot.dof()).map(|_| rng.random_range(-10.0..10.0)).collect();
            let a = sym.evaluate(&q, &qd, &qdd).unwrap();
            let b = num.evaluate(&q, &qd, &qdd).unwrap();
            let tag = |f: &str| format!("{name} {f} at q = {q:?}");
            assert_close(&tag("torque"), a.torque.as_slice(), b.torque.as_slice(), 1e-12);
            assert_close(&tag("gravity"), a.gravity.as_slice(), b.gravity.as_slice(), 1e-12);
            assert_close(&tag("coriolis"), a.coriolis.as_slice(), b.coriolis.as_slice(), 1e-12);
            assert_close(&tag("inertia"), a.inertia.as_slice(), b.inertia.as_slice(), 1e-12);
            assert_close(&tag("jacobian0"), a.jacobian0.as_slice(), b.jacobian0.as_slice(), 1e-12);
            assert_close(&tag("fkine"), a.fkine.as_slice(), b.fkine.as_slice(), 1e-12);
        }
    }
}
