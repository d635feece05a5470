//! `symdyn servo`: step and frequency responses of a joint's servo loop, and the 30° joint-1
//! swing under computed torque, simulated with the runtime's models.

use std::io::Write;
use std::path::PathBuf;

use serde_json::json;
use symdyn_compiler::{ChainSelection, Robot};
use symdyn_runtime::{
    Arm, Axis, ComputedTorque, DigitalVelocityLoop, Friction, Quintic, VelocityLoop,
};

use crate::Error;
use crate::plant::{PUMA_MODEL, Puma, drive};

/// Which loop to simulate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Loop {
    /// The analog velocity loop (§2.3.5, eq. 2.77).
    Velocity,
    /// The Unimate digital position loop (§2.3.6) over the analog velocity loop.
    Position,
    /// Current mode (Fig. 2.27): the host sets the motor current directly.
    Current,
    /// The 50 Hz digital axis-velocity loop (§7.5.1).
    DigitalVelocity,
    /// The 2 ms computed-torque controller (§8.1.5) on the whole arm.
    ComputedTorque,
    /// Hybrid visual control of joint 1 (§8.1.6): the computed-torque swing until the
    /// target is in view, then a 20 ms visual PD law over the computed-torque velocity loop.
    Hybrid,
}

/// What to excite it with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Response {
    /// A step of the demand.
    Step,
    /// Sinusoidal demands over a frequency sweep (gain and phase by correlation).
    Frequency,
    /// The 30° joint swing in 0.5 s (quintic), for computed torque.
    Swing,
}

/// Arguments of `symdyn servo`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The robot (default: the Puma 560 of robots/puma560.yaml, compiled in). The analog
    /// velocity loop has the Puma joint 6's measured gains on every joint, except that a
    /// Puma model's joint 1 (name `puma560…`) is trimmed to its Table 2.20 speed.
    #[arg(long)]
    model: Option<PathBuf>,
    /// The joint, 1-based.
    #[arg(long, default_value_t = 6)]
    joint: usize,
    /// The loop.
    #[arg(long = "loop", value_enum, default_value_t = Loop::Velocity)]
    servo: Loop,
    /// The excitation.
    #[arg(long, value_enum, default_value_t = Response::Step)]
    response: Response,
    /// Demand amplitude: volts for the velocity loop, motor rad/s for the digital velocity
    /// loop, degrees of swing for computed torque, and for the hybrid loop the target's
    /// offset from the swing's end in mm (default: where the book's arm came to rest).
    #[arg(long)]
    amplitude: Option<f64>,
    /// Simulated time, s.
    #[arg(long)]
    duration: Option<f64>,
    /// Write the time series as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write a plot as SVG.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Print JSON (summary and series) instead of the summary table.
    #[arg(long)]
    json: bool,
}

/// A named result: columns of samples and a few summary numbers.
struct Series {
    title: String,
    x: &'static str,
    columns: Vec<&'static str>,
    rows: Vec<Vec<f64>>,
    summary: Vec<(&'static str, f64, &'static str)>,
}

