//! The servo experiments called as a library, each against an independent computation or
//! the book's value.

mod common;
use common::{model, puma};
use symdyn_experiments::servo::{
    ComputedTorqueSetup, CurrentStepSetup, DigitalFrequencySetup, HybridSetup, Joints,
    UnimateMoveSetup, computed_torque, current_step, digital_velocity_frequency, hybrid,
    position_move, puma_swing, step_response,
};
use symdyn_experiments::{Puma, QN, drive};
use symdyn_runtime::{Axis, Drive, Dynamics, Friction, Kinematics, VelocityLoop};

#[test]
fn the_simulated_digital_velocity_loop_follows_its_discrete_linear_model() {
    // Written out here from the loop's structure (§7.5.1): the motor `Km/(Js + B)` behind a
    // zero-order hold at T = 20 ms, the 3-point estimator (3 − 4z⁻¹ + z⁻²)/(2T) on its
    // angle, and the PI Kv (1 − 0.85 z⁻¹)/(1 − z⁻¹):
    // Ω/Ωd = C·Pω / (1 + C·E·Pθ), evaluated at z = e^{jωT}.
    let v = digital_velocity_frequency(&puma(), &DigitalFrequencySetup::default()).unwrap();
    let s = |k: &str| v.merit(k).unwrap();
    let (kv, j, b, km, t) = (s("kv"), s("inertia"), s("viscous"), s("km"), 0.02);
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let div = |a: C, b: C| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let p = b / j;
    let a = (-p * t).exp();
    let model = |f: f64| {
        let w = std::f64::consts::TAU * f * t;
        let z = (w.cos(), w.sin());
        let zi = div((1.0, 0.0), z);
        let zi2 = mul(zi, zi);
        let p_omega = div(((km / b) * (1.0 - a), 0.0), (z.0 - a, z.1));
        let b1 = (km / b) * (t - (1.0 - a) / p);
        let b0 = (km / b) * ((1.0 - a) / p - a * t);
        let p_theta = div((b1 * z.0 + b0, b1 * z.1), mul((z.0 - 1.0, z.1), (z.0 - a, z.1)));
        let e = ((3.0 - 4.0 * zi.0 + zi2.0) / (2.0 * t), (-4.0 * zi.1 + zi2.1) / (2.0 * t));
        let c = div((kv * (1.0 - 0.85 * zi.0), -kv * 0.85 * zi.1), (1.0 - zi.0, -zi.1));
        let cl = div(mul(c, p_omega), (1.0 + mul(mul(c, e), p_theta).0, mul(mul(c, e), p_theta).1));
        (20.0 * (cl.0.hypot(cl.1)).log10(), cl.1.atan2(cl.0).to_degrees())
    };
    let mut checked = 0;
    for r in &v.rows {
        let (f, db, phase) = (r[0], r[1], r[2]);
        // The model is of the speed at the sampling instants; the simulation correlates the
        // continuous speed, whose inter-sample ripple shows above a few hertz.
        if f > 2.5 {
            continue;
        }
        let (want_db, want_phase) = model(f);
        assert!(
            (db - want_db).abs() < 0.1 && (phase - want_phase).abs() < 1.0,
            "{f} Hz: simulated {db} dB {phase}°, model {want_db} dB {want_phase}°"
        );
        checked += 1;
    }
    assert!(checked >= 10, "{checked} frequencies");
}

#[test]
fn the_velocity_loop_step_on_the_linearised_motor_is_eq_2_77s_first_order_response() {
    // Joint 6 with the effective inertia and damping of eqs. 2.66–2.67 and no limits: the
    // loop is first order, gain and pole from its closed form.
    let d6 = drive(&puma(), 5).unwrap();
    let (j, b) = (33e-6, 1.04e-3);
    let linear = Drive { friction: Friction::viscous(b), imax: 1e9, vmax: 1e9, ..d6 };
    let mut axis = Axis::new(j, linear);
    let (gain, pole) = VelocityLoop::PUMA.linear(d6.ki, d6.km, j, b);
    let (speed, t63) =
        step_response((&mut axis, VelocityLoop::PUMA), 1.0, (1e-6, 0.1), &mut |_, _, _| {});
    assert!((speed / gain - 1.0).abs() < 1e-3, "{speed} vs {gain}");
    assert!((1.0 / t63 / pole - 1.0).abs() < 0.01, "{} vs {pole}", 1.0 / t63);
    // The book's eq. 2.79: 12.8 radm/s per V.
    assert!((speed - 12.8).abs() < 0.02 * 12.8, "{speed}");
}

