//! The symbolic DAGs against the numeric reference engine, every robot in `robots/`.

use std::f64::consts::PI;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{JointKind, NumericEngine, SymbolicEngine};

mod common;
use common::robots;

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
                .independent()
                .into_iter()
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