/// The inertia joint `j`'s motor sees: armature plus the link's `M_jj` at `q`, reflected.
fn motor_inertia(robot: &Robot, j: usize, q: &[f64]) -> Result<f64, Error> {
    let m = symdyn_compiler::NumericEngine::new(robot)
        .inertia(q)
        .map_err(|e| Error::msg(e.to_string()))?;
    let g = robot.joints[j].motor.map_or(1.0, |m| m.gear);
    // M includes the armature G² Jm already.
    Ok(m[(j, j)] / (g * g))
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = match &args.model {
        Some(p) => symdyn_compiler::load(p, &ChainSelection::default())?,
        None => symdyn_compiler::load_str(PUMA_MODEL, "robots/puma560.yaml")?,
    };
    let n = robot.dof();
    if args.joint == 0 || args.joint > n {
        return Err(Error::msg(format!("--joint: expected 1 to {n}, found {}", args.joint)));
    }
    let j = args.joint - 1;
    check(args)?;
    let q0: Vec<f64> = robot
        .joints
        .iter()
        .map(|jt| {
            jt.limits
                .q
                .map_or(0.0, |(lo, hi)| if lo <= 0.0 && hi >= 0.0 { 0.0 } else { 0.5 * (lo + hi) })
        })
        .collect();
    let vl = || crate::plant::velocity_loop(&robot, j, &drive(&robot, j)?);
    let series = match (args.servo, args.response) {
        (Loop::Position, Response::Step) => unimate(
            (&robot, j, &q0, vl()?),
            0.0,
            args.amplitude.unwrap_or(1.0).to_radians(),
            0.0,
            args.duration.unwrap_or(1.0),
        )?,
        (Loop::Position, Response::Swing) => {
            let from = args.amplitude.map_or(0.5, f64::to_radians); // Fig. 8.3 swings from 0.5 rad to 0
            unimate((&robot, j, &q0, vl()?), from, 0.0, 0.5, args.duration.unwrap_or(0.8))?
        }
        (Loop::Velocity, Response::Step) => velocity_step(
            (&robot, j, &q0, vl()?),
            args.amplitude.unwrap_or(1.0),
            args.duration.unwrap_or(0.1),
        )?,
        (Loop::Velocity, Response::Frequency) => {
            velocity_frequency((&robot, j, &q0, vl()?), args.amplitude.unwrap_or(0.1))?
        }
        (Loop::Current, Response::Step) => current_step(
            &robot,
            j,
            &q0,
            args.amplitude.unwrap_or(1.0),
            args.duration.unwrap_or(1.0),
        )?,
        (Loop::DigitalVelocity, Response::Frequency) => {
            digital_velocity_frequency(&robot, j, &q0, args.amplitude.unwrap_or(5.0))?
        }
        (Loop::Position, Response::Frequency) => {
            position_frequency((&robot, j, &q0, vl()?), args.amplitude.unwrap_or(0.2).to_radians())?
        }
        (Loop::DigitalVelocity, Response::Step) => digital_velocity_step(
            &robot,
            j,
            &q0,
            args.amplitude.unwrap_or(10.0),
            args.duration.unwrap_or(1.0),
        )?,
        (Loop::ComputedTorque, Response::Swing | Response::Step) => {
            // The arm plant runs the committed generated Puma: another model's drives would
            // be paired with dynamics that are not its own.
            if args.model.is_some() {
                return Err(Error::msg(
                    "--loop computed-torque runs the committed generated Puma 560; leave out --model",
                ));
            }
            swing(&robot, j, args.amplitude.unwrap_or(30.0), args.duration.unwrap_or(0.8))?
        }
        (Loop::Hybrid, Response::Swing | Response::Step) => {
            if args.model.is_some() || j != 0 {
                return Err(Error::msg(
                    "--loop hybrid is joint 1 of the committed generated Puma 560 (§8.1.6); use --joint 1 and leave out --model",
                ));
            }
            hybrid(&robot, args.amplitude.map(|mm| mm * 1e-3), args.duration.unwrap_or(0.8))?
        }
        (l, r) => {
            return Err(Error::msg(format!(
                "--response {} is not available for --loop {}",
                crate::format::name(r),
                crate::format::name(l)
            )));
        }
    };
    if let Some(file) = &args.csv {
        let mut text = format!("{},{}\n", series.x, series.columns.join(","));
        for r in &series.rows {
            text += &r.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(",");
            text.push('\n');
        }
        std::fs::write(file, text)
            .map_err(|e| Error::msg(format!("{}: cannot write: {e}", file.display())))?;
    }
    if let Some(file) = &args.plot {
        plot(file, &series)?;
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        let summary: serde_json::Map<String, serde_json::Value> =
            series.summary.iter().map(|(k, v, _)| (k.to_string(), json!(v))).collect();
        let columns: Vec<&str> =
            std::iter::once(series.x).chain(series.columns.iter().copied()).collect();
        let v = json!({"title": series.title, "summary": summary, "columns": columns, "rows": series.rows});
        writeln!(out, "{v}")?;
    } else {
        writeln!(out, "{}", series.title)?;
        for (k, v, unit) in &series.summary {
            writeln!(out, "  {k:<24} {:>12} {unit}", crate::format::num(*v))?;
        }
    }
    out.flush()?;
    Ok(())
}

/// The longest simulated time `servo` accepts, s: its runs are seconds of servo time, and
/// every loop steps at 10–100 µs.
const MAX_DURATION: f64 = 60.0;
/// The shortest, s: a few of the slowest loop's (20 ms) periods.
const MIN_DURATION: f64 = 0.05;

/// The numeric arguments' ranges.
fn check(args: &Args) -> Result<(), Error> {
    if let Some(d) = args.duration {
        if args.response == Response::Frequency {
            return Err(Error::msg(
                "--duration does not apply to --response frequency: each frequency runs for whole periods of its own",
            ));
        }
        if !(d.is_finite() && (MIN_DURATION..=MAX_DURATION).contains(&d)) {
            return Err(Error::msg(format!(
                "--duration: expected {MIN_DURATION} to {MAX_DURATION} s, found {d}"
            )));
        }
    }
    if let Some(a) = args.amplitude {
        // The hybrid loop's amplitude is the target's offset, where 0 is a real choice.
        let zero_ok = args.servo == Loop::Hybrid;
        // A frequency response's amplitude is a sine's: it must be positive.
        let positive = args.response == Response::Frequency;
        if !(a.is_finite() && a.abs() <= 1e3 && (zero_ok || a != 0.0) && (!positive || a > 0.0)) {
            return Err(Error::msg(format!(
                "--amplitude: expected a finite, {}value of at most 1000 in size, found {a}",
                if positive {
                    "positive "
                } else if zero_ok {
                    ""
                } else {
                    "non-zero "
                }
            )));
        }
    }
    Ok(())
}

fn velocity_step(
    (robot, j, q0, vl): (&Robot, usize, &[f64], VelocityLoop),
    volts: f64,
    duration: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    let mut axis = Axis::new(motor_inertia(robot, j, q0)?, d);
    let mut rows = Vec::new();
    let mut k = 0;
    let (last, rise) =
        crate::plant::velocity_step((&mut axis, vl), volts, (1e-5, duration), &mut |t, w, i| {
            k += 1;
            if k % 10 == 0 {
                rows.push(vec![t, volts, w, i]);
            }
        });
    Ok(Series {
        title: format!(
            "joint {} analog velocity loop, {volts} V step (motor inertia incl. link at q0, Table 2.12 friction){}",
            j + 1,
            if rise.is_nan() {
                " — the motor never moved: stiction holds it against this demand"
            } else {
                ""
            }
        ),
        x: "t_s",
        columns: vec!["demand_V", "motor_speed_radm_s", "current_A"],
        rows,
        summary: vec![
            ("final_speed", last, "radm/s"),
            ("gain", last / vl.demand_limit.min(volts.abs()).copysign(volts), "radm/s per V"),
            ("time_constant", rise, "s"),
            ("pole", 1.0 / rise, "rad/s"),
        ],
    })
}

