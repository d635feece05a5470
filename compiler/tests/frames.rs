//! The named frames three ways: the symbolic DAGs (world-axes point velocities carried
//! outward, `symbolic/frames.rs`) against the numeric engine (spatial motion vectors body by
//! body, `numeric/frames.rs`) in all three references on every robot; the velocities and
//! accelerations against central differences of the numeric pose along a trajectory; and
//! `J̇ q̇` against differences of `J(q(t)) q̇`. The tool frame is `fkine` and `jacobian0`.

mod common;

use common::close;
use nalgebra::{Matrix3, Vector3};
use symdyn_compiler::{FrameSelection, NumericEngine, Reference, SymbolicEngine};

use common::every_robot;

#[test]
fn every_frame_is_the_numeric_engines_in_every_reference() {
    for (name, robot) in every_robot() {
        assert!(!robot.frames.is_empty(), "{name}: no frames");
        let symbolic = SymbolicEngine::with_frames(&robot, &FrameSelection::All).unwrap();
        let numeric = NumericEngine::new(&robot);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(7);
        for _ in 0..30 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            for f in 0..robot.frames.len() {
                for reference in Reference::ALL {
                    let what = format!("{name} {} {reference:?}", robot.frames[f].name);
                    let s = symbolic.frame(f, reference, &q, &qd, &qdd, true).unwrap().unwrap();
                    // Without the task: the same kinematics, bit for bit, and no Λ.
                    let bare = symbolic.frame(f, reference, &q, &qd, &qdd, false).unwrap().unwrap();
                    assert!(bare.operational_inertia.is_none(), "{what}");
                    assert_eq!((bare.pose, &bare.jacobian), (s.pose, &s.jacobian), "{what}");
                    assert_eq!(
                        [
                            bare.velocity,
                            bare.acceleration,
                            bare.classical_acceleration,
                            bare.jdot_qd
                        ],
                        [s.velocity, s.acceleration, s.classical_acceleration, s.jdot_qd],
                        "{what}"
                    );
                    let n = numeric.frame(f, reference, &q, &qd, &qdd, true).unwrap();
                    close(&format!("{what} pose"), s.pose.as_slice(), n.pose.as_slice(), 1e-12);
                    let (sj, nj) = (s.jacobian.transpose(), n.jacobian.transpose());
                    close(&format!("{what} jacobian"), sj.as_slice(), nj.as_slice(), 1e-12);
                    for (label, a, b) in [
                        ("velocity", s.velocity, n.velocity),
                        ("acceleration", s.acceleration, n.acceleration),
                        ("classical", s.classical_acceleration, n.classical_acceleration),
                        ("jdot_qd", s.jdot_qd, n.jdot_qd),
                    ] {
                        close(&format!("{what} {label}"), a.as_slice(), b.as_slice(), 1e-11);
                    }
                    let (st, nt) = (s.operational_inertia.unwrap(), n.operational_inertia.unwrap());
                    // A singular task (fewer joints than its rows, a frame on the base, a
                    // singular configuration) is left out: its Λ is NaN or rounding.
                    let posed = |l: &nalgebra::DMatrix<f64>| conditioned(l) <= 1e6;
                    for (label, a, b, lambda) in [
                        ("Λ", &st.inertia, &nt.inertia, &nt.inertia),
                        ("J̄", &st.inverse, &nt.inverse, &nt.inertia),
                        ("Λ linear", &st.linear_inertia, &nt.linear_inertia, &nt.linear_inertia),
                        ("J̄ linear", &st.linear_inverse, &nt.linear_inverse, &nt.linear_inertia),
                    ] {
                        if posed(lambda) {
                            close(&format!("{what} {label}"), a.as_slice(), b.as_slice(), 1e-8);
                        }
                    }
                    let jv = &n.jacobian * nalgebra::DVector::from_column_slice(&qd);
                    close(&format!("{what} J qd"), jv.as_slice(), n.velocity.as_slice(), 1e-11);
                }
            }
        }
    }
}

/// The ratio of the largest to the smallest singular value.
/// The ratio of the largest to the smallest singular value (infinite for a matrix that is
/// zero or not finite).
fn conditioned(m: &nalgebra::DMatrix<f64>) -> f64 {
    if m.iter().any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    let s = m.clone().svd(false, false).singular_values;
    let ratio = s.max() / s.min();
    if ratio.is_nan() { f64::INFINITY } else { ratio }
}

