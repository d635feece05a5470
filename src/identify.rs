//! `symdyn identify`: the base parameters estimated from measured joint data.

use std::io::{BufWriter, Write};
use std::path::PathBuf;

use serde_json::json;
use symdyn_compiler::identify::{self, DEFAULT_CUTOFF, IdentificationReport};
use symdyn_compiler::regressor::Regressor;

use crate::Error;

/// The long help: the data file, the estimate, the JSON keys.
const HELP: &str = "\
The data file is CSV with a header row naming its columns: q1..qN and tau1..tauN required;
qd1..qdN, qdd1..qddN and t optional; any order; other columns ignored. Missing qd/qdd are
derived from q (t is then required, uniformly spaced): a zero-phase 4th-order Butterworth
low-pass at --cutoff run forward and backward, then central differences; the first and
last ceil(2 rate / cutoff) samples are then left out.

Estimation: weighted least squares on the stacked base regressor, each joint's weight
1/sigma_j from an ordinary least-squares pass, re-estimated from the weighted residuals
until it settles; std from the covariance (Y^T S^-1 Y)^-1, S = diag(sigma_j^2). The
condition number is the 2-norm one of the weighted regressor, columns scaled to unit norm.

--json prints {\"parameters\": [{\"name\", \"estimate\", \"std\", \"model\"}], \"condition\",
\"residual_rms\" (per joint), \"sigma\" (per joint), \"samples\" (used), \"trimmed\" (left out
at each end), \"derived\": {\"qd\", \"qdd\"}, \"cutoff\" (null when nothing is derived),
\"friction\"}. --out writes {\"names\": [...], \"values\": [...]}, the order of torque_with.";

/// Arguments of `symdyn identify`.
#[derive(Debug, clap::Args)]
#[command(after_long_help = HELP)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// The measured samples (CSV with a header row).
    #[arg(long)]
    data: PathBuf,
    /// Identify friction too (viscous and Coulomb per motor; by direction when the model's is).
    #[arg(long)]
    friction: bool,
    /// Cut-off (Hz) of the low-pass applied before differentiating q.
    #[arg(long, default_value_t = DEFAULT_CUTOFF)]
    cutoff: f64,
    /// Write the estimates as {"names": [...], "values": [...]} (the order of torque_with).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON instead of the table.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load()?;
    let data = identify::read_data(&args.data, robot.dof())?;
    let samples = data.samples(args.cutoff)?;
    let reg = Regressor::new(&robot, args.friction)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let fit = identify::identify(&reg, &samples)
        .map_err(|e| Error::msg(format!("{}: {e}", args.data.display())))?;
    if let Some(out) = &args.out {
        let names: Vec<&str> = fit.parameters.iter().map(|p| p.name.as_str()).collect();
        let v = json!({"names": names, "values": fit.values()});
        std::fs::write(out, format!("{}\n", serde_json::to_string_pretty(&v).unwrap_or_default()))
            .map_err(|e| {
                Error::msg(format!("{}: cannot write the estimates: {e}", out.display()))
            })?;
    }

    let report = IdentificationReport {
        model: &robot.name,
        data: &args.data,
        samples: &samples,
        fit: &fit,
        friction: args.friction,
        out: args.out.as_deref(),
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