fn velocity_frequency(
    (robot, j, q0, vl): (&Robot, usize, &[f64], VelocityLoop),
    volts: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    let inertia = motor_inertia(robot, j, q0)?;
    let mut rows = Vec::new();
    for k in 0..25 {
        let f = 10f64.powf(-0.5 + 3.0 * k as f64 / 24.0); // 0.3 Hz .. 300 Hz
        let w = std::f64::consts::TAU * f;
        let mut axis = Axis::new(inertia, d);
        // A bias keeps the motor moving one way, so the small-signal response is measured
        // away from stiction (the book's effective-B linearisation).
        let bias = 2.0;
        let periods = 20.0;
        let duration = periods / f;
        let dt = (1.0 / (f * 400.0)).min(1e-4);
        let steps = (duration / dt).round() as usize;
        let (mut sc, mut cc, mut count) = (0.0, 0.0, 0.0);
        for s in 0..steps {
            let t = s as f64 * dt;
            let v = bias + volts * (w * t).sin();
            let i = d.current(vl.current_demand(&axis, v), axis.omega);
            axis.step(dt, i, 0.0);
            if t >= duration / 2.0 {
                sc += axis.omega * (w * (t + dt)).sin();
                cc += axis.omega * (w * (t + dt)).cos();
                count += 1.0;
            }
        }
        // Over whole periods the bias's mean drops out of the correlations.
        let (a, b) = (2.0 * sc / count, 2.0 * cc / count);
        let gain = (a * a + b * b).sqrt() / volts;
        let phase = b.atan2(a).to_degrees();
        rows.push(vec![f, 20.0 * gain.log10(), phase]);
    }
    let dc = rows.first().map_or(f64::NAN, |r| r[1]);
    let corner = corner(&rows, dc - 3.0);
    Ok(Series {
        title: format!(
            "joint {} analog velocity loop, frequency response ({volts} V sine on a 2 V bias)",
            j + 1
        ),
        x: "f_Hz",
        columns: vec!["gain_dB", "phase_deg"],
        rows,
        summary: vec![("low_frequency_gain", dc, "dB"), ("minus_3dB", corner, "Hz")],
    })
}

fn current_step(
    robot: &Robot,
    j: usize,
    q0: &[f64],
    amps: f64,
    duration: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    let mut axis = Axis::new(motor_inertia(robot, j, q0)?, d);
    let dt = 1e-4;
    let mut rows = Vec::new();
    let steps = (duration / dt).round() as usize;
    for k in 0..steps {
        let i = d.current(amps, axis.omega);
        axis.step(dt, i, 0.0);
        if k % 10 == 9 {
            rows.push(vec![(k + 1) as f64 * dt, amps, i, axis.omega]);
        }
    }
    let last = rows.last().cloned().unwrap_or_default();
    Ok(Series {
        title: format!(
            "joint {} in current mode, {amps} A demand (current limit, back EMF and voltage saturation, Table 2.12 friction)",
            j + 1
        ),
        x: "t_s",
        columns: vec!["demand_A", "current_A", "motor_speed_radm_s"],
        rows,
        summary: vec![
            ("final_speed", last.get(3).copied().unwrap_or(f64::NAN), "radm/s"),
            ("final_current", last.get(2).copied().unwrap_or(f64::NAN), "A"),
        ],
    })
}

/// The first harmonic of a response to `sin(ωt)`: gain and phase by correlation over
/// whole periods.
struct Correlator {
    w: f64,
    sin: f64,
    cos: f64,
    n: f64,
}

impl Correlator {
    fn new(f: f64) -> Correlator {
        Correlator { w: std::f64::consts::TAU * f, sin: 0.0, cos: 0.0, n: 0.0 }
    }

    fn add(&mut self, t: f64, y: f64) {
        self.sin += y * (self.w * t).sin();
        self.cos += y * (self.w * t).cos();
        self.n += 1.0;
    }

    /// `(gain in dB, phase in degrees)` for an input of `amplitude`.
    fn result(&self, amplitude: f64) -> (f64, f64) {
        let (a, b) = (2.0 * self.sin / self.n, 2.0 * self.cos / self.n);
        (20.0 * ((a * a + b * b).sqrt() / amplitude).log10(), b.atan2(a).to_degrees())
    }
}

/// Where a swept gain (rows `[f, dB, …]`, rising `f`) first falls below `level` dB:
/// interpolated linearly in log f between the two sweep points that bracket it.
fn corner(rows: &[Vec<f64>], level: f64) -> f64 {
    rows.windows(2).find(|w| w[0][1] >= level && w[1][1] < level).map_or(f64::NAN, |w| {
        let (f0, g0, f1, g1) = (w[0][0].ln(), w[0][1], w[1][0].ln(), w[1][1]);
        (f0 + (f1 - f0) * (g0 - level) / (g0 - g1)).exp()
    })
}

/// A run of `duration` s, `duration ≥ min_s` and at least `min_periods` periods of `f`,
/// made a whole number of periods and a multiple of `parts` of them, so a correlation
/// from `duration / parts` to the end spans whole periods.
fn whole_periods(f: f64, min_s: f64, min_periods: f64, parts: f64) -> f64 {
    let n = (min_s * f).max(min_periods);
    (n / parts).ceil() * parts / f
}

/// Frequencies from `lo` to `hi` Hz, `n` of them, evenly on a log scale.
fn sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
}

