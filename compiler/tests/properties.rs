//! Structural properties of the numeric engine's dynamics and kinematics
//! (`shared/spec/dynamics.md`, "How to know it is right"), for every robot file in
//! `robots/` (every `*.yaml` and `*.urdf`, found at test time):
//! - `M(q)` is symmetric positive definite;
//! - the Jacobian agrees with central finite differences of forward kinematics;
//! - `torque = M qdd + C qd + G`;
//! - gravity is linear in the gravity vector and nothing else depends on it;
//! - a proptest of the decomposition and of the symmetry of `M` for the Puma;
//! - a frictionless forward-dynamics simulation conserves total energy.

use std::sync::LazyLock;

use nalgebra::{DMatrix, DVector, Matrix3, Point3, Vector3};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{NumericEngine, Robot};

mod common;
use common::*;

/// Absolute floor for comparisons of quantities that may vanish.
const FLOOR: f64 = 1e-12;

// ---------------------------------------------------------------------------------------
// Robots and random states.

static PUMA: LazyLock<Robot> = LazyLock::new(|| robot("puma560.yaml"));

fn dv(v: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(v)
}
/// `V(q) = −Σ m gᵀ p_c`, from the body poses `base · T_1(q_1) ⋯ T_i(q_i)`.
fn potential(robot: &Robot, q: &[f64]) -> f64 {
    let mut poses: Vec<symdyn_compiler::Pose> = Vec::new();
    let mut v = 0.0;
    for (joint, &(qi, _, _)) in robot.joints.iter().zip(&common::chain_state(robot, q)) {
        let pose = joint.parent.map_or(robot.base, |p| poses[p]) * joint.transform(qi);
        poses.push(pose);
        let com = pose.transform_point(&Point3::from(joint.body.com)).coords;
        v -= joint.body.mass * robot.gravity.dot(&com);
    }
    v
}

// ---------------------------------------------------------------------------------------
// (1) M symmetric positive definite.

#[test]
fn inertia_is_symmetric_positive_definite() {
    for (name, robot, states, mut rng) in cases(11, 1000, 0) {
        let engine = NumericEngine::new(&robot);
        let mut worst_asym = 0.0_f64;
        let mut worst_rel_min_eig = f64::INFINITY;
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let m = engine.inertia(&q).expect("inertia");
            let asym = (&m - m.transpose()).norm();
            assert!(
                asym <= 1e-12 * m.norm(),
                "{name}: M not symmetric (‖M − Mᵀ‖ = {asym:e}) at q = {q:?}: {m}"
            );
            worst_asym = worst_asym.max(asym / m.norm());
            assert!(
                m.clone().cholesky().is_some(),
                "{name}: Cholesky of M fails at q = {q:?}: {m}"
            );
            let eig = ((&m + m.transpose()) * 0.5).symmetric_eigenvalues();
            let (lo, hi) = (eig.min(), eig.max());
            assert!(lo > 0.0, "{name}: M has eigenvalue {lo:e} ≤ 0 at q = {q:?}: {m}");
            worst_rel_min_eig = worst_rel_min_eig.min(lo / hi);
        }
        println!(
            "{name}: worst ‖M − Mᵀ‖/‖M‖ = {worst_asym:.2e}, smallest λ_min/λ_max = {worst_rel_min_eig:.2e}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// (2) The Jacobian against finite differences of forward kinematics.

#[test]
fn jacobian_matches_finite_differences_of_fkine() {
    const H: f64 = 1e-5;
    for (name, robot, states, mut rng) in cases(12, 200, 50) {
        let engine = NumericEngine::new(&robot);
        let n = robot.dof();
        let mut worst = 0.0_f64;
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let jac = engine.jacobian0(&q).expect("jacobian0");
            assert_eq!(jac.shape(), (6, n), "{name}: Jacobian shape");
            let mut fd = DMatrix::zeros(6, n);
            for k in 0..n {
                let plus = engine.fkine(&shifted(&q, k, H)).expect("fkine");
                let minus = engine.fkine(&shifted(&q, k, -H)).expect("fkine");
                let v =
                    (plus.fixed_view::<3, 1>(0, 3) - minus.fixed_view::<3, 1>(0, 3)) / (2.0 * H);
                let rp: Matrix3<f64> = plus.fixed_view::<3, 3>(0, 0).into_owned();
                let rm: Matrix3<f64> = minus.fixed_view::<3, 3>(0, 0).into_owned();
                // R(q + h) R(q − h)ᵀ ≈ I + 2h [ω]×, in world axes.
                let a = rp * rm.transpose();
                let w = Vector3::new(
                    a[(2, 1)] - a[(1, 2)],
                    a[(0, 2)] - a[(2, 0)],
                    a[(1, 0)] - a[(0, 1)],
                ) / (4.0 * H);
                fd.fixed_view_mut::<3, 1>(0, k).copy_from(&v);
                fd.fixed_view_mut::<3, 1>(3, k).copy_from(&w);
            }
            let err = (&fd - &jac).norm();
            let scale = jac.norm();
            assert!(
                err <= 1e-6 * scale + FLOOR,
                "{name}: ‖J − J_fd‖ = {err:e} (‖J‖ = {scale:e}) at q = {q:?}\nengine {jac}finite differences {fd}"
            );
            worst = worst.max(err / scale);
        }
        println!("{name}: Jacobian worst ‖J − J_fd‖/‖J‖ = {worst:.2e}");
    }
}

// ---------------------------------------------------------------------------------------
// (3) torque = M qdd + C qd + G.

/// `‖τ − (M qdd + C qd + G)‖ / (‖M qdd‖ + ‖C qd‖ + ‖G‖)`.
fn decomposition_error(engine: &NumericEngine, q: &[f64], qd: &[f64], qdd: &[f64]) -> f64 {
    let tau = engine.torque(q, qd, qdd).expect("torque");
    let mqdd = engine.inertia(q).expect("inertia") * dv(qdd);
    let c = engine.coriolis(q, qd).expect("coriolis");
    let g = engine.gravity(q).expect("gravity");
    let scale = mqdd.norm() + c.norm() + g.norm();
    let err = (&tau - (&mqdd + &c + &g)).norm();
    if scale > 0.0 { err / scale } else { err }
}

#[test]
fn torque_is_inertia_times_qdd_plus_coriolis_plus_gravity() {
    for (name, robot, states, mut rng) in cases(13, 200, 50) {
        let engine = NumericEngine::new(&robot);
        let mut worst = 0.0_f64;
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let qd = random_rates(&robot, &mut rng);
            let qdd: Vec<f64> = (0..robot.dof()).map(|_| 5.0 * normalish(&mut rng)).collect();
            let rel = decomposition_error(&engine, &q, &qd, &qdd);
            assert!(
                rel <= 1e-10,
                "{name}: τ ≠ M qdd + C qd + G (relative {rel:e}) at q = {q:?}, qd = {qd:?}, qdd = {qdd:?}"
            );
            worst = worst.max(rel);
        }
        println!("{name}: decomposition worst relative error {worst:.2e}");
    }
}

