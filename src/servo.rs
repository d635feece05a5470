//! `symdyn servo`: parses the flags, runs one of `symdyn_experiments::servo`'s experiments
//! and writes its series as CSV, SVG, JSON or a summary table.

use std::io::Write;
use std::path::PathBuf;

use serde_json::json;
use symdyn_experiments::Series;
use symdyn_experiments::servo::{
    self as exp, CurrentStepSetup, DigitalFrequencySetup, DigitalStepSetup, HybridSetup, Joints,
    MAX_DURATION, MIN_DURATION, PositionFrequencySetup, UnimateMoveSetup, VelocityFrequencySetup,
    VelocityStepSetup,
};

use crate::Error;
use crate::format::name;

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

/// `--joint`: one joint, or every joint (computed torque).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum JointArg {
    One(usize),
    All,
}

fn parse_joint(s: &str) -> Result<JointArg, String> {
    match s {
        "all" => Ok(JointArg::All),
        _ => s
            .parse()
            .map(JointArg::One)
            .map_err(|_| format!("expected a joint number or `all`, found {s:?}")),
    }
}

/// Arguments of `symdyn servo`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The robot (default: the Puma 560 of robots/puma560.yaml, compiled in). The analog
    /// velocity loop has the Puma joint 6's measured gains on every joint, except that a
    /// Puma model's joint 1 (name `puma560…`) is trimmed to its Table 2.20 speed.
    #[arg(long)]
    model: Option<PathBuf>,
    /// URDF only: the link the chain starts from (default: the root link).
    #[arg(long, requires = "model")]
    base: Option<String>,
    /// URDF only: the link the chain ends at (default: the deepest leaf).
    #[arg(long, requires = "model")]
    tip: Option<String>,
    /// URDF only: accept inertias that break the triangle inequality of principal moments.
    #[arg(long, requires = "model")]
    allow_nonphysical: bool,
    /// The joint, 1-based; `all` moves every joint (--loop computed-torque only).
    #[arg(long, default_value = "6", value_parser = parse_joint)]
    joint: JointArg,
    /// The loop.
    #[arg(long = "loop", value_enum, default_value_t = Loop::Velocity)]
    servo: Loop,
    /// The excitation.
    #[arg(long, value_enum, default_value_t = Response::Step)]
    response: Response,
    /// Demand amplitude: volts for the velocity loop, motor rad/s for the digital velocity
    /// loop, degrees of swing for computed torque (every moving joint from qn), and for the
    /// hybrid loop the target's offset from the swing's end in mm (default: where the
    /// book's arm came to rest).
    #[arg(long)]
    amplitude: Option<f64>,
    /// Computed torque: targets, comma-separated, absolute, in degrees (metres for a
    /// prismatic joint): one per joint, or one with a single --joint. Without it the Puma
    /// swings by --amplitude from qn, and a --model's joints go to the middle of their
    /// `limits.q` (halfway to the upper limit for a joint that starts there).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    to: Vec<f64>,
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

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = match &args.model {
        Some(p) => {
            let selection = symdyn_compiler::ChainSelection {
                base: args.base.clone(),
                tip: args.tip.clone(),
                allow_nonphysical: args.allow_nonphysical,
            };
            symdyn_compiler::load(p, &selection)?
        }
        None => symdyn_experiments::puma()?,
    };
    let n = robot.dof();
    let joint = match args.joint {
        JointArg::One(j) if j == 0 || j > n => {
            return Err(Error::msg(format!("--joint: expected 1 to {n}, found {j}")));
        }
        JointArg::One(j) => j,
        JointArg::All if args.servo == Loop::ComputedTorque => 1,
        JointArg::All => {
            return Err(Error::msg(
                "--joint all moves every joint: use it with --loop computed-torque",
            ));
        }
    };
    check(args)?;
    let (amplitude, duration) = (args.amplitude, args.duration);
    let series = match (args.servo, args.response) {
        (Loop::Position, Response::Step) => {
            let to = amplitude.unwrap_or(1.0).to_radians();
            let s = UnimateMoveSetup {
                duration: duration.unwrap_or(1.0),
                ..UnimateMoveSetup::step(joint, to)
            };
            exp::position_move(&robot, &s)?
        }
        (Loop::Position, Response::Swing) => {
            let d = UnimateMoveSetup::default(); // Fig. 8.3 swings from 0.5 rad to 0
            let from = amplitude.map_or(d.from, f64::to_radians);
            let s = UnimateMoveSetup { joint, from, duration: duration.unwrap_or(d.duration), ..d };
            exp::position_move(&robot, &s)?
        }
        (Loop::Velocity, Response::Step) => {
            let d = VelocityStepSetup::default();
            let s = VelocityStepSetup {
                joint,
                volts: amplitude.unwrap_or(d.volts),
                duration: duration.unwrap_or(d.duration),
            };
            exp::velocity_step(&robot, &s)?
        }
        (Loop::Velocity, Response::Frequency) => {
            let volts = amplitude.unwrap_or(VelocityFrequencySetup::default().volts);
            exp::velocity_frequency(&robot, &VelocityFrequencySetup { joint, volts })?
        }
        (Loop::Current, Response::Step) => {
            let d = CurrentStepSetup::default();
            let s = CurrentStepSetup {
                joint,
                amps: amplitude.unwrap_or(d.amps),
                duration: duration.unwrap_or(d.duration),
            };
            exp::current_step(&robot, &s)?
        }
        (Loop::DigitalVelocity, Response::Frequency) => {
            let speed = amplitude.unwrap_or(DigitalFrequencySetup::default().speed);
            exp::digital_velocity_frequency(&robot, &DigitalFrequencySetup { joint, speed })?
        }
        (Loop::Position, Response::Frequency) => {
            let a = amplitude.map_or(PositionFrequencySetup::default().amplitude, f64::to_radians);
            exp::position_frequency(&robot, &PositionFrequencySetup { joint, amplitude: a })?
        }
        (Loop::DigitalVelocity, Response::Step) => {
            let d = DigitalStepSetup::default();
            let s = DigitalStepSetup {
                joint,
                speed: amplitude.unwrap_or(d.speed),
                duration: duration.unwrap_or(d.duration),
            };
            exp::digital_velocity_step(&robot, &s)?
        }
        (Loop::ComputedTorque, Response::Swing | Response::Step) => {
            let joints = match args.joint {
                JointArg::All => Joints::All,
                JointArg::One(j) => Joints::One(j),
            };
            if args.model.is_some() {
                // Any model: its interpreted dynamics, the plant and the controller's model.
                if amplitude.is_some() {
                    return Err(Error::msg(
                        "--amplitude swings the committed Puma from qn; with --model give the targets with --to (default: mid-range)",
                    ));
                }
                let to = targets(args, &robot, joint)?;
                exp::track(&robot, joints, to.as_deref(), duration)?.series
            } else {
                let to = targets(args, &robot, joint)?
                    .map(|t| {
                        <[f64; 6]>::try_from(t).map_err(|_| Error::msg("the Puma has 6 joints"))
                    })
                    .transpose()?;
                let degrees = amplitude.unwrap_or(30.0);
                exp::puma_swing(&robot, joints, (degrees, to), duration.unwrap_or(0.8))?.series
            }
        }
        (Loop::Hybrid, Response::Swing | Response::Step) => {
            if args.model.is_some() || joint != 1 {
                return Err(Error::msg(
                    "--loop hybrid is joint 1 of the committed generated Puma 560 (§8.1.6); use --joint 1 and leave out --model",
                ));
            }
            let d = HybridSetup::default();
            let s = HybridSetup {
                target: amplitude.map(|mm| mm * 1e-3),
                duration: duration.unwrap_or(d.duration),
            };
            exp::hybrid(&robot, &s)?.series()
        }
        (l, r) => {
            return Err(Error::msg(format!(
                "--response {} is not available for --loop {}",
                name(r),
                name(l)
            )));
        }
    };
    write(args, &series)
}