/// The Unimate position loop's response to a sinusoidal setpoint of `amplitude` rad
/// (Fig. 2.24's loop, integral off, host setpoints every 14.8 ms), riding on a slow ramp so
/// the joint keeps moving one way (stiction aside, as the book's linear analysis is).
fn position_frequency(
    (robot, j, q0, vl): (&Robot, usize, &[f64], VelocityLoop),
    amplitude: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    if d.encoder <= 0.0 {
        return Err(Error::msg(format!("joint {} has no encoder in the model", j + 1)));
    }
    let inertia = motor_inertia(robot, j, q0)?;
    let g = d.gear;
    let counts = |q: f64| q * g / d.count();
    let period = 16.0 * symdyn_runtime::T_SERVO;
    let mut rows = Vec::new();
    for f in sweep(0.5, 30.0, 16) {
        let mut axis = Axis::new(inertia, d);
        let mut pl = symdyn_runtime::PositionLoop::new(16, false);
        pl.velocity_loop = vl;
        pl.hold(0.0);
        let (dt, duration) = (1e-5, whole_periods(f, 1.0, 12.0, 3.0));
        let ramp = 0.2; // rad/s
        let w = std::f64::consts::TAU * f;
        let mut c = Correlator::new(f);
        for k in 0..(duration / dt).round() as usize {
            let t = k as f64 * dt;
            let i = pl.step(dt, &axis, &mut |n| {
                let ts = n as f64 * period;
                counts(ramp * ts + amplitude * (w * ts).sin())
            });
            axis.step(dt, d.current(i, axis.omega), 0.0);
            if t >= duration / 3.0 {
                c.add(t + dt, axis.theta / g - ramp * (t + dt));
            }
        }
        let (db, phase) = c.result(amplitude);
        rows.push(vec![f, db, phase]);
    }
    let corner = corner(&rows, -3.0);
    Ok(Series {
        title: format!(
            "joint {} Unimate position loop (no integral), frequency response ({} rad setpoint sine on a 0.2 rad/s ramp)",
            j + 1,
            crate::format::num(amplitude)
        ),
        x: "f_Hz",
        columns: vec!["gain_dB", "phase_deg"],
        rows,
        summary: vec![("minus_3dB", corner, "Hz")],
    })
}

/// The digital axis-velocity loop's response `Ω/Ωd` to a sinusoidal demand of `speed`
/// motor rad/s on a bias, sampled at 50 Hz (Fig. 7.27's loop, simulated on the motor).
fn digital_velocity_frequency(
    robot: &Robot,
    j: usize,
    q0: &[f64],
    speed: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    let inertia = motor_inertia(robot, j, q0)?;
    let period = 0.02;
    let kv = crate::plant::dvl_gain(&d, inertia, period);
    let count = d.count();
    let mut rows = Vec::new();
    for f in sweep(0.1, 20.0, 16) {
        let mut axis = Axis::new(inertia, d);
        let mut dvl = DigitalVelocityLoop::new(period, kv, 0.85);
        let bias = 3.0 * speed;
        let (dt, duration) = (1e-4, whole_periods(f, 4.0, 10.0, 2.0));
        let every = (period / dt).round() as usize;
        let w = std::f64::consts::TAU * f;
        let mut current = 0.0;
        let mut c = Correlator::new(f);
        for k in 0..(duration / dt).round() as usize {
            let t = k as f64 * dt;
            if k % every == 0 {
                let measured =
                    if count > 0.0 { (axis.theta / count).floor() * count } else { axis.theta };
                current = dvl.update(measured, bias + speed * (w * t).sin());
            }
            axis.step(dt, d.current(current, axis.omega), 0.0);
            if t >= duration / 2.0 {
                c.add(t + dt, axis.omega - bias);
            }
        }
        let (db, phase) = c.result(speed);
        rows.push(vec![f, db, phase]);
    }
    let corner = corner(&rows, -3.0);
    let lag = rows.windows(2).find(|w| w[0][0] <= 0.668 && w[1][0] > 0.668).map_or(f64::NAN, |w| {
        -(w[0][2] + (w[1][2] - w[0][2]) * (0.668 - w[0][0]) / (w[1][0] - w[0][0]))
    });
    Ok(Series {
        title: format!(
            "joint {} digital axis-velocity loop (50 Hz), frequency response ({speed} radm/s sine on a {} radm/s bias)",
            j + 1,
            3.0 * speed
        ),
        x: "f_Hz",
        columns: vec!["gain_dB", "phase_deg"],
        rows,
        summary: vec![
            ("minus_3dB", corner, "Hz"),
            ("phase_lag_at_0.67_Hz", lag, "deg"),
            // The loop's parameters, so its linear model can be written down beside it.
            ("kv", kv, "A per radm/s"),
            ("inertia", inertia, "kg·m² (motor side)"),
            ("viscous", d.friction.b_pos, "N·m·s/radm"),
            ("km", d.km, "N·m/A"),
        ],
    })
}

/// Joint 6's simulated digital velocity loop at the nominal pose: its −3 dB frequency (Hz)
/// and its phase lag at the standard motion's 0.67 Hz (degrees).
pub(crate) fn dvl_simulated(robot: &Robot) -> Result<(f64, f64), Error> {
    let s = digital_velocity_frequency(robot, 5, &crate::plant::QN, 5.0)?;
    Ok((s.summary[0].1, s.summary[1].1))
}

