//! Floating bases in the numeric reference engine (Pinocchio's free-flyer conventions:
//! `q = [x y z qx qy qz qw, joints…]`, `v = [linear, angular velocity of the base in its
//! frame, joint rates…]`), checked against what must hold whatever the formulation:
//! - at rest the joints feel what the same robot bolted down at that pose feels, and the base
//!   carries the whole weight, at the whole centre of mass;
//! - `M` does not depend on where the base is or how it is turned;
//! - the tool's velocity is `J v` (finite differences of `fkine` along the motion);
//! - the kinetic energy `½ vᵀ M v` is the bodies' `½ m |v_c|² + ½ ωᵀ I ω`, with their
//!   velocities from finite differences of their poses along the motion.
//!
//! Pinocchio itself is compared in `checks/external/floating_pinocchio.py`.

mod common;

use nalgebra::{DVector, Matrix3, Point3, Quaternion, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, NumericEngine, Pose, Robot, load};

fn floating(file: &str) -> Robot {
    let selection =
        ChainSelection { floating: true, allow_nonphysical: true, ..Default::default() };
    load(&common::robots_dir().join(file), &selection).expect("loads floating")
}

/// A random configuration: a base pose, a unit quaternion, joints in range.
fn random_q(robot: &Robot, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut q: Vec<f64> = (0..3).map(|_| rng.random_range(-1.0..1.0)).collect();
    let quat: Vector3<f64> = Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0));
    let w: f64 = rng.random_range(-1.0..1.0);
    let norm = (quat.norm_squared() + w * w).sqrt();
    q.extend([quat.x / norm, quat.y / norm, quat.z / norm, w / norm]);
    q.extend(common::random_q(robot, rng));
    q
}

/// A random state: a configuration and velocities and accelerations in [−1, 1].
fn random_state(robot: &Robot, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = random_q(robot, rng);
    let n = robot.nv();
    let v: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
    let a: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
    (q, v, a)
}

fn base_pose(q: &[f64]) -> Pose {
    let r = UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]));
    Pose::from_parts(nalgebra::Translation3::new(q[0], q[1], q[2]), r.to_rotation_matrix())
}

/// `q` moved for `t` seconds at velocity `v` (first order in the base, exact enough for a
/// central difference): position `+ R v t`, orientation `R exp(ω t)`, joints `+ q̇ t`.
fn moved(q: &[f64], v: &[f64], t: f64) -> Vec<f64> {
    let pose = base_pose(q);
    let mut out = q.to_vec();
    let d = pose.rotation * Vector3::new(v[0], v[1], v[2]) * t;
    for i in 0..3 {
        out[i] += d[i];
    }
    let r = UnitQuaternion::from_rotation_matrix(&pose.rotation)
        * UnitQuaternion::from_scaled_axis(Vector3::new(v[3], v[4], v[5]) * t);
    out[3..7].copy_from_slice(&[r.i, r.j, r.k, r.w]);
    for (x, rate) in out[7..].iter_mut().zip(&v[6..]) {
        *x += rate * t;
    }
    out
}

fn robots() -> Vec<(&'static str, Robot)> {
    ["external/hyq.urdf", "hand3.urdf", "arm7.urdf"].map(|f| (f, floating(f))).into()
}

#[test]
fn at_rest_the_joints_feel_the_bolted_down_robot_and_the_base_holds_the_weight() {
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    for (name, robot) in robots() {
        let engine = NumericEngine::new(&robot);
        let body = robot.floating.expect("a floating base");
        for _ in 0..50 {
            let q = random_q(&robot, &mut rng);
            let tau = engine.gravity(&q).unwrap();
            // The same robot bolted down at that pose.
            let mut fixed = robot.clone();
            fixed.floating = None;
            fixed.base = base_pose(&q);
            let joints = NumericEngine::new(&fixed).gravity(&q[7..]).unwrap();
            common::close(
                &format!("{name}: joints"),
                &tau.as_slice()[6..],
                joints.as_slice(),
                1e-12,
            );
            // The base holds up every body: f = −m Rᵀ g at the whole centre of mass.
            let pose = base_pose(&q);
            let (mut mass, mut moment) = (body.mass, body.com * body.mass);
            let poses = body_poses(&robot, &q);
            for (j, p) in robot.joints.iter().zip(&poses) {
                let c = pose.inverse() * p * Point3::from(j.body.com);
                mass += j.body.mass;
                moment += c.coords * j.body.mass;
            }
            let up: Vector3<f64> = -(pose.rotation.inverse() * robot.gravity);
            let f = up * mass;
            let n = (moment / mass).cross(&f);
            let want = [f.x, f.y, f.z, n.x, n.y, n.z];
            common::close(&format!("{name}: base wrench"), &tau.as_slice()[..6], &want, 1e-12);
        }
    }
}

