//! `symdyn reproduce`: the book's numbers next to what the models here compute, at run time.

use std::io::Write;

use serde::Serialize;
use symdyn_compiler::load_str;
use symdyn_runtime::{
    Axis, Drive, Dynamics, Friction, VelocityLoop, dvl_gain_for_real_pole, dvl_poles,
    multirate_mean_delay,
};

use crate::Error;
use crate::format::num;
use crate::plant::{PUMA_MODEL, Puma, drive};

/// Arguments of `symdyn reproduce`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Print the rows as a JSON array.
    #[arg(long)]
    json: bool,
    /// Only the rows whose id starts with this.
    #[arg(long)]
    only: Option<String>,
    /// A Puma model to compute from instead of the compiled-in robots/puma560.yaml (to see
    /// how the numbers move with the parameters); it must keep the Puma's six joints.
    #[arg(long)]
    model: Option<std::path::PathBuf>,
}

/// One reproduced number.
#[derive(Debug, Serialize)]
struct Row {
    id: String,
    book: f64,
    ours: f64,
    unit: &'static str,
    source: &'static str,
    note: String,
}

fn rows(model: Option<&std::path::Path>) -> Result<Vec<Row>, Error> {
    let robot = match model {
        Some(p) => symdyn_compiler::load(p, &Default::default())?,
        None => load_str(PUMA_MODEL, "robots/puma560.yaml")?,
    };
    if robot.dof() != 6 {
        return Err(Error::msg(format!(
            "reproduce needs the Puma's six joints, the model has {}",
            robot.dof()
        )));
    }
    // The compiled-in model runs through the generated code; another model through the
    // numeric engine (the generated crate is the committed Puma's).
    let engine = symdyn_compiler::NumericEngine::new(&robot);
    let gravity = |q: &[f64; 6]| -> [f64; 6] {
        match model {
            None => Puma.gravity(q),
            Some(_) => engine.gravity(q).map_or([f64::NAN; 6], |g| core::array::from_fn(|i| g[i])),
        }
    };
    let m11_at = |q: &[f64; 6]| -> f64 {
        match model {
            None => Puma.inertia(q)[0][0],
            Some(_) => engine.inertia(q).map_or(f64::NAN, |m| m[(0, 0)]),
        }
    };
    let mut rows = Vec::new();
    let mut row =
        |id: &str, book: f64, ours: f64, unit: &'static str, source: &'static str, note: String| {
            rows.push(Row { id: id.into(), book, ours, unit, source, note });
        };

    // Gravity at the nominal pose, from the generated code.
    let qn = crate::plant::QN;
    let g = gravity(&qn);
    for (j, book) in [(1, 31.6399), (2, 6.0351), (4, 0.028253)] {
        row(
            &format!("gravity-qn-j{}", j + 1),
            book,
            g[j],
            "N·m",
            "puma560.md reference; §2.2.2",
            if model.is_none() {
                "generated torque code (generated/puma560), consensus parameters".into()
            } else {
                "the numeric engine on the given model".into()
            },
        );
    }

    // Joint 6's analog velocity loop (eq. 2.77, 2.79), simulated on the linearised motor.
    let d6 = drive(&robot, 5)?;
    let (jeff, beff) = (33e-6, 1.04e-3);
    let linear6 = Drive { friction: Friction::viscous(beff), imax: 1e9, vmax: 1e9, ..d6 };
    let mut axis = Axis::new(jeff, linear6);
    let (gain, pole) = VelocityLoop::PUMA.linear(d6.ki, d6.km, jeff, beff);
    let (speed, t63) = crate::plant::velocity_step(
        (&mut axis, VelocityLoop::PUMA),
        1.0,
        (1e-6, 0.1),
        &mut |_, _, _| {},
    );
    row(
        "j6-velocity-loop-dc-gain",
        12.8,
        speed,
        "radm/s per V",
        "eq. 2.79",
        format!(
            "simulated step of the eq. 2.77 loop (Kgain 2.26, Kvel 1.75, Ktach 34e-3, |Ki| {}, Km {}, Jeff 33e-6, Beff 1.04e-3); analytic {}",
            num(d6.ki.abs()),
            num(d6.km),
            num(gain)
        ),
    );
    row(
        "j6-velocity-loop-pole",
        137.0,
        1.0 / t63,
        "rad/s",
        "eq. 2.79",
        format!(
            "1 / (63 % rise time) of the simulated step; analytic {}. With Km = 0.0534 (LMOTOR, Fig. 2.18) the pole lands near 130; the book's 137 fits Km ≈ 0.057 (between its 0.0548 and 0.060)",
            num(pole)
        ),
    );
    row(
        "j6-mechanical-pole",
        5.0,
        beff / jeff / std::f64::consts::TAU,
        "Hz",
        "eq. 2.64",
        "Beff / Jeff / 2π with the effective values of eqs. 2.66-2.67".into(),
    );
    row(
        "dac-usable-range",
        0.88,
        10.0 / 11.3,
        "V",
        "eq. 2.83",
        "10 V of velocity demand over the ≈11.3 gain the book gives lead network (DC gain 13·37.3/373 = 1.3) and integral/gain stage together: arithmetic on the book's own numbers until the position-loop model lands".into(),
    );

    // Voltage-saturated no-load motor speeds (Table 2.21): full current demand, motor alone.
    for (j, book) in [120.0, 163.0, 129.0, 406.0, 366.0, 440.0].into_iter().enumerate() {
        let d = drive(&robot, j)?;
        let mut axis = Axis::new(d.jm, d);
        let dt = 1e-4;
        for _ in 0..100_000 {
            let i = d.current(d.imax, axis.omega);
            axis.step(dt, i, 0.0);
        }
        row(
            &format!("j{}-vsat-speed", j + 1),
            book,
            axis.omega,
            "radm/s",
            "Table 2.21",
            format!(
                "simulated: current demand at the limit, amplifier saturating at vmax = {} V so the current falls as (vmax − Km ω)/Rm, Table 2.12 friction. The book lost vmax; puma560.yaml sets it per joint from these speeds (spec instruction), so this row checks the motor model, not an independent prediction",
                num(d.vmax)
            ),
        );
    }

    // The digital axis-velocity loop of joint 6 (§7.5.1, eq. 7.41).
    if let Some(k) = dvl_gain_for_real_pole(0.384, 0.1, 1.0) {
        let poles = dvl_poles(k);
        let real = poles
            .iter()
            .filter(|p| p.im.abs() < 1e-9 && p.re > 0.2 && p.re < 0.6)
            .map(|p| p.re)
            .next();
        let pair = poles.iter().find(|p| p.im > 1e-9).copied();
        let slow = poles.iter().filter(|p| p.im.abs() < 1e-9 && p.re > 0.6).map(|p| p.re).next();
        row(
            "j6-dvl-pole-real",
            0.384,
            real.unwrap_or(f64::NAN),
            "z",
            "§7.5.1, eq. 7.41",
            format!(
                "K = 6.02e-4·Kv recovered so that a real closed-loop pole sits here: K = {}, Kv = {}",
                num(k),
                num(k / 6.02e-4)
            ),
        );
        row(
            "j6-dvl-pole-complex-abs",
            0.564,
            pair.map_or(f64::NAN, |p| p.abs()),
            "|z|",
            "§7.5.1, eq. 7.41",
            format!(
                "the pair at that gain is {} ± {}j: the book prints 0.121 ± 0.551j, the sign of the real part is lost in the text (a pair at +0.121 is not reachable on this root locus with the real pole at 0.384). A fourth pole at {} nearly cancels the compensator zero at 0.85",
                num(pair.map_or(f64::NAN, |p| p.re)),
                num(pair.map_or(f64::NAN, |p| p.im)),
                num(slow.unwrap_or(f64::NAN))
            ),
        );
        let simulated = crate::servo::dvl_simulated(&robot).unwrap_or((f64::NAN, f64::NAN));
        // The real pole sets the bandwidth the book quotes ("a real pole at 7.6 Hz ... a
        // closed-loop bandwidth of nearly 8 Hz").
        let real = poles
            .iter()
            .filter(|p| p.im.abs() < 1e-9)
            .fold(0.0f64, |a, p| if (p.re - 0.384).abs() < (a - 0.384).abs() { p.re } else { a });
        let low = (1..400)
            .map(|i| i as f64 * 0.05)
            .find(|&f| symdyn_runtime::dvl_response(k, f).abs() < std::f64::consts::FRAC_1_SQRT_2)
            .unwrap_or(f64::NAN);
        row(
            "fix-dvl-bandwidth-hz",
            8.0,
            -real.ln() / (std::f64::consts::TAU * 0.02),
            "Hz",
            "§7.5.1, eq. 7.41, Figs. 7.26–7.27",
            format!(
                "frequency of the dominant real closed-loop pole z = {} of the joint-6 digital axis-velocity loop (50 Hz, 3-point estimator, PI (z − 0.85)/(z − 1)) as eq. 7.41 models it, which is how the book states its 'nearly 8 Hz'. Note: that model's fourth pole, {} near the PI zero 0.85, makes |Ω̂/Ωd| sag to about 0.62 between 1 and 9 Hz, so a strict −3 dB reading would say {} Hz. The same design simulated on the joint-6 motor model (servo --loop digital-velocity --response frequency) has no such slow mode: −3 dB at {} Hz, {} ° lag at 0.67 Hz",
                num(real),
                num(poles.iter().map(|p| p.re).fold(0.0, f64::max)),
                num(low),
                num(simulated.0),
                num(simulated.1)
            ),
        );
        let lag = -arg(symdyn_runtime::dvl_response(k, 4.2 / std::f64::consts::TAU));
        row(
            "fix-dvl-phase-lag-deg",
            18.0,
            lag.to_degrees(),
            "deg",
            "§7.5.1, Fig. 7.27",
            "phase lag of Ω̂/Ωd at the standard target motion's 4.2 rad/s (0.67 Hz)".into(),
        );
    }

    // The Unimate position loop of joint 6 (§2.3.6, Figs. 2.24–2.25), linearised: encoder
    // gain, 10/2048, stage, lead, the eq. 2.77 velocity loop, an integrator, and one servo
    // period of delay (second-order Padé).
    let (vgain, vpole) = VelocityLoop::PUMA.linear(d6.ki, d6.km, jeff, beff);
    let kenc = d6.encoder / std::f64::consts::TAU;
    let k0 = kenc * 10.0 / 2048.0 * 13.0 * vgain * vpole;
    let ks = 11.3 / 1.3;
    for integral in [false, true] {
        let poles = position_loop_poles(k0, vpole, ks, if integral { 303.0 } else { 0.0 });
        let mut pairs: Vec<(f64, f64)> = poles
            .iter()
            .filter(|p| p.1 > 1e-6)
            .map(|p| ((p.0 * p.0 + p.1 * p.1).sqrt(), -p.0 / (p.0 * p.0 + p.1 * p.1).sqrt()))
            .filter(|(w, _)| *w < 2000.0)
            .collect();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let structure = "stage Ks = 11.3/1.3 before the lead network (so lead and stage give eq. 2.83's 11.3), \
            j6 velocity loop of eq. 2.77 (Jeff, Beff), 500 counts/rev, one 924 µs period of delay (Padé)";
        if !integral {
            if let Some(&(w, z)) = pairs.last() {
                row(
                    "j6-position-loop-pair-noint-wn",
                    57.0,
                    w / std::f64::consts::TAU,
                    "Hz",
                    "§2.3.6, Fig. 2.24",
                    format!("complex pair of the linearised loop: {structure}"),
                );
                row(
                    "j6-position-loop-pair-noint-zeta",
                    0.62,
                    z,
                    "",
                    "§2.3.6, Fig. 2.24",
                    "damping of that pair".into(),
                );
            }
            row(
                "j6-position-loop-bandwidth-noint",
                32.0,
                position_loop_bandwidth(k0, vpole, ks),
                "Hz",
                "§2.3.6, Fig. 2.24",
                "−3 dB of the closed loop. NOT reproduced, and the printed numbers cannot all hold in this structure: the real pole the book calls dominant sits next to the lead zero (37.3 rad/s) that nearly cancels it; searching velocity-loop poles 100–200 rad/s and loop gains ×0.3–×5, every setting that puts the pair at 57 Hz, ζ 0.62 has its −3 dB point below 10 Hz, not at 32 Hz".into(),
            );
        } else {
            let first = pairs.first().copied().unwrap_or((f64::NAN, f64::NAN));
            row(
                "j6-position-loop-int-wn",
                1.2,
                first.0 / std::f64::consts::TAU,
                "Hz",
                "§2.3.6, Fig. 2.25",
                format!(
                    "lowest complex pair with the on-station integral 303/(s+1) of v_DAC added to the stage ({structure}). NOT reproduced: the stage's form is garbled in the text (Fig. 2.26 prints −303/(s+1), eq. 2.82 313(s/31.3+1)/(s+1)); none of the readings tried gives the book's lightly damped 1.2 Hz pair: with the integral in parallel with or in series with the stage, over integral gains 1–1e5, the lowest pair keeps ζ > 0.79"
                ),
            );
            row(
                "j6-position-loop-int-zeta",
                0.25,
                first.1,
                "",
                "§2.3.6, Fig. 2.25",
                "damping of that pair; see the row above".into(),
            );
        }
    }
    // The position error that saturates the velocity demand (§8.1.3: 0.018 rad at the link).
    let d1 = drive(&robot, 0)?;
    let counts = (10.0 / 11.3) / (10.0 / 2048.0);
    row(
        "j1-position-error-saturation",
        0.018,
        counts * d1.count() / d1.gear.abs(),
        "rad",
        "§8.1.3, eq. 2.83",
        format!(
            "{} counts of error give the 0.885 V that saturates the ±10 V velocity demand; at 1000 counts/rev and G1",
            num(counts)
        ),
    );
    // The 0.5 s joint-1 swing under Unimate position control (§8.1.3, Fig. 8.3), simulated.
    // Joint 1's velocity loop trimmed to Table 2.20 (or, where this model's drive cannot
    // hold that speed or the model is not a Puma, joint 6's gains, and the rows say so).
    let vl1 = crate::plant::velocity_loop(&robot, 0, &d1).unwrap_or(VelocityLoop::PUMA);
    let trimmed = vl1 != VelocityLoop::PUMA;
    let swing = |integral| {
        let inertia = m11_at(&qn) / (d1.gear * d1.gear);
        crate::plant::unimate_move(
            (&d1, vl1),
            inertia,
            (0.5, 0.0, 0.5),
            (1.0, integral),
            &mut |_, _, _, _| {},
        )
    };
    let (with, without) = (swing(true), swing(false));
    row(
        "j1-unimate-swing-overshoot",
        8.3e-3,
        with.overshoot,
        "rad",
        "§8.1.3, Fig. 8.4",
        format!(
            "largest excursion past the destination of the same simulated swing, on-station integral enabled: the axis, held back by its saturated velocity loop, arrives late and fast, overshoots, and the integral (Fig. 2.26: switched in within 50 counts, its lag relaxing off station) pulls it back to {} counts from the target. About half the book's: the book's loop has a lightly damped integral-mode pair (1.2 Hz, ζ 0.25; its overshoot rings at about 7 Hz) that this position-loop model does not reproduce (see j6-position-loop-int-*), and Fig. 8.4's structural ringing (§8.1.4) is not in this rigid-link run",
            num(with.final_error)
        ),
    );
    row(
        "j1-unimate-overshoot-noint-ratio",
        0.6,
        without.overshoot / with.overshoot,
        "",
        "§8.1.3",
        format!(
            "overshoot with the integral disabled over overshoot with it (the book: 'only 60 %'); without it the axis stops {} counts from the target (the book: 6 short, friction holding it). Not reproduced: without the integral this model's well-damped loop brings the arm in from behind with no overshoot at all, and stiction stops it short; the book's 60 % reflects the lightly damped loop the overshoot row describes",
            num(without.final_error)
        ),
    );
    row(
        "j1-unimate-swing-vsat",
        -1.6,
        swing(true).peak_speed,
        "rad/s",
        "§8.1.3, Fig. 8.3",
        if trimmed {
            format!(
                "peak link velocity of the simulated swing from 0.5 rad to 0 in 0.5 s (setpoints every 16 servo periods, motor inertia with the link's M11 at the §8.1 pose, Table 2.12 friction, voltage saturation). As the book explains, the velocity loop saturates: joint 1's loop gain (Kvel, trimmed per axis; Kvel = {} here against joint 6's 1.75) is set so that the ±10 V demand holds Table 2.20's θ̇max of 1.42 rad/s, below the 1.92 rad/s the amplifier voltage allows (Table 2.21). The book measured −1.6 and calls Table 2.20's 1.42 'of a similar order', blaming gain variation in the analog electronics or friction (its footnote)",
                num(vl1.kvel)
            )
        } else {
            "peak link velocity of the simulated swing from 0.5 rad to 0 in 0.5 s with joint 6's velocity-loop gains: this model's joint 1 is not trimmed to Table 2.20's 1.42 rad/s (its drive cannot hold that speed, or the model is not a Puma 560)".into()
        },
    );
    row(
        "j1-unimate-decel-time",
        0.45,
        with.desaturated_at,
        "s",
        "§8.1.3, Fig. 8.3",
        "when the swing's velocity demand last comes off its ±10 V limit and the axis decelerates (the book: 'by t = 0.45 s position error is sufficiently small that the velocity demand rises above the saturation level'); here the lead network's transient brings it off a little before the error itself falls below row j1-position-error-saturation's 0.018 rad".into(),
    );

    // The joint-1 structural mode (§8.1.4), simulated: the motor held still (a stiff
    // position loop), the load released from a twist, the ringing's period measured.
    let mut mode = symdyn_runtime::TwoInertia::JOINT1;
    mode.jm = 1e6; // the motor held
    mode.state = [0.0, 0.0, 1e-3, 0.0];
    let dt = 1e-5;
    let (mut crossings, mut first, mut last, mut prev) = (0, 0.0, 0.0, mode.state[2]);
    for k in 0..100_000 {
        mode.step(dt, 0.0);
        let x = mode.state[2];
        if prev > 0.0 && x <= 0.0 {
            let t = k as f64 * dt;
            if crossings == 0 {
                first = t;
            }
            last = t;
            crossings += 1;
        }
        prev = x;
    }
    let period = if crossings > 1 { (last - first) / (crossings - 1) as f64 } else { f64::NAN };
    row(
        "j1-structural-mode",
        19.0,
        1.0 / period,
        "Hz",
        "§8.1.4, Fig. 8.9",
        format!(
            "ringing of the load with the motor held, simulated (damped frequency; ω0 = √(K/Jl) = 120 rad/s). Transmission damping B = 2ζ0ω0Jl = {} so that ζ0 = 0.029 as stated: the printed B = 9.05e-3 gives ζ0 = 0.0029",
            num(symdyn_runtime::TwoInertia::JOINT1.b)
        ),
    );

    // The fixation loop's single-rate model (§6.4, eqs. 6.39–6.45), simulated on the
    // rasterised centroid measurement: Kp = 1.3e-4, Klens = 708, Tv/Tr = 20/14 ms.
    let camera = symdyn_runtime::Camera::BOOK;
    let lp = symdyn_runtime::SingleRate::new(camera, 1.3e-4 * 0.02 / 0.014);
    row(
        "fix-p-dominant-pole-hz",
        1.9,
        lp.dominant_pole_hz(),
        "Hz",
        "§6.4, Fig. 6.27",
        format!("largest root of z³ − z² + K, K = Kp·Klens·Tv/Tr = {}", num(lp.gain())),
    );
    row(
        "fix-p-latency-ms",
        60.0,
        lp.latency_fields().map_or(f64::NAN, |k| k as f64 * 20.0),
        "ms",
        "§6.4, Fig. 6.20",
        "fields from a target step to the first camera motion in the simulated loop: the centroid a field late and the robot's one-step integration delay (the book measured 58 ms)".into(),
    );

    // The nodal point (§6.3.2, eqs. 6.17–6.21): the measured lens gain for rotational
    // fixation from the rasterised centroid's slope over ±10 mrad of camera rotation.
    let nodal = symdyn_runtime::Camera {
        nodal: Some(symdyn_runtime::Nodal::BOOK),
        target_radius: 12.0,
        ..camera
    };
    let slope: Vec<f64> = (0..40)
        .filter_map(|k| {
            let off = k as f64 * 2.5e-4; // sub-pixel phases, averaged
            let (a, _) = nodal.measure(0.01 + off, 0.0)?;
            let (b, _) = nodal.measure(-0.01 + off, 0.0)?;
            Some((a - b) / 0.02)
        })
        .collect();
    row(
        "fix-nodal-klens",
        724.0,
        slope.iter().sum::<f64>() / slope.len().max(1) as f64,
        "pixel/rad",
        "§6.3.2, eqs. 6.17–6.21",
        format!(
            "centroid shift per radian of camera rotation, measured on the rasterised target through the lens geometry: αx f = 634 with the nodal point r = 86 mm in front of the rotation axis and the target l = 610 mm beyond it (the small-angle eq. 6.21, αx f (l + r)/l = {}); the book measured 724 and inferred r from it",
            num(symdyn_runtime::Nodal::BOOK.klens())
        ),
    );

    // The multi-rate sampler delay (§6.4, eqs. 6.35–6.38): vision 20 ms, setpoints 14 ms.
    let phases: Vec<f64> =
        (0..1400).map(|k| multirate_mean_delay(0.020, 0.014, k as f64 * 1e-5)).collect();
    let overall = phases.iter().sum::<f64>() / phases.len() as f64;
    let (lo, hi) =
        phases.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| (a.min(d), b.max(d)));
    row(
        "fix-multirate-mean-delay21-ms",
        7.0,
        overall * 1e3,
        "ms",
        "§6.4, eqs. 6.35–6.38, Figs. 6.24–6.25",
        format!(
            "mean wait from a vision result to the next robot setpoint over the 140 ms pattern, averaged over the clocks' relative phase; per phase between {} and {} ms (the book: 6 to 8)",
            num(lo * 1e3),
            num(hi * 1e3)
        ),
    );

    // The compensators of §7.3 on the standard motion of Figs. 7.5 and 7.9 (M = 0.2 rad at
    // 4.2 rad/s), simulated on the rasterised centroid.
    use crate::fixate::{Controller, Model, Setup, Target, rms_pkpk, simulate};
    // Joint 6 of this model is the fixating axis.
    let pan = crate::fixate::joint_axis(&robot, 5)?;
    let standard = |controller, model| Setup {
        controller,
        model,
        filter: crate::fixate::Filter::Kalman,
        axis: None,
        alpha: crate::fixate::FEEDFORWARD_ALPHA,
        target: Target::Sine,
        peak_velocity: 0.84,
        klens: 708.0,
        design_klens: 708.0,
        kp: 1.3e-4,
        duration: 5.0,
        exposure: 0.002,
        seed: 1,
        pan,
    };
    if let Ok(run) = simulate(&standard(Controller::Pid, Model::SingleRate)) {
        let pid = crate::fixate::compensator(&standard(Controller::Pid, Model::SingleRate), camera);
        let mut lp = symdyn_runtime::SingleRate::new(camera, 0.0);
        lp.compensator = pid?;
        let pair = lp.dominant_pole();
        row(
            "fix-pid-pkpk-px",
            90.0,
            rms_pkpk(&run.errors((1.0, 5.0), 708.0).0).1,
            "pixel",
            "§7.3, eqs. 7.12–7.14, Fig. 7.5",
            format!(
                "peak-to-peak image error from 1 s to 5 s of 0.2 sin(4.2 t), single-rate model; zeros at 0.3 and 0.9 as printed, the gain (lost) set for the dominant pair at real part 0.85: {} ± {}j",
                num(pair.re),
                num(pair.im.abs())
            ),
        );
    }
    let single = simulate(&standard(Controller::Poleplace, Model::SingleRate));
    if let (Ok(multi), Ok(single)) =
        (simulate(&standard(Controller::Poleplace, Model::MultiRate)), single)
    {
        row(
            "fix-poleplace-pkpk-px",
            28.0,
            rms_pkpk(&multi.errors((1.0, 5.0), 708.0).0).1,
            "pixel",
            "§7.3.4, eqs. 7.23–7.24, Fig. 7.9",
            format!(
                "peak-to-peak image error from 1 s to 5 s of 0.2 sin(4.2 t) on the multi-rate model (vision 20 ms, setpoints 14 ms, robot clock {} ms behind); single-rate model: {} px. The design is re-derived: Type-2 pole placement on Klens/(z²(z − 1)) with poles at 0.6 ± 0.4j, 0.4, 0 (rest at 0) gives exactly the printed denominator z³ − 0.6z² + 0.4z − 0.8 = (z − 1)(z + 0.2 ∓ 0.872j) and numerator ratio 7.01 : 5.65 (signs restored; as printed it is unstable on every plant normalisation)",
                num(multi.phase.unwrap_or(f64::NAN) * 1e3),
                num(rms_pkpk(&single.errors((1.0, 5.0), 708.0).0).1)
            ),
        );
    }
    // The velocity feed-forward controller of §7.5 on the standard motion at 1 rad/s peak,
    // over the 50 Hz digital axis-velocity loop, with the Kalman filter and the lens gain of
    // the book's model (Fig. 7.33: 634 pixel/rad).
    let ff = Setup {
        controller: Controller::Feedforward,
        model: Model::Nonlinear,
        peak_velocity: 1.0,
        klens: 634.0,
        design_klens: 634.0,
        ..standard(Controller::Feedforward, Model::Nonlinear)
    };
    let rms_at = |alpha| {
        simulate(&Setup { alpha, ..ff })
            .map_or(f64::NAN, |r| rms_pkpk(&r.errors((1.0, 5.0), ff.klens).0).0)
    };
    if let Ok(run) = simulate(&ff) {
        let (rms, pkpk) = rms_pkpk(&run.errors((1.0, 5.0), ff.klens).0);
        row(
            "fix-feedforward-rms-px",
            11.0,
            rms,
            "pixel",
            "§7.5, eq. 7.62, Fig. 7.34",
            format!(
                "RMS image error from 1 s to 5 s (initial transient excluded) of 0.238 sin(4.2 t), iKp = 0.03, iKi = 0.0042 (window 10 px; the book's is not given), Kalman filter (α = {}), joint 6 over its digital axis-velocity loop with stick–slip friction; peak-to-peak {} px. Ours is about half the book's: the book's Kalman tuning is lost (the filter here is set by the 70 ms feed-forward lag the book reports, next row), and a lower α lags more and raises the error (α = 0.4: {} px, α = 0.3: {} px)",
                num(ff.alpha),
                num(pkpk),
                num(rms_at(0.4)),
                num(rms_at(0.3))
            ),
        );
        row(
            "fix-feedforward-lag-ms",
            70.0,
            crate::fixate::feedforward_lag(&run.rows, 1.0) * 1e3,
            "ms",
            "§7.5.3, Fig. 7.34",
            "how far the target-velocity estimate lags the axis velocity in the same run (least-squares shift): the estimator's own lag plus the unit delay on the position data".into(),
        );
    }
    // Table 7.1: RMS error against peak target velocity for pole placement, 0 to 3 s with
    // the initial transient, on the non-linear multi-rate model (Unimate position loop on
    // the stick–slip joint-6 axis).
    for v in [0.25, 0.5, 1.0, 1.5, 2.0] {
        let setup = Setup {
            peak_velocity: v,
            duration: 3.0,
            ..standard(Controller::Poleplace, Model::Nonlinear)
        };
        if let Ok(run) = simulate(&setup) {
            // A lost target still counts, with an unbounded sensor's error.
            let (e, lost) = run.errors((0.0, 3.0), setup.klens);
            let fastest =
                run.rows.windows(2).map(|w| ((w[1][2] - w[0][2]) / 0.02).abs()).fold(0.0, f64::max);
            row(
                &format!("fix-table7.1-v{v}"),
                f64::NAN,
                rms_pkpk(&e).0,
                "pixel",
                "§7.3.4, Table 7.1",
                format!(
                    "RMS image error over 0–3 s (transient included) for peak target velocity {v} rad/s, pole placement on the non-linear model (Unimate position loop, DAC and voltage limits, stick–slip joint 6); the book's values were lost in extraction, its shape is reproduced: error grows in proportion to speed until the axis saturates, then collapses. Fastest axis motion {} rad/s{}",
                    num(fastest),
                    if lost > 0 {
                        format!(
                            " — here the target left the 512-pixel view in {lost} of the fields"
                        )
                    } else {
                        String::new()
                    }
                ),
            );
        }
    }

    // The arm rows simulate the committed generated Puma; another model changes only their
    // drives and friction.
    let arm_note = if model.is_some() {
        " (--model: the arm's rigid-body dynamics stay the committed generated Puma's; its drives and friction are the model's)"
    } else {
        ""
    };
    // The computed-torque velocity loop of joint 1 (§8.1.5, Fig. 8.11): the velocity filter
    // λ = 0.85 at 2 ms, and a 1 rad/s velocity step through the controller (eq. 8.39's form)
    // on the arm with friction.
    {
        use symdyn_runtime::{Arm, ComputedTorque, Quintic};
        let mut friction = [(1.0, Friction::NONE); 6];
        let (mut limit, mut resolution) = ([0.0; 6], [0.0; 6]);
        for i in 0..6 {
            let d = drive(&robot, i)?;
            friction[i] = (d.gear, d.friction);
            limit[i] = d.km * d.imax * d.gear.abs();
            resolution[i] = d.count() / d.gear.abs();
        }
        let hold: [Quintic; 6] =
            core::array::from_fn(|i| Quintic { start: qn[i], end: qn[i], duration: 1.0 });
        let mut ct = ComputedTorque::new(hold, friction, resolution, limit);
        let filter_hz = -ct.lambda.ln() / (std::f64::consts::TAU * ct.period);
        row(
            "j1-ct-velocity-filter-hz",
            13.0,
            filter_hz,
            "Hz",
            "§8.1.5, eq. 8.37",
            format!(
                "the single-pole velocity filter's bandwidth, −ln λ / (2π T) with λ = {} at T = {} s",
                num(ct.lambda),
                num(ct.period)
            ),
        );
        ct.velocity_demand[0] = Some(1.0);
        let mut arm: Arm<6, Puma> = Arm::new(Puma, qn, friction);
        let mut tau = [0.0; 6];
        let mut trace = Vec::new();
        symdyn_runtime::run(&mut arm, &mut [&mut ct], &mut tau, 2e-4, 0.5, &mut |t, p, _| {
            trace.push((t, p.state.qd[0]));
        });
        let at = |f: f64| trace.iter().find(|p| p.1 >= f).map_or(f64::NAN, |p| p.0);
        let rise = at(0.9) - at(0.1);
        row(
            "j1-ct-velocity-rise-time",
            0.1,
            rise,
            "s",
            "§8.1.5, Fig. 8.11",
            format!(
                "10–90 % rise of joint 1's velocity for a 1 rad/s step demand through the 2 ms computed-torque velocity loop (Kv 30, λ 0.85, 80 % friction feed-forward) on the arm with Table 2.12 friction; as a first-order bandwidth 0.35/t_r = {} Hz (the book: 'approximately 5 Hz'). Faster than the book's measurement: the model's loop is the ideal first-order Kv = 30/s (2.2/Kv = 73 ms) with the friction feed-forward at the demanded speed pushing the start, and without the book's structural resonance and estimate noise{arm_note}",
                num(0.35 / rise)
            ),
        );
    }

    // Hybrid visual control of joint 1 (§8.1.6).
    if let Ok(h) = crate::servo::hybrid_run(&robot, None, 1.0) {
        row(
            "j1-hybrid-settle-time",
            0.6,
            h.settled_at,
            "s",
            "§8.1.6, eqs. 8.38–8.39, Figs. 8.13–8.14",
            format!(
                "from the start of the 0.5 rad swing until the centroid stays within 1 pixel (0.766 mm) of the target; the target came into view (exposure) at {} s, control passed to vision at {} s (the book: 0.32 and 0.40 s), the arm came to rest at θ1 = {} rad (the book: −0.0884). Gains (lost; 'set empirically') for the least spectral radius of the linear loop, with a windowed integral as the book suggests for friction: iKp = {}, iKv = {}, iKi = {}; r = {} m from the generated fkine at qn{arm_note}",
                num(h.seen_at),
                num(h.switched_at),
                num(h.rows.last().map_or(f64::NAN, |r| r[2])),
                num(h.gains.0),
                num(h.gains.1),
                num(h.gains.2),
                num(h.radius)
            ),
        );
    }

    // Encoders and current loops.
    row(
        "j6-link-radians-per-count",
        1.64e-4,
        d6.count() / d6.gear.abs(),
        "rad",
        "eq. 6.50",
        "2π / (500 counts · G6 = 76.686)".into(),
    );
    row(
        "j1-six-counts",
        37e-3,
        6.0 * d1.count(),
        "radm",
        "§8.1",
        "6 encoder counts on the joint-1 motor (1000 counts/rev)".into(),
    );
    row(
        "j1-current-loop-ki",
        0.883,
        1.0 / (6.06 * 0.2),
        "A/V",
        "eq. 2.63, Table 2.16",
        "closed-loop transconductance ≈ 1/(6.06·Rs), base shunt Rs = 0.2 Ω; Table 2.16 measures 0.883".into(),
    );
    row(
        "j6-current-loop-ki",
        0.449,
        1.0 / (6.06 * 0.39),
        "A/V",
        "eq. 2.63, Table 2.16",
        "1/(6.06·Rs), wrist shunt Rs = 0.39 Ω; Table 2.16 measures 0.449".into(),
    );
    Ok(rows)
}

