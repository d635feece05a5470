//! The mass family (`com`, `com_jacobian`, `com_velocity`, `kinetic_energy`,
//! `potential_energy`, the total mass) three ways: the symbolic DAGs against the numeric
//! engine (the centre body by body, the Jacobian from each body's point velocities, the
//! kinetic energy from its own `M`), the Jacobian against central differences of the
//! numeric centre along `integrate`, and the total against the model's bodies.

mod common;

use common::close;
use symdyn_compiler::{NumericEngine, SymbolicEngine};

#[test]
fn the_mass_family_is_the_numeric_engines_on_every_robot() {
    let mut all = common::robots();
    all.extend(common::floating());
    for (name, robot) in all {
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let numeric = NumericEngine::new(&robot);
        let total: f64 = robot.joints.iter().map(|j| j.body.mass).sum::<f64>()
            + robot.floating.as_ref().map_or(0.0, |b| b.mass);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(5);
        for _ in 0..200 {
            let (q, qd, _) = common::random_state(&robot, &mut rng);
            let (s, n) = (symbolic.mass(&q, &qd).unwrap(), numeric.mass(&q, &qd).unwrap());
            assert!((s.total_mass - total).abs() <= 1e-12 * total, "{name}: total mass");
            assert_eq!(s.total_mass, n.total_mass, "{name}");
            close(&format!("{name} com"), s.com.as_slice(), n.com.as_slice(), 1e-12);
            let (sj, nj) = (s.com_jacobian.transpose(), n.com_jacobian.transpose());
            close(&format!("{name} com_jacobian"), sj.as_slice(), nj.as_slice(), 1e-12);
            let v = s.com_velocity;
            close(&format!("{name} com_velocity"), v.as_slice(), n.com_velocity.as_slice(), 1e-12);
            close(&format!("{name} T"), &[s.kinetic_energy], &[n.kinetic_energy], 1e-11);
            close(&format!("{name} V"), &[s.potential_energy], &[n.potential_energy], 1e-11);
        }
    }
}

/// `com_jacobian` column `k` is the centre's rate along velocity coordinate `k` (the
/// joints' angles, a floating base's `integrate` directions): central differences.
#[test]
fn the_com_jacobian_is_the_centres_rate_along_integrate() {
    let mut all = common::robots();
    all.extend(common::floating());
    for (name, robot) in all {
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let numeric = NumericEngine::new(&robot);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(6);
        for _ in 0..20 {
            let (q, qd, _) = common::random_state(&robot, &mut rng);
            let j = symbolic.mass(&q, &qd).unwrap().com_jacobian;
            let h = 1e-6;
            for k in 0..robot.nv() {
                let mut e = vec![0.0; robot.nv()];
                let at = |s: f64, e: &mut Vec<f64>| {
                    e[k] = s;
                    let q = robot.integrate(&q, e).unwrap();
                    numeric.mass(&q, &qd).unwrap().com
                };
                let d = (at(h, &mut e) - at(-h, &mut e)) / (2.0 * h);
                let column: Vec<f64> = j.column(k).iter().copied().collect();
                close(&format!("{name} ∂com/∂v{k}"), &column, d.as_slice(), 1e-8);
            }
        }
    }
}

/// The gravity torque is the potential energy's gradient along the velocity coordinates
/// (`G = ∂V/∂q`, the base's rows along `integrate`): the energy and the dynamics agree.
#[test]
fn gravity_is_the_gradient_of_the_potential_energy() {
    let mut all = common::robots();
    all.extend(common::floating());
    for (name, robot) in all {
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(7);
        for _ in 0..20 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let g = symbolic.evaluate(&q, &qd, &qdd).unwrap().gravity;
            let h = 1e-6;
            let grad: Vec<f64> = (0..robot.nv())
                .map(|k| {
                    let mut e = vec![0.0; robot.nv()];
                    let mut at = |s: f64| {
                        e[k] = s;
                        let q = robot.integrate(&q, &e).unwrap();
                        symbolic.mass(&q, &qd).unwrap().potential_energy
                    };
                    (at(h) - at(-h)) / (2.0 * h)
                })
                .collect();
            close(&format!("{name} G = ∂V/∂q"), &grad, g.as_slice(), 1e-7);
        }
    }
}
