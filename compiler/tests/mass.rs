//! The mass family (`com`, `com_jacobian`, `com_velocity`, `kinetic_energy`,
//! `potential_energy`, the total mass) three ways: the symbolic DAGs against the numeric
//! engine (the centre body by body, the Jacobian from each body's point velocities, the
//! kinetic energy from its own `M`), the Jacobian against central differences of the
//! numeric centre along `integrate`, and the total against the model's bodies.

mod common;

use common::close;
use symdyn_compiler::{NumericEngine, SymbolicEngine};

use common::every_robot;

#[test]
fn the_mass_family_is_the_numeric_engines_on_every_robot() {
    for (name, robot) in every_robot() {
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
    for (name, robot) in every_robot() {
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
    for (name, robot) in every_robot() {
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

/// Along a simulated motion the energy changes by the work the joints' torques do,
/// `E(T) − E(0) = ∫ q̇ᵀ τ dt` (no friction): RK4 on the symbolic forward dynamics (the
/// `LDLᵀ` program), the work integrated with the state, a floating base through
/// `integrate` with its six coordinates unforced.
#[test]
fn the_energy_changes_by_the_work_of_the_torques() {
    let robots = [
        ("puma560.yaml".to_string(), common::robot("puma560.yaml")),
        ("stanford.yaml".to_string(), common::robot("stanford.yaml")),
        ("torso2.yaml".to_string(), common::robot("torso2.yaml")),
    ];
    let floating = common::floating().into_iter().filter(|(n, _)| n.starts_with("puma560"));
    for (name, robot) in robots.into_iter().chain(floating) {
        let engine = SymbolicEngine::new(&robot).unwrap();
        let nv = robot.nv();
        let first = robot.velocity_offset();
        let energy = |q: &[f64], qd: &[f64]| {
            let m = engine.mass(q, qd).unwrap();
            m.kinetic_energy + m.potential_energy
        };
        let tau = |t: f64| -> Vec<f64> {
            (0..nv)
                .map(|k| if k < first { 0.0 } else { 0.5 * (3.0 * t + k as f64).sin() })
                .collect()
        };
        // d/dt (q, q̇, W) = (q̇, q̈(q, q̇, τ), q̇ᵀ τ); q moves on its configuration space.
        let rate = |q: &[f64], qd: &[f64], t: f64| {
            let tau = tau(t);
            let zero = vec![0.0; nv];
            let f = engine.family(q, qd, &zero, Some(&tau)).unwrap().forward.unwrap();
            let power: f64 = qd.iter().zip(&tau).map(|(a, b)| a * b).sum();
            (f.qdd.as_slice().to_vec(), power)
        };
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(8);
        let (mut q, mut qd, _) = common::random_state(&robot, &mut rng);
        let (e0, mut work) = (energy(&q, &qd), 0.0);
        let (dt, steps) = (1e-3, 500);
        let moved = |q: &[f64], v: &[f64], s: f64| {
            robot.integrate(q, &v.iter().map(|x| s * x).collect::<Vec<_>>()).unwrap()
        };
        let add = |a: &[f64], b: &[f64], s: f64| -> Vec<f64> {
            a.iter().zip(b).map(|(x, y)| x + s * y).collect()
        };
        for step in 0..steps {
            let t = step as f64 * dt;
            let (a1, p1) = rate(&q, &qd, t);
            let v2 = add(&qd, &a1, dt / 2.0);
            let (a2, p2) = rate(&moved(&q, &qd, dt / 2.0), &v2, t + dt / 2.0);
            let v3 = add(&qd, &a2, dt / 2.0);
            let (a3, p3) = rate(&moved(&q, &v2, dt / 2.0), &v3, t + dt / 2.0);
            let v4 = add(&qd, &a3, dt);
            let (a4, p4) = rate(&moved(&q, &v3, dt), &v4, t + dt);
            // The configuration along the averaged velocity, the rates along the averaged
            // acceleration (RK4 on the tangent space, in `integrate` steps).
            let v: Vec<f64> =
                (0..nv).map(|k| (qd[k] + 2.0 * v2[k] + 2.0 * v3[k] + v4[k]) / 6.0).collect();
            let a: Vec<f64> =
                (0..nv).map(|k| (a1[k] + 2.0 * a2[k] + 2.0 * a3[k] + a4[k]) / 6.0).collect();
            q = moved(&q, &v, dt);
            qd = add(&qd, &a, dt);
            work += dt * (p1 + 2.0 * p2 + 2.0 * p3 + p4) / 6.0;
        }
        let e1 = energy(&q, &qd);
        let scale = e0.abs().max(e1.abs()).max(work.abs()).max(1.0);
        let gap = (e1 - e0 - work).abs() / scale;
        assert!(gap < 1e-6, "{name}: E changed by {} against the work {work} ({gap:e})", e1 - e0);
        assert!(work.abs() > 1e-3, "{name}: the torques did work ({work})");
    }
}
