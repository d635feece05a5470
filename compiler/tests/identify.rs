//! `identify`: the excitation trajectory, the data file and its derivation, the weighted
//! least-squares estimate, and every rejection.

mod common;

use std::f64::consts::PI;
use std::sync::OnceLock;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::identify::{
    self, Data, Excitation, Fourier, IdentifyError, Options, Samples, State, filter,
};
use symdyn_compiler::regressor::Regressor;
use symdyn_compiler::{NumericEngine, Robot};

/// A robot, its regressor (no friction) and an excitation optimised on a small budget.
struct Case {
    robot: Robot,
    reg: Regressor,
    excitation: Excitation,
}

fn case(file: &str) -> Case {
    let robot = common::robot(file);
    let reg = Regressor::new(&robot, false).unwrap();
    let options = Options { evaluations: 300, seed: 7, ..Options::default() };
    let excitation = identify::optimise(&reg, &identify::envelopes(&robot), &options).unwrap();
    Case { robot, reg, excitation }
}

fn puma() -> &'static Case {
    static CASE: OnceLock<Case> = OnceLock::new();
    CASE.get_or_init(|| case("puma560.yaml"))
}

fn stanford() -> &'static Case {
    static CASE: OnceLock<Case> = OnceLock::new();
    CASE.get_or_init(|| case("stanford.yaml"))
}

/// `count` samples at `rate` Hz along the trajectory, torques from the numeric engine.
fn synthesise(c: &Case, rate: f64, count: usize) -> (Vec<f64>, Samples) {
    let times = Fourier::times(rate, count);
    let states = c.excitation.trajectory.states(&times);
    let engine = NumericEngine::new(&c.robot);
    let tau = states
        .iter()
        .map(|s| engine.torque(&s.q, &s.qd, &s.qdd).unwrap().as_slice().to_vec())
        .collect();
    (times, Samples::new(states, tau))
}

/// A standard normal deviate (Box–Muller).
fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = 1.0 - rng.random::<f64>();
    let u2 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

#[test]
fn the_excitation_keeps_every_limit_is_periodic_and_its_rates_are_the_derivatives() {
    for c in [puma(), stanford()] {
        let f = &c.excitation.trajectory;
        let envelopes = identify::envelopes(&c.robot);
        let name = &c.robot.name;
        assert_eq!(f.harmonics(), 5);
        assert_eq!(f.dof(), c.robot.dof());
        // At 2000 points of the period every limit holds, narrowed by the 5 % margin (to
        // the 0.2 % the dense check grid can miss between its points) ...
        let mut reach = vec![0.0f64; f.dof()];
        for k in 0..2000 {
            let t = f.period * k as f64 / 2000.0;
            let s = f.state(t);
            for (i, e) in envelopes.iter().enumerate() {
                let inner = e.narrowed(0.05);
                let slack = 0.002 * (e.q.1 - e.q.0);
                assert!(
                    s.q[i] >= inner.q.0 - slack && s.q[i] <= inner.q.1 + slack,
                    "{name} joint {}: q = {} outside {:?} at t = {t}",
                    i + 1,
                    s.q[i],
                    inner.q
                );
                assert!(
                    s.qd[i].abs() <= inner.qd * 1.002,
                    "{name} joint {}: qd = {}",
                    i + 1,
                    s.qd[i]
                );
                assert!(
                    s.qdd[i].abs() <= inner.qdd * 1.002,
                    "{name} joint {}: qdd = {}",
                    i + 1,
                    s.qdd[i]
                );
                // ... and each joint uses its envelope: some limit is reached.
                let (mid, half) = (0.5 * (inner.q.0 + inner.q.1), 0.5 * (inner.q.1 - inner.q.0));
                let r = [
                    (s.q[i] - mid).abs() / half,
                    s.qd[i].abs() / inner.qd,
                    s.qdd[i].abs() / inner.qdd,
                ];
                reach[i] = reach[i].max(r[1]).max(r[2]);
                if s.q[i] > inner.q.1 - 0.01 * half || s.q[i] < inner.q.0 + 0.01 * half {
                    reach[i] = reach[i].max(1.0);
                }
            }
        }
        for (i, r) in reach.iter().enumerate() {
            assert!(*r > 0.99, "{name} joint {} reaches only {r} of its tightest limit", i + 1);
        }
        // Periodic, and at rest at the start and at the period.
        let (s0, s1) = (f.state(0.0), f.state(f.period));
        for i in 0..f.dof() {
            assert!((s0.q[i] - s1.q[i]).abs() < 1e-12, "{name}: q({i}) not periodic");
            assert!((s0.qd[i] - s1.qd[i]).abs() < 1e-12, "{name}: qd({i}) not periodic");
            assert!(s0.qd[i].abs() < 1e-12 && s0.qdd[i].abs() < 1e-12, "{name}: not at rest");
        }
        // qd and qdd are the derivatives of q: central differences, step 1e-4 s (error
        // h²/6 |q'''| < 1e-7 for these amplitudes; rounding 1e-16/h ≈ 1e-12).
        let h = 1e-4;
        for k in 0..50 {
            let t = 0.37 + f.period * k as f64 / 50.0;
            let (a, s, b) = (f.state(t - h), f.state(t), f.state(t + h));
            for i in 0..f.dof() {
                let qd = (b.q[i] - a.q[i]) / (2.0 * h);
                let qdd = (b.qd[i] - a.qd[i]) / (2.0 * h);
                let qdd2 = (b.q[i] - 2.0 * s.q[i] + a.q[i]) / (h * h);
                assert!((qd - s.qd[i]).abs() < 1e-6, "{name} {i} at {t}: {qd} vs {}", s.qd[i]);
                assert!((qdd - s.qdd[i]).abs() < 1e-6, "{name} {i} at {t}: {qdd} vs {}", s.qdd[i]);
                assert!(
                    (qdd2 - s.qdd[i]).abs() < 1e-3,
                    "{name} {i} at {t}: {qdd2} vs {}",
                    s.qdd[i]
                );
            }
        }
    }
}

