//! Numeric engine against independent references: the spec's Puma gravity at qn, the
//! closed-form two-link arm, and the same robot written three ways (DH, MDH, URDF).

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{NumericEngine, Robot};

mod common;
use common::{close, random_state, robot};

const QN: [f64; 6] = [0.0, PI / 4.0, -PI, 0.0, PI / 4.0, 0.0];
/// `../shared/spec/puma560.md`: gravity torque at qn.
const GRAVITY_QN: [f64; 6] = [0.0, 31.6399, 6.0351, 0.0, 0.028253, 0.0];

#[test]
fn puma_gravity_at_qn_matches_the_spec_for_every_notation() {
    for file in ["puma560.yaml", "puma560_mdh.yaml", "puma560.urdf"] {
        let r = robot(file);
        let g = NumericEngine::new(&r).gravity(&QN).unwrap();
        for (j, (got, want)) in g.iter().zip(GRAVITY_QN).enumerate() {
            // The spec prints 4-5 significant digits.
            assert!((got - want).abs() < 6e-5, "{file} joint {}: {got} vs {want}", j + 1);
        }
    }
}

#[test]
fn puma_at_rest_feels_no_armature() {
    let r = robot("puma560.yaml");
    let e = NumericEngine::new(&r);
    let zero = [0.0; 6];
    assert_eq!(e.torque(&QN, &zero, &zero).unwrap(), e.gravity(&QN).unwrap());
}