/// Each body's world pose, composed here from the joint transforms and the parents.
fn body_poses(robot: &Robot, q: &[f64]) -> Vec<Pose> {
    let mut poses: Vec<Pose> = Vec::new();
    for (j, &(qi, _, _)) in robot.joints.iter().zip(&common::chain_state(robot, &q[7..])) {
        let parent = j.parent.map_or(base_pose(q), |p| poses[p]);
        poses.push(parent * j.transform(qi));
    }
    poses
}

#[test]
fn the_inertia_matrix_does_not_depend_on_the_base_pose() {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    for (name, robot) in robots() {
        let engine = NumericEngine::new(&robot);
        for _ in 0..20 {
            let q = random_q(&robot, &mut rng);
            let mut other = random_q(&robot, &mut rng);
            other[7..].copy_from_slice(&q[7..]);
            let (a, b) = (engine.inertia(&q).unwrap(), engine.inertia(&other).unwrap());
            common::close(name, a.as_slice(), b.as_slice(), 1e-12);
        }
    }
}

#[test]
fn the_tool_moves_at_j_v_and_the_kinetic_energy_is_the_bodies() {
    let mut rng = ChaCha8Rng::seed_from_u64(43);
    let h = 1e-5;
    for (name, robot) in robots() {
        let engine = NumericEngine::new(&robot);
        let n = robot.nv();
        for _ in 0..20 {
            let q = random_q(&robot, &mut rng);
            let v: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
            let (a, b) = (moved(&q, &v, h), moved(&q, &v, -h));
            // Tool velocity.
            let (ta, tb) = (engine.fkine(&a).unwrap(), engine.fkine(&b).unwrap());
            let dp = (ta.fixed_view::<3, 1>(0, 3) - tb.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
            let dr: Matrix3<f64> =
                (ta.fixed_view::<3, 3>(0, 0) - tb.fixed_view::<3, 3>(0, 0)) / (2.0 * h);
            let r = engine.fkine(&q).unwrap().fixed_view::<3, 3>(0, 0).into_owned();
            let w = dr * r.transpose(); // [ω]×
            let want = [dp[0], dp[1], dp[2], w[(2, 1)], w[(0, 2)], w[(1, 0)]];
            let jv = engine.jacobian0(&q).unwrap() * DVector::from_column_slice(&v);
            common::close(&format!("{name}: J v"), jv.as_slice(), &want, 1e-8);
            // Kinetic energy, body by body (the base's body included).
            let m = engine.inertia(&q).unwrap();
            let vv = DVector::from_column_slice(&v);
            let kinetic = 0.5 * vv.dot(&(&m * &vv));
            let mut bodies: Vec<(Pose, Pose, Pose, &symdyn_compiler::Inertial)> = vec![(
                base_pose(&q),
                base_pose(&a),
                base_pose(&b),
                robot.floating.as_ref().expect("floating"),
            )];
            let (pq, pa, pb) =
                (body_poses(&robot, &q), body_poses(&robot, &a), body_poses(&robot, &b));
            for (k, j) in robot.joints.iter().enumerate() {
                bodies.push((pq[k], pa[k], pb[k], &j.body));
            }
            let mut sum = 0.0;
            for (p, pa, pb, body) in bodies {
                let c = |x: &Pose| x * Point3::from(body.com);
                let vc = (c(&pa) - c(&pb)) / (2.0 * h);
                let dr = (pa.rotation.matrix() - pb.rotation.matrix()) / (2.0 * h);
                let wx = dr * p.rotation.matrix().transpose();
                let w = Vector3::new(wx[(2, 1)], wx[(0, 2)], wx[(1, 0)]);
                let inertia = p.rotation.matrix() * body.inertia * p.rotation.matrix().transpose();
                sum += 0.5 * body.mass * vc.norm_squared() + 0.5 * w.dot(&(inertia * w));
            }
            assert!((kinetic - sum).abs() <= 1e-7 * (1.0 + kinetic), "{name}: {kinetic} vs {sum}");
        }
    }
}

#[test]
fn a_floating_state_has_seven_configuration_and_six_velocity_coordinates() {
    let robot = floating("hand3.urdf");
    assert_eq!((robot.nq(), robot.nv()), (robot.dof() + 7, robot.dof() + 6));
    let engine = NumericEngine::new(&robot);
    let e = engine.torque(&vec![0.0; robot.nv()], &vec![0.0; robot.nv()], &vec![0.0; robot.nv()]);
    assert_eq!(e.unwrap_err().expected, robot.nq());
    // The grouped (emitted) functions of a floating base are built through its regressor,
    // whose first ten standard parameters are the base body's.
    let options = symdyn_compiler::CompileOptions {
        dags: symdyn_compiler::Dags::Grouped,
        ..Default::default()
    };
    let c = symdyn_compiler::Compiled::new(&robot, &options).unwrap();
    let reg = c.regressor.as_ref().expect("a regressor");
    assert_eq!((reg.dof(), reg.nq()), (robot.nv(), robot.nq()));
    assert!(c.floating_torque.is_some());
    let names: Vec<&str> = reg.standard[..10].iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["XX0", "XY0", "XZ0", "YY0", "YZ0", "ZZ0", "MX0", "MY0", "MZ0", "M0"]);
    // An interpreted model takes it with both lengths, `Interpreted<NV, NQ>`, and names
    // them when asked for a fixed base's.
    let e = symdyn_compiler::Interpreted::<6>::new(&robot).unwrap_err();
    assert!(matches!(e, symdyn_compiler::InterpretedError::Shape { nq: 13, nv: 12, .. }), "{e}");
    assert!(e.to_string().contains("13 configuration and 12 velocity coordinates"), "{e}");
    assert!(symdyn_compiler::Interpreted::<12, 13>::new(&robot).is_ok());
}