#[test]
fn current_mode_settles_at_the_voltage_saturated_speed() {
    // At the current limit the motor runs until the amplifier's voltage runs out: in the
    // steady state Km (vmax − Km ω)/Rm = B ω + Tc, so ω = (Km vmax/Rm − Tc)/(B + Km²/Rm)
    // (Table 2.21: 120 radm/s for joint 1).
    let robot = puma();
    let d = drive(&robot, 0).unwrap();
    let run =
        current_step(&robot, &CurrentStepSetup { joint: 1, amps: d.imax, duration: 3.0 }).unwrap();
    let want = (d.km * d.vmax / d.rm - d.friction.coulomb.pos)
        / (d.friction.viscous.pos + d.km * d.km / d.rm);
    let speed = run.merit("final_speed").unwrap();
    assert!((speed / want - 1.0).abs() < 1e-3, "{speed} vs {want}");
    assert!((speed - 120.0).abs() < 1.2, "{speed}");
    assert!(run.merit("final_current").unwrap() < d.imax);
}

#[test]
fn the_joint_1_swing_saturates_at_table_2_20s_speed() {
    let run = position_move(&puma(), &UnimateMoveSetup::default()).unwrap();
    let peak = run.merit("peak_speed").unwrap();
    assert!((peak + symdyn_experiments::J1_VELOCITY_LIMIT).abs() < 0.03, "{peak}");
    assert_eq!(run.columns[0], "q_demand_rad");
    // The demand starts at the swing's start and ends at its end.
    let q = run.column("q_demand_rad").unwrap();
    assert!((q[0] - 0.5).abs() < 1e-3 && q.last().unwrap().abs() < 1e-12);
}

/// A pendulum: a point mass `m` at `l` on a revolute joint about a horizontal axis, the
/// motor's armature `ia` on the joint. Written out by hand: `τ = (m l² + ia) q̈ + m g l cos q`.
#[derive(Debug, Clone, Copy)]
struct Pendulum {
    m: f64,
    l: f64,
    ia: f64,
}

const G: f64 = 9.81;

impl Dynamics<1> for Pendulum {
    fn torque(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
        [(self.m * self.l * self.l + self.ia) * qdd[0] + self.gravity(q)[0]]
    }
    fn gravity(&self, q: &[f64; 1]) -> [f64; 1] {
        [self.m * G * self.l * q[0].cos()]
    }
    fn inertia(&self, _q: &[f64; 1]) -> [[f64; 1]; 1] {
        [[self.m * self.l * self.l + self.ia]]
    }
    fn coriolis(&self, _q: &[f64; 1], _qd: &[f64; 1]) -> [f64; 1] {
        [0.0]
    }
}

