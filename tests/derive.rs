//! The emitted code, compiled here through `#[derive(Dynamics)]` for every robot in
//! `robots/`, against the numeric reference engine at 10⁴ random states each.

mod common;

use std::f64::consts::PI;

use common::close;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, JointKind, NumericEngine, load};
use symdyn_macros::Dynamics;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/puma560.yaml")]
struct Puma;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/puma560_mdh.yaml")]
struct PumaMdh;

/// A kinematics-only model (the Puma's URDF without `<inertial>`): no forward family, no
/// `Derivatives` impl; the `Dynamics` impl's forward dynamics is the trait's own (NaN).
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "compiler/tests/models/puma560_kinematic.urdf")]
struct PumaKinematic;

/// Named frames chosen in the attribute (the elbow's DH frame and the tool), and HyQ's feet
/// (its tips, the default) on a floating base.
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/puma560.yaml", frames = ["elbow", "tool"])]
struct PumaFrames;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/puma560.urdf", allow_nonphysical = true)]
struct PumaUrdf;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/planar2.yaml")]
struct Planar2;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/stanford.yaml")]
struct Stanford;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/cylindrical3.yaml")]
struct Cylindrical3;

/// arm7.urdf is a tree (a finger slides on link 5): its arm is the chain to `tool0`.
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/arm7.urdf", tip = "tool0")]
struct Arm7;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/arm7.urdf", tip = "camera")]
struct Arm7Camera;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/workcell.urdf", base = "arm_base")]
struct Workcell;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/gripper_mimic.urdf")]
struct GripperMimic;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/torso2.yaml")]
struct Torso2;

/// The whole hand: the wrist and three fingers on separate branches, the thumb's base a
/// follower of the index finger's.
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/hand3.urdf")]
struct Hand3;

/// The hand's middle finger: the wrist and f2's two joints, the other fingers locked (the
/// thumb follows the index finger, both locked).
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/hand3.urdf", tip = "f2_tip")]
struct Hand3Middle;

const COVERED: [&str; 11] = [
    "arm7.urdf",
    "cylindrical3.yaml",
    "gripper_mimic.urdf",
    "hand3.urdf",
    "planar2.yaml",
    "puma560.urdf",
    "puma560.yaml",
    "puma560_mdh.yaml",
    "stanford.yaml",
    "torso2.yaml",
    "workcell.urdf",
];

fn check<const N: usize, D: symdyn_runtime::Dynamics<N> + symdyn_runtime::Kinematics<N>>(
    model: &D,
    file: &str,
    selection: ChainSelection,
) {
    let robot = load(&common::root().join("robots").join(file), &selection).unwrap();
    assert_eq!(robot.dof(), N);
    assert_eq!(D::DOF, N);
    let engine = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..10_000 {
        let mut q = [0.0; N];
        for (qi, j) in q.iter_mut().zip(&robot.joints) {
            let (lo, hi) = j.limits.q.unwrap_or(match j.kind {
                JointKind::Revolute => (-PI, PI),
                JointKind::Prismatic => (-0.5, 0.5),
            });
            *qi = rng.random_range(lo..=hi);
        }
        let qd: [f64; N] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; N] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        let e = engine.evaluate(&q, &qd, &qdd).unwrap();
        let flat = |m: &[[f64; N]]| m.iter().flatten().copied().collect::<Vec<_>>();
        let row_major = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
        close(&format!("{file} torque"), &model.torque(&q, &qd, &qdd), e.torque.as_slice(), 1e-12);
        close(&format!("{file} gravity"), &model.gravity(&q), e.gravity.as_slice(), 1e-12);
        close(&format!("{file} coriolis"), &model.coriolis(&q, &qd), e.coriolis.as_slice(), 1e-12);
        close(&format!("{file} inertia"), &flat(&model.inertia(&q)), &row_major(&e.inertia), 1e-12);
        close(
            &format!("{file} jacobian0"),
            &flat(&model.jacobian0(&q)),
            &row_major(&e.jacobian0),
            1e-12,
        );
        let fk: Vec<f64> = model.fkine(&q).iter().flatten().copied().collect();
        close(&format!("{file} fkine"), &fk, e.fkine.transpose().as_slice(), 1e-12);
    }
}

#[test]
fn every_robot_file_is_derived_here() {
    let mut files: Vec<String> = std::fs::read_dir(common::root().join("robots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml") || n.ends_with(".urdf"))
        .collect();
    files.sort();
    assert_eq!(files, COVERED, "add a #[derive(Dynamics)] for each new robot file");
}

