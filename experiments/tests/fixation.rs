//! The fixation loop called as a library: against the closed loop worked out separately,
//! the book's figures, and the pan axis taken from a robot's drive.

mod common;
use common::{model, puma};
use symdyn_experiments::fixation::{
    Controller, FixationSetup, LoopModel, TwoAxisSetup, fixate, pan_axis, two_axis,
};
use symdyn_runtime::{Complex, roots};
#[test]
fn pole_placement_moves_along_its_root_locus_with_the_lens_gain() {
    // Eq. 7.23's design, from the book's numbers alone: on the plant Klens/(z²(z − 1)) with
    // the printed denominator R = z³ − 0.6 z² + 0.4 z − 0.8, the closed loop
    // R (z³ − z²) + Klens S must be z³ (z − 0.4)(z² − 1.2 z + 0.52) (poles 0.6 ± 0.4j, 0.4,
    // 0) at Klens = 708: so 708 S = 0.992 z³ − 0.8 z² (the printed 7.01 : 5.65), and at
    // another lens gain, k = Klens/708, the loop is z² (z⁴ − 1.6 z³ + z² +
    // (0.992 k − 1.2) z + 0.8 − 0.8 k).
    let pan = pan_axis(&puma(), 6).unwrap();
    for klens in [500.0, 708.0, 1000.0, 1200.0] {
        let k = klens / 708.0;
        let ch = [1.0, -1.6, 1.0, 0.992 * k - 1.2, 0.8 - 0.8 * k];
        let mut out = [Complex::default(); 15];
        let n = roots(&ch, &mut out);
        let want = out[..n].iter().map(|z| z.abs()).fold(0.0, f64::max);
        let setup =
            FixationSetup { controller: Controller::Poleplace, klens, ..Default::default() };
        let run = fixate(&pan, &setup).unwrap();
        assert!(
            (run.dominant_pole_abs - want).abs() < 2e-3,
            "{klens}: {} vs {want}",
            run.dominant_pole_abs
        );
    }
}

#[test]
fn the_single_rate_loop_is_linear_and_the_pid_reproduces_fig_7_5() {
    let pan = pan_axis(&puma(), 6).unwrap();
    let rms = |v: f64| {
        let setup = FixationSetup { peak_velocity: v, ..Default::default() };
        fixate(&pan, &setup).unwrap().merits(setup.duration, setup.klens).rms_px
    };
    assert!((rms(0.5) / rms(0.25) - 2.0).abs() < 0.05);
    let setup =
        FixationSetup { controller: Controller::Pid, peak_velocity: 0.84, ..Default::default() };
    let pkpk = fixate(&pan, &setup).unwrap().merits(5.0, 708.0).pkpk_px;
    assert!((pkpk - 90.0).abs() < 10.0, "{pkpk} px (the book: about 90)");
}

#[test]
fn the_pan_axis_is_the_robots_joint_drive_at_its_nominal_pose() {
    // The Puma's joint 6 by default: its drive, and M66 at qn reflected through the gear.
    let robot = puma();
    let pan = pan_axis(&robot, 6).unwrap();
    let d = symdyn_experiments::drive(&robot, 5).unwrap();
    let m = symdyn_compiler::NumericEngine::new(&robot).inertia(&symdyn_experiments::QN).unwrap();
    assert_eq!(pan.drive, d);
    assert!((pan.inertia - m[(5, 5)] / (d.gear * d.gear)).abs() < 1e-15);
    // Another joint's drive changes a run on the drive model: joint 4 carries the forearm's
    // inertia behind a slower gear.
    let ff = FixationSetup {
        controller: Controller::Feedforward,
        model: LoopModel::Nonlinear,
        ..Default::default()
    };
    let rms = |joint| {
        let run = fixate(&pan_axis(&robot, joint).unwrap(), &ff).unwrap();
        run.merits(ff.duration, ff.klens).rms_px
    };
    assert_ne!(rms(4), rms(6));
    // A drive without the motor data is a clear error naming what is missing.
    let stanford = model("stanford.yaml", None);
    let err = pan_axis(&stanford, 6).unwrap_err().to_string();
    assert_eq!(
        err,
        "joint 6's motor gives no Km, Rm, Ki, imax or vmax, which the servo models need"
    );
    assert!(pan_axis(&robot, 7).is_err() && pan_axis(&robot, 0).is_err());
}

