//! The centroidal momentum (`centroidal_map`, `centroidal_bias`, `centroidal_inertia`)
//! three ways: the symbolic DAGs (composite inertias of the subtrees about the world's
//! origin) against the numeric engine (each body's momentum about the centre of mass,
//! summed body by body: `A_G v` is the robot's total momentum); the linear rows against
//! `m · com_jacobian`; and the bias against central differences of `A_G(q(t)) v` along
//! `integrate` at constant `v`.

mod common;

use common::close;
use nalgebra::DVector;
use symdyn_compiler::{NumericEngine, SymbolicEngine};

use common::every_robot;

#[test]
fn the_centroidal_momentum_is_the_bodies_summed() {
    for (name, robot) in every_robot() {
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let numeric = NumericEngine::new(&robot);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(11);
        for _ in 0..100 {
            let (q, qd, _) = common::random_state(&robot, &mut rng);
            let (s, n) =
                (symbolic.centroidal(&q, &qd).unwrap(), numeric.centroidal(&q, &qd).unwrap());
            let (sm, nm) = (s.map.transpose(), n.map.transpose());
            close(&format!("{name} A_G"), sm.as_slice(), nm.as_slice(), 1e-12);
            let h = &s.map * DVector::from_column_slice(&qd);
            close(&format!("{name} A_G v"), h.as_slice(), n.momentum.as_slice(), 1e-12);
            close(&format!("{name} bias"), s.bias.as_slice(), n.bias.as_slice(), 1e-11);
            close(&format!("{name} inertia"), s.inertia.as_slice(), n.inertia.as_slice(), 1e-12);
            let mass = numeric.mass(&q, &qd).unwrap();
            let linear = mass.com_jacobian * mass.total_mass;
            let rows = s.map.rows(0, 3).into_owned();
            close(&format!("{name} m J_com"), rows.as_slice(), linear.as_slice(), 1e-12);
        }
    }
}

#[test]
fn the_bias_is_the_rate_of_the_momentum_at_rest_accelerations() {
    for (name, robot) in every_robot() {
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(12);
        for _ in 0..10 {
            let (q, qd, _) = common::random_state(&robot, &mut rng);
            let h = |t: f64| {
                let step: Vec<f64> = qd.iter().map(|v| v * t).collect();
                let q = robot.integrate(&q, &step).unwrap();
                symbolic.centroidal(&q, &qd).unwrap().map * DVector::from_column_slice(&qd)
            };
            let d = 1e-5;
            let rate = (h(d) - h(-d)) / (2.0 * d);
            let bias = symbolic.centroidal(&q, &qd).unwrap().bias;
            close(&format!("{name} Ȧ_G v"), rate.as_slice(), bias.as_slice(), 1e-6);
        }
    }
}
