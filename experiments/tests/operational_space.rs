//! Operational-space control on the Puma 560 and the Panda: the controller's law checked
//! through the models' forward dynamics against the second difference of the frame's
//! position (neither its Jacobian nor its drift), and the closed loop on target.

mod common;
use common::{model, puma};
use symdyn_compiler::{CompileOptions, FrameSelection, Interpreted, Robot};
use symdyn_experiments::servo::{Loop, OperationalSpaceSetup, Request, puma_reach, reach, run};
use symdyn_experiments::{Error, Puma, QN};
use symdyn_runtime::{Dynamics, Frames, ReferenceFrame};

/// `robot`'s interpreted model with the functions of frame `frame`.
fn with_frame<const N: usize>(robot: &Robot, frame: &str) -> Interpreted<N> {
    let frames = FrameSelection::Named(vec![frame.into()]);
    Interpreted::with_options(robot, &CompileOptions { frames, ..Default::default() }).unwrap()
}

/// A deterministic state near `q0`: angles within ±0.4 rad, rates within ±1 rad/s.
fn state<const N: usize>(q0: &[f64; N], k: usize) -> ([f64; N], [f64; N]) {
    let r = |i: usize, s: f64| ((i * 7 + k * 13) as f64 * s).sin();
    (core::array::from_fn(|i| q0[i] + 0.4 * r(i, 1.3)), core::array::from_fn(|i| r(i, 2.9)))
}

/// At several states: the torque the controller asks for gives (by the model's forward
/// dynamics) joint accelerations under which the frame's origin, moved along
/// `q(t) = q + v t + q̈ t²/2` and differenced twice, accelerates at the task law's
/// `ẍ_d + Kp (x_d − x) + Kd (ẋ_d − ẋ)`, whatever posture the null space holds.
fn task_law_holds<const N: usize, D: Dynamics<N> + Frames<N>>(model: &D, start: [f64; N]) {
    let position = |q: &[f64; N]| {
        let p = model.frame_pose(0, q);
        [p[0][3], p[1][3], p[2][3]]
    };
    for k in 0..4 {
        let (q, v) = state(&start, k);
        let to = position(&state(&start, k + 10).0);
        for posture in [start, q.map(|x| x + 0.3)] {
            let setup = OperationalSpaceSetup {
                lambda: 0.0,
                ..OperationalSpaceSetup::new(posture, 0, to, 0.5)
            };
            let mut c = setup.controller(model);
            // λ = 0: the estimate is the last difference, v up to rounding.
            let before: [f64; N] = core::array::from_fn(|i| q[i] - v[i] * c.period);
            let t = 0.2;
            c.control(model, t - c.period, &before);
            let tau = c.control(model, t, &q);
            let v = c.velocity();
            let qdd = model.forward_dynamics(&q, &v, &tau);
            let at = |s: f64| -> [f64; N] {
                core::array::from_fn(|i| q[i] + v[i] * s + 0.5 * qdd[i] * s * s)
            };
            let x0 = position(&q);
            // The second central difference at h and h/2, Richardson-extrapolated (error h⁴).
            let second = |h: f64, a: usize| {
                (position(&at(h))[a] - 2.0 * x0[a] + position(&at(-h))[a]) / (h * h)
            };
            let j = model.frame_jacobian(0, &q, ReferenceFrame::LocalWorldAligned);
            let (pd, vd, ad) = c.demand(t);
            for a in 0..3 {
                let h = 2e-4;
                let xdd = (4.0 * second(h / 2.0, a) - second(h, a)) / 3.0;
                let xdot: f64 = (0..N).map(|i| j[a][i] * v[i]).sum();
                let want = ad[a] + c.kp * (pd[a] - x0[a]) + c.kd * (vd[a] - xdot);
                let tol = 1e-7 * want.abs().max(10.0);
                assert!((xdd - want).abs() < tol, "state {k}, axis {a}: {xdd} vs {want}");
            }
        }
    }
}

#[test]
fn the_controller_gives_the_puma_and_the_panda_the_task_laws_acceleration() {
    let p = puma();
    task_law_holds(&with_frame::<6>(&p, "tool"), QN);
    task_law_holds(&Puma, QN);
    let panda = model("external/panda.urdf", Some("panda_hand_tcp"));
    let start: [f64; 7] = symdyn_experiments::nominal_pose(&panda).try_into().unwrap();
    task_law_holds(&with_frame::<7>(&panda, "panda_hand_tcp"), start);
}