#[test]
fn optimisation_lowers_the_condition_number_and_is_deterministic() {
    let times = Fourier::times(50.0, 500);
    for c in [puma(), stanford()] {
        let e = &c.excitation;
        let after = identify::condition(&c.reg, &e.trajectory.states(&times));
        let before = identify::condition(&c.reg, &e.initial.states(&times));
        assert!(after < 0.8 * before, "{}: {before} -> {after}", c.robot.name);
        assert!(e.condition <= e.initial_condition);
        // The grid the optimiser uses is representative of the finer sampling.
        assert!((after / e.condition - 1.0).abs() < 0.05, "{after} vs {}", e.condition);
    }
    // The same seed gives the same trajectory; another seed another.
    let c = puma();
    let env = identify::envelopes(&c.robot);
    let opts = Options { evaluations: 40, seed: 3, ..Options::default() };
    let a = identify::optimise(&c.reg, &env, &opts).unwrap();
    let b = identify::optimise(&c.reg, &env, &opts).unwrap();
    assert_eq!(a, b);
    let d = identify::optimise(&c.reg, &env, &Options { seed: 4, ..opts }).unwrap();
    assert_ne!(a.trajectory, d.trajectory);
}

#[test]
fn the_stacked_regressor_is_the_standard_one_at_the_kept_columns() {
    let c = puma();
    let friction = Regressor::new(&c.robot, true).unwrap();
    for reg in [&c.reg, &friction] {
        let states: Vec<State> = symdyn_compiler::regressor::random_states(&c.robot, 20, 11)
            .into_iter()
            .map(|(q, qd, qdd)| State { q, qd, qdd })
            .collect();
        let w = identify::stacked(reg, &states);
        let n = reg.dof();
        for (k, s) in states.iter().enumerate() {
            let kept: Vec<usize> = reg.base.iter().map(|b| b.terms[0].0).collect();
            let standard = reg.standard_matrix(&s.q, &s.qd, &s.qdd).select_columns(&kept);
            assert_eq!(w.rows(k * n, n), standard);
        }
    }
}