#[test]
fn two_axis_fixation_corrects_the_wrist_coupling() {
    let robot = puma();
    let run = two_axis(&robot, &TwoAxisSetup { peak_velocity: 1.0, ..Default::default() }).unwrap();
    assert_eq!(run.coupling, robot.gear_matrix()[(5, 4)]);
    assert!(run.coupling != 0.0);
    // The tilt motion is half the pan's, so is its error, roughly; both far under the
    // feedback designs' tens of pixels.
    assert!(run.pan_px.0 < 12.0 && run.tilt_px.0 < 1.2 * run.pan_px.0 && run.lost_fields == 0);
    let first = TwoAxisSetup { pan_joint: 1, ..Default::default() };
    assert!(two_axis(&robot, &first).is_err());
}

#[test]
fn values_out_of_range_are_field_errors_naming_the_field() {
    use symdyn_experiments::Error;
    let robot = puma();
    let pan = pan_axis(&robot, 6).unwrap();
    let field = |setup: FixationSetup| match fixate(&pan, &setup) {
        Err(Error::Field { field, .. }) => field,
        other => panic!("{setup:?}: {:?}", other.map(|r| r.latency_ms)),
    };
    let d = FixationSetup::default();
    // The RMS window starts at 1 s: a run must reach past it.
    assert_eq!(field(FixationSetup { duration: 1.05, ..d }), "duration");
    assert!(fixate(&pan, &FixationSetup { duration: 1.2, ..d }).is_ok());
    assert_eq!(field(FixationSetup { klens: 0.0, ..d }), "klens");
    assert_eq!(field(FixationSetup { kp: f64::NAN, ..d }), "kp");
    assert_eq!(field(FixationSetup { peak_velocity: 1e3, ..d }), "peak_velocity");
    assert_eq!(field(FixationSetup { exposure: 0.05, ..d }), "exposure");
    for j in [0, 7] {
        assert!(matches!(pan_axis(&robot, j), Err(Error::Field { field: "pan_joint", .. })));
    }
    let two = TwoAxisSetup { duration: 1e4, ..TwoAxisSetup::default() };
    assert!(matches!(two_axis(&robot, &two), Err(Error::Field { field: "duration", .. })));
}

#[test]
fn the_report_has_the_contract_keys_and_the_command_lines_names() {
    use symdyn_experiments::fixation::{Filter, Report, TwoAxisReport};
    let robot = puma();
    let pan = pan_axis(&robot, 6).unwrap();
    let setup = FixationSetup { model: LoopModel::MultiRate, ..FixationSetup::default() };
    let run = fixate(&pan, &setup).unwrap();
    let report = Report::new(&setup, &run);
    let v = serde_json::to_value(&report).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut want = vec![
        "controller",
        "model",
        "filter",
        "rms_px",
        "pkpk_px",
        "latency_ms",
        "dominant_pole_hz",
        "single_rate_dominant_pole_hz",
        "dominant_pole_abs",
        "linear_model_stable",
        "linear",
        "robot_clock_phase_ms",
        "window_s",
        "lost_fields",
        "seed",
    ];
    let mut keys = keys.clone();
    keys.sort();
    want.sort();
    assert_eq!(keys, want);
    // Names as the command line spells them; a feedback run has no filter, and its
    // dominant pole is the single-rate model's only on that model.
    assert_eq!(
        (v["controller"].as_str(), v["model"].as_str()),
        (Some("proportional"), Some("multi-rate"))
    );
    assert!(v["filter"].is_null() && v["dominant_pole_hz"].is_null(), "{v}");
    assert_eq!(v["rms_px"].as_f64(), Some(run.merits(setup.duration, setup.klens).rms_px));
    assert!(v["robot_clock_phase_ms"].is_number() && v["linear"] == true, "{v}");
    assert!(
        report.to_string().starts_with("fixation: proportional controller, multi-rate model\n")
    );
    // The feed-forward controller has no linear model: its pole is NaN, written as null.
    let ff = FixationSetup {
        controller: Controller::Feedforward,
        model: LoopModel::Nonlinear,
        filter: Filter::AbCd,
        ..FixationSetup::default()
    };
    let v = serde_json::to_value(Report::new(&ff, &fixate(&pan, &ff).unwrap())).unwrap();
    assert_eq!(v["filter"].as_str(), Some("ab-cd"));
    assert!(v["dominant_pole_abs"].is_null() && v["linear_model_stable"].is_null(), "{v}");
    let two = TwoAxisSetup::default();
    let report = TwoAxisReport::new(&two, &two_axis(&robot, &two).unwrap(), 1);
    let v = serde_json::to_value(&report).unwrap();
    assert!(v["coupling_G65"].is_number() && v.get("pan_joint").is_none(), "{v}");
    assert!(report.to_string().starts_with("two-axis fixation (pan joint 6, tilt joint 5)"));
}
