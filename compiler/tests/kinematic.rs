//! A kinematics-only model: the Puma's URDF without its `<inertial>` elements, as many vendor
//! URDFs come. It loads with one warning naming the massless joints; its kinematics are the
//! full model's (every frame, both engines); its torques are zero; its crate leaves out what
//! needs `M⁻¹` and says so.

mod common;

use common::close;
use symdyn_compiler::{
    ChainSelection, CompileOptions, Compiled, Dags, FrameSelection, NumericEngine, PackageOptions,
    Reference, SymbolicEngine, load, load_with_warnings, package,
};

fn kinematic() -> symdyn_compiler::Robot {
    let path = common::workspace().join("compiler/tests/models/puma560_kinematic.urdf");
    let (robot, warnings) = load_with_warnings(&path, &ChainSelection::default()).unwrap();
    let [w] = warnings.as_slice() else { panic!("one warning: {warnings:?}") };
    for j in ["j1", "j2", "j3", "j4", "j5", "j6"] {
        assert!(w.found.contains(&format!("{j:?}")), "{w}");
    }
    assert!(w.found.contains("kinematics-only"), "{w}");
    robot
}

#[test]
fn its_kinematics_are_the_full_models_and_its_torques_zero() {
    let robot = kinematic();
    let full = load(
        &common::robots_dir().join("puma560.urdf"),
        &ChainSelection { allow_nonphysical: true, ..Default::default() },
    )
    .unwrap();
    assert_eq!(robot.massless_joints().len(), 6);
    assert_eq!(robot.frames.len(), full.frames.len());
    let symbolic = SymbolicEngine::with_frames(&robot, &FrameSelection::All).unwrap();
    let (numeric, reference) = (NumericEngine::new(&robot), NumericEngine::new(&full));
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(13);
    for _ in 0..50 {
        let (q, qd, qdd) = common::random_state(&robot, &mut rng);
        for f in 0..robot.frames.len() {
            for r in Reference::ALL {
                let want = reference.frame(f, r, &q, &qd, &qdd, false).unwrap();
                let got = symbolic.frame(f, r, &q, &qd, &qdd, false).unwrap().unwrap();
                let what = format!("{} {r:?}", robot.frames[f].name);
                close(&what, got.pose.as_slice(), want.pose.as_slice(), 1e-12);
                close(&what, got.jacobian.as_slice(), want.jacobian.as_slice(), 1e-12);
                close(&what, got.jdot_qd.as_slice(), want.jdot_qd.as_slice(), 1e-12);
            }
        }
        let tau = numeric.torque(&q, &qd, &qdd).unwrap();
        assert!(tau.iter().all(|t| *t == 0.0), "{tau}");
        let e = symbolic.evaluate(&q, &qd, &qdd).unwrap();
        assert!(e.torque.iter().all(|t| *t == 0.0), "{}", e.torque);
        // What needs M⁻¹ is NaN in the engines (null in eval's JSON).
        let family = numeric.family(&q, &qd, &qdd, Some(&qdd)).unwrap();
        assert!(family.forward.unwrap().qdd.iter().all(|x| x.is_nan()));
    }
}

#[test]
fn its_crate_leaves_out_what_needs_the_inverse_inertia() {
    let robot = kinematic();
    let options = CompileOptions { dags: Dags::Grouped, ..Default::default() };
    let compiled = Compiled::new(&robot, &options).unwrap();
    assert!(!compiled.has_inverse_inertia());
    let opts = PackageOptions {
        source: "puma560_kinematic.urdf".into(),
        name: "puma560_kinematic".into(),
        command: "symdyn build puma560_kinematic.urdf".into(),
        culling: None,
        friction: false,
        c: false,
        python: false,
    };
    let krate = package(&compiled, &opts).unwrap();
    let file = |name: &str| krate.files.iter().find(|(p, _)| p == name).map(|(_, s)| s.clone());
    let lib = file("src/lib.rs").unwrap();
    for f in ["forward_dynamics", "inverse_inertia", "forward_derivatives"] {
        assert!(!lib.contains(&format!("pub fn {f}(")), "{f} written");
    }
    assert!(!lib.contains("operational_inertia_"), "operational inertia written");
    for f in ["torque", "inertia", "jacobian0", "fkine", "coriolis_matrix", "regressor"] {
        assert!(lib.contains(&format!("pub fn {f}(")), "{f} missing");
    }
    assert!(lib.contains("pub fn jacobian_tool0(") || lib.contains("pub fn jacobian_"), "frames");
    let readme = file("README.md").unwrap();
    assert!(readme.contains("A kinematics-only model"), "{readme}");
    let tests = file("tests/reference.rs").unwrap();
    assert!(!tests.contains("forward_dynamics("), "the forward template is left out");
}

/// On a floating base too: `floating_torque` solves for the base's acceleration through
/// `M`, so it is left out with the rest, and the engine has none.
#[test]
fn on_a_floating_base_it_leaves_out_the_floating_torque_too() {
    let path = common::workspace().join("compiler/tests/models/puma560_kinematic.urdf");
    let selection = ChainSelection { floating: true, ..Default::default() };
    let (robot, _) = load_with_warnings(&path, &selection).unwrap();
    let options = CompileOptions { dags: Dags::Grouped, ..Default::default() };
    let compiled = Compiled::new(&robot, &options).unwrap();
    assert!(!compiled.has_inverse_inertia() && compiled.floating_torque.is_none());
    let opts = PackageOptions {
        source: "puma560_kinematic.urdf".into(),
        name: "puma560_kinematic".into(),
        command: "symdyn build puma560_kinematic.urdf --floating".into(),
        culling: None,
        friction: false,
        c: false,
        python: false,
    };
    let krate = package(&compiled, &opts).unwrap();
    let lib = krate.files.iter().find(|(p, _)| p == "src/lib.rs").map(|(_, s)| s.clone()).unwrap();
    for f in ["forward_dynamics", "inverse_inertia", "forward_derivatives", "floating_torque"] {
        assert!(!lib.contains(&format!("pub fn {f}(")), "{f} written");
    }
    for f in ["torque", "integrate", "neutral", "jacobian0"] {
        assert!(lib.contains(&format!("pub fn {f}(")), "{f} missing");
    }
    let engine = SymbolicEngine::new(&robot).unwrap();
    let (q, qd) = (robot.neutral(), vec![0.1; robot.nv()]);
    assert!(engine.floating_torque(&q, &qd, &qd).unwrap().is_none());
    // Alone, what needs M⁻¹ is absent too; the rest is there.
    assert!(!engine.has_inverse_inertia());
    assert!(!engine.provides("inverse_inertia") && engine.provides("gravity"));
    for f in ["inverse_inertia", "forward_dynamics"] {
        assert_eq!(engine.function(f, &q, &qd, &qd, &qd).unwrap(), None, "{f}");
    }
    let g = engine.function("gravity", &q, &qd, &qd, &qd).unwrap().expect("gravity");
    assert_eq!(g.len(), robot.nv());
}