#[test]
fn noise_free_data_give_the_model_back() {
    for c in [puma(), stanford()] {
        let (_, samples) = synthesise(c, 100.0, 1000);
        let fit = identify::identify(&c.reg, &samples).unwrap();
        let truth = c.reg.values();
        let scale = truth.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (p, t) in fit.parameters.iter().zip(&truth) {
            assert_eq!(p.model, *t);
            // Relative to the value, or to 1e-6 of the largest parameter for those that are
            // zero in the model (a link's first moment along an axis it has no offset on).
            let err = (p.estimate - t).abs() / t.abs().max(1e-6 * scale);
            assert!(err < 1e-8, "{}: {} {} vs {t} ({err:e})", c.robot.name, p.name, p.estimate);
        }
        assert!(fit.residual_rms.iter().all(|r| *r < 1e-9), "{:?}", fit.residual_rms);
        assert_eq!(fit.samples, 1000);
    }
    // With friction: torques from torque_with (the model's friction included).
    let c = puma();
    let reg = Regressor::new(&c.robot, true).unwrap();
    let times = Fourier::times(100.0, 1000);
    let states = c.excitation.trajectory.states(&times);
    let truth = reg.values();
    let tau = states
        .iter()
        .map(|s| reg.torque_with(&truth, &s.q, &s.qd, &s.qdd).as_slice().to_vec())
        .collect();
    let fit = identify::identify(&reg, &Samples::new(states, tau)).unwrap();
    for (p, t) in fit.parameters.iter().zip(&truth) {
        assert!(
            (p.estimate - t).abs() < 1e-8 * t.abs().max(1e-3),
            "{}: {} vs {t}",
            p.name,
            p.estimate
        );
    }
}

#[test]
fn noisy_torques_give_estimates_within_three_sigma_and_stds_fall_as_one_over_root_n() {
    let c = puma();
    let truth = c.reg.values();
    // Per joint noise of 2 % of its torque's RMS: the weights differ by joint.
    let run = |periods: usize, seed: u64| {
        let (_, mut samples) = synthesise(c, 100.0, 1000 * periods);
        let n = c.reg.dof();
        let rms: Vec<f64> = (0..n)
            .map(|j| {
                (samples.tau.iter().map(|t| t[j] * t[j]).sum::<f64>() / samples.tau.len() as f64)
                    .sqrt()
            })
            .collect();
        let sigma: Vec<f64> = rms.iter().map(|r| 0.02 * r).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for t in &mut samples.tau {
            for j in 0..n {
                t[j] += sigma[j] * gauss(&mut rng);
            }
        }
        (identify::identify(&c.reg, &samples).unwrap(), sigma)
    };
    let (one, sigma) = run(1, 42);
    let (four, _) = run(4, 43);
    let mut worst: f64 = 0.0;
    for (fit, what) in [(&one, "1000 samples"), (&four, "4000 samples")] {
        for (p, t) in fit.parameters.iter().zip(&truth) {
            let z = (p.estimate - t).abs() / p.std;
            worst = worst.max(z);
            assert!(
                z < 3.0,
                "{what}: {} = {} ± {}, truth {t} ({z:.2} σ)",
                p.name,
                p.estimate,
                p.std
            );
        }
        // The per-joint noise levels are found.
        for (s, want) in fit.sigma.iter().zip(&sigma) {
            assert!((s / want - 1.0).abs() < 0.1, "{what}: σ {s} vs {want}");
        }
    }
    // Four times the samples: half the standard deviation.
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for (a, b) in one.parameters.iter().zip(&four.parameters) {
        let ratio = a.std / b.std;
        (lo, hi) = (lo.min(ratio), hi.max(ratio));
        assert!(
            (ratio - 2.0).abs() < 0.2,
            "{}: std {} vs {} (ratio {ratio})",
            a.name,
            a.std,
            b.std
        );
    }
    let relative: Vec<String> = one
        .parameters
        .iter()
        .map(|p| format!("{}: {:.2} %", p.name, 100.0 * p.std / p.estimate.abs()))
        .collect();
    println!("worst |error| / std: {worst:.2}; std ratio 1000/4000 samples in [{lo:.3}, {hi:.3}]");
    println!(
        "σ found {:?} for {sigma:?}; relative std at 1000 samples: {}",
        one.sigma,
        relative.join(", ")
    );
}