#[test]
fn the_symbolic_dags_of_a_floating_base_are_the_numeric_engines() {
    let mut rng = ChaCha8Rng::seed_from_u64(44);
    for (name, robot) in robots() {
        let numeric = NumericEngine::new(&robot);
        let symbolic = symdyn_compiler::SymbolicEngine::new(&robot).expect("compiles");
        for _ in 0..30 {
            let (q, v, a) = random_state(&robot, &mut rng);
            let (x, y) =
                (numeric.evaluate(&q, &v, &a).unwrap(), symbolic.evaluate(&q, &v, &a).unwrap());
            for (what, p, s) in [
                ("torque", x.torque.as_slice(), y.torque.as_slice()),
                ("gravity", x.gravity.as_slice(), y.gravity.as_slice()),
                ("coriolis", x.coriolis.as_slice(), y.coriolis.as_slice()),
                ("inertia", x.inertia.as_slice(), y.inertia.as_slice()),
                ("jacobian0", x.jacobian0.as_slice(), y.jacobian0.as_slice()),
                ("fkine", x.fkine.as_slice(), y.fkine.as_slice()),
            ] {
                common::close(&format!("{name}: {what}"), s, p, 1e-12);
            }
            let tau = x.torque.as_slice();
            let (fx, fy) = (
                numeric.family(&q, &v, &a, Some(tau)).unwrap(),
                symbolic.family(&q, &v, &a, Some(tau)).unwrap(),
            );
            let (gx, gy) = (fx.forward.unwrap(), fy.forward.unwrap());
            common::close(&format!("{name}: forward dynamics"), gy.qdd.as_slice(), &a, 1e-9);
            for (what, p, s, tol) in [
                ("∂τ/∂q", fx.torque_dq.as_slice(), fy.torque_dq.as_slice(), 1e-6),
                ("∂τ/∂v", fx.torque_dqd.as_slice(), fy.torque_dqd.as_slice(), 1e-6),
                ("C", fx.coriolis_matrix.as_slice(), fy.coriolis_matrix.as_slice(), 1e-6),
                ("M⁻¹", fx.inverse_inertia.as_slice(), fy.inverse_inertia.as_slice(), 1e-9),
                ("∂q̈/∂q", gx.dq.as_slice(), gy.dq.as_slice(), 1e-4),
                ("∂q̈/∂v", gx.dqd.as_slice(), gy.dqd.as_slice(), 1e-4),
            ] {
                common::close(&format!("{name}: {what}"), s, p, tol);
            }
        }
    }
}

