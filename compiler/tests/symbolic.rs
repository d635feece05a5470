//! The symbolic DAGs against the numeric reference engine, every robot in `robots/`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{NumericEngine, SymbolicEngine};

mod common;
use common::{close, random_state, robots};

#[test]
fn symbolic_equals_numeric_on_ten_thousand_states_per_robot() {
    for (name, robot) in robots() {
        let num = NumericEngine::new(&robot);
        let sym = SymbolicEngine::new(&robot).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        for _ in 0..10_000 {
            let (q, qd, qdd) = random_state(&robot, &mut rng);
            let a = sym.evaluate(&q, &qd, &qdd).unwrap();
            let b = num.evaluate(&q, &qd, &qdd).unwrap();
            let tag = |f: &str| format!("{name} {f} at q = {q:?}");
            close(&tag("torque"), a.torque.as_slice(), b.torque.as_slice(), 1e-12);
            close(&tag("gravity"), a.gravity.as_slice(), b.gravity.as_slice(), 1e-12);
            close(&tag("coriolis"), a.coriolis.as_slice(), b.coriolis.as_slice(), 1e-12);
            close(&tag("inertia"), a.inertia.as_slice(), b.inertia.as_slice(), 1e-12);
            close(&tag("jacobian0"), a.jacobian0.as_slice(), b.jacobian0.as_slice(), 1e-12);
            close(&tag("fkine"), a.fkine.as_slice(), b.fkine.as_slice(), 1e-12);
        }
    }
}

/// `SymbolicEngine::function`, one tape per function, against the numeric engine (the
/// recursion, its `M⁻¹` by nalgebra), on the fixed robots and the floating ones; the
/// derivatives and the Coriolis matrix (central differences there) against the engine's
/// own family, whose DAGs they are, bit for bit.
#[test]
fn each_function_alone_is_the_numeric_engines() {
    let mut rng = ChaCha8Rng::seed_from_u64(45);
    for (name, robot) in robots().into_iter().chain(common::floating()) {
        let num = NumericEngine::new(&robot);
        let sym = SymbolicEngine::new(&robot).unwrap();
        let n = robot.nv();
        let z = vec![0.0; n];
        for _ in 0..20 {
            let (q, qd, qdd) = random_state(&robot, &mut rng);
            let e = num.evaluate(&q, &qd, &qdd).unwrap();
            let tau: Vec<f64> = e.torque.iter().map(|t| t + 0.5).collect();
            let f = num.family(&q, &qd, &qdd, Some(&tau)).unwrap();
            let m = num.mass(&q, &qd).unwrap();
            let rows = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
            let mut bias = e.coriolis.clone();
            bias += &e.gravity;
            let own = sym.family(&q, &qd, &qdd, None).unwrap();
            let mut derivatives = rows(&own.torque_dq);
            derivatives.extend(rows(&own.torque_dqd));
            let cases: [(&str, Vec<f64>, f64); 18] = [
                ("torque", e.torque.as_slice().to_vec(), 1e-12),
                ("gravity", e.gravity.as_slice().to_vec(), 1e-12),
                ("bias", bias.as_slice().to_vec(), 1e-12),
                ("coriolis", e.coriolis.as_slice().to_vec(), 1e-12),
                ("inertia", rows(&e.inertia), 1e-12),
                ("jacobian0", rows(&e.jacobian0), 1e-12),
                ("fkine", e.fkine.transpose().as_slice().to_vec(), 1e-12),
                ("torque_derivatives", derivatives, 0.0),
                ("coriolis_matrix", rows(&own.coriolis_matrix), 0.0),
                ("inverse_inertia", rows(&f.inverse_inertia), 1e-9),
                ("forward_dynamics", f.forward.unwrap().qdd.as_slice().to_vec(), 1e-9),
                ("com", m.com.as_slice().to_vec(), 1e-12),
                ("com_jacobian", rows(&m.com_jacobian), 1e-12),
                ("com_velocity", m.com_velocity.as_slice().to_vec(), 1e-12),
                ("kinetic_energy", vec![m.kinetic_energy], 1e-12),
                ("potential_energy", vec![m.potential_energy], 1e-12),
                ("centroidal_map", rows(&m.centroidal.map), 1e-12),
                ("centroidal_bias", m.centroidal.bias.as_slice().to_vec(), 1e-12),
            ];
            assert_eq!(cases.each_ref().map(|c| c.0), SymbolicEngine::FUNCTIONS);
            for (function, want, tol) in cases {
                // What a function does not read is not zeros here: the random state's qdd
                // for forward dynamics, a torque for the others.
                let got = sym.function(function, &q, &qd, &qdd, &tau).unwrap().expect(function);
                let tag = format!("{name} {function}");
                if tol == 0.0 {
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&got), bits(&want), "{tag}");
                } else {
                    close(&tag, &got, &want, tol);
                }
            }
        }
        assert_eq!(sym.function("pose", &vec![0.0; robot.nq()], &z, &z, &z).unwrap(), None);
        let short = sym.function("torque", &vec![0.0; robot.nq()], &z[1..], &z, &z);
        assert!(short.is_err(), "{name}: a short qd is an error");
    }
}