#[test]
fn rates_and_accelerations_derived_from_positions_match_the_analytic_ones() {
    let c = puma();
    let f = &c.excitation.trajectory;
    let (rate, count) = (100.0, 1000);
    let (times, samples) = synthesise(c, rate, count);
    let data = Data {
        file: "derived.csv".into(),
        dof: f.dof(),
        t: Some(times),
        q: samples.states.iter().map(|s| s.q.clone()).collect(),
        qd: None,
        qdd: None,
        tau: samples.tau.clone(),
        lines: (2..count + 2).collect(),
    };
    let derived = data.samples(10.0).unwrap();
    assert!(derived.derived_qd && derived.derived_qdd);
    assert_eq!(derived.trimmed, 20);
    assert_eq!(derived.states.len(), count - 40);
    // The tolerance is the differences' truncation error: (x[k+1] − x[k−1])/2h − x' ≈
    // h²/6 x''' and the second difference's h²/12 x'''', bounded per joint by the Fourier
    // amplitudes (|q'''| ≤ Σ (ωl)² |c_l|, |q''''| ≤ Σ (ωl)³ |c_l|, |c_l| = √(a² + b²)); the
    // filter passes the trajectory's 0.1–0.5 Hz with a gain within 1e-10 of one at a 10 Hz
    // cut-off, so it adds nothing visible. Twice the bound, and 1e-9 for rounding.
    let h = 1.0 / rate;
    let w = f.omega();
    for j in 0..f.dof() {
        let amp = |power: i32| -> f64 {
            (0..f.harmonics())
                .map(|l| (w * (l + 1) as f64).powi(power) * f.a[j][l].hypot(f.b[j][l]))
                .sum()
        };
        let tol_qd = 2.0 * h * h / 6.0 * amp(2) + 1e-9;
        let tol_qdd = 2.0 * h * h / 12.0 * amp(3) + 1e-9;
        let (mut e_qd, mut e_qdd) = (0.0f64, 0.0f64);
        for (k, s) in derived.states.iter().enumerate() {
            let truth = &samples.states[k + derived.trimmed];
            assert_eq!(s.q, truth.q);
            e_qd = e_qd.max((s.qd[j] - truth.qd[j]).abs());
            e_qdd = e_qdd.max((s.qdd[j] - truth.qdd[j]).abs());
        }
        assert!(e_qd <= tol_qd, "joint {}: qd error {e_qd:e} > {tol_qd:e}", j + 1);
        assert!(e_qdd <= tol_qdd, "joint {}: qdd error {e_qdd:e} > {tol_qdd:e}", j + 1);
    }
    // And the parameters follow, to the accuracy the derived accelerations allow: their
    // relative error is at most `rel` (the worst joint's tol_qdd / max |qdd|), so the
    // torque the estimates predict at the true states is off by about `rel` of the
    // torque's inertial part at most (its RMS bounded here by the torque's); and the
    // parameters of any size (above 1 % of the largest) by less than 1e-3.
    let rel = (0..f.dof())
        .map(|j| {
            let amp3: f64 = (0..f.harmonics())
                .map(|l| (w * (l + 1) as f64).powi(3) * f.a[j][l].hypot(f.b[j][l]))
                .sum();
            let peak = samples.states.iter().fold(0.0f64, |m, s| m.max(s.qdd[j].abs()));
            2.0 * h * h / 12.0 * amp3 / peak
        })
        .fold(0.0f64, f64::max);
    let fit = identify::identify(&c.reg, &derived).unwrap();
    let estimates = fit.values();
    let n = f.dof();
    let (mut err2, mut tau2) = (vec![0.0; n], vec![0.0; n]);
    for (s, tau) in samples.states.iter().zip(&samples.tau) {
        let predicted = c.reg.torque_with(&estimates, &s.q, &s.qd, &s.qdd);
        for j in 0..n {
            err2[j] += (predicted[j] - tau[j]).powi(2);
            tau2[j] += tau[j] * tau[j];
        }
    }
    for j in 0..n {
        let r = (err2[j] / tau2[j]).sqrt();
        assert!(
            r < rel,
            "joint {}: predicted torque off by {r:e} of its RMS (bound {rel:e})",
            j + 1
        );
    }
    let truth = c.reg.values();
    let largest = truth.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (p, t) in fit.parameters.iter().zip(&truth) {
        if t.abs() > 0.01 * largest {
            let e = (p.estimate - t).abs() / t.abs();
            assert!(e < 1e-3, "{}: {} vs {t} ({e:e})", p.name, p.estimate);
        }
    }
}

