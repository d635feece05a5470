//! The committed Puma crate's culled torque and split form against what they stand for.

mod common;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{
    ChainSelection, NumericEngine, Peaks, SymbolicDynamics, Var, culled, expand, load, rank,
};

fn random(rng: &mut ChaCha8Rng, scale: f64) -> [f64; 6] {
    std::array::from_fn(|_| rng.random_range(-scale..scale))
}

#[test]
fn torque_culled_is_the_culled_sum_of_products_at_the_model_thresholds() {
    let robot =
        load(&common::root().join("robots/puma560.yaml"), &ChainSelection::default()).unwrap();
    let d = SymbolicDynamics::new(&robot).unwrap();
    let peaks = Peaks::from_limits(&robot).unwrap();
    let cull = robot.cull.clone().unwrap();
    let polys: Vec<_> = expand(&d.arena, &d.torque, 6)
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, p)| culled(&rank(&robot, p, &peaks), cull.threshold(i + 1)))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for _ in 0..2000 {
        let (q, qd, qdd) = (random(&mut rng, 3.0), random(&mut rng, 2.0), random(&mut rng, 10.0));
        let at = |v: Var| match v {
            Var::Sin(j) => q[j as usize].sin(),
            Var::Cos(j) => q[j as usize].cos(),
            Var::Q(j) => q[j as usize],
            Var::Qd(j) => qd[j as usize],
            Var::Qdd(j) => qdd[j as usize],
            Var::Tau(_) | Var::Param(_) => f64::NAN,
        };
        let got = puma560::torque_culled(&q, &qd, &qdd);
        for i in 0..6 {
            let scale: f64 = polys[i].terms.iter().map(|(m, c)| (c * m.eval(&at)).abs()).sum();
            let want = polys[i].eval(&at);
            assert!(
                (got[i] - want).abs() <= 1e-12 * scale.max(1.0),
                "joint {}: {} vs {want}",
                i + 1,
                got[i]
            );
        }
    }
}

#[test]
fn torque_from_coefficients_is_torque() {
    let robot =
        load(&common::root().join("robots/puma560.yaml"), &ChainSelection::default()).unwrap();
    let engine = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    for _ in 0..10_000 {
        let (q, qd, qdd) = (random(&mut rng, 3.0), random(&mut rng, 3.0), random(&mut rng, 10.0));
        let c = puma560::coefficients(&q);
        let a = puma560::torque_from(&c, &qd, &qdd);
        let b = puma560::torque(&q, &qd, &qdd);
        let e = engine.torque(&q, &qd, &qdd).unwrap();
        for i in 0..6 {
            assert!(
                (a[i] - b[i]).abs() <= 1e-12 * b[i].abs().max(1.0),
                "joint {}: {} vs {}",
                i + 1,
                a[i],
                b[i]
            );
            assert!((a[i] - e[i]).abs() <= 1e-12 * e[i].abs().max(1.0));
        }
        // Coefficients refreshed once serve many rates and accelerations.
        let (qd2, qdd2) = (random(&mut rng, 3.0), random(&mut rng, 10.0));
        let a2 = puma560::torque_from(&c, &qd2, &qdd2);
        let b2 = puma560::torque(&q, &qd2, &qdd2);
        assert!(a2.iter().zip(&b2).all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0)));
    }
}
