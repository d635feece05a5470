//! `symdyn servo`: parses the flags, runs one of `symdyn_experiments::servo`'s experiments
//! ([`exp::run`] of a [`Request`]) and writes its series as CSV, SVG, JSON or a summary
//! table.

use std::io::Write;
use std::path::PathBuf;

use serde_json::json;
use symdyn_experiments::servo::{self as exp, Joints, Loop, Request, Response};

use crate::Error;
use crate::format::name;

/// `--joint`: a number, or `all`.
fn parse_joint(s: &str) -> Result<Joints, String> {
    match s {
        "all" => Ok(Joints::All),
        _ => s
            .parse()
            .map(Joints::One)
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
    /// URDF only: the link the model starts from (default: the root link).
    #[arg(long, requires = "model")]
    base: Option<String>,
    /// URDF only, repeatable (`--tip a --tip b`): keep only the joints that support these
    /// links, the others locked at zero; one --tip is a serial chain. Default: the whole
    /// tree below the base.
    #[arg(long = "tip", value_name = "LINK", requires = "model")]
    tips: Vec<String>,
    /// URDF only: accept inertias that break the triangle inequality of principal moments.
    #[arg(long, requires = "model")]
    allow_nonphysical: bool,
    /// The joint, 1-based; `all` moves every joint (--loop computed-torque only).
    #[arg(long, default_value = "6", value_parser = parse_joint)]
    joint: Joints,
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
    /// Operational space: the frame origin's target `x,y,z` in metres, world axes (default:
    /// where the frame is with every joint at computed torque's default target).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    to: Vec<f64>,
    /// Operational space: the frame whose origin moves, as the model file names it
    /// (default: the first tip frame, a DH table's `tool`).
    #[arg(long)]
    frame: Option<String>,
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
                tips: args.tips.clone(),
                allow_nonphysical: args.allow_nonphysical,
                floating: false,
            };
            symdyn_compiler::load(p, &selection)?
        }
        None => symdyn_experiments::puma()?,
    };
    if args.joint == Joints::All && args.servo != Loop::ComputedTorque {
        return Err(Error::msg(
            "--joint all moves every joint: use it with --loop computed-torque",
        ));
    }
    if args.model.is_some() && args.amplitude.is_some() && args.servo == Loop::ComputedTorque {
        return Err(Error::msg(
            "--amplitude swings the committed Puma from qn; with --model give the targets with --to (default: mid-range)",
        ));
    }
    if !args.servo.responses().contains(&args.response) {
        let (r, l) = (name(args.response), name(args.servo));
        return Err(Error::msg(format!("--response {r} is not available for --loop {l}")));
    }
    let request = Request {
        servo: args.servo,
        response: args.response,
        joint: args.joint,
        amplitude: args.amplitude,
        to: args.to.clone(),
        frame: args.frame.clone(),
        duration: args.duration,
        interpreted: args.model.is_some(),
    };
    let series = exp::run(&robot, &request)?;
    if let Some(file) = &args.csv {
        crate::write_file(file, &series.csv())?;
    }
    if let Some(file) = &args.plot {
        symdyn_experiments::figure::series(file, &series)?;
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
