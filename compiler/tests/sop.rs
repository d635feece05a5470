//! The sum-of-products form against the factored DAGs it was expanded from, and its split
//! into M, C qd and G against the separately built inertia, Coriolis and gravity DAGs.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{NumericEngine, Robot, SymbolicDynamics, Var, expand, split};

mod common;
use common::{random_state, robots};
/// The value of every variable at a state.
fn vars<'a>(
    robot: &'a Robot,
    q: &'a [f64],
    qd: &'a [f64],
    qdd: &'a [f64],
) -> impl Fn(Var) -> f64 + 'a {
    move |v| match v {
        Var::Sin(j) => (q[j as usize] + robot.independent()[j as usize].offset).sin(),
        Var::Cos(j) => (q[j as usize] + robot.independent()[j as usize].offset).cos(),
        Var::Q(j) => q[j as usize],
        Var::Qd(j) => qd[j as usize],
        Var::Qdd(j) => qdd[j as usize],
        Var::Tau(_) | Var::Param(_) => f64::NAN,
    }
}
#[test]
fn the_expansion_equals_the_factored_form_and_splits_into_m_c_g() {
    for (name, robot) in robots() {
        let n = robot.dof();
        let dynamics = SymbolicDynamics::new(&robot).unwrap();
        if robot.angles().len() > n {
            // A mimic joint's own angle: refused, clearly.
            let e = expand(&dynamics.arena, &dynamics.torque, n).unwrap_err();
            assert_eq!(e, symdyn_compiler::ExpandError::OwnAngle, "{name}");
            continue;
        }
        let torque = expand(&dynamics.arena, &dynamics.torque, n).unwrap();
        let parts: Vec<_> = torque
            .iter()
            .map(|p| {
                split(p, n).unwrap_or_else(|| panic!("{name}: a term fits neither M, C nor G"))
            })
            .collect();
        let engine = NumericEngine::new(&robot);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for _ in 0..500 {
            let (q, qd, qdd) = random_state(&robot, &mut rng);
            let at = vars(&robot, &q, &qd, &qdd);
            let e = engine.evaluate(&q, &qd, &qdd).unwrap();
            // Size of what the terms add up to, for a relative tolerance.
            for i in 0..n {
                let scale: f64 = torque[i].terms.iter().map(|(m, c)| (c * m.eval(&at)).abs()).sum();
                let tol = 1e-10 * scale.max(1.0);
                assert!((torque[i].eval(&at) - e.torque[i]).abs() <= tol, "{name} torque {i}");
                assert!((parts[i].gravity.eval(&at) - e.gravity[i]).abs() <= tol, "{name} G {i}");
                assert!(
                    (parts[i].coriolis.eval(&at) - e.coriolis[i]).abs() <= tol,
                    "{name} C qd {i}"
                );
                for j in 0..n {
                    assert!(
                        (parts[i].inertia[j].eval(&at) - e.inertia[(i, j)]).abs() <= tol,
                        "{name} M {i},{j}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_two_link_arm_expands_to_its_textbook_terms() {
    // Fu, Gonzalez & Lee: tau2 = (m2 l²/3 + m2 l² C2/2) qdd1 + m2 l²/3 qdd2 + m2 l² S2 qd1²/2
    //                            + m2 g l C12 / 2, with C12 = C1 C2 − S1 S2; m2 = l = 1.
    let robot = robots().into_iter().find(|(n, _)| n == "planar2.yaml").unwrap().1;
    let dynamics = SymbolicDynamics::new(&robot).unwrap();
    let torque = expand(&dynamics.arena, &dynamics.torque, 2).unwrap();
    let mut got: Vec<(String, f64)> =
        torque[1].terms.iter().map(|(m, c)| (m.to_string(), *c)).collect();
    got.sort_by(|a, b| a.0.cmp(&b.0));
    let g = 9.81;
    let mut want = vec![
        ("qdd1".to_string(), 1.0 / 3.0),
        ("C2*qdd1".to_string(), 0.5),
        ("qdd2".to_string(), 1.0 / 3.0),
        ("S2*qd1^2".to_string(), 0.5),
        ("C1*C2".to_string(), g / 2.0),
        ("S1*S2".to_string(), -g / 2.0),
    ];
    want.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(got.len(), want.len(), "{got:?}");
    for ((gm, gc), (wm, wc)) in got.iter().zip(&want) {
        assert_eq!(gm, wm);
        assert!((gc - wc).abs() < 1e-12, "{gm}: {gc} vs {wc}");
    }
}