fn digital_velocity_step(
    robot: &Robot,
    j: usize,
    q0: &[f64],
    speed: f64,
    duration: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    let inertia = motor_inertia(robot, j, q0)?;
    let period = 0.02;
    // Kv from the book's closed-loop real pole (eq. 7.41, K = 0.4833 puts it at 0.384),
    // mapped to this motor: the ZOH-discretised Km/(s(Js + B)) times the 3-point
    // estimator's 3/(2T) (the book's 6.02e-4 scale is for its own units).
    let kv = crate::plant::dvl_gain(&d, inertia, period);
    let mut axis = Axis::new(inertia, d);
    let mut dvl = DigitalVelocityLoop::new(period, kv, 0.85);
    let dt = 1e-4;
    let count = d.count();
    let mut current = 0.0;
    let mut rows = Vec::new();
    let steps = (duration / dt).round() as usize;
    let every = (period / dt).round() as usize;
    for s in 0..steps {
        if s % every == 0 {
            let measured =
                if count > 0.0 { (axis.theta / count).floor() * count } else { axis.theta };
            current = d.current(dvl.update(measured, speed), axis.omega);
        }
        axis.step(dt, current, 0.0);
        if s % 10 == 9 {
            rows.push(vec![(s + 1) as f64 * dt, speed, axis.omega, current]);
        }
    }
    let tail: Vec<f64> = rows.iter().filter(|r| r[0] > 0.75 * duration).map(|r| r[2]).collect();
    let mean = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    let peak = rows.iter().map(|r| r[2]).fold(f64::NEG_INFINITY, f64::max);
    Ok(Series {
        title: format!(
            "joint {} digital axis-velocity loop (50 Hz, 3-point estimator, PI Kv (z-0.85)/(z-1)), {speed} radm/s step",
            j + 1
        ),
        x: "t_s",
        columns: vec!["demand_radm_s", "motor_speed_radm_s", "current_A"],
        rows,
        summary: vec![
            ("kv", kv, "A per radm/s"),
            ("mean_final_speed", mean, "radm/s"),
            ("overshoot", (peak - speed) / speed * 100.0, "%"),
        ],
    })
}

/// Joint `j` under the Unimate position loop (with on-station integral) from `from` to `to`
/// (link rad): a step when `move_time` is 0, else a quintic of that duration; setpoints every
/// 16 servo periods (14.8 ms), the motor with the link's inertia at `q0`.
fn unimate(
    (robot, j, q0, vl): (&Robot, usize, &[f64], VelocityLoop),
    from: f64,
    to: f64,
    move_time: f64,
    duration: f64,
) -> Result<Series, Error> {
    let d = drive(robot, j)?;
    if d.encoder <= 0.0 {
        return Err(Error::msg(format!("joint {} has no encoder in the model", j + 1)));
    }
    let g = d.gear;
    let mut rows = Vec::new();
    let result = crate::plant::unimate_move(
        (&d, vl),
        motor_inertia(robot, j, q0)?,
        (from, to, move_time),
        (duration, true),
        &mut |t, demand, axis, pl| {
            rows.push(vec![
                t,
                demand,
                axis.theta / g,
                axis.omega / g,
                pl.dac(),
                pl.velocity_demand(),
            ]);
        },
    );
    let (peak, final_error) = (result.peak_speed, result.final_error);
    Ok(Series {
        title: format!(
            "joint {} under the Unimate position loop (924 µs, setpoints every 14.8 ms, on-station integral), {} to {} rad",
            j + 1,
            crate::format::num(from),
            crate::format::num(to)
        ),
        x: "t_s",
        columns: vec!["q_demand_rad", "q_rad", "qd_rad_s", "v_dac_V", "velocity_demand_V"],
        rows,
        summary: vec![
            ("peak_speed", peak, "rad/s"),
            ("final_error", final_error, "encoder counts"),
        ],
    })
}

/// What a hybrid run did.
pub(crate) struct HybridRun {
    /// Time, s; joint-1 demand and angle, rad; velocity, rad/s; centroid, pixel (NaN when
    /// not reported); torque, N·m.
    pub rows: Vec<Vec<f64>>,
    /// When control passed to vision, s.
    pub switched_at: f64,
    /// When the target first came into view, s.
    pub seen_at: f64,
    /// From when the centroid stays within a pixel of the goal, s.
    pub settled_at: f64,
    /// The radius of camera rotation, m.
    pub radius: f64,
    /// The target's lateral offset from the swing's end, m.
    pub target: f64,
    /// The visual gains iKp (rad/s per pixel), iKv (rad/s per pixel/s), iKi (rad/s per
    /// pixel·s).
    pub gains: (f64, f64, f64),
    /// The linear design's spectral radius.
    pub spectral_radius: f64,
}

