//! The identification experiment, end to end: the runtime's `Arm` (the generated Puma with a
//! payload the tool is not told about, motor friction through the coupled gear matrix)
//! driven by computed torque along `symdyn excite`'s trajectory, torques logged with noise,
//! `symdyn identify --friction` on the log; every base parameter must come back within 3σ
//! of the truth, and the identified model must predict the torque along another trajectory.

mod common;

use std::f64::consts::PI;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::regressor::Regressor;
use symdyn_compiler::{ChainSelection, Robot, load};
use symdyn_runtime::{Arm, Dynamics, WithParameters};

#[derive(Debug, Clone, Copy, Default)]
struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

const N: usize = 6;

/// A 2.5 kg payload 0.12 m out along link 6's z, a solid block about its centre.
fn payload() -> (f64, [f64; 3], [[f64; 3]; 3]) {
    (2.5, [0.01, -0.02, 0.12], [[0.004, 0.0, 0.0], [0.0, 0.005, 0.0], [0.0, 0.0, 0.003]])
}

/// Standard parameters with the payload folded into link 6 (about its frame origin).
fn with_payload(names: &[&str], standard: &[f64]) -> Vec<f64> {
    let (m, c, ic) = payload();
    let mut s = standard.to_vec();
    let mut add = |name: &str, v: f64| {
        let k = names.iter().position(|n| *n == name).unwrap_or_else(|| panic!("{name}"));
        s[k] += v;
    };
    let cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    let io = |i: usize, j: usize| ic[i][j] + m * (if i == j { cc } else { 0.0 } - c[i] * c[j]);
    add("XX6", io(0, 0));
    add("XY6", io(0, 1));
    add("XZ6", io(0, 2));
    add("YY6", io(1, 1));
    add("YZ6", io(1, 2));
    add("ZZ6", io(2, 2));
    add("MX6", m * c[0]);
    add("MY6", m * c[1]);
    add("MZ6", m * c[2]);
    add("M6", m);
    s
}

fn puma() -> Robot {
    let path = common::root().join("robots/puma560.yaml");
    let sel = ChainSelection { allow_nonphysical: true, ..Default::default() };
    load(&path, &sel).unwrap()
}

/// The excitation of `symdyn excite --json` as a function of time (the Fourier series of
/// its documentation, evaluated here from the printed coefficients).
struct Fourier {
    omega: f64,
    q0: Vec<f64>,
    a: Vec<Vec<f64>>,
    b: Vec<Vec<f64>>,
}

impl Fourier {
    fn from_json(v: &serde_json::Value) -> Fourier {
        let omega = v["omega"].as_f64().unwrap();
        let c = v["coefficients"].as_array().unwrap();
        Fourier {
            omega,
            q0: c.iter().map(|j| j["q0"].as_f64().unwrap()).collect(),
            a: c.iter().map(|j| common::floats(&j["a"])).collect(),
            b: c.iter().map(|j| common::floats(&j["b"])).collect(),
        }
    }

    fn at(&self, t: f64) -> ([f64; N], [f64; N], [f64; N]) {
        let (mut q, mut qd, mut qdd) = ([0.0; N], [0.0; N], [0.0; N]);
        for i in 0..N {
            q[i] = self.q0[i];
            for l in 0..self.a[i].len() {
                let w = self.omega * (l + 1) as f64;
                let (s, c) = (w * t).sin_cos();
                let (a, b) = (self.a[i][l], self.b[i][l]);
                q[i] += a / w * s - b / w * c;
                qd[i] += a * c + b * s;
                qdd[i] += -a * w * s + b * w * c;
            }
        }
        (q, qd, qdd)
    }
}

/// Logged samples: `(q, qd, qdd, tau)` at the controller's rate.
type Log = Vec<([f64; N], [f64; N], [f64; N], [f64; N])>;

/// Runs the true arm along the excitation of `seed` for `periods` periods under computed
/// torque by the nominal model, logging every `every`-th control sample at which no joint
/// is held by stiction (at rest the friction is whatever holds the joint, which no
/// identification model has).
fn experiment(seed: &str, periods: f64, every: usize) -> Log {
    let ex = common::json(&["excite", "robots/puma560.yaml", "--seed", seed, "--json"]);
    let traj = Fourier::from_json(&ex);
    let robot = puma();
    let names = puma560::STANDARD_NAMES;
    let truth = puma560::base_parameters(
        &with_payload(&names, &puma560::STANDARD_VALUES).try_into().unwrap(),
    );
    let model = WithParameters::new(Puma, truth);
    let friction = symdyn_experiments::ArmDrives::<N>::of(&robot).unwrap().friction;
    let (q0, _, _) = traj.at(0.0);
    let mut arm = Arm::new(model, q0, friction);
    // The wrist's cross-coupling too: the motors turn at G qd.
    let g = robot.gear_matrix();
    arm.gear = core::array::from_fn(|i| core::array::from_fn(|j| g[(i, j)]));
    let dt = 1e-3;
    let (kp, kv) = (400.0, 40.0);
    let period = 2.0 * PI / traj.omega;
    let steps = (periods * period / dt).round() as usize;
    let mut log = Log::new();
    for k in 0..steps {
        let t = k as f64 * dt;
        let (qr, qdr, qddr) = traj.at(t);
        let s = arm.state;
        // The controller knows the nominal Puma (no payload) and its friction.
        let acc: [f64; N] =
            core::array::from_fn(|i| qddr[i] + kp * (qr[i] - s.q[i]) + kv * (qdr[i] - s.qd[i]));
        let m = Puma.inertia(&s.q);
        let h = Puma.torque(&s.q, &s.qd, &[0.0; N]);
        let tf = arm.friction_torque(&qdr);
        let tau: [f64; N] =
            core::array::from_fn(|i| h[i] + tf[i] + (0..N).map(|j| m[i][j] * acc[j]).sum::<f64>());
        if k % every == 0 && !arm.stuck.iter().any(|x| *x) && s.qd.iter().all(|v| *v != 0.0) {
            let (qdd, _) = arm.acceleration(&s, &tau, &arm.stuck).unwrap();
            log.push((s.q, s.qd, qdd, tau));
        }
        arm.step(dt, &tau);
        assert!(!arm.fault, "the arm faulted at t = {t}");
    }
    log
}