#[test]
fn the_committed_pumas_frame_functions_are_the_interpreted_models() {
    let p = puma();
    let interpreted = with_frame::<6>(&p, "tool");
    assert_eq!(Puma.frame_count(), 1);
    assert_eq!((Puma.frame_name(0), Puma.frame_index("tool")), (Some("tool"), Some(0)));
    for k in 0..20 {
        let (q, v) = state(&QN, k);
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        let (pa, pb) = (Puma.frame_pose(0, &q), interpreted.frame_pose(0, &q));
        assert!(close(pa.as_flattened(), pb.as_flattened()), "pose at {q:?}");
        for r in [ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned] {
            let (ja, jb) = (Puma.frame_jacobian(0, &q, r), interpreted.frame_jacobian(0, &q, r));
            assert!(close(ja.as_flattened(), jb.as_flattened()), "{r:?} jacobian at {q:?}");
            let (da, db) =
                (Puma.frame_jdot_qd(0, &q, &v, r), interpreted.frame_jdot_qd(0, &q, &v, r));
            assert!(close(&da, &db), "{r:?} drift at {q:?}");
        }
        // The tool frame's pose is fkine's, its world-aligned Jacobian jacobian0's.
        use symdyn_runtime::Kinematics;
        assert!(close(Puma.frame_pose(0, &q).as_flattened(), Puma.fkine(&q).as_flattened()));
        let (j, j0) =
            (Puma.frame_jacobian(0, &q, ReferenceFrame::LocalWorldAligned), Puma.jacobian0(&q));
        assert!(close(j.as_flattened(), j0.as_flattened()));
    }
    // The crate's own `ReferenceFrame` defaults as the runtime's does.
    assert_eq!(puma560::ReferenceFrame::default(), puma560::ReferenceFrame::LocalWorldAligned);
    assert_eq!(ReferenceFrame::default(), ReferenceFrame::LocalWorldAligned);
    // Past the last frame: NaN, no panic.
    assert!(Puma.frame_pose(1, &QN).as_flattened().iter().all(|x| x.is_nan()));
    assert!(
        interpreted
            .frame_jdot_qd(5, &QN, &[0.0; 6], ReferenceFrame::World)
            .iter()
            .all(|x| x.is_nan())
    );
}

#[test]
fn the_puma_and_the_panda_end_within_a_millimetre_of_their_targets() {
    // The committed generated Puma and the interpreted one (Coulomb friction, 80 % fed
    // forward, encoders), and the Panda (no friction in its URDF), each to a default target
    // and a given one.
    let p = puma();
    let panda = model("external/panda.urdf", Some("panda_hand_tcp"));
    let runs = [
        ("committed Puma, default", puma_reach(&p, None, None, None)),
        ("committed Puma", puma_reach(&p, Some("tool"), Some([0.3, -0.3, 0.6]), None)),
        ("interpreted Puma", reach(&p, None, Some([0.5, 0.2, 0.3]), None)),
        ("Panda, default", reach(&panda, None, None, None)),
        ("Panda", reach(&panda, Some("panda_hand_tcp"), Some([0.4, 0.3, 0.4]), None)),
    ];
    for (what, run) in runs {
        let run = run.unwrap();
        let distance = run.series.merit("distance").unwrap();
        assert!(distance > 0.2, "{what}: a move of {distance} m is too short to test");
        assert!(run.final_error < 1e-3, "{what}: {} m from the target", run.final_error);
        assert!(run.peak_error < 1e-2, "{what}: {} m off the line", run.peak_error);
        // The series' last row is where the summary says the origin ended.
        let last = run.series.rows.last().unwrap();
        assert_eq!(&last[4..7], &run.final_position[..], "{what}");
    }
}

#[test]
fn operational_space_requests_check_their_fields() {
    let field = |r: Request| match run(&puma(), &r) {
        Err(Error::Field { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    let osc = Request { servo: Loop::OperationalSpace, ..Request::default() };
    assert_eq!(field(Request { to: vec![0.1, 0.2], ..osc.clone() }), "to");
    assert_eq!(field(Request { to: vec![f64::NAN, 0.0, 0.0], ..osc.clone() }), "to");
    assert_eq!(field(Request { amplitude: Some(1.0), ..osc.clone() }), "amplitude");
    assert_eq!(field(Request { frame: Some("elbow".into()), ..osc.clone() }), "frame");
    assert_eq!(field(Request { frame: Some("tool".into()), ..Request::default() }), "frame");
    // The interpreted model has every frame, the committed crate its tool only.
    let elbow = Request { frame: Some("nope".into()), interpreted: true, ..osc.clone() };
    assert_eq!(field(elbow), "frame");
    // A planar arm's origin cannot move in three directions.
    let planar = model("planar2.yaml", None);
    let err = reach(&planar, None, None, None).unwrap_err().to_string();
    assert!(err.contains("singular"), "{err}");
}