/// Fu, Gonzalez & Lee's two-link arm: equal lengths l, uniform rods, gravity along −y.
fn two_link_closed_form(
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> ([f64; 2], [[f64; 2]; 2], [f64; 2], [f64; 2]) {
    let (l, m1, m2, g) = (1.0, 2.0, 1.0, 9.81);
    let (c1, c2, s2, c12) = (q[0].cos(), q[1].cos(), q[1].sin(), (q[0] + q[1]).cos());
    let m11 = m1 * l * l / 3.0 + 4.0 * m2 * l * l / 3.0 + m2 * c2 * l * l;
    let m12 = m2 * l * l / 3.0 + m2 * l * l * c2 / 2.0;
    let m22 = m2 * l * l / 3.0;
    let h1 = -m2 * s2 * l * l * qd[0] * qd[1] - m2 * s2 * l * l * qd[1] * qd[1] / 2.0;
    let h2 = m2 * s2 * l * l * qd[0] * qd[0] / 2.0;
    let g1 = m1 * g * l * c1 / 2.0 + m2 * g * l * c12 / 2.0 + m2 * g * l * c1;
    let g2 = m2 * g * l * c12 / 2.0;
    let tau = [m11 * qdd[0] + m12 * qdd[1] + h1 + g1, m12 * qdd[0] + m22 * qdd[1] + h2 + g2];
    (tau, [[m11, m12], [m12, m22]], [h1, h2], [g1, g2])
}

#[test]
fn two_link_arm_matches_its_closed_form() {
    let r = robot("planar2.yaml");
    let e = NumericEngine::new(&r);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..2000 {
        let (q, qd, qdd) = random_state(&r, &mut rng);
        let (tau, m, h, g) = two_link_closed_form(&q, &qd, &qdd);
        close("torque", e.torque(&q, &qd, &qdd).unwrap().as_slice(), &tau, 1e-12);
        close("gravity", e.gravity(&q).unwrap().as_slice(), &g, 1e-12);
        close("coriolis", e.coriolis(&q, &qd).unwrap().as_slice(), &h, 1e-12);
        let mm = e.inertia(&q).unwrap();
        close("inertia", mm.as_slice(), &[m[0][0], m[1][0], m[0][1], m[1][1]], 1e-12);
        // The tip: (l c1 + l c12, l s1 + l s12).
        let t = e.fkine(&q).unwrap();
        let (x, y) = (q[0].cos() + (q[0] + q[1]).cos(), q[0].sin() + (q[0] + q[1]).sin());
        assert!((t[(0, 3)] - x).abs() < 1e-12 && (t[(1, 3)] - y).abs() < 1e-12);
    }
}

/// Every quantity of two robots at the same random states.
fn assert_same_dynamics(a: &Robot, b: &Robot, states: usize, seed: u64) {
    let (ea, eb) = (NumericEngine::new(a), NumericEngine::new(b));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..states {
        let (q, qd, qdd) = random_state(a, &mut rng);
        let (x, y) = (ea.evaluate(&q, &qd, &qdd).unwrap(), eb.evaluate(&q, &qd, &qdd).unwrap());
        let pairs: [(&str, &[f64], &[f64]); 6] = [
            ("torque", x.torque.as_slice(), y.torque.as_slice()),
            ("gravity", x.gravity.as_slice(), y.gravity.as_slice()),
            ("coriolis", x.coriolis.as_slice(), y.coriolis.as_slice()),
            ("inertia", x.inertia.as_slice(), y.inertia.as_slice()),
            ("jacobian0", x.jacobian0.as_slice(), y.jacobian0.as_slice()),
            ("fkine", x.fkine.as_slice(), y.fkine.as_slice()),
        ];
        for (what, u, v) in pairs {
            close(&format!("{} vs {}: {what} at q = {q:?}", a.name, b.name), u, v, 1e-12);
        }
    }
}

#[test]
fn modified_dh_puma_equals_standard_dh_puma() {
    assert_same_dynamics(&robot("puma560.yaml"), &robot("puma560_mdh.yaml"), 2000, 3);
}

#[test]
fn urdf_puma_equals_yaml_puma_without_motors() {
    assert_same_dynamics(&robot("puma560.yaml").without_motors(), &robot("puma560.urdf"), 2000, 4);
}

#[test]
fn wrist_coupling_adds_exactly_the_coupled_armature_term() {
    // puma560.md: with the coupling block removed the torque matches the diagonal-armature
    // libraries; with it, the difference is exactly (Gᵀ diag(Jm) G − diag(G² Jm)) qdd.
    let coupled = robot("puma560.yaml");
    let mut plain = coupled.clone();
    plain.coupling = None;
    let g = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686];
    let jm = [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6];
    let (g45, g46, g56) = (0.0, -0.01049, -0.1805);
    let mut gm = DMatrix::from_diagonal(&DVector::from_row_slice(&g));
    gm[(4, 3)] = g45 * g[4];
    gm[(5, 3)] = g46 * g[5];
    gm[(5, 4)] = g56 * g[5];
    let full = gm.transpose() * DMatrix::from_diagonal(&DVector::from_row_slice(&jm)) * &gm;
    let diag = DMatrix::from_fn(6, 6, |i, j| if i == j { g[i] * g[i] * jm[i] } else { 0.0 });
    let (ec, ep) = (NumericEngine::new(&coupled), NumericEngine::new(&plain));
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..500 {
        let (q, qd, qdd) = random_state(&coupled, &mut rng);
        let diff = ec.torque(&q, &qd, &qdd).unwrap() - ep.torque(&q, &qd, &qdd).unwrap();
        let want = (&full - &diag) * DVector::from_row_slice(&qdd);
        assert!((diff - want).norm() < 1e-12);
    }
    // And the diagonal-armature torque is the rigid body plus G² Jm qdd.
    let rigid = NumericEngine::new(&coupled).robot().without_motors();
    let er = NumericEngine::new(&rigid);
    let (q, qd, qdd) = random_state(&coupled, &mut rng);
    let d = ep.torque(&q, &qd, &qdd).unwrap() - er.torque(&q, &qd, &qdd).unwrap();
    assert!((d - &diag * DVector::from_row_slice(&qdd)).norm() < 1e-12);
}

#[test]
fn a_unit_link_six_torque_needs_the_motor_torques_of_eq_2_58() {
    // tau_m = G⁻ᵀ tau_l (power balance); the spec's coupling was fitted to these numbers.
    let g = robot("puma560.yaml").gear_matrix();
    let tm = g.transpose().try_inverse().unwrap()
        * DVector::from_row_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    let want = [0.0, 0.0, 0.0, 0.000138, 0.002510, 0.013040];
    for (got, want) in tm.iter().zip(want) {
        assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    }
}

/// Standard DH text → the same robot in modified DH text, moving the inertials.
/// (prismatic, a, alpha, d, theta, mass, com, principal inertia) of one standard-DH row.
type Row = (bool, f64, f64, f64, f64, f64, [f64; 3], [f64; 3]);