#[test]
fn the_csv_reads_in_any_column_order_and_round_trips() {
    let c = puma();
    let (times, samples) = synthesise(c, 100.0, 50);
    let text = identify::csv(&times, &samples.states, Some(&samples.tau));
    let data = identify::parse_data(&text, "x.csv", 6).unwrap();
    assert_eq!(data.t.as_deref(), Some(&times[..]));
    let back = data.samples(10.0).unwrap();
    assert_eq!(back, samples, "the CSV's numbers read back exactly");
    // Columns in another order, extra columns (not even numbers) ignored, CRLF, blank lines.
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let order: Vec<usize> = (0..header.len()).rev().collect();
    let mut shuffled =
        format!("note,{}\r\n", order.iter().map(|&k| header[k]).collect::<Vec<_>>().join(","));
    for l in lines {
        let cells: Vec<&str> = l.split(',').collect();
        shuffled +=
            &format!("n/a,{}\r\n\n", order.iter().map(|&k| cells[k]).collect::<Vec<_>>().join(","));
    }
    let again = identify::parse_data(&shuffled, "y.csv", 6).unwrap();
    assert_eq!(again.samples(10.0).unwrap(), samples);
}

fn csv_error(text: &str) -> String {
    identify::parse_data(text, "bad.csv", 2).and_then(|d| d.samples(10.0)).unwrap_err().to_string()
}

#[test]
fn bad_data_files_are_rejected_with_their_line_and_column() {
    let header = "t, q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2";
    let good = "0,0,0,0,0,0,0,1,2";
    let cases = [
        (String::new(), "bad.csv: expected a header row"),
        (format!("{header}\n"), "bad.csv: expected rows of samples after the header, found none"),
        (
            format!("{header}\n{good}\n0.1,0,0,0\n"),
            "bad.csv:3: expected 9 comma-separated values (as the header has), found 4",
        ),
        (
            format!("{header}\n{good}\n0.1, 0,abc,0,0,0,0,1,2\n"),
            "bad.csv:3:8: expected a finite number in column \"q2\", found \"abc\"",
        ),
        (
            format!("{header}\n0.1,0,0,0,0,0,0,NaN,2\n"),
            "bad.csv:2:17: expected a finite number in column \"tau1\", found \"NaN\"",
        ),
        (
            format!("{header}\n0.1,0,0,0,0,0,0,1,inf\n"),
            "bad.csv:2:19: expected a finite number in column \"tau2\", found \"inf\"",
        ),
        (
            format!("{header}\n0.1,0,0,0,0,0,,1,2\n"),
            "bad.csv:2:15: expected a finite number in column \"qdd2\", found \"\"",
        ),
        (
            "t,q1,q2,tau1\n0,0,0,0\n".into(),
            "bad.csv:1: column tau2 is required; the header has t,q1,q2,tau1",
        ),
        ("q2,tau1,tau2\n0,0,0\n".into(), "bad.csv:1: column q1 is required"),
        (
            "t,q1,q2,qd1,tau1,tau2\n0,0,0,0,0,0\n".into(),
            "bad.csv:1: column qd2 is missing while qd1 is given (give all of qd1..qd2 or none)",
        ),
        (
            "t,q1,q2,q1,tau1,tau2\n".into(),
            "bad.csv:1:9: column \"q1\" appears twice (first as column 2)",
        ),
        (
            "t,q1,,tau1,tau2\n".into(),
            "bad.csv:1:6: expected a column name, found an empty header cell",
        ),
        (
            "q1,q2,tau1,tau2\n0,0,0,0\n".into(),
            "bad.csv: column t is required to derive the missing qd columns",
        ),
        (
            "t,q1,q2,qd1,qd2,tau1,tau2\n0,0,0,0,0,0,0\n".into(),
            "bad.csv: deriving qdd needs at least 8 samples, found 1",
        ),
    ];
    for (text, want) in &cases {
        let got = csv_error(text);
        assert!(got.starts_with(want), "{text:?}:\n  got  {got}\n  want {want}");
    }
    // Times: uniform and increasing when something is derived; the line is named.
    let mut rows = String::from("t,q1,q2,tau1,tau2\n");
    for k in 0..100 {
        let t = if k == 57 { 0.575 } else { k as f64 * 0.01 };
        rows += &format!("{t},0,0,0,0\n");
    }
    let got = csv_error(&rows);
    assert!(
        got.starts_with("bad.csv:59: deriving qd needs uniformly spaced, increasing times t"),
        "{got}"
    );
    // The cut-off must lie below the Nyquist frequency of the samples.
    let mut rows = String::from("t,q1,q2,tau1,tau2\n");
    for k in 0..100 {
        rows += &format!("{},0,0,0,0\n", k as f64 * 0.05);
    }
    let got = csv_error(&rows);
    assert!(
        got.starts_with("--cutoff: the cut-off must lie between 0 and the Nyquist frequency 10 Hz"),
        "{got}"
    );
    // Too short to keep anything after leaving out the filter's ends.
    let mut rows = String::from("t,q1,q2,tau1,tau2\n");
    for k in 0..30 {
        rows += &format!("{},0,0,0,0\n", k as f64 * 0.01);
    }
    let got = csv_error(&rows);
    assert!(got.contains("leaves out 20 samples at each end"), "{got}");
    // A file that is not there.
    let got =
        identify::read_data(std::path::Path::new("/nonexistent/d.csv"), 2).unwrap_err().to_string();
    assert!(got.starts_with("/nonexistent/d.csv: cannot read the data file"), "{got}");
}

