//! `Interpreted<N>` (the DAGs as tapes behind `symdyn_runtime::Dynamics<N>`) against
//! independent computations: the numeric reference engine on every robot in `robots/` (as
//! given, and moved: random base, tool, gravity and joint offsets), central differences of
//! that engine for the derivative family with `Ṁ = C + Cᵀ`, the committed generated Puma
//! crate (bit for bit where the crate does not fuse), `dispatch` over the number of joints,
//! and an `Arm` held at rest by gravity compensation.

mod common;

use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{
    CompileOptions, Dags, Interpreted, InterpretedError, JointKind, NumericEngine, Robot, WithDof,
    dispatch, dispatch_with,
};
use symdyn_runtime::{Arm, Derivatives, Dynamics, Friction, Kinematics};

/// The generated Puma crate as a `Dynamics<6>` model.
struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

/// A matrix's entries, row by row.
fn rows(m: &DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)])).collect()
}

fn array<const N: usize>(v: &[f64]) -> [f64; N] {
    v.try_into().unwrap_or_else(|_| panic!("{} values for {N} joints", v.len()))
}

/// Largest error of each checked quantity, with its name.
#[derive(Default)]
struct Worst(Vec<(&'static str, f64)>);

impl Worst {
    fn record(&mut self, what: &'static str, err: f64, tol: f64, context: &str) {
        assert!(err <= tol, "{context}: {what}: relative error {err:e} > {tol:e}");
        match self.0.iter_mut().find(|(w, _)| *w == what) {
            Some((_, e)) => *e = e.max(err),
            None => self.0.push((what, err)),
        }
    }

    fn merge(&mut self, other: Worst) {
        for (what, err) in other.0 {
            self.record(what, err, f64::INFINITY, "");
        }
    }

    fn report(&self, title: &str) {
        let parts: Vec<String> = self.0.iter().map(|(w, e)| format!("{w} {e:.1e}")).collect();
        eprintln!("{title}: {}", parts.join(", "));
    }
}

/// The six functions against the numeric engine at `states` random states.
struct AgainstNumeric<'a> {
    name: &'a str,
    robot: &'a Robot,
    states: usize,
    seed: u64,
}

impl WithDof for AgainstNumeric<'_> {
    type Output = Worst;

    fn run<const N: usize>(self, model: Interpreted<N>) -> Worst {
        let engine = NumericEngine::new(self.robot);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut worst = Worst::default();
        for k in 0..self.states {
            let q = common::random_q(self.robot, &mut rng);
            let qd = common::random_rates(self.robot, &mut rng);
            let qdd = common::random_rates(self.robot, &mut rng);
            let want = engine.evaluate(&q, &qd, &qdd).unwrap();
            let (q, qd, qdd) = (array::<N>(&q), array::<N>(&qd), array::<N>(&qdd));
            let at = format!("{} state {k}", self.name);
            let tol = 1e-12;
            let t = model.torque(&q, &qd, &qdd);
            worst.record("torque", common::rel_err(&t, want.torque.as_slice()), tol, &at);
            let g = model.gravity(&q);
            worst.record("gravity", common::rel_err(&g, want.gravity.as_slice()), tol, &at);
            let m = model.inertia(&q);
            worst.record(
                "inertia",
                common::rel_err(m.as_flattened(), &rows(&want.inertia)),
                tol,
                &at,
            );
            let c = model.coriolis(&q, &qd);
            worst.record("coriolis", common::rel_err(&c, want.coriolis.as_slice()), tol, &at);
            let j = model.jacobian0(&q);
            worst.record(
                "jacobian0",
                common::rel_err(j.as_flattened(), &rows(&want.jacobian0)),
                tol,
                &at,
            );
            let f = model.fkine(&q);
            let fk: Vec<f64> =
                (0..4).flat_map(|i| (0..4).map(move |j| (i, j))).map(|ij| want.fkine[ij]).collect();
            worst.record("fkine", common::rel_err(f.as_flattened(), &fk), tol, &at);
        }
        worst
    }
}

/// `robot` with a random offset on every independent joint (the DH `theta` or `d`): the
/// robots here have no revolute offsets of their own.
fn with_offsets(robot: &Robot, rng: &mut ChaCha8Rng) -> Robot {
    let mut r = robot.clone();
    for j in r.joints.iter_mut().filter(|j| j.mimic.is_none()) {
        let size = match j.kind {
            JointKind::Revolute => 1.5,
            JointKind::Prismatic => 0.1,
        };
        j.offset += size * (2.0 * rng.random::<f64>() - 1.0);
    }
    r
}