/// `(a₀ + a₁ s + …)` polynomials, lowest power first.
fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    (0..a.len().max(b.len())).map(|i| a.get(i).unwrap_or(&0.0) + b.get(i).unwrap_or(&0.0)).collect()
}

/// The Padé (2, 2) delay of one servo period: numerator and denominator, lowest power first.
fn pade() -> (Vec<f64>, Vec<f64>) {
    let t = symdyn_runtime::T_SERVO;
    (vec![1.0, -t / 2.0, t * t / 12.0], vec![1.0, t / 2.0, t * t / 12.0])
}

/// Closed-loop poles `(re, im)` of `k0·stage(s)·(s + 37.3)·delay / (s (s + 373)(s + p))`,
/// `p` the joint-6 velocity-loop pole, `stage = ks + ki/(s + 1)`.
fn position_loop_poles(k0: f64, vp: f64, ks: f64, ki: f64) -> Vec<(f64, f64)> {
    let (pn, pd) = pade();
    // stage = (ks s + ks + ki) / (s + 1)
    let (sn, sd) =
        if ki != 0.0 { (vec![ks + ki, ks], vec![1.0, 1.0]) } else { (vec![ks], vec![1.0]) };
    let den =
        poly_mul(&poly_mul(&poly_mul(&poly_mul(&[0.0, 1.0], &[373.0, 1.0]), &[vp, 1.0]), &pd), &sd);
    let num: Vec<f64> =
        poly_mul(&poly_mul(&[37.3, 1.0], &pn), &sn).iter().map(|c| c * k0).collect();
    let mut ch = poly_add(&den, &num);
    ch.reverse(); // highest power first for `roots`
    let mut out = [symdyn_runtime::Complex::default(); 15];
    let n = symdyn_runtime::roots(&ch, &mut out);
    out[..n].iter().map(|c| (c.re, c.im)).collect()
}