#[test]
fn derived_code_equals_the_numeric_engine() {
    let all = ChainSelection::default;
    check::<6, _>(&Puma, "puma560.yaml", all());
    check::<6, _>(&PumaMdh, "puma560_mdh.yaml", all());
    check::<6, _>(&PumaUrdf, "puma560.urdf", ChainSelection { allow_nonphysical: true, ..all() });
    check::<2, _>(&Planar2, "planar2.yaml", all());
    check::<6, _>(&Stanford, "stanford.yaml", all());
    check::<3, _>(&Cylindrical3, "cylindrical3.yaml", all());
    let tool0 = ChainSelection { tips: vec!["tool0".into()], ..all() };
    check::<7, _>(&Arm7, "arm7.urdf", tool0);
    check::<5, _>(
        &Arm7Camera,
        "arm7.urdf",
        ChainSelection { tips: vec!["camera".into()], ..all() },
    );
    check::<3, _>(
        &Workcell,
        "workcell.urdf",
        ChainSelection { base: Some("arm_base".into()), ..all() },
    );
    check::<3, _>(&GripperMimic, "gripper_mimic.urdf", all());
    check::<7, _>(&Torso2, "torso2.yaml", all());
    check::<6, _>(&Hand3, "hand3.urdf", all());
    let middle = ChainSelection { tips: vec!["f2_tip".into()], ..all() };
    check::<3, _>(&Hand3Middle, "hand3.urdf", middle);
}

#[test]
fn the_associated_functions_read_as_the_contract_says() {
    let q = [0.0, std::f64::consts::FRAC_PI_4, -PI, 0.0, std::f64::consts::FRAC_PI_4, 0.0];
    let g = Puma::gravity(&q);
    assert!((g[1] - 31.6399).abs() < 6e-5);
    assert_eq!(Puma::DOF, 6);
    // The coordinates' shape and names, as the model file has them.
    assert_eq!((Puma::NQ, Puma::NV, Puma::FLOATING), (6, 6, false));
    assert_eq!((puma560::NQ, puma560::NV, puma560::FLOATING), (6, 6, false));
    let names = ["waist", "shoulder", "elbow", "wrist_roll", "wrist_pitch", "wrist_yaw"];
    assert_eq!(Puma::JOINT_NAMES, names);
    assert_eq!(puma560::JOINT_NAMES, names);
    // The generated crate and the derived type are the same code, sines and cosines included
    // (the same kernel text): bit for bit unless `fma` fuses in the crate (target FMA + std).
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for _ in 0..100 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        close("torque", &Puma::torque(&q, &qd, &qd), &puma560::torque(&q, &qd, &qd), 1e-12);
        close(
            "inertia",
            Puma::inertia(&q).as_flattened(),
            puma560::inertia(&q).as_flattened(),
            1e-12,
        );
    }
}

#[test]
#[cfg(not(target_feature = "fma"))]
fn the_derived_puma_and_the_generated_crate_agree_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    for _ in 0..10_000 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&Puma::torque(&q, &qd, &qdd)), bits(&puma560::torque(&q, &qd, &qdd)));
        assert_eq!(bits(&Puma::gravity(&q)), bits(&puma560::gravity(&q)));
        assert_eq!(
            bits(Puma::inertia(&q).as_flattened()),
            bits(puma560::inertia(&q).as_flattened())
        );
        assert_eq!(bits(Puma::fkine(&q).as_flattened()), bits(puma560::fkine(&q).as_flattened()));
    }
}