#[test]
fn the_six_functions_match_the_numeric_engine_on_every_robot() {
    let mut all = Worst::default();
    for (name, robot) in common::robots() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let moved = with_offsets(&common::moved(&robot, &mut rng), &mut rng);
        for (how, r, seed) in [("as given", &robot, 11), ("moved, offsets", &moved, 12)] {
            for dags in [Dags::General, Dags::Grouped] {
                let title = format!("{name} ({how}, {} joints, {dags:?})", r.dof());
                let visitor = AgainstNumeric { name: &title, robot: r, states: 1000, seed };
                let worst =
                    dispatch_with(r, &CompileOptions { dags, ..Default::default() }, visitor)
                        .unwrap();
                worst.report(&title);
                all.merge(worst);
            }
        }
    }
    all.report("every robot");
}

/// `∂τ/∂q`, `∂τ/∂q̇` against central differences of the numeric torque, the Coriolis matrix
/// against the Christoffel sums of central differences of the numeric inertia and against
/// the numeric `C q̇`, and `Ṁ = C + Cᵀ` with `Ṁ` differenced along `q̇`.
struct DerivativesAgainstDifferences<'a> {
    name: &'a str,
    robot: &'a Robot,
    states: usize,
}

impl WithDof for DerivativesAgainstDifferences<'_> {
    type Output = Worst;

    fn run<const N: usize>(self, model: Interpreted<N>) -> Worst {
        let engine = NumericEngine::new(self.robot);
        let mut rng = ChaCha8Rng::seed_from_u64(23);
        let mut worst = Worst::default();
        let h = 1e-6;
        for k in 0..self.states {
            let q = common::random_q(self.robot, &mut rng);
            let qd = common::random_rates(self.robot, &mut rng);
            let qdd = common::random_rates(self.robot, &mut rng);
            let at = format!("{} state {k}", self.name);
            let shift = |v: &[f64], j: usize, s: f64| {
                let mut v = v.to_vec();
                v[j] += s;
                v
            };
            let (mut fq, mut fqd) = (DMatrix::zeros(N, N), DMatrix::zeros(N, N));
            let mut dm = Vec::new(); // ∂M/∂q_j
            for j in 0..N {
                let t = |q: &[f64], qd: &[f64]| engine.torque(q, qd, &qdd).unwrap();
                fq.set_column(
                    j,
                    &((t(&shift(&q, j, h), &qd) - t(&shift(&q, j, -h), &qd)) / (2.0 * h)),
                );
                fqd.set_column(
                    j,
                    &((t(&q, &shift(&qd, j, h)) - t(&q, &shift(&qd, j, -h))) / (2.0 * h)),
                );
                let m = |q: &[f64]| engine.inertia(q).unwrap();
                dm.push((m(&shift(&q, j, h)) - m(&shift(&q, j, -h))) / (2.0 * h));
            }
            let christoffel = DMatrix::from_fn(N, N, |i, j| {
                (0..N).map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k]).sum()
            });
            let along =
                |s: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + s * b).collect() };
            let mdot = (engine.inertia(&along(h)).unwrap() - engine.inertia(&along(-h)).unwrap())
                / (2.0 * h);
            let coriolis = engine.coriolis(&q, &qd).unwrap();

            let (q, qd, qdd) = (array::<N>(&q), array::<N>(&qd), array::<N>(&qdd));
            let symdyn_runtime::TorqueDerivatives { dq, dqd } =
                model.torque_derivatives(&q, &qd, &qdd);
            let c = model.coriolis_matrix(&q, &qd);
            let tol = 1e-6;
            worst.record("dtau/dq", common::rel_err(dq.as_flattened(), &rows(&fq)), tol, &at);
            worst.record("dtau/dqd", common::rel_err(dqd.as_flattened(), &rows(&fqd)), tol, &at);
            worst.record(
                "C (Christoffel)",
                common::rel_err(c.as_flattened(), &rows(&christoffel)),
                tol,
                &at,
            );
            let cm = DMatrix::from_fn(N, N, |i, j| c[i][j]);
            let cqd = &cm * DVector::from_column_slice(&qd);
            worst.record("C qd", common::rel_err(cqd.as_slice(), coriolis.as_slice()), 1e-11, &at);
            let sum = &cm + cm.transpose();
            worst.record("Mdot = C + C^T", common::rel_err(&rows(&sum), &rows(&mdot)), tol, &at);
        }
        worst
    }
}