/// `--to` as every joint's target (rad, or m for a prismatic joint); the joints it does not
/// name keep their start ([`symdyn_experiments::nominal_pose`]: qn on the Puma).
fn targets(
    args: &Args,
    robot: &symdyn_compiler::Robot,
    joint: usize,
) -> Result<Option<Vec<f64>>, Error> {
    if args.to.is_empty() {
        return Ok(None);
    }
    if args.model.is_none() && args.amplitude.is_some() {
        return Err(Error::msg(
            "--to sets the targets, --amplitude a swing from qn: give one of them",
        ));
    }
    if args.to.iter().any(|d| !(d.is_finite() && d.abs() <= 720.0)) {
        return Err(Error::msg("--to: expected finite angles of at most 720° (or metres) in size"));
    }
    let joints = robot.independent();
    let si = |i: usize, v: f64| match joints[i].kind {
        symdyn_compiler::JointKind::Revolute => v.to_radians(),
        symdyn_compiler::JointKind::Prismatic => v,
    };
    let n = joints.len();
    let mut to = symdyn_experiments::nominal_pose(robot);
    match (args.joint, args.to.len()) {
        (JointArg::One(_), 1) => to[joint - 1] = si(joint - 1, args.to[0]),
        (_, k) if k == n => to = (0..n).map(|i| si(i, args.to[i])).collect(),
        (_, k) => {
            return Err(Error::msg(format!(
                "--to: expected {n} comma-separated targets (or one with --joint J), found {k}"
            )));
        }
    }
    Ok(Some(to))
}

/// The numeric arguments' ranges.
fn check(args: &Args) -> Result<(), Error> {
    if !args.to.is_empty() && args.servo != Loop::ComputedTorque {
        return Err(Error::msg(
            "--to sets computed torque's targets: use it with --loop computed-torque",
        ));
    }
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
            let kind = if positive {
                "positive "
            } else if zero_ok {
                ""
            } else {
                "non-zero "
            };
            return Err(Error::msg(format!(
                "--amplitude: expected a finite, {kind}value of at most 1000 in size, found {a}"
            )));
        }
    }
    Ok(())
}

/// The series to `--csv`, `--plot` and standard output.
fn write(args: &Args, series: &Series) -> Result<(), Error> {
    if let Some(file) = &args.csv {
        crate::write_file(file, &series.csv())?;
    }
    if let Some(file) = &args.plot {
        symdyn_experiments::figure::series(file, series)?;
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        let summary: serde_json::Map<String, serde_json::Value> =
            series.summary.iter().map(|m| (m.name.clone(), json!(m.value))).collect();
        let columns: Vec<&str> =
            std::iter::once(series.x).chain(series.columns.iter().map(String::as_str)).collect();
        let v = json!({"title": series.title, "summary": summary, "columns": columns, "rows": series.rows});
        writeln!(out, "{v}")?;
    } else {
        writeln!(out, "{}", series.title)?;
        for m in &series.summary {
            writeln!(out, "  {:<24} {:>12} {}", m.name, crate::format::num(m.value), m.unit)?;
        }
    }
    out.flush()?;
    Ok(())
}