// ---------------------------------------------------------------------------------------
// (4) Gravity is linear in g; nothing else depends on it.

#[test]
fn gravity_is_linear_in_the_gravity_vector() {
    for (name, robot, states, mut rng) in cases(14, 100, 25) {
        let mut doubled = robot.clone();
        doubled.gravity = robot.gravity * 2.0;
        let mut zero = robot.clone();
        zero.gravity = Vector3::zeros();
        let mut other = robot.clone();
        other.gravity = Vector3::from_fn(|_, _| 5.0 * normalish(&mut rng));
        let mut sum = robot.clone();
        sum.gravity = robot.gravity + other.gravity;
        let (e, e2, e0, eo, es) = (
            NumericEngine::new(&robot),
            NumericEngine::new(&doubled),
            NumericEngine::new(&zero),
            NumericEngine::new(&other),
            NumericEngine::new(&sum),
        );
        let mut worst = 0.0_f64;
        let mut record = |what: &str, err: f64, scale: f64, q: &[f64]| {
            assert!(
                err <= 1e-12 * scale + FLOOR,
                "{name}: {what}: error {err:e} (scale {scale:e}) at q = {q:?}"
            );
            if scale > 0.0 {
                worst = worst.max(err / scale);
            }
        };
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let qd = random_rates(&robot, &mut rng);
            let qdd: Vec<f64> = (0..robot.dof()).map(|_| 5.0 * normalish(&mut rng)).collect();
            let zeros = vec![0.0; robot.dof()];

            let g = e.gravity(&q).expect("gravity");
            let g2 = e2.gravity(&q).expect("gravity");
            record("G(2g) = 2 G(g)", (&g2 - &g * 2.0).norm(), g2.norm(), &q);

            let go = eo.gravity(&q).expect("gravity");
            let gs = es.gravity(&q).expect("gravity");
            record("G(g + g') = G(g) + G(g')", (&gs - (&g + &go)).norm(), g.norm() + go.norm(), &q);

            let g0 = e0.gravity(&q).expect("gravity");
            record("G(0) = 0", g0.norm(), g.norm(), &q);

            let m = e.inertia(&q).expect("inertia");
            let m0 = e0.inertia(&q).expect("inertia");
            record("M independent of g", (&m0 - &m).norm(), m.norm(), &q);

            let c = e.coriolis(&q, &qd).expect("coriolis");
            let c0 = e0.coriolis(&q, &qd).expect("coriolis");
            record("C independent of g", (&c0 - &c).norm(), c.norm(), &q);

            let tau0 = e0.torque(&q, &zeros, &qdd).expect("torque");
            let mqdd = &m * dv(&qdd);
            record("τ(q, 0, qdd) with g = 0 equals M qdd", (&tau0 - &mqdd).norm(), mqdd.norm(), &q);

            let tau = e.torque(&q, &zeros, &zeros).expect("torque");
            record("τ(q, 0, 0) = G(q)", (&tau - &g).norm(), g.norm(), &q);
        }
        println!("{name}: gravity linearity worst relative error {worst:.2e}");
    }
}