#[test]
fn the_derivatives_match_differences_of_the_numeric_engine_on_every_robot() {
    let mut all = Worst::default();
    for (name, robot) in common::robots() {
        let robot = with_offsets(&robot, &mut ChaCha8Rng::seed_from_u64(7));
        for dags in [Dags::General, Dags::Grouped] {
            let title = format!("{name} ({} joints, offsets, {dags:?})", robot.dof());
            let visitor =
                DerivativesAgainstDifferences { name: &title, robot: &robot, states: 1000 };
            let worst =
                dispatch_with(&robot, &CompileOptions { dags, ..Default::default() }, visitor)
                    .unwrap();
            worst.report(&title);
            all.merge(worst);
        }
    }
    all.report("every robot");
}

#[test]
fn the_puma_agrees_with_the_generated_crate() {
    for dags in [Dags::Grouped, Dags::General] {
        against_generated(dags);
    }
}

/// Every function of `Interpreted<6>` on `dags` against the generated crate at 10⁴ states.
fn against_generated(dags: Dags) {
    let robot = common::robot("puma560.yaml");
    let model = Interpreted::<6>::with_dags(&robot, dags).unwrap();
    assert_eq!(model.dags(), dags);
    let mut rng = ChaCha8Rng::seed_from_u64(41);
    let mut worst = Worst::default();
    // States at which a DAG function's value differs in any bit.
    let mut differ = 0;
    let states = 10_000;
    for k in 0..states {
        let q = array::<6>(&common::random_q(&robot, &mut rng));
        let qd = array::<6>(&common::random_rates(&robot, &mut rng));
        let qdd = array::<6>(&common::random_rates(&robot, &mut rng));
        let tau: [f64; 6] = std::array::from_fn(|i| 50.0 * common::normalish(&mut rng) + i as f64);
        let at = format!("puma560 ({dags:?}) state {k}");
        let mut exact = true;
        let mut dag = |what, a: &[f64], b: &[f64]| {
            exact &= a == b;
            worst.record(what, common::rel_err(a, b), 1e-12, &at);
        };
        dag("torque", &model.torque(&q, &qd, &qdd), &Puma.torque(&q, &qd, &qdd));
        dag("gravity", &model.gravity(&q), &Puma.gravity(&q));
        dag("inertia", model.inertia(&q).as_flattened(), Puma.inertia(&q).as_flattened());
        dag("coriolis", &model.coriolis(&q, &qd), &Puma.coriolis(&q, &qd));
        dag("jacobian0", model.jacobian0(&q).as_flattened(), Puma.jacobian0(&q).as_flattened());
        dag("fkine", model.fkine(&q).as_flattened(), Puma.fkine(&q).as_flattened());
        let (a, b) =
            (model.torque_derivatives(&q, &qd, &qdd), Puma.torque_derivatives(&q, &qd, &qdd));
        dag("dtau/dq", a.dq.as_flattened(), b.dq.as_flattened());
        dag("dtau/dqd", a.dqd.as_flattened(), b.dqd.as_flattened());
        let (a, b) = (model.coriolis_matrix(&q, &qd), Puma.coriolis_matrix(&q, &qd));
        dag("coriolis_matrix", a.as_flattened(), b.as_flattened());
        // The forward-dynamics program: the same unrolled LDLᵀ nodes here and there.
        let (a, b) = (model.forward_dynamics(&q, &qd, &tau), Puma.forward_dynamics(&q, &qd, &tau));
        dag("forward_dynamics", &a, &b);
        dag(
            "inverse_inertia",
            model.inverse_inertia(&q).as_flattened(),
            Puma.inverse_inertia(&q).as_flattened(),
        );
        let (a, b) =
            (model.forward_derivatives(&q, &qd, &tau), Puma.forward_derivatives(&q, &qd, &tau));
        dag("dqdd/dq", a.dq.as_flattened(), b.dq.as_flattened());
        dag("dqdd/dqd", a.dqd.as_flattened(), b.dqd.as_flattened());
        dag("dqdd/dtau", a.inverse_inertia.as_flattened(), b.inverse_inertia.as_flattened());
        differ += usize::from(!exact);
        // And forward dynamics inverts the generated torque.
        let back = model.forward_dynamics(&q, &qd, &Puma.torque(&q, &qd, &qdd));
        worst.record("forward(torque(qdd)) - qdd", common::rel_err(&back, &qdd), 1e-9, &at);
    }
    worst.report(&format!("puma560 ({dags:?}) against the generated crate"));
    eprintln!(
        "puma560 ({dags:?}): DAG functions differ in some bit at {differ} of {states} states"
    );
    // The emitted DAGs, nodes in the same association, the same sine kernel: without FMA
    // (the crate fuses `a * b + c` only where the target has it) the same bits.
    if dags == Dags::Grouped && !cfg!(target_feature = "fma") {
        assert_eq!(differ, 0, "the generated crate and the grouped tapes should agree bit for bit");
    }
}