/// The derived type and `Interpreted::<N>` on the grouped DAGs run the same nodes of one
/// pipeline (`Compiled`), the forward-dynamics program included: bit for bit at 10⁴ states
/// (the derive never fuses: the runtime's `fma` is `a * b + c`).
fn same_bits_as_interpreted<const N: usize, D: symdyn_runtime::Derivatives<N>>(
    model: &D,
    file: &str,
    selection: ChainSelection,
) {
    use symdyn_compiler::{Dags, Interpreted};
    use symdyn_runtime::{Derivatives as _, Dynamics as _};
    let robot = load(&common::root().join("robots").join(file), &selection).unwrap();
    let interpreted = Interpreted::<N>::with_dags(&robot, Dags::Grouped).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for k in 0..10_000 {
        let q: [f64; N] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qd: [f64; N] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; N] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        let tau: [f64; N] = std::array::from_fn(|_| rng.random_range(-50.0..50.0));
        let at = |what: &str| format!("{file} {what}, state {k}");
        let same = |what: &str, a: &[f64], b: &[f64]| assert_eq!(bits(a), bits(b), "{}", at(what));
        same("torque", &model.torque(&q, &qd, &qdd), &interpreted.torque(&q, &qd, &qdd));
        same("gravity", &model.gravity(&q), &interpreted.gravity(&q));
        same("bias", &model.bias(&q, &qd), &interpreted.bias(&q, &qd));
        same("inertia", model.inertia(&q).as_flattened(), interpreted.inertia(&q).as_flattened());
        let (a, b) =
            (model.forward_dynamics(&q, &qd, &tau), interpreted.forward_dynamics(&q, &qd, &tau));
        same("forward_dynamics", &a, &b);
        let (a, b) = (model.inverse_inertia(&q), interpreted.inverse_inertia(&q));
        same("inverse_inertia", a.as_flattened(), b.as_flattened());
        let (a, b) = (
            model.forward_derivatives(&q, &qd, &tau),
            interpreted.forward_derivatives(&q, &qd, &tau),
        );
        same("forward_derivatives dq", a.dq.as_flattened(), b.dq.as_flattened());
        same("forward_derivatives dqd", a.dqd.as_flattened(), b.dqd.as_flattened());
        let (a, b) = (a.inverse_inertia, b.inverse_inertia);
        same("forward_derivatives dtau", a.as_flattened(), b.as_flattened());
    }
}

#[test]
fn every_derived_robot_and_its_interpreted_model_agree_bit_for_bit() {
    let all = ChainSelection::default;
    same_bits_as_interpreted::<6, _>(&Puma, "puma560.yaml", all());
    same_bits_as_interpreted::<6, _>(&PumaMdh, "puma560_mdh.yaml", all());
    let nonphysical = ChainSelection { allow_nonphysical: true, ..all() };
    same_bits_as_interpreted::<6, _>(&PumaUrdf, "puma560.urdf", nonphysical);
    same_bits_as_interpreted::<2, _>(&Planar2, "planar2.yaml", all());
    same_bits_as_interpreted::<6, _>(&Stanford, "stanford.yaml", all());
    same_bits_as_interpreted::<3, _>(&Cylindrical3, "cylindrical3.yaml", all());
    let tool0 = ChainSelection { tips: vec!["tool0".into()], ..all() };
    same_bits_as_interpreted::<7, _>(&Arm7, "arm7.urdf", tool0);
    let camera = ChainSelection { tips: vec!["camera".into()], ..all() };
    same_bits_as_interpreted::<5, _>(&Arm7Camera, "arm7.urdf", camera);
    let workcell = ChainSelection { base: Some("arm_base".into()), ..all() };
    same_bits_as_interpreted::<3, _>(&Workcell, "workcell.urdf", workcell);
    same_bits_as_interpreted::<3, _>(&GripperMimic, "gripper_mimic.urdf", all());
    same_bits_as_interpreted::<7, _>(&Torso2, "torso2.yaml", all());
    same_bits_as_interpreted::<6, _>(&Hand3, "hand3.urdf", all());
    let middle = ChainSelection { tips: vec!["f2_tip".into()], ..all() };
    same_bits_as_interpreted::<3, _>(&Hand3Middle, "hand3.urdf", middle);
}

#[test]
fn the_generated_crate_carries_the_runtime_kernel_verbatim() {
    let root = common::root();
    let read = |p: &str| std::fs::read(root.join(p)).unwrap();
    assert_eq!(read("generated/puma560/src/trig.rs"), read("runtime/src/trig.rs"));
}