impl Kinematics<1> for Pendulum {
    fn jacobian0(&self, q: &[f64; 1]) -> [[f64; 1]; 6] {
        let (s, c) = q[0].sin_cos();
        [[-self.l * s], [self.l * c], [0.0], [0.0], [0.0], [1.0]]
    }
    fn fkine(&self, q: &[f64; 1]) -> [[f64; 4]; 4] {
        let (s, c) = q[0].sin_cos();
        [
            [c, -s, 0.0, self.l * c],
            [s, c, 0.0, self.l * s],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

#[test]
fn computed_torque_on_a_hand_written_model_tracks_and_drives_it_by_its_inverse_dynamics() {
    // A perfect model, no friction, no quantisation: what error there is comes from the
    // velocity filter's lag, about T λ/(1 − λ) = 11 ms. Along a quintic of 1 rad in 0.5 s
    // (peak acceleration 5.77 rad/s² per rad per s², 23 rad/s²) the estimate lags by
    // 23 · 0.011 = 0.26 rad/s, which Kv turns into 7.8 rad/s² of spurious demand and Kp
    // balances with 7.8 / 2e3 = 3.9e-3 rad of error. Once the demand stops it dies away. The
    // torque is the model's inverse dynamics along the demand, (m l² + ia) q̈d + m g l cos qd.
    let p = Pendulum { m: 2.0, l: 0.5, ia: 0.05 };
    let setup = ComputedTorqueSetup::<1> {
        to: [1.0],
        joints: Joints::One(1),
        duration: 1.5,
        ..Default::default()
    };
    let run = computed_torque(&p, &setup).unwrap();
    let lag = 0.002 * 0.85 / 0.15;
    let estimate = 10.0 / 3f64.sqrt() / 0.25 * lag * 30.0 / 2e3;
    assert!((run.peak_error[0] / estimate - 1.0).abs() < 0.3, "{:?} vs {estimate}", run.peak_error);
    assert!(run.final_error[0].abs() < 1e-6, "{:?}", run.final_error);
    let s = &run.series;
    assert_eq!(s.columns[4], "error_rad");
    // The plant is the model: the torque applied is M q̈ + G(q) along the motion itself.
    // Rows are 1 ms apart and the controller holds its torque for 2 ms from each even
    // millisecond, so at an odd one the angle's second difference is the acceleration
    // under that torque.
    let (t, q) = (s.column("t_s").unwrap(), s.column("q_rad").unwrap());
    let tau = s.column("torque_Nm").unwrap();
    for k in (50..450).step_by(50) {
        let qdd = (q[k + 1] - 2.0 * q[k] + q[k - 1]) / 1e-6;
        let want = (p.m * p.l * p.l + p.ia) * qdd + p.m * G * p.l * q[k].cos();
        assert!(
            (tau[k] - want).abs() < 1e-3 * want.abs().max(1.0),
            "t = {}: {} vs {want}",
            t[k],
            tau[k]
        );
    }
}

#[test]
fn the_puma_swing_is_computed_torque_on_the_generated_puma() {
    let robot = puma();
    let swing = puma_swing(&robot, Joints::One(1), (30.0, None), 0.8).unwrap();
    let mut to = QN;
    to[0] += 30f64.to_radians();
    let setup = ComputedTorqueSetup::for_robot(&robot, QN, to, Joints::One(1)).unwrap();
    assert_eq!(computed_torque(&Puma, &setup).unwrap(), swing);
    // Fig. 8.12's swing is tracked within a few milliradians with Table 2.12 friction.
    let peak = swing.series.merit("peak_error").unwrap();
    assert!(peak < 5e-3 && peak == swing.peak_error[0], "{peak}");
    // Every joint at once: one error column per joint, then the torques.
    let all = puma_swing(&robot, Joints::All, (5.0, None), 0.8).unwrap();
    let names: Vec<String> = (1..=6).map(|j| format!("error{j}_rad")).collect();
    assert_eq!(all.series.columns[..6], names[..]);
    assert_eq!(all.series.columns[6], "torque1_Nm");
    assert!(all.peak_error.iter().all(|e| *e > 0.0 && *e < 0.05), "{:?}", all.peak_error);
    let worst = all.series.merit("peak_error").unwrap();
    assert_eq!(worst, all.peak_error.iter().copied().fold(0.0, f64::max));
    // A joint that is not there is an error, not a panic.
    let bad = ComputedTorqueSetup { joints: Joints::One(7), ..setup };
    assert!(computed_torque(&Puma, &bad).is_err());
}

#[test]
fn hybrid_control_takes_over_and_settles_on_the_target() {
    let run = hybrid(&puma(), &HybridSetup::default()).unwrap();
    // Control passes to vision four reported fields after the first sighting (the centroid
    // is reported a field after its exposure).
    assert!((run.switched_at - run.seen_at - 0.1).abs() < 1e-9, "{run:?}");
    // Settles within a pixel well inside the second after the start (the book: 0.6 s) and
    // rests over the target: near −0.0884 rad, where the book's arm came to rest.
    assert!(run.settled_at < 1.0 && (run.final_angle() + 0.0884).abs() < 0.002);
    let far = hybrid(&puma(), &HybridSetup { target: Some(-0.08), ..Default::default() }).unwrap();
    assert!(far.final_angle() < run.final_angle());
}

#[test]
fn computed_torque_tracks_every_joint_of_three_robots_from_their_model_files() {
    // The Stanford arm (a prismatic joint), the Panda as published (URDF) and the Puma,
    // each interpreted from its file: every joint to its default target (mid-range, or
    // halfway to the upper limit), the move timed by the model's limits.
    for (file, tip) in [
        ("stanford.yaml", None),
        ("external/panda.urdf", Some("panda_hand_tcp")),
        ("puma560.yaml", None),
    ] {
        let robot = model(file, tip);
        let run = symdyn_experiments::servo::track(&robot, Joints::All, None, None).unwrap();
        let start = symdyn_experiments::nominal_pose(&robot);
        let q = robot.independent();
        for j in 0..robot.dof() {
            // Every joint really moved: its start and target differ by a twentieth of its range.
            let (lo, hi) = q[j].limits.q.unwrap();
            let target = if (0.5 * (lo + hi) - start[j]).abs() > 0.01 * (hi - lo) {
                0.5 * (lo + hi)
            } else {
                0.5 * (start[j] + hi)
            };
            assert!((target - start[j]).abs() > 0.05 * (hi - lo), "{file} joint {}", j + 1);
            // Tracked during the move and on target at the end: the Puma's Coulomb friction,
            // 80 % fed forward, leaves it a milliradian or two short.
            let (peak, end) = (run.peak_error[j], run.final_error[j].abs());
            assert!(peak < 5e-3, "{file} joint {}: peak error {peak}", j + 1);
            assert!(end < 2e-3, "{file} joint {}: final error {end}", j + 1);
        }
    }
}

#[test]
fn the_interpreted_puma_runs_the_generated_pumas_computed_torque() {
    // Without friction or encoders nothing but rounding separates the interpreted model
    // from the committed generated crate.
    let robot = puma();
    let mut to = QN;
    for (t, d) in to.iter_mut().zip([20.0, -15.0, 25.0, 30.0, -20.0, 40.0]) {
        *t += f64::to_radians(d);
    }
    let setup = ComputedTorqueSetup { start: QN, to, ..ComputedTorqueSetup::default() };
    let interpreted = symdyn_compiler::Interpreted::<6>::new(&robot).unwrap();
    let a = computed_torque(&interpreted, &setup).unwrap();
    let b = computed_torque(&Puma, &setup).unwrap();
    for (ra, rb) in a.series.rows.iter().zip(&b.series.rows) {
        for (x, y) in ra.iter().zip(rb) {
            assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0), "{x} vs {y}");
        }
    }
    assert!(b.peak_error.iter().all(|e| *e > 1e-5), "the arm moved: {:?}", b.peak_error);
}

#[test]
fn a_request_runs_the_set_up_its_loop_and_response_name_with_the_books_defaults() {
    use symdyn_experiments::Error;
    use symdyn_experiments::servo::{Loop, Request, Response, VelocityStepSetup, run, targets};
    let robot = puma();
    // Left to its defaults a request is the typed set-up's `Default`.
    let step = run(&robot, &Request::default()).unwrap();
    assert_eq!(
        step,
        symdyn_experiments::servo::velocity_step(&robot, &VelocityStepSetup::default()).unwrap()
    );
    // The position swing of Fig. 8.3 from its default start, on joint 1.
    let swing = Request {
        servo: Loop::Position,
        response: Response::Swing,
        joint: Joints::One(1),
        ..Request::default()
    };
    assert_eq!(
        run(&robot, &swing).unwrap(),
        position_move(&robot, &UnimateMoveSetup::default()).unwrap()
    );
    // Values out of range, or for another run, are field errors naming the field.
    let field = |r: Request| match run(&robot, &r) {
        Err(Error::Field { field, .. }) => field,
        other => panic!("{r:?}: {other:?}"),
    };
    assert_eq!(field(Request { duration: Some(1e9), ..Request::default() }), "duration");
    assert_eq!(field(Request { amplitude: Some(0.0), ..Request::default() }), "amplitude");
    assert_eq!(field(Request { to: vec![10.0], ..Request::default() }), "to");
    assert_eq!(field(Request { joint: Joints::One(7), ..Request::default() }), "joint");
    let frequency =
        Request { response: Response::Frequency, duration: Some(1.0), ..Request::default() };
    assert_eq!(field(frequency), "duration");
    // Targets: degrees for revolute joints, metres for prismatic ones (Stanford's joint 3),
    // the others at the start pose.
    let stanford = model("stanford.yaml", None);
    let start = symdyn_experiments::nominal_pose(&stanford);
    let one = targets(&stanford, Joints::One(3), &[0.4]).unwrap().unwrap();
    assert_eq!(one[2], 0.4);
    assert_eq!([&one[..2], &one[3..]].concat(), [&start[..2], &start[3..]].concat());
    let all = targets(&stanford, Joints::All, &[90.0, 0.0, 0.2, 0.0, 0.0, -45.0]).unwrap().unwrap();
    assert!((all[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && all[2] == 0.2);
    assert!((all[5] + std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    assert!(targets(&stanford, Joints::All, &[1.0, 2.0]).is_err());
}