// ---------------------------------------------------------------------------------------
// (5) A proptest of (3) and the symmetry of M, for the Puma.

fn puma_state() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    let n = PUMA.dof();
    (
        proptest::collection::vec(0.0..1.0_f64, n),
        proptest::collection::vec(-2.0..2.0_f64, n),
        proptest::collection::vec(-10.0..10.0_f64, n),
    )
        .prop_map(|(u, qd, qdd)| {
            let q = u
                .iter()
                .enumerate()
                .map(|(i, &u)| {
                    let (lo, hi) = range(&PUMA, i);
                    lo + (hi - lo) * u
                })
                .collect();
            (q, qd, qdd)
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn puma_torque_decomposes_and_inertia_is_symmetric((q, qd, qdd) in puma_state()) {
        let engine = NumericEngine::new(&PUMA);
        let rel = decomposition_error(&engine, &q, &qd, &qdd);
        prop_assert!(rel <= 1e-10, "τ ≠ M qdd + C qd + G: relative {:e}", rel);
        let m = engine.inertia(&q).expect("inertia");
        let asym = (&m - m.transpose()).norm();
        prop_assert!(asym <= 1e-12 * m.norm(), "‖M − Mᵀ‖ = {:e}, ‖M‖ = {:e}", asym, m.norm());
    }
}

// ---------------------------------------------------------------------------------------
// (6) Energy conservation in a frictionless forward-dynamics simulation.

/// At one state: `M(q)`, the kinetic energy `½ qdᵀ M qd` and `qdd = M⁻¹ (−C qd − G)`.
/// `C qd + G` is `torque(q, qd, 0)` (one RNE instead of two; the decomposition is checked
/// above), which keeps the debug-mode run short.
fn forward_dynamics(
    engine: &NumericEngine,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> (DVector<f64>, f64) {
    let zeros = vec![0.0; q.len()];
    let m = engine.inertia(q.as_slice()).expect("inertia");
    let kinetic = 0.5 * qd.dot(&(&m * qd));
    let bias = engine.torque(q.as_slice(), qd.as_slice(), &zeros).expect("torque");
    let qdd = m.cholesky().expect("M is positive definite along the trajectory").solve(&(-bias));
    (qdd, kinetic)
}

/// Classical RK4 at `dt` for `duration` from a random state; returns the largest
/// `|E(t) − E(0)|` (checked at every step) relative to the energy exchanged (the largest
/// kinetic energy plus the range of the potential).
fn energy_drift(robot: &Robot, seed: u64, duration: f64, dt: f64) -> f64 {
    let engine = NumericEngine::new(robot);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut q = dv(&random_q(robot, &mut rng));
    let mut qd = dv(&random_rates(robot, &mut rng));
    let steps = (duration / dt).round() as usize;
    let mut e0 = None;
    let (mut max_dev, mut max_t, mut v_min, mut v_max) =
        (0.0_f64, 0.0_f64, f64::INFINITY, f64::NEG_INFINITY);
    for step in 0..=steps {
        // The first stage's M also gives this state's energy.
        let (k1v, t) = forward_dynamics(&engine, &q, &qd);
        let v = potential(robot, q.as_slice());
        let e = t + v;
        let e_start = *e0.get_or_insert(e);
        max_dev = max_dev.max((e - e_start).abs());
        max_t = max_t.max(t);
        v_min = v_min.min(v);
        v_max = v_max.max(v);
        if step == steps {
            break;
        }
        let k1q = qd.clone();
        let (q2, v2) = (&q + &k1q * (dt / 2.0), &qd + &k1v * (dt / 2.0));
        let (k2v, _) = forward_dynamics(&engine, &q2, &v2);
        let k2q = v2;
        let (q3, v3) = (&q + &k2q * (dt / 2.0), &qd + &k2v * (dt / 2.0));
        let (k3v, _) = forward_dynamics(&engine, &q3, &v3);
        let k3q = v3;
        let (q4, v4) = (&q + &k3q * dt, &qd + &k3v * dt);
        let (k4v, _) = forward_dynamics(&engine, &q4, &v4);
        let k4q = v4;
        q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
        qd += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (dt / 6.0);
    }
    let scale = max_t + (v_max - v_min);
    assert!(scale > 0.0, "nothing moved");
    max_dev / scale
}

#[test]
fn puma_simulation_conserves_energy() {
    let drift = energy_drift(&PUMA, 16, 0.5, 1e-4);
    println!("puma560.yaml: 0.5 s RK4 relative energy drift {drift:.2e}");
    assert!(drift < 1e-6, "relative energy drift {drift:e}");
}

#[test]
fn every_robot_simulation_conserves_energy() {
    for (k, (name, robot)) in robots().into_iter().enumerate() {
        let drift = energy_drift(&robot, 17 + k as u64, 0.1, 1e-3);
        println!("{name}: 0.1 s RK4 (dt 1e-3) relative energy drift {drift:.2e}");
        assert!(drift < 1e-6, "{name}: relative energy drift {drift:e}");
    }
}