fn dh_to_mdh(rows: &[Row]) -> (String, String) {
    let mut sdh = String::from("name: r\nconvention: standard\nlinks:\n");
    let mut mdh = String::from("name: r\nconvention: modified\nlinks:\n");
    let mut prev = (0.0, 0.0);
    let mut tool = String::new();
    for (i, &(prismatic, a, alpha, d, theta, m, c, inertia)) in rows.iter().enumerate() {
        let kind = if prismatic { "prismatic" } else { "revolute" };
        let (sa, ca) = alpha.sin_cos();
        // com' = (a, 0, 0) + Rx(alpha) c;  I' = Rx I Rxᵀ for a diagonal I.
        let c2 = [c[0] + a, ca * c[1] - sa * c[2], sa * c[1] + ca * c[2]];
        let (ix, iy, iz) = (inertia[0], inertia[1], inertia[2]);
        let iyy = ca * ca * iy + sa * sa * iz;
        let izz = sa * sa * iy + ca * ca * iz;
        let iyz = sa * ca * (iy - iz);
        sdh += &format!(
            "  - {{joint: {kind}, a: {a:e}, alpha: {alpha:e}, d: {d:e}, theta: {theta:e}, mass: {m:e}, com: [{:e}, {:e}, {:e}], inertia: [{ix:e}, {iy:e}, {iz:e}, 0, 0, 0]}}\n",
            c[0], c[1], c[2]
        );
        mdh += &format!(
            "  - {{joint: {kind}, a: {:e}, alpha: {:e}, d: {d:e}, theta: {theta:e}, mass: {m:e}, com: [{:e}, {:e}, {:e}], inertia: [{ix:e}, {iyy:e}, {izz:e}, 0, {iyz:e}, 0]}}\n",
            prev.0, prev.1, c2[0], c2[1], c2[2]
        );
        prev = (a, alpha);
        if i + 1 == rows.len() {
            // The last Tx(a) Rx(alpha) of standard DH becomes the MDH tool: xyz then rpy.
            tool = format!("tool: {{xyz: [{a:e}, 0, 0], rpy: [{alpha:e}, 0, 0]}}\n");
        }
    }
    (sdh, mdh + &tool)
}

#[test]
fn random_chains_agree_in_standard_and_modified_dh() {
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    for _ in 0..40 {
        let n = rng.random_range(1..=8);
        let rows: Vec<_> = (0..n)
            .map(|_| {
                let inertia = [
                    rng.random_range(0.0..0.2),
                    rng.random_range(0.0..0.2),
                    rng.random_range(0.0..0.2),
                ];
                (
                    rng.random_bool(0.3),
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-PI..PI),
                    rng.random_range(-0.5..0.5),
                    rng.random_range(-PI..PI),
                    rng.random_range(0.0..5.0),
                    [
                        rng.random_range(-0.3..0.3),
                        rng.random_range(-0.3..0.3),
                        rng.random_range(-0.3..0.3),
                    ],
                    inertia,
                )
            })
            .collect();
        let (sdh, mdh) = dh_to_mdh(&rows);
        let a = symdyn_compiler::load_str(&sdh, "standard.yaml")
            .unwrap_or_else(|e| panic!("{e}\n{sdh}"));
        let b = symdyn_compiler::load_str(&mdh, "modified.yaml")
            .unwrap_or_else(|e| panic!("{e}\n{mdh}"));
        assert_same_dynamics(&a, &b, 20, rng.random());
    }
}

#[test]
fn a_payload_adds_its_weight_through_the_tool_jacobian() {
    // The camera of Table 2.11 (0.425 kg) at the wrist centre, which is the Puma's tool
    // origin: its gravity torque is m Jvᵀ(−g) with the tool Jacobian.
    let base = std::fs::read_to_string(common::robots_dir().join("puma560.yaml")).unwrap();
    let with = format!(
        "{base}payload: {{mass: 0.425, com: [0, 0, 0], inertia: [6.2e-3, 6.2e-3, 1.0e-3, 0, 0, 0]}}\n"
    );
    let (a, b) = (
        symdyn_compiler::load_str(&base, "puma560.yaml").unwrap(),
        symdyn_compiler::load_str(&with, "puma560_camera.yaml").unwrap(),
    );
    let (ea, eb) = (NumericEngine::new(&a), NumericEngine::new(&b));
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for _ in 0..200 {
        let (q, _, _) = random_state(&a, &mut rng);
        let dg = eb.gravity(&q).unwrap() - ea.gravity(&q).unwrap();
        let j = ea.jacobian0(&q).unwrap();
        let want = j.rows(0, 3).transpose() * (-a.gravity) * 0.425;
        assert!((&dg - &want).norm() < 1e-12, "{dg} vs {want}");
        // And its inertia adds to M: positive semi-definite, at least m Jvᵀ Jv.
        let dm = eb.inertia(&q).unwrap() - ea.inertia(&q).unwrap();
        let jv = j.rows(0, 3).into_owned();
        let rest = &dm - jv.transpose() * &jv * 0.425;
        assert!(rest.symmetric_eigenvalues().min() > -1e-12);
    }
}