/// The time derivative of the state `(q, v)` with no joint torques: `ṗ = R v`, the
/// quaternion at `½ q ⊗ (ω, 0)`, the joints at their rates, `v̇` by forward dynamics.
fn rates(engine: &NumericEngine, q: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = v.len();
    let vd = engine.forward_dynamics(q, v, &vec![0.0; n]).expect("forward dynamics");
    let pose = base_pose(q);
    let p = pose.rotation * Vector3::new(v[0], v[1], v[2]);
    let r = Quaternion::new(q[6], q[3], q[4], q[5]) * Quaternion::new(0.0, v[3], v[4], v[5]) * 0.5;
    let mut qd = vec![p.x, p.y, p.z, r.i, r.j, r.k, r.w];
    qd.extend_from_slice(&v[6..]);
    (qd, vd.as_slice().to_vec())
}

#[test]
fn free_floating_in_zero_gravity_the_momentum_is_kept() {
    // HyQ and the hand, thrown spinning with their joints moving, no torque anywhere: the
    // spatial momentum about the world origin, `R M[0..6] v` shifted from the base origin,
    // stays what it was, to what RK4 (4th order, 1 ms) makes of 2 s.
    let mut rng = ChaCha8Rng::seed_from_u64(45);
    for file in ["external/hyq.urdf", "hand3.urdf"] {
        let mut robot = floating(file);
        robot.gravity = Vector3::zeros();
        let engine = NumericEngine::new(&robot);
        let (mut q, mut v, _) = random_state(&robot, &mut rng);
        let first = q.clone();
        let momentum = |q: &[f64], v: &[f64]| -> [f64; 6] {
            let m = engine.inertia(q).unwrap();
            let h = m * DVector::from_column_slice(v);
            let pose = base_pose(q);
            let linear = pose.rotation * Vector3::new(h[0], h[1], h[2]);
            let angular = pose.rotation * Vector3::new(h[3], h[4], h[5])
                + pose.translation.vector.cross(&linear);
            [linear.x, linear.y, linear.z, angular.x, angular.y, angular.z]
        };
        let start = momentum(&q, &v);
        let dt = 1e-3;
        for _ in 0..2000 {
            let step = |q: &[f64], v: &[f64], dq: &[f64], dv: &[f64], h: f64| {
                let q: Vec<f64> = q.iter().zip(dq).map(|(x, d)| x + h * d).collect();
                let v: Vec<f64> = v.iter().zip(dv).map(|(x, d)| x + h * d).collect();
                (q, v)
            };
            let (k1q, k1v) = rates(&engine, &q, &v);
            let (q2, v2) = step(&q, &v, &k1q, &k1v, dt / 2.0);
            let (k2q, k2v) = rates(&engine, &q2, &v2);
            let (q3, v3) = step(&q, &v, &k2q, &k2v, dt / 2.0);
            let (k3q, k3v) = rates(&engine, &q3, &v3);
            let (q4, v4) = step(&q, &v, &k3q, &k3v, dt);
            let (k4q, k4v) = rates(&engine, &q4, &v4);
            let avg = |a: &[f64], b: &[f64], c: &[f64], d: &[f64]| -> Vec<f64> {
                (0..a.len()).map(|i| (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]) / 6.0).collect()
            };
            (q, v) = step(&q, &v, &avg(&k1q, &k2q, &k3q, &k4q), &avg(&k1v, &k2v, &k3v, &k4v), dt);
            let norm = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
            q[3..7].iter_mut().for_each(|x| *x /= norm);
        }
        let end = momentum(&q, &v);
        let scale = start.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let drift = start.iter().zip(&end).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        println!("{file}: momentum drift over 2 s {:.1e} relative", drift / scale);
        assert!(drift <= 1e-9 * scale, "{file}: {start:?} → {end:?}");
        // And it moved: the base turned or travelled, or the joints swung.
        assert!(
            robot.difference(&first, &q).unwrap().iter().any(|x| x.abs() > 0.1),
            "{file}: {q:?}"
        );
    }
}