/// `Λ` is the inverse of `J M⁻¹ Jᵀ` and `J̄` a right inverse of `J` (`J J̄ = I`), with `M`
/// and `J` from the symbolic engine's `inertia` and the frame's Jacobian: the definition.
#[test]
fn the_operational_inertia_inverts_the_tasks_mobility() {
    for (name, robot) in every_robot() {
        if robot.nv() < 6 {
            continue;
        }
        let symbolic = SymbolicEngine::with_frames(&robot, &FrameSelection::Tips).unwrap();
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(10);
        for _ in 0..20 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let m = symbolic.evaluate(&q, &qd, &qdd).unwrap().inertia;
            let minv = m.clone().try_inverse().unwrap();
            for f in robot.tip_frames() {
                for reference in Reference::ALL {
                    let k = symbolic.frame(f, reference, &q, &qd, &qdd, true).unwrap().unwrap();
                    let t = k.operational_inertia.unwrap();
                    let what = format!("{name} {} {reference:?}", robot.frames[f].name);
                    for (j, lambda, bar) in [
                        (k.jacobian.clone(), &t.inertia, &t.inverse),
                        (k.jacobian.rows(0, 3).into_owned(), &t.linear_inertia, &t.linear_inverse),
                    ] {
                        let mobility = &j * &minv * j.transpose();
                        if conditioned(&mobility) > 1e6 {
                            // Singular: NaN where it is exactly so (zero rows).
                            continue;
                        }

                        let eye = nalgebra::DMatrix::<f64>::identity(j.nrows(), j.nrows());
                        let back = lambda * &mobility;
                        close(
                            &format!("{what} Λ (J M⁻¹ Jᵀ)"),
                            back.as_slice(),
                            eye.as_slice(),
                            1e-8,
                        );
                        let right = &j * bar;
                        close(&format!("{what} J J̄"), right.as_slice(), eye.as_slice(), 1e-8);
                        let want = &minv * j.transpose() * lambda;
                        close(&format!("{what} J̄"), bar.as_slice(), want.as_slice(), 1e-8);
                    }
                }
            }
        }
    }
}

/// The DH tool and a URDF's tool link are `fkine` and `jacobian0` (world-aligned).
#[test]
fn the_tool_frame_is_fkine_and_jacobian0() {
    for (name, robot) in every_robot() {
        let Some(tool) = robot.frames.iter().position(|f| {
            f.body == robot.tip()
                && (f.placement.to_homogeneous() - robot.tool.to_homogeneous()).norm() < 1e-15
        }) else {
            panic!("{name}: no frame at the tool")
        };
        let numeric = NumericEngine::new(&robot);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(8);
        for _ in 0..20 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let f =
                numeric.frame(tool, Reference::LocalWorldAligned, &q, &qd, &qdd, false).unwrap();
            let fk = numeric.fkine(&q).unwrap();
            close(&format!("{name} fkine"), f.pose.as_slice(), fk.as_slice(), 1e-12);
            let j0 = numeric.jacobian0(&q).unwrap();
            close(&format!("{name} jacobian0"), f.jacobian.as_slice(), j0.as_slice(), 1e-12);
        }
    }
}

/// The rotation `R₁ R₀ᵀ ≈ exp([ω h]×)`'s vector over `h`, from its skew part (exact to
/// `O(h²)` for the small angles of a difference, where the angle's arccosine is not).
fn rate(r0: &Matrix3<f64>, r1: &Matrix3<f64>, h: f64) -> Vector3<f64> {
    let d = r1 * r0.transpose();
    Vector3::new(d[(2, 1)] - d[(1, 2)], d[(0, 2)] - d[(2, 0)], d[(1, 0)] - d[(0, 1)]) / (2.0 * h)
}