#[test]
fn too_few_samples_and_unidentifiable_parameters_are_named() {
    let c = puma();
    let (_, samples) = synthesise(c, 100.0, 1000);
    let p = c.reg.base.len();
    let few = Samples::new(samples.states[..3].to_vec(), samples.tau[..3].to_vec());
    let err = identify::identify(&c.reg, &few).unwrap_err();
    let needed = p / 6 + 2;
    assert_eq!(err, IdentifyError::TooFewSamples { samples: 3, needed, parameters: p, joints: 6 });
    assert!(
        err.to_string()
            .starts_with(&format!("3 samples give 18 equations for {p} base parameters of 6 joints: identification needs at least {needed} samples")),
        "{err}"
    );

    // Finite cells whose regressor overflows are named, not handed to the SVD.
    let mut huge = samples.clone();
    huge.states[7].qd[0] = 1e300;
    let err = identify::identify(&c.reg, &huge).unwrap_err().to_string();
    assert!(err.starts_with("sample 8: the regressor or the torque is not finite"), "{err}");

    // Stanford's joint 6 never moves: its motor's armature has no effect (no coupling to
    // other joints, as the Puma's wrist motors have). Joint 6's torque still tells link 6's
    // inertial parameters from link 5's.
    let st = stanford();
    let engine = NumericEngine::new(&st.robot);
    let (_, mut frozen) = synthesise(st, 100.0, 1000);
    for (s, tau) in frozen.states.iter_mut().zip(&mut frozen.tau) {
        s.q[5] = 0.3;
        s.qd[5] = 0.0;
        s.qdd[5] = 0.0;
        *tau = engine.torque(&s.q, &s.qd, &s.qdd).unwrap().as_slice().to_vec();
    }
    let err = identify::identify(&st.reg, &frozen).unwrap_err();
    let IdentifyError::RankDeficient { rank, total, parameters } = &err else { panic!("{err}") };
    let p6 = st.reg.base.len();
    assert_eq!((*rank, *total), (p6 - 1, p6));
    assert_eq!(parameters, &["Ia6"]);
    let message = err.to_string();
    assert!(
        message.starts_with(&format!(
            "the data do not identify every base parameter: the regressor has rank {} of {p6} ",
            p6 - 1
        )),
        "{message}"
    );
    assert!(message.ends_with("not identifiable from these data: Ia6"), "{message}");

    // A parameter whose column is zero in the data: the Puma standing still has no
    // inertial effects, only gravity.
    let mut still = samples.clone();
    for s in &mut still.states {
        s.qd.iter_mut().for_each(|v| *v = 0.0);
        s.qdd.iter_mut().for_each(|v| *v = 0.0);
    }
    let err = identify::identify(&c.reg, &still).unwrap_err().to_string();
    for name in ["ZZR1", "Ia6"] {
        if c.reg.base.iter().any(|b| b.name == name) {
            assert!(err.contains(name), "{name} missing: {err}");
        }
    }
}