#[test]
fn with_the_base_unactuated_the_base_acceleration_needs_no_force_on_it() {
    // floating_torque (RobCoGen's id): the torque at [a_base, q̈_joints] has a zero base
    // wrench and the joint torques it returns; the two engines agree.
    let mut rng = ChaCha8Rng::seed_from_u64(46);
    for (name, robot) in robots() {
        let numeric = NumericEngine::new(&robot);
        let symbolic = symdyn_compiler::SymbolicEngine::new(&robot).expect("compiles");
        for _ in 0..30 {
            let (q, v, a) = random_state(&robot, &mut rng);
            let x = numeric.floating_torque(&q, &v, &a).unwrap().expect("floating");
            let y = symbolic.floating_torque(&q, &v, &a).unwrap().expect("floating");
            common::close(&format!("{name}: engines"), y.as_slice(), x.as_slice(), 1e-10);
            let mut acc = a.clone();
            acc[..6].copy_from_slice(&x.as_slice()[..6]);
            let tau = numeric.torque(&q, &v, &acc).unwrap();
            let scale = tau.amax().max(1.0);
            assert!(
                tau.rows(0, 6).amax() <= 1e-10 * scale,
                "{name}: base wrench {:?}",
                tau.rows(0, 6)
            );
            common::close(
                &format!("{name}: joints"),
                &x.as_slice()[6..],
                &tau.as_slice()[6..],
                1e-10,
            );
        }
    }
    // A fixed base has none.
    let fixed = common::robot("puma560.yaml");
    assert!(
        NumericEngine::new(&fixed)
            .floating_torque(&[0.0; 6], &[0.0; 6], &[0.0; 6])
            .unwrap()
            .is_none()
    );
}

/// `base: floating` in a DH file is the free-flyer `--floating` adds to a URDF: the Puma as
/// DH YAML (motors dropped, as the URDF has none) against `puma560.urdf` (whose base link is
/// massless, as frame 0 of a DH file is), both floating.
#[test]
fn a_dh_file_with_base_floating_is_the_urdf_on_a_free_flyer() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    let text = std::fs::read_to_string(root.join("puma560.yaml")).unwrap();
    assert!(!text.contains("\nbase:"), "the Puma file places no base");
    // On a fixed base only the waist's inertia about its axis (0.35) matters, and the YAML
    // gives only that; floating, the two across it do too (the URDF's 0.175).
    let waist = "inertia: [0, 0.35, 0, 0, 0, 0]";
    assert!(text.contains(waist));
    let text = text.replacen(waist, "inertia: [0.175, 0.35, 0.175, 0, 0, 0]", 1);
    let dh = symdyn_compiler::load_str(&format!("{text}\nbase: floating\n"), "puma560.yaml")
        .unwrap()
        .without_motors();
    let selection =
        ChainSelection { floating: true, allow_nonphysical: true, ..Default::default() };
    let urdf = symdyn_compiler::load(&root.join("puma560.urdf"), &selection).unwrap();
    assert_eq!((dh.nq(), dh.nv()), (13, 12));
    let (a, b) = (NumericEngine::new(&dh), NumericEngine::new(&urdf));
    let mut rng = ChaCha8Rng::seed_from_u64(61);
    for _ in 0..500 {
        let (q, v, acc) = random_state(&dh, &mut rng);
        let (x, y) = (a.evaluate(&q, &v, &acc).unwrap(), b.evaluate(&q, &v, &acc).unwrap());
        for (what, u, w) in [
            ("torque", x.torque.as_slice(), y.torque.as_slice()),
            ("inertia", x.inertia.as_slice(), y.inertia.as_slice()),
            ("fkine", x.fkine.as_slice(), y.fkine.as_slice()),
        ] {
            let scale = w.iter().fold(1.0_f64, |m, t| m.max(t.abs()));
            for (p, r) in u.iter().zip(w) {
                assert!((p - r).abs() <= 1e-11 * scale, "{what}: {p} vs {r}");
            }
        }
    }
    // A base that is neither a pose nor `floating` is a positioned error.
    let e = symdyn_compiler::load_str(&format!("{text}\nbase: flying\n"), "p.yaml").unwrap_err();
    assert!(e.to_string().contains("`floating`") && e.to_string().contains("flying"), "{e}");
}