/// Along `q(t) = integrate(q, qd t + ½ qdd t²)` (a fixed base; on a floating base constant
/// body velocity, `qdd = 0` for its six), the frame origin's world velocity and
/// acceleration and the angular velocity are central differences of the numeric pose; and
/// `J̇ q̇` (world-aligned) is the rate of `J(q(t)) q̇` at `q̈ = 0`.
#[test]
fn velocities_and_accelerations_are_the_poses_rates() {
    for (name, robot) in every_robot() {
        let numeric = NumericEngine::new(&robot);
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(9);
        let lwa = Reference::LocalWorldAligned;
        for _ in 0..5 {
            let (q, qd, mut qdd) = common::random_state(&robot, &mut rng);
            let k = robot.velocity_offset();
            qdd[..k].iter_mut().for_each(|x| *x = 0.0);
            let at = |t: f64| -> Vec<f64> {
                let mut step: Vec<f64> = qd.iter().map(|v| v * t).collect();
                for (s, a) in step.iter_mut().zip(&qdd).skip(k) {
                    *s += 0.5 * a * t * t;
                }
                robot.integrate(&q, &step).unwrap()
            };
            let rates = |t: f64| -> Vec<f64> {
                qd.iter()
                    .zip(&qdd)
                    .enumerate()
                    .map(|(i, (v, a))| if i < k { *v } else { v + a * t })
                    .collect()
            };
            for f in 0..robot.frames.len() {
                let what = format!("{name} {}", robot.frames[f].name);
                let now = numeric.frame(f, lwa, &q, &qd, &qdd, false).unwrap();
                let pose = |t: f64| numeric.frame(f, lwa, &at(t), &rates(t), &qdd, false).unwrap();
                let h = 1e-5;
                let (a, b) = (pose(-h), pose(h));
                let p = |m: &nalgebra::Matrix4<f64>| Vector3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]);
                let r = |m: &nalgebra::Matrix4<f64>| m.fixed_view::<3, 3>(0, 0).into_owned();
                let v = (p(&b.pose) - p(&a.pose)) / (2.0 * h);
                close(&format!("{what} ṗ"), v.as_slice(), &now.velocity.as_slice()[..3], 1e-6);
                let w = rate(&r(&a.pose), &r(&b.pose), 2.0 * h);
                close(&format!("{what} ω"), w.as_slice(), &now.velocity.as_slice()[3..], 1e-6);
                let acc = (b.velocity - a.velocity) / (2.0 * h);
                let c = now.classical_acceleration;
                close(&format!("{what} p̈, ω̇"), acc.as_slice(), c.as_slice(), 1e-6);
                // J̇ q̇: the rate of J(q(t)) q̇ with q̇ held.
                let drift = |t: f64| {
                    let q =
                        robot.integrate(&q, &qd.iter().map(|v| v * t).collect::<Vec<_>>()).unwrap();
                    let j = numeric.frame(f, lwa, &q, &qd, &qdd, false).unwrap().jacobian;
                    j * nalgebra::DVector::from_column_slice(&qd)
                };
                let jd = (drift(h) - drift(-h)) / (2.0 * h);
                close(&format!("{what} J̇ q̇"), jd.as_slice(), now.jdot_qd.as_slice(), 1e-6);
            }
        }
    }
}

#[test]
fn dh_models_name_their_links_base_and_tool() {
    let robot = common::robot("puma560.yaml");
    let names: Vec<&str> = robot.frames.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        names,
        ["base", "waist", "shoulder", "elbow", "wrist_roll", "wrist_pitch", "wrist_yaw", "tool"]
    );
    assert_eq!(robot.tip_frames(), [7]);
    assert_eq!(FrameSelection::parse("elbow, tool").resolve(&robot).unwrap(), [3, 7]);
    let e = FrameSelection::parse("elbow,hand").resolve(&robot).unwrap_err();
    assert!(e.to_string().contains("no frame \"hand\""), "{e}");
}

/// A task with more rows than motions is refused with NaN, never a trap: the planar arm's
/// linear task (its tool cannot leave the plane: `J M⁻¹ Jᵀ` has a zero row, and `L D Lᵀ`
/// a zero pivot there).
#[test]
fn a_singular_task_is_nan() {
    let robot = common::robot("planar2.yaml");
    let symbolic = SymbolicEngine::with_frames(&robot, &FrameSelection::Tips).unwrap();
    let f = robot.tip_frames()[0];
    let k =
        symbolic.frame(f, Reference::LocalWorldAligned, &[0.3, 0.4], &[0.0; 2], &[0.0; 2], true);
    let t = k.unwrap().unwrap().operational_inertia.unwrap();
    // The pivot of the direction it cannot move in is zero: its row and column are NaN.
    for m in [&t.linear_inertia, &t.inertia] {
        assert!(m.iter().any(|x| x.is_nan()), "{m}");
    }
    assert!(t.linear_inertia[(2, 2)].is_nan() && t.linear_inertia[(0, 0)].is_finite());
}
