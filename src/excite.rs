//! `symdyn excite`: an optimised Fourier excitation trajectory for identification.

use std::io::{BufWriter, Write};
use std::path::PathBuf;
use std::time::Instant;

use symdyn_compiler::identify::{self, ExcitationReport, Fourier, Options};
use symdyn_compiler::regressor::Regressor;

use crate::Error;

/// The long help: the trajectory, the condition number, the JSON keys.
const HELP: &str = "\
The trajectory is a Fourier series per joint,
  q_i(t) = q0_i + sum_l (a_il/(w l)) sin(w l t) - (b_il/(w l)) cos(w l t),  w = 2 pi / period,
starting at rest (qd = qdd = 0 at t = 0 and every period), within the model's limits less
the margin (where the model has none: +-pi rad, 2 rad/s, 5 rad/s^2; prismatic +-0.5 m,
0.5 m/s, 2 m/s^2), optimised (random starts, then a coordinate search; deterministic for a
seed) for the condition number of the base regressor stacked over the samples, with its
columns scaled to unit norm: the number printed, the unscaled one beside it.

--json prints {\"model\", \"joints\", \"parameters\" (base parameters), \"friction\",
\"harmonics\", \"period\", \"omega\", \"seed\", \"rate\", \"samples\", \"evaluations\",
\"condition\", \"condition_initial\" (the first random coefficients), \"condition_unscaled\",
\"condition_initial_unscaled\", \"coefficients\": [{\"joint\", \"name\", \"q0\", \"a\", \"b\"}],
\"limits\": [{\"q\", \"qd\", \"qdd\", \"defaulted\"}], \"peaks\": [{\"q\", \"qd\", \"qdd\"}],
\"out\"}; the condition numbers are at the samples of one period written to --out.";

/// Arguments of `symdyn excite`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = HELP)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Harmonics per joint (at least 2).
    #[arg(long, default_value_t = 5)]
    harmonics: usize,
    /// The period of the trajectory (s).
    #[arg(long, default_value_t = 10.0)]
    period: f64,
    /// Seed of the random starting coefficients (the result is the same for the same seed).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Samples per second written to --out.
    #[arg(long, visible_alias = "samples-per-second", default_value_t = 100.0)]
    rate: f64,
    /// Periods written to --out.
    #[arg(long, default_value_t = 1)]
    periods: usize,
    /// Condition-number evaluations the optimiser may spend.
    #[arg(long, default_value_t = 1500)]
    evaluations: usize,
    /// Safety margin on every limit (0.05: 95 % of each speed and acceleration limit, the
    /// central 95 % of each range).
    #[arg(long, default_value_t = 0.05)]
    margin: f64,
    /// Include the friction columns in the regressor that is conditioned.
    #[arg(long)]
    friction: bool,
    /// Write the samples as CSV: t,q1..qN,qd1..qdN,qdd1..qddN.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON instead of the summary.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let start = Instant::now();
    let robot = args.file.load()?;
    let count = identify::sample_count(args.rate, args.period, args.periods)?;
    let options = Options {
        harmonics: args.harmonics,
        period: args.period,
        seed: args.seed,
        margin: args.margin,
        evaluations: args.evaluations,
        ..Options::default()
    };
    options.check()?;
    let reg = Regressor::new(&robot, args.friction)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let envelopes = identify::envelopes(&robot);
    let joints = robot.independent();
    for (i, (e, j)) in envelopes.iter().zip(&joints).enumerate() {
        if let Some(used) = e.defaults_used(j.kind) {
            let what = format!("{:?}", j.kind).to_lowercase();
            eprintln!(
                "note: joint {} ({what}, {:?}): no such limit in the model; using {used}",
                i + 1,
                j.name
            );
        }
    }
    let e = identify::optimise(&reg, &envelopes, &options)?;
    let times = Fourier::times(args.rate, count);
    let states = e.trajectory.states(&times);
    let one = &states[..count / args.periods];
    let conditions = |f: &Fourier| identify::conditions(&reg, &f.states(&times[..one.len()]));
    let (condition, unscaled) = conditions(&e.trajectory);
    let (initial, initial_unscaled) = conditions(&e.initial);
    if let Some(out) = &args.out {
        std::fs::write(out, identify::csv(&times, &states, None)).map_err(|err| {
            Error::msg(format!("{}: cannot write the samples: {err}", out.display()))
        })?;
    }
    let peaks = e.trajectory.peaks((64 * args.harmonics).max(1024));
    let seconds = start.elapsed().as_secs_f64();

    let names: Vec<String> = joints.iter().map(|j| j.name.clone()).collect();
    let report = ExcitationReport {
        model: &robot.name,
        joints: &names,
        excitation: &e,
        parameters: reg.base.len(),
        friction: args.friction,
        seed: args.seed,
        rate: args.rate,
        samples: count,
        one_period: one.len(),
        conditions: [condition, initial, unscaled, initial_unscaled],
        peaks: &peaks,
        out: args.out.as_deref(),
        seconds,
    };
    let stdout = std::io::stdout();
    let mut o = BufWriter::new(stdout.lock());
    if args.json {
        writeln!(o, "{}", serde_json::to_string_pretty(&report.json()).unwrap_or_default())?;
    } else {
        write!(o, "{report}")?;
    }
    o.flush()?;
    Ok(())
}