/// `WithParameters` over a derived type with its own `BASE_VALUES` against its `Dynamics`,
/// and `regressor · BASE_VALUES` against `torque_with`, at random states.
fn check_parameterised<const N: usize, const P: usize, D>(model: D, seed: u64)
where
    D: symdyn_runtime::Dynamics<N> + symdyn_runtime::Parameterised<N, P> + Copy,
{
    use symdyn_runtime::{Dynamics as _, WithParameters};
    let near = |what: &str, got: &[f64], want: &[f64]| {
        let scale = want.iter().fold(1.0f64, |m, w| m.max(w.abs()));
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= 1e-9 * scale, "{what}: {g} vs {w}");
        }
    };
    let with = WithParameters::new(model, D::BASE_VALUES);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..200 {
        let q: [f64; N] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qd: [f64; N] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; N] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        near("torque", &with.torque(&q, &qd, &qdd), &model.torque(&q, &qd, &qdd));
        near("gravity", &with.gravity(&q), &model.gravity(&q));
        near("coriolis", &with.coriolis(&q, &qd), &model.coriolis(&q, &qd));
        near("inertia", with.inertia(&q).as_flattened(), model.inertia(&q).as_flattened());
        let y = model.regressor(&q, &qd, &qdd);
        let yp: [f64; N] =
            std::array::from_fn(|i| y[i].iter().zip(&D::BASE_VALUES).map(|(a, b)| a * b).sum());
        near("regressor", &yp, &model.torque_with(&D::BASE_VALUES, &q, &qd, &qdd));
    }
}

#[test]
fn the_derived_parameterised_impl_reproduces_the_derived_dynamics() {
    check_parameterised(Puma, 11);
    check_parameterised(Planar2, 12);
    check_parameterised(Cylindrical3, 13);
    check_parameterised(Arm7, 14);
    check_parameterised(GripperMimic, 15);
}

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/puma560.yaml", friction = true)]
struct PumaFriction;

#[test]
fn with_friction_the_derived_torque_with_adds_the_motors_friction() {
    // The friction the regressor adds is the motors' (Gᵀ τ_f(G qd) with the wrist coupling,
    // the model's direction-dependent values), computed here from the model directly.
    let path = common::root().join("robots/puma560.yaml");
    let robot = load(&path, &ChainSelection::default()).unwrap();
    assert!(PumaFriction::BASE_IS_FRICTION.iter().any(|f| *f));
    let mut rng = ChaCha8Rng::seed_from_u64(77);
    for _ in 0..500 {
        let q: [f64; 6] = core::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qd: [f64; 6] = core::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let qdd: [f64; 6] = core::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let p = PumaFriction::BASE_VALUES;
        let with = PumaFriction::torque_with(&p, &q, &qd, &qdd);
        let rigid = PumaFriction::torque(&q, &qd, &qdd);
        let y = PumaFriction::regressor(&q, &qd, &qdd);
        let motor = common::motor_friction(&robot, &qd);
        for i in 0..6 {
            let friction = motor[i];
            let yp: f64 = y[i].iter().zip(&p).map(|(a, b)| a * b).sum();
            close("torque_with", &[with[i]], &[rigid[i] + friction], 1e-12);
            close("regressor", &[yp], &[with[i]], 1e-12);
        }
    }
}

#[test]
fn the_derived_trait_forwards_the_derivative_family() {
    use symdyn_runtime::{Derivatives, Dynamics, ForwardDerivatives, TorqueDerivatives};
    let (q, qd, qdd) = (
        [0.1, 0.7, -2.2, 0.4, 0.9, -1.3],
        [0.8, -0.5, 1.1, 2.0, -1.7, 3.0],
        [1.5, -2.0, 3.0, -4.0, 5.0, -6.0],
    );
    let tau = PumaFriction::torque(&q, &qd, &qdd);
    let (dq, dqd) = PumaFriction::torque_derivatives(&q, &qd, &qdd);
    assert_eq!(PumaFriction.torque_derivatives(&q, &qd, &qdd), TorqueDerivatives { dq, dqd });
    assert_eq!(
        PumaFriction.forward_dynamics(&q, &qd, &tau),
        PumaFriction::forward_dynamics(&q, &qd, &tau)
    );
    assert_eq!(PumaFriction.inverse_inertia(&q), PumaFriction::inverse_inertia(&q));
    assert_eq!(PumaFriction.coriolis_matrix(&q, &qd), PumaFriction::coriolis_matrix(&q, &qd));
    let (dq, dqd, inverse_inertia) = PumaFriction::forward_derivatives(&q, &qd, &tau);
    assert_eq!(
        PumaFriction.forward_derivatives(&q, &qd, &tau),
        ForwardDerivatives { dq, dqd, inverse_inertia }
    );
    close("forward_dynamics", &PumaFriction.forward_dynamics(&q, &qd, &tau), &qdd, 1e-12);
}