/// The §8.1.6 experiment: joint 1 swings from 0.5 rad to 0 in 0.5 s under computed torque
/// at the nominal pose; the target sits `target` m (laterally, at the camera's radius) from
/// where the swing ends — by default where the book's arm came to rest, θ1 = −0.0884 rad
/// (the book also says "approximately 20 mm", which at this pose's radius would be
/// −0.033 rad: the two printed numbers disagree). Klens = 0.766 mm/pixel; the visual PD gains (set "empirically" in
/// the book) are those of [`hybrid_gains`].
pub(crate) fn hybrid_run(
    robot: &Robot,
    target: Option<f64>,
    duration: f64,
) -> Result<HybridRun, Error> {
    use symdyn_runtime::{Camera, Dynamics, Hybrid};
    let q0 = crate::plant::QN;
    let mut friction = [(1.0, Friction::NONE); 6];
    let mut limit = [0.0; 6];
    let mut resolution = [0.0; 6];
    for i in 0..6 {
        let d = drive(robot, i)?;
        friction[i] = (d.gear, d.friction);
        limit[i] = d.km * d.imax * d.gear.abs();
        resolution[i] = d.count() / d.gear.abs();
    }
    let start = 0.5;
    let trajectory: [Quintic; 6] = core::array::from_fn(|i| Quintic {
        start: q0[i] + if i == 0 { start } else { 0.0 },
        end: q0[i],
        duration: 0.5,
    });
    let t = Puma.fkine(&q0);
    let radius = t[0][3].hypot(t[1][3]);
    let target = target.unwrap_or(-0.0884 * radius);
    let klens = 1.0 / 0.766e-3; // pixel per metre
    let field = 0.02;
    let gains = hybrid_gains(radius * klens, field, 30.0);
    let spectral_radius = hybrid_spectral_radius(radius * klens, field, 30.0, gains);
    let mut start_q = q0;
    start_q[0] += start;
    let mut arm: Arm<6, Puma> = Arm::new(Puma, start_q, friction);
    let ct = ComputedTorque::new(trajectory, friction, resolution, limit);
    let camera = Camera { klens, ..Camera::BOOK };
    let mut hy = Hybrid::new(ct, 0, (camera, radius, target), (gains.0, gains.1));
    hy.ki = gains.2;
    let mut tau = [0.0; 6];
    let mut rows = Vec::new();
    let mut seen_at = f64::NAN;
    let mut k = 0;
    let report = symdyn_runtime::run(
        &mut arm,
        &mut [&mut hy],
        &mut tau,
        2e-4,
        duration,
        &mut |t, plant, input| {
            k += 1;
            if k % 5 == 0 {
                let (qd, _, _) = trajectory[0].at(t);
                rows.push(vec![t, qd, plant.state.q[0], plant.state.qd[0], f64::NAN, input[0]]);
            }
        },
    );
    if report.fault {
        return Err(Error::msg(
            "the simulation met a non-positive-definite M or a non-finite value",
        ));
    }
    // The centroid the vision system would report each field, from the logged angle (the
    // controller's own view is one field older).
    for r in rows.iter_mut() {
        let at_field = ((r[0] / field).round() * field - r[0]).abs() < 1e-9;
        if at_field {
            r[4] = camera.measure(target - radius * r[2], 0.0).map_or(f64::NAN, |m| m.0);
            if seen_at.is_nan() && r[4].is_finite() {
                seen_at = r[0];
            }
        }
    }
    let fields: Vec<&Vec<f64>> = rows.iter().filter(|r| r[4].is_finite()).collect();
    let settled_at = fields
        .iter()
        .rposition(|r| r[4].abs() > 1.0)
        .map_or(seen_at, |i| fields.get(i + 1).map_or(f64::NAN, |r| r[0]));
    Ok(HybridRun {
        switched_at: hy.switched_at().unwrap_or(f64::NAN),
        seen_at,
        settled_at,
        radius,
        target,
        gains,
        spectral_radius,
        rows,
    })
}

/// The visual gains `(iKp, iKv, iKi)` of eq. 8.38 plus the integral the book found
/// "helpful in the longer term in bringing the robot to the destination" against friction,
/// chosen to make the linear loop's slowest pole as fast as it can be (least spectral
/// radius, by a refined grid search). The loop, per field `T`: the centroid `x = −G θ`
/// (`G` pixel/rad) reported one field late; `v = iKp x + iKv (x − x₋₁)/T + iKi T Σ x`; the
/// computed-torque velocity loop a first-order lag of rate `a` (its Kv = 30/s) before the
/// integrator, zero-order-hold discretised: `θ/v = (b1 z + b0)/((z − 1)(z − p))`,
/// `p = e^(−aT)`. Characteristic polynomial, with `g1 = G·iKp`, `g2 = G·iKv/T`,
/// `g3 = G·iKi·T`: `z²(z − 1)²(z − p) + (b1 z + b0)(g1 z(z − 1) + g2 (z − 1)² + g3 z²)`.
pub(crate) fn hybrid_gains(g: f64, t: f64, a: f64) -> (f64, f64, f64) {
    let radius = |k: [f64; 3]| hybrid_radius(t, a, k);
    let (mut best, mut k) = (f64::INFINITY, [0.0; 3]);
    let (mut lo, mut hi) = ([0.0; 3], [2.0 / t, 2.0 / t, 0.4 / t]);
    for _ in 0..6 {
        for i in 0..=12 {
            for j in 0..=12 {
                for l in 0..=12 {
                    let x = [
                        lo[0] + (hi[0] - lo[0]) * i as f64 / 12.0,
                        lo[1] + (hi[1] - lo[1]) * j as f64 / 12.0,
                        lo[2] + (hi[2] - lo[2]) * l as f64 / 12.0,
                    ];
                    let r = radius(x);
                    if r < best {
                        (best, k) = (r, x);
                    }
                }
            }
        }
        for i in 0..3 {
            let w = (hi[i] - lo[i]) / 5.0;
            (lo[i], hi[i]) = ((k[i] - w).max(0.0), k[i] + w);
        }
    }
    (k[0] / g, k[1] * t / g, k[2] / (g * t))
}

/// The spectral radius of the [`hybrid_gains`] loop model for gains `(iKp, iKv, iKi)`.
pub(crate) fn hybrid_spectral_radius(g: f64, t: f64, a: f64, k: (f64, f64, f64)) -> f64 {
    hybrid_radius(t, a, [k.0 * g, k.1 * g / t, k.2 * g * t])
}