fn csv(log: &Log, noise: &[f64; N], rng: &mut ChaCha8Rng) -> String {
    let mut s = String::from("t");
    for what in ["q", "qd", "qdd", "tau"] {
        for j in 1..=N {
            s += &format!(",{what}{j}");
        }
    }
    s.push('\n');
    for (k, (q, qd, qdd, tau)) in log.iter().enumerate() {
        s += &format!("{}", k as f64 * 5e-3);
        for v in q.iter().chain(qd).chain(qdd) {
            s += &format!(",{v:?}");
        }
        for (j, v) in tau.iter().enumerate() {
            // Box–Muller.
            let (u1, u2): (f64, f64) = (rng.random_range(f64::EPSILON..1.0), rng.random());
            let e = noise[j] * (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos();
            s += &format!(",{:?}", v + e);
        }
        s.push('\n');
    }
    s
}

#[test]
fn identification_recovers_the_payload_arm_within_three_sigma_and_predicts_torque() {
    let log = experiment("1", 2.0, 5);
    assert!(log.len() > 3000, "{} samples", log.len());
    // Noise: 2 % of each joint's RMS torque.
    let rms: [f64; N] = core::array::from_fn(|j| {
        (log.iter().map(|s| s.3[j] * s.3[j]).sum::<f64>() / log.len() as f64).sqrt()
    });
    let noise: [f64; N] = core::array::from_fn(|j| 0.02 * rms[j]);
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let dir = std::env::temp_dir().join(format!("symdyn-identification-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = dir.join("log.csv");
    std::fs::write(&data, csv(&log, &noise, &mut rng)).unwrap();
    let out = dir.join("params.json");
    let (data_s, out_s) = (data.to_string_lossy().into_owned(), out.to_string_lossy().into_owned());
    let id = common::json(&[
        "identify",
        "robots/puma560.yaml",
        "--data",
        &data_s,
        "--friction",
        "--json",
        "--out",
        &out_s,
    ]);

    // The truth: the model's base parameters with the payload, friction as the arm's.
    let robot = puma();
    let reg = Regressor::new(&robot, true).unwrap();
    let names: Vec<&str> = reg.standard.iter().map(|p| p.name.as_str()).collect();
    let standard: Vec<f64> = reg.standard.iter().map(|p| p.value).collect();
    let truth = reg.base_values(&with_payload(&names, &standard));
    let params = id["parameters"].as_array().unwrap();
    assert_eq!(params.len(), reg.base.len());
    let mut worst: (f64, String) = (0.0, String::new());
    for (p, (b, t)) in params.iter().zip(reg.base.iter().zip(&truth)) {
        assert_eq!(p["name"].as_str().unwrap(), b.name);
        let (est, std) = (p["estimate"].as_f64().unwrap(), p["std"].as_f64().unwrap());
        let z = (est - t).abs() / std;
        if z > worst.0 {
            worst = (z, b.name.clone());
        }
        assert!(z <= 3.0, "{}: estimate {est} ± {std}, truth {t} ({z:.2} σ)", b.name);
    }
    eprintln!("worst: {:.2} σ ({}), {} samples", worst.0, worst.1, log.len());

    // The payload is seen: the parameters it moves by more than 10σ are estimated at the
    // truth, not at the model file's values.
    let estimates: Vec<f64> = params.iter().map(|p| p["estimate"].as_f64().unwrap()).collect();
    let nominal = reg.values();
    let mut moved = Vec::new();
    for (k, p) in params.iter().enumerate() {
        let std = p["std"].as_f64().unwrap();
        if (truth[k] - nominal[k]).abs() > 10.0 * std {
            moved.push(reg.base[k].name.clone());
            assert!((estimates[k] - truth[k]).abs() < (estimates[k] - nominal[k]).abs());
        }
    }
    assert!(moved.len() >= 5, "the payload moves {moved:?}");
    eprintln!("the payload moves {moved:?}");
    let saved: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let values = common::floats(&saved["values"]);
    assert_eq!(values, estimates, "--out holds the estimates in torque_with's order");

    // Prediction along another excitation, noise-free: the identified model's torque (by
    // the compiler's torque_with, friction included) against what the arm was given.
    let other = experiment("7", 1.0, 5);
    let mut err = [0.0f64; N];
    for (q, qd, qdd, tau) in &other {
        let p = reg.torque_with(&estimates, q, qd, qdd);
        for j in 0..N {
            err[j] += (p[j] - tau[j]).powi(2);
        }
    }
    for j in 0..N {
        let e = (err[j] / other.len() as f64).sqrt();
        eprintln!(
            "joint {}: prediction rms {e:.3e} (noise σ {:.3e}, rms torque {:.3e})",
            j + 1,
            noise[j],
            rms[j]
        );
        assert!(
            e < 0.25 * noise[j],
            "joint {}: prediction rms {e} vs the noise σ {}",
            j + 1,
            noise[j]
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