/// The `N` dispatch chose, and the model's own count.
struct Which;

impl WithDof for Which {
    type Output = (usize, usize, String);

    fn run<const N: usize>(self, model: Interpreted<N>) -> (usize, usize, String) {
        (N, <Interpreted<N> as Dynamics<N>>::DOF, model.name().to_string())
    }
}

#[test]
fn dispatch_picks_the_number_of_joints() {
    assert_eq!(dispatch(&common::chain(1), Which).unwrap(), (1, 1, "chain1".to_string()));
    assert_eq!(
        dispatch(&common::robot("puma560.yaml"), Which).unwrap(),
        (6, 6, "puma560".to_string())
    );
    let grouped = dispatch_with(
        &common::robot("puma560.yaml"),
        &CompileOptions { dags: Dags::Grouped, ..Default::default() },
        Which,
    )
    .unwrap();
    assert_eq!(grouped, (6, 6, "puma560".to_string()));
    let arm7 = common::robot("arm7.urdf");
    assert_eq!(dispatch(&arm7, Which).unwrap().0, 7);
    // Mimic followers are not joints of the model.
    let gripper = common::robot("gripper_mimic.urdf");
    assert_eq!(gripper.joints.len(), 5);
    assert_eq!(dispatch(&gripper, Which).unwrap().0, 3);
    // One joint more than a model file may have (built in code: the front ends refuse it).
    let mut long = common::chain(32);
    let mut extra = long.joints[31].clone();
    (extra.name, extra.parent) = ("j33".into(), Some(31));
    long.joints.push(extra);
    // A floating base is not dispatched, and says so.
    let mut floating = common::chain(3);
    floating.floating = Some(symdyn_compiler::Inertial::zero());
    let e = dispatch(&floating, Which).unwrap_err();
    assert!(matches!(e, InterpretedError::FloatingDispatch { .. }), "{e}");
    assert!(e.to_string().contains("floating base, which `dispatch`"), "{e}");
    let err = dispatch(&long, Which).unwrap_err();
    assert_eq!(err, InterpretedError::Unsupported { found: 33 });
    assert_eq!(err.to_string(), "expected 1 to 32 joints, found 33");
    // The longest and the shortest chain dispatch takes (a model file's most joints), and
    // two against the numeric engine.
    assert_eq!(dispatch(&common::chain(32), Which).unwrap().0, 32);
    for joints in [1, 12] {
        let (robot, name) = (common::chain(joints), format!("chain{joints}"));
        let visitor = AgainstNumeric { name: &name, robot: &robot, states: 200, seed: 9 };
        dispatch(&robot, visitor).unwrap().report(&name);
    }
}

#[test]
fn a_model_of_the_wrong_size_is_an_error() {
    let err = Interpreted::<5>::new(&common::robot("puma560.yaml")).unwrap_err();
    assert_eq!(err, InterpretedError::Dof { robot: "puma560".into(), expected: 5, found: 6 });
    assert_eq!(
        err.to_string(),
        "`puma560` has 6 independent joints (mimic followers not counted), expected 5"
    );
    let gripper = common::robot("gripper_mimic.urdf");
    assert!(matches!(
        Interpreted::<5>::new(&gripper),
        Err(InterpretedError::Dof { expected: 5, found: 3, .. })
    ));
    assert!(Interpreted::<3>::new(&gripper).is_ok());
}

#[test]
fn non_finite_states_give_non_finite_values_without_a_panic() {
    let model = Interpreted::<6>::new(&common::robot("puma560.yaml")).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300] {
        let q = [0.1, bad, 0.3, -0.2, 0.5, 0.0];
        let x = [bad; 6];
        let t = model.torque(&q, &x, &x);
        let _ = (model.gravity(&q), model.inertia(&q), model.coriolis(&q, &x));
        let _ = (model.jacobian0(&q), model.fkine(&q), model.coriolis_matrix(&q, &x));
        let _ = (model.torque_derivatives(&q, &x, &x), model.inverse_inertia(&q));
        let _ = model.forward_derivatives(&q, &x, &x);
        if bad.is_finite() {
            continue;
        }
        assert!(t.iter().any(|v| v.is_nan()), "{bad}: {t:?}");
        let f = model.forward_dynamics(&q, &x, &x);
        assert!(f.iter().all(|v| v.is_nan()), "{bad}: {f:?}");
    }
}