/// `frames = [...]` gives the frames' functions, each reference its arm, equal to the
/// numeric engine's spatial motion vectors; the tool's pose is `fkine`.
#[test]
fn the_derived_frames_are_the_numeric_engines() {
    use symdyn_runtime::ReferenceFrame;
    let robot =
        load(&common::root().join("robots/puma560.yaml"), &ChainSelection::default()).unwrap();
    let engine = NumericEngine::new(&robot);
    assert_eq!(PumaFrames::FRAMES, ["elbow", "tool"]);
    let (elbow, tool) = (robot.frame("elbow").unwrap(), robot.frame("tool").unwrap());
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    let pairs = [
        (ReferenceFrame::Local, symdyn_compiler::Reference::Local),
        (ReferenceFrame::World, symdyn_compiler::Reference::World),
        (ReferenceFrame::LocalWorldAligned, symdyn_compiler::Reference::LocalWorldAligned),
    ];
    for _ in 0..1000 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-PI..PI));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        close(
            "pose_tool",
            PumaFrames::pose_tool(&q).as_flattened(),
            Puma::fkine(&q).as_flattened(),
            1e-12,
        );
        for (r, reference) in pairs {
            for (f, pose, jacobian, velocity, acceleration, classical, jdot) in [
                (
                    elbow,
                    PumaFrames::pose_elbow(&q),
                    PumaFrames::jacobian_elbow(&q, r),
                    PumaFrames::velocity_elbow(&q, &qd, r),
                    PumaFrames::acceleration_elbow(&q, &qd, &qdd, r),
                    PumaFrames::classical_acceleration_elbow(&q, &qd, &qdd, r),
                    PumaFrames::jdot_qd_elbow(&q, &qd, r),
                ),
                (
                    tool,
                    PumaFrames::pose_tool(&q),
                    PumaFrames::jacobian_tool(&q, r),
                    PumaFrames::velocity_tool(&q, &qd, r),
                    PumaFrames::acceleration_tool(&q, &qd, &qdd, r),
                    PumaFrames::classical_acceleration_tool(&q, &qd, &qdd, r),
                    PumaFrames::jdot_qd_tool(&q, &qd, r),
                ),
            ] {
                let want = engine.frame(f, reference, &q, &qd, &qdd, false).unwrap();
                let what = |w: &str| format!("{} {w} {r:?}", robot.frames[f].name);
                close(&what("pose"), pose.as_flattened(), want.pose.transpose().as_slice(), 1e-12);
                close(
                    &what("jacobian"),
                    jacobian.as_flattened(),
                    want.jacobian.transpose().as_slice(),
                    1e-12,
                );
                close(&what("velocity"), &velocity, want.velocity.as_slice(), 1e-12);
                close(&what("acceleration"), &acceleration, want.acceleration.as_slice(), 1e-12);
                close(
                    &what("classical"),
                    &classical,
                    want.classical_acceleration.as_slice(),
                    1e-12,
                );
                close(&what("jdot_qd"), &jdot, want.jdot_qd.as_slice(), 1e-12);
                // The runtime's `Frames`, by index, is each frame's own functions.
                use symdyn_runtime::Frames;
                let i = PumaFrames.frame_index(&robot.frames[f].name).unwrap();
                assert_eq!(PumaFrames.frame_pose(i, &q), pose);
                assert_eq!(PumaFrames.frame_jacobian(i, &q, r), jacobian);
                assert_eq!(PumaFrames.frame_jdot_qd(i, &q, &qd, r), jdot);
            }
        }
    }
    use symdyn_runtime::Frames;
    assert_eq!((PumaFrames.frame_count(), PumaFrames.frame_name(1)), (2, Some("tool")));
    let past = PumaFrames.frame_jacobian(2, &[0.0; 6], ReferenceFrame::World);
    assert!(past.as_flattened().iter().all(|x| x.is_nan()));
}

/// The kinematics-only derive: the full model's kinematics, zero torques, NaN forward
/// dynamics from the trait's default (its `M` is singular).
#[test]
fn a_kinematics_only_model_derives_its_kinematics() {
    use symdyn_runtime::{Dynamics, Kinematics};
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    for _ in 0..1000 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-PI..PI));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let j = Kinematics::jacobian0(&PumaKinematic, &q);
        close("jacobian0", j.as_flattened(), PumaUrdf::jacobian0(&q).as_flattened(), 1e-12);
        close(
            "fkine",
            PumaKinematic::fkine(&q).as_flattened(),
            PumaUrdf::fkine(&q).as_flattened(),
            1e-12,
        );
        assert_eq!(Dynamics::torque(&PumaKinematic, &q, &qd, &qd), [0.0; 6]);
        let qdd = Dynamics::forward_dynamics(&PumaKinematic, &q, &qd, &[1.0; 6]);
        assert!(qdd.iter().all(|x| x.is_nan()), "{qdd:?}");
    }
}