fn hybrid_radius(t: f64, a: f64, k: [f64; 3]) -> f64 {
    let p = (-a * t).exp();
    let (b1, b0) = (t - (1.0 - p) / a, (1.0 - p) / a - p * t);
    // Controller numerator, highest power first: z², z, 1.
    let c = [k[0] + k[1] + k[2], -k[0] - 2.0 * k[1], k[1]];
    // z²(z − 1)²(z − p) = z⁵ − (2 + p) z⁴ + (1 + 2p) z³ − p z².
    let mut ch = [1.0, -(2.0 + p), 1.0 + 2.0 * p, -p, 0.0, 0.0];
    for (i, ci) in c.iter().enumerate() {
        ch[2 + i] += b1 * ci;
        ch[3 + i] += b0 * ci;
    }
    let mut out = [symdyn_runtime::Complex::default(); 15];
    let n = symdyn_runtime::roots(&ch, &mut out);
    out[..n].iter().map(|z| z.abs()).fold(0.0, f64::max)
}

fn hybrid(robot: &Robot, target: Option<f64>, duration: f64) -> Result<Series, Error> {
    let run = hybrid_run(robot, target, duration)?;
    Ok(Series {
        title: format!(
            "joint 1 hybrid visual control (§8.1.6): 0.5 rad to 0 quintic in 0.5 s under computed torque, then θ̇d = iKp iX + iKv iẊ̂ + iKi ∫iX every 20 ms (gains for the least spectral radius); target {} mm past the swing's end, r = {} m, Klens 0.766 mm/pixel",
            crate::format::num(run.target * 1e3),
            crate::format::num(run.radius)
        ),
        x: "t_s",
        columns: vec!["q_demand_rad", "q_rad", "qd_rad_s", "centroid_px", "torque_Nm"],
        summary: vec![
            ("seen_at", run.seen_at, "s"),
            ("switched_at", run.switched_at, "s"),
            ("settled_within_1px_at", run.settled_at, "s"),
            ("final_angle", run.rows.last().map_or(f64::NAN, |r| r[2]), "rad"),
            ("iKp", run.gains.0, "rad/s per pixel"),
            ("iKv", run.gains.1, "rad/s per pixel/s"),
            ("iKi", run.gains.2, "rad/s per pixel·s"),
            ("design_spectral_radius", run.spectral_radius, ""),
        ],
        rows: run.rows,
    })
}

fn swing(robot: &Robot, j: usize, degrees: f64, duration: f64) -> Result<Series, Error> {
    let q0 = crate::plant::QN;
    let mut friction = [(1.0, Friction::NONE); 6];
    let mut limit = [0.0; 6];
    let mut resolution = [0.0; 6];
    for i in 0..6 {
        let d = drive(robot, i)?;
        friction[i] = (d.gear, d.friction);
        limit[i] = d.km * d.imax * d.gear.abs();
        resolution[i] = d.count() / d.gear.abs();
    }
    let trajectory: [Quintic; 6] = core::array::from_fn(|i| Quintic {
        start: q0[i],
        end: q0[i] + if i == j { degrees.to_radians() } else { 0.0 },
        duration: 0.5,
    });
    let mut arm: Arm<6, Puma> = Arm::new(Puma, q0, friction);
    let mut ct = ComputedTorque::new(trajectory, friction, resolution, limit);
    let mut tau = [0.0; 6];
    let mut rows = Vec::new();
    let mut k = 0;
    let report = symdyn_runtime::run(
        &mut arm,
        &mut [&mut ct],
        &mut tau,
        2e-4,
        duration,
        &mut |t, plant, input| {
            k += 1;
            if k % 5 == 0 {
                let (qd, vd, _) = trajectory[j].at(t);
                rows.push(vec![
                    t,
                    qd,
                    plant.state.q[j],
                    vd,
                    plant.state.qd[j],
                    plant.state.q[j] - qd,
                    input[j],
                ]);
            }
        },
    );
    if report.fault {
        return Err(Error::msg(
            "the simulation met a non-positive-definite M or a non-finite value",
        ));
    }
    let worst = rows.iter().map(|r| r[5].abs()).fold(0.0, f64::max);
    let last = rows.last().map_or(f64::NAN, |r| r[5]);
    let peak_v = rows.iter().map(|r| r[4].abs()).fold(0.0, f64::max);
    Ok(Series {
        title: format!(
            "joint {} {degrees}° quintic swing in 0.5 s under computed torque (2 ms, Kp 2e3, Kv 30, λ 0.85, 80 % friction)",
            j + 1
        ),
        x: "t_s",
        columns: vec![
            "q_demand_rad",
            "q_rad",
            "qd_demand_rad_s",
            "qd_rad_s",
            "error_rad",
            "torque_Nm",
        ],
        rows,
        summary: vec![
            ("peak_error", worst, "rad"),
            ("final_error", last, "rad"),
            ("peak_speed", peak_v, "rad/s"),
        ],
    })
}

/// The series as a book-style figure: columns grouped into panels by their unit (the
/// suffix after the quantity's name), demands dotted, responses solid.
fn plot(file: &std::path::Path, s: &Series) -> Result<(), Error> {
    use crate::figure::{Curve, Panel, Style};
    // (quantity, unit): "qd_rad_s" is the quantity "qd" in rad/s.
    let split = |c: &str| {
        ["_rad_s", "_radm_s", "_rad", "_Nm", "_A", "_V", "_px", "_dB", "_deg", "_counts"]
            .iter()
            .find(|u| c.ends_with(*u))
            .map_or((c.replace('_', " "), c.to_string()), |u| {
                (c[..c.len() - u.len()].replace('_', " "), u[1..].replace('_', "/"))
            })
    };
    let mut panels: Vec<Panel> = Vec::new();
    for (i, c) in s.columns.iter().enumerate() {
        let (quantity, u) = split(c);
        let curve = Curve {
            label: quantity,
            style: if c.contains("demand") { Style::Dotted } else { Style::Solid },
            points: joined_if_sampled(s.rows.iter().map(|r| (r[0], r[i + 1])).collect()),
        };
        match panels.last_mut() {
            Some(p) if p.y_label == u => p.curves.push(curve),
            _ => panels.push(Panel { y_label: u, curves: vec![curve], log_x: s.x == "f_Hz" }),
        }
    }
    let x_label = if s.x == "f_Hz" { "Frequency (Hz)" } else { "Time (s)" };
    crate::figure::write(file, &panels, x_label, &s.title)
}