#[test]
fn bad_excitation_options_are_rejected() {
    let c = puma();
    let env = identify::envelopes(&c.robot);
    for (opts, want) in [
        (Options { harmonics: 1, ..Options::default() }, "--harmonics: expected at least 2"),
        (
            Options { period: 0.0, ..Options::default() },
            "--period: expected a positive number of seconds, found 0",
        ),
        (
            Options { margin: 1.0, ..Options::default() },
            "--margin: expected a fraction in [0, 1), found 1",
        ),
        (Options { harmonics: 101, ..Options::default() }, "--harmonics: expected at least 2"),
        (
            Options { evaluations: 100_001, ..Options::default() },
            "--evaluations: expected at most 100000, found 100001",
        ),
    ] {
        assert_eq!(
            opts.check().unwrap_err().to_string(),
            identify::optimise(&c.reg, &env, &opts).unwrap_err().to_string()
        );
        let err = identify::optimise(&c.reg, &env, &opts).unwrap_err().to_string();
        assert!(err.starts_with(want), "{err}");
    }
    let mut stuck = env.clone();
    stuck[2].q = (0.5, 0.5);
    let err = identify::optimise(&c.reg, &stuck, &Options::default()).unwrap_err().to_string();
    assert!(err.starts_with("joint 3: its limits leave no room to move"), "{err}");
}

#[test]
fn the_filter_and_differences_are_what_derivation_uses() {
    // A 1 Hz sine at 200 Hz: filtered at 20 Hz its amplitude is kept to 1e-9.
    let rate = 200.0;
    let x: Vec<f64> = (0..2000).map(|k| (2.0 * PI * k as f64 / rate).sin()).collect();
    let b = identify::Butterworth::lowpass(identify::FILTER_ORDER, 20.0, rate).unwrap();
    let y = b.filtfilt(&x);
    for k in 100..1900 {
        assert!((y[k] - x[k]).abs() < 1e-9, "{k}: {} vs {}", y[k], x[k]);
    }
    let d = filter::derivative(&y, 1.0 / rate);
    // Truncation h²/6 |x'''| = (1/200)²/6 (2π)³ = 1.0e-3.
    for (k, d) in d.iter().enumerate().take(1900).skip(100) {
        let want = 2.0 * PI * (2.0 * PI * k as f64 / rate).cos();
        assert!((d - want).abs() < 1.1e-3, "{k}: {d} vs {want}");
    }
}

#[test]
fn the_sample_count_and_the_defaulted_limits_are_checked_and_named() {
    use symdyn_compiler::JointKind;
    use symdyn_compiler::identify::{DEFAULT_PRISMATIC, DEFAULT_REVOLUTE, Envelope, sample_count};
    // 100 Hz over 10 s, twice: 2000 samples; bounds refused with the flag that set them.
    assert_eq!(sample_count(100.0, 10.0, 2).unwrap(), 2000);
    assert_eq!(sample_count(0.3, 10.0, 1).unwrap(), 3);
    let err =
        |r: Result<usize, symdyn_compiler::identify::IdentifyError>| r.unwrap_err().to_string();
    assert!(err(sample_count(0.0, 10.0, 1)).starts_with("--rate:"));
    assert!(err(sample_count(f64::NAN, 10.0, 1)).starts_with("--rate:"));
    assert!(err(sample_count(100.0, -1.0, 1)).starts_with("--period:"));
    assert!(err(sample_count(100.0, 10.0, 0)).starts_with("--periods: expected at least 1"));
    assert!(err(sample_count(100.0, 10.0, 1001)).starts_with("--periods: expected at most"));
    assert!(err(sample_count(1e12, 10.0, 1)).contains("at most 1e7"));
    assert!(err(sample_count(0.1, 10.0, 1)).contains("need at least 2"));
    // Only the limits the model lacked are named, in the joint's unit.
    let limited = Envelope { q: (-1.0, 2.5), qd: 1.0, qdd: 3.0, defaulted: [false, true, false] };
    assert_eq!(limited.defaults_used(JointKind::Revolute).unwrap(), "|qd| <= 1 rad/s");
    assert_eq!(
        DEFAULT_PRISMATIC.defaults_used(JointKind::Prismatic).unwrap(),
        "q in [-0.5, 0.5] m, |qd| <= 0.5 m/s, |qdd| <= 2 m/s^2"
    );
    assert_eq!(
        DEFAULT_REVOLUTE.defaults_used(JointKind::Revolute).unwrap(),
        "q in [-3.14159, 3.14159] rad, |qd| <= 2 rad/s, |qdd| <= 5 rad/s^2"
    );
    let given = Envelope { defaulted: [false; 3], ..limited };
    assert_eq!(given.defaults_used(JointKind::Revolute), None);
}