/// A kinematics-only crate as `symdyn build` writes it (no `forward_dynamics`,
/// `inverse_inertia` or `forward_derivatives`), here the kinematics-only derive's functions
/// under a crate's names.
mod kinematic_crate {
    use super::PumaKinematic as P;
    pub use symdyn_runtime::ReferenceFrame;
    pub const DOF: usize = P::DOF;
    pub const NQ: usize = P::NQ;
    pub const BASE_COUNT: usize = P::BASE_VALUES.len();
    pub const BASE_VALUES: [f64; BASE_COUNT] = P::BASE_VALUES;
    pub const BASE_IS_FRICTION: [bool; BASE_COUNT] = P::BASE_IS_FRICTION;
    pub const FRAMES: [&str; P::FRAMES.len()] = P::FRAMES;
    pub fn torque(q: &[f64; NQ], qd: &[f64; DOF], qdd: &[f64; DOF]) -> [f64; DOF] {
        P::torque(q, qd, qdd)
    }
    pub fn inertia(q: &[f64; NQ]) -> [[f64; DOF]; DOF] {
        P::inertia(q)
    }
    pub fn gravity(q: &[f64; NQ]) -> [f64; DOF] {
        P::gravity(q)
    }
    pub fn coriolis(q: &[f64; NQ], qd: &[f64; DOF]) -> [f64; DOF] {
        P::coriolis(q, qd)
    }
    pub fn bias(q: &[f64; NQ], qd: &[f64; DOF]) -> [f64; DOF] {
        P::bias(q, qd)
    }
    pub fn jacobian0(q: &[f64; NQ]) -> [[f64; DOF]; 6] {
        P::jacobian0(q)
    }
    pub fn fkine(q: &[f64; NQ]) -> [[f64; 4]; 4] {
        P::fkine(q)
    }
    pub fn frame_pose(frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        P::frame_pose(frame, q)
    }
    pub fn frame_jacobian(frame: usize, q: &[f64; NQ], r: ReferenceFrame) -> [[f64; DOF]; 6] {
        P::frame_jacobian(frame, q, r)
    }
    pub fn frame_jdot_qd(
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; DOF],
        r: ReferenceFrame,
    ) -> [f64; 6] {
        P::frame_jdot_qd(frame, q, qd, r)
    }
    pub fn torque_with(
        p: &[f64; BASE_COUNT],
        q: &[f64; NQ],
        qd: &[f64; DOF],
        qdd: &[f64; DOF],
    ) -> [f64; DOF] {
        P::torque_with(p, q, qd, qdd)
    }
    pub fn torque_with_derivatives(
        p: &[f64; BASE_COUNT],
        q: &[f64; NQ],
        qd: &[f64; DOF],
        qdd: &[f64; DOF],
    ) -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF]) {
        P::torque_with_derivatives(p, q, qd, qdd)
    }
    pub fn regressor(q: &[f64; NQ], qd: &[f64; DOF], qdd: &[f64; DOF]) -> [[f64; BASE_COUNT]; DOF] {
        P::regressor(q, qd, qdd)
    }
}

struct KinematicCrate;
symdyn_runtime::impl_dynamics!(KinematicCrate, kinematic_crate, kinematics_only);

#[test]
fn impl_dynamics_takes_a_kinematics_only_crate() {
    use symdyn_runtime::{Dynamics, Frames, Kinematics};
    let q = [0.3, -0.2, 0.5, 0.1, -0.4, 0.7];
    // Its kinematics are the full model's; nothing has mass, so no torque and no M⁻¹.
    let full = PumaUrdf::jacobian0(&q);
    close("jacobian0", KinematicCrate.jacobian0(&q).as_flattened(), full.as_flattened(), 1e-12);
    let tool = KinematicCrate.frame_index(kinematic_crate::FRAMES[0]).unwrap();
    let pose = KinematicCrate.frame_pose(tool, &q);
    assert_eq!(pose, PumaKinematic::frame_pose(tool, &q));
    assert_eq!(KinematicCrate.gravity(&q), [0.0; 6]);
    assert!(KinematicCrate.forward_dynamics(&q, &[0.0; 6], &[1.0; 6]).iter().all(|x| x.is_nan()));
    assert!(KinematicCrate.inverse_inertia(&q).as_flattened().iter().all(|x| x.is_nan()));
}