/// `points` as a curve draws them: a series with values at few rows is sampled data (the
/// centroid, once a field, in 2 ms rows), so its samples are joined instead of left as
/// isolated points between NaN gaps; a series with values at most rows keeps its gaps.
fn joined_if_sampled(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if points.iter().filter(|p| p.1.is_finite()).count() * 5 < points.len() {
        points.retain(|p| p.1.is_finite());
    }
    points
}

#[cfg(test)]
mod tests {
    #[test]
    fn sampled_series_are_joined_and_gaps_in_dense_ones_kept() {
        let sampled: Vec<(f64, f64)> =
            (0..100).map(|k| (k as f64, if k % 10 == 0 { 1.0 } else { f64::NAN })).collect();
        assert_eq!(super::joined_if_sampled(sampled).len(), 10);
        let dense: Vec<(f64, f64)> =
            (0..100).map(|k| (k as f64, if k == 50 { f64::NAN } else { 1.0 })).collect();
        assert_eq!(super::joined_if_sampled(dense).len(), 100);
    }

    #[test]
    fn the_corner_is_interpolated_between_sweep_points() {
        // A first-order lag with its −3.01 dB point at 7 Hz, swept coarsely (16 points
        // over 0.1–20 Hz, about 40 % apart).
        let fc = 7.0;
        let rows: Vec<Vec<f64>> = super::sweep(0.1, 20.0, 16)
            .map(|f| vec![f, -10.0 * (1.0 + (f / fc).powi(2)).log10()])
            .collect();
        let got = super::corner(&rows, -10.0 * 2f64.log10());
        assert!((got / fc - 1.0).abs() < 0.03, "{got} Hz");
        assert!(super::corner(&rows, -100.0).is_nan());
        // Whole periods: 12 of them at 0.5 Hz, and a multiple of 3 past 12 at 30 Hz.
        assert_eq!(super::whole_periods(0.5, 1.0, 12.0, 3.0), 24.0);
        let n = super::whole_periods(30.0, 1.0, 12.0, 3.0) * 30.0;
        assert!((n - 30.0).abs() < 1e-9, "{n}");
    }

    #[test]
    fn the_correlator_reads_gain_and_phase_of_a_sinusoid() {
        let (f, gain, phase) = (3.0, 0.25, -40f64);
        let mut c = super::Correlator::new(f);
        let w = std::f64::consts::TAU * f;
        for k in 0..10_000 {
            let t = k as f64 * (2.0 / f) / 10_000.0; // two whole periods
            c.add(t, 2.0 * gain * (w * t + phase.to_radians()).sin() + 0.7);
        }
        let (db, ph) = c.result(2.0);
        assert!((db - 20.0 * gain.log10()).abs() < 1e-3, "{db}");
        assert!((ph - phase).abs() < 0.05, "{ph}");
    }

    /// The visual loop of [`super::hybrid_gains`] simulated directly: the first-order
    /// velocity lag and the integrator integrated finely between 20 ms controller samples,
    /// the centroid reported a field late. The error must decay at the design's spectral
    /// radius, which must be well inside the unit circle.
    #[test]
    fn the_hybrid_gains_make_the_linear_loop_decay_at_their_spectral_radius() {
        let (g, t, a) = (1000.0, 0.02, 30.0);
        let (kp, kv, ki) = super::hybrid_gains(g, t, a);
        assert!(kp > 0.0 && kv > 0.0 && ki > 0.0);
        let (mut theta, mut vel) = (-0.1, 0.0); // x = −G θ = 100 px
        let (mut exposed, mut previous, mut integral) = (None, None, 0.0);
        let mut demand = 0.0;
        let mut peaks = Vec::new();
        for field in 0..120 {
            let x: f64 = -g * theta;
            let r: Option<f64> = exposed;
            exposed = Some(x);
            if let Some(xr) = r {
                integral += xr * t;
                let rate = previous.map_or(0.0, |p: f64| (xr - p) / t);
                demand = kp * xr + kv * rate + ki * integral;
                previous = Some(xr);
            }
            for _ in 0..2000 {
                let h = t / 2000.0;
                vel += h * a * (demand - vel);
                theta += h * vel;
            }
            if field % 20 == 19 {
                peaks.push(x.abs().max(1e-300));
            }
        }
        // Over 20 fields the error shrinks by about ρ²⁰ (ρ ≈ 0.7: 1e-3), a slower decay
        // would mean the design's polynomial is not this loop's.
        let rho = super::hybrid_spectral_radius(g, t, a, (kp, kv, ki));
        assert!(rho < 0.75, "{rho}");
        let measured = (peaks[4] / peaks[2]).powf(1.0 / 40.0);
        assert!(
            (measured - rho).abs() < 0.03,
            "decay {measured} per field vs ρ = {rho}: {peaks:?}"
        );
    }
}