#[test]
fn the_model_is_send_and_sync() {
    fn send_sync<T: Send + Sync + Clone + std::fmt::Debug>() {}
    send_sync::<Interpreted<6>>();
    let model = Interpreted::<6>::new(&common::robot("puma560.yaml")).unwrap();
    let q = [0.1, -0.4, 0.3, 0.2, -0.5, 0.7];
    let want = model.gravity(&q);
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..2).map(|_| s.spawn(|| model.gravity(&q))).collect();
        for h in handles {
            assert_eq!(h.join().unwrap(), want);
        }
    });
    assert_eq!(model.clone().gravity(&q), want);
}

/// `Arm` driven by `Interpreted<7>` from rest, 0.5 s at 1 kHz, with `tau` from `torque`.
fn hold(model: Interpreted<7>, q0: [f64; 7], compensate: bool) -> (f64, f64, bool) {
    let mut arm = Arm::new(model, q0, [(1.0, Friction::NONE); 7]);
    let dt = 1e-3;
    for _ in 0..500 {
        let tau = if compensate { arm.model.gravity(&arm.state.q) } else { [0.0; 7] };
        arm.step(dt, &tau);
    }
    let dq = arm.state.q.iter().zip(&q0).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    let qd = arm.state.qd.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    (dq, qd, arm.fault)
}

#[test]
fn an_arm_under_gravity_compensation_stays_at_rest() {
    let robot = common::robot("arm7.urdf");
    let model = Interpreted::<7>::new(&robot).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let q0 = array::<7>(&common::random_q(&robot, &mut rng));
    assert!(model.gravity(&q0).iter().any(|g| g.abs() > 1.0), "a pose gravity acts on");
    let (dq, qd, fault) = hold(model.clone(), q0, true);
    eprintln!("arm7 held 0.5 s: |q − q0| {dq:.1e}, |qd| {qd:.1e}");
    assert!(!fault);
    assert!(dq <= 1e-9 && qd <= 1e-9, "drifted: |q − q0| {dq:e}, |qd| {qd:e}");
    // Without compensation the same arm falls: the check above can fail.
    let (dq, _, _) = hold(model, q0, false);
    assert!(dq > 1e-3, "uncompensated arm moved only {dq:e}");
}

#[test]
fn the_interpreted_frames_are_the_ones_asked_for_in_the_models_order() {
    use symdyn_compiler::FrameSelection;
    use symdyn_runtime::{Frames, ReferenceFrame};
    let robot = common::robot("puma560.yaml");
    let frames = FrameSelection::Named(vec!["tool".into(), "elbow".into()]);
    let options = CompileOptions { frames, ..Default::default() };
    let model = Interpreted::<6>::with_options(&robot, &options).unwrap();
    // The model's order (`FrameSelection::resolve`'s, as a crate's `FRAMES`), not the list's.
    assert_eq!(model.frame_count(), 2);
    assert_eq!(
        (model.frame_name(0), model.frame_name(1), model.frame_name(2)),
        (Some("elbow"), Some("tool"), None)
    );
    assert_eq!(model.frame_index("tool"), Some(1));
    // Each index is that frame, against the numeric engine.
    let engine = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(24);
    let q = array::<6>(&common::random_q(&robot, &mut rng));
    for (i, name) in ["elbow", "tool"].into_iter().enumerate() {
        let f = robot.frame(name).unwrap();
        let want = engine
            .frame(f, symdyn_compiler::Reference::World, &q, &[0.0; 6], &[0.0; 6], false)
            .unwrap();
        let got = model.frame_jacobian(i, &q, ReferenceFrame::World);
        for (r, row) in got.iter().enumerate() {
            for (c, x) in row.iter().enumerate() {
                assert!((x - want.jacobian[(r, c)]).abs() < 1e-12, "{name} ({r}, {c})");
            }
        }
    }
    // Past the last: NaN. An unknown frame: the error names it.
    assert!(model.frame_pose(2, &q).as_flattened().iter().all(|x| x.is_nan()));
    let nope =
        CompileOptions { frames: FrameSelection::Named(vec!["nope".into()]), ..Default::default() };
    let err = Interpreted::<6>::with_options(&robot, &nope).unwrap_err();
    assert!(matches!(err, InterpretedError::Frame(_)) && err.to_string().contains("nope"), "{err}");
}