/// The −3 dB frequency (Hz) of the closed position loop without integral action.
fn position_loop_bandwidth(k0: f64, vp: f64, ks: f64) -> f64 {
    let t = symdyn_runtime::T_SERVO;
    for k in 0..4000 {
        let f = 10f64.powf(-1.0 + 4.0 * k as f64 / 4000.0);
        let w = std::f64::consts::TAU * f;
        // L(jw) = k0 ks (jw + 37.3) e^{-jwT} / (jw (jw + 373)(jw + vp))
        let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
        let div = |a: (f64, f64), b: (f64, f64)| {
            let d = b.0 * b.0 + b.1 * b.1;
            ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
        };
        let num = mul((k0 * ks * 37.3, k0 * ks * w), ((w * t).cos(), -(w * t).sin()));
        let den = mul(mul((0.0, w), (373.0, w)), (vp, w));
        let l = div(num, den);
        let tf = div(l, (1.0 + l.0, l.1));
        if (tf.0 * tf.0 + tf.1 * tf.1).sqrt() < std::f64::consts::FRAC_1_SQRT_2 {
            return f;
        }
    }
    f64::NAN
}

/// The argument of `z`.
fn arg(z: symdyn_runtime::Complex) -> f64 {
    z.im.atan2(z.re)
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let mut rows = rows(args.model.as_deref())?;
    if let Some(p) = &args.only {
        rows.retain(|r| r.id.starts_with(p.as_str()));
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        serde_json::to_writer_pretty(&mut out, &rows).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "{:<28} {:>12} {:>12} {:<14} {:<22} note",
            "id", "book", "ours", "unit", "source"
        )?;
        for r in &rows {
            writeln!(
                out,
                "{:<28} {:>12} {:>12} {:<14} {:<22} {}",
                r.id,
                if r.book.is_nan() { "lost".into() } else { num(r.book) },
                num(r.ours),
                r.unit,
                r.source,
                r.note
            )?;
        }
    }
    out.flush()?;
    Ok(())
}
