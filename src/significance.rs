//! `symdyn significance`: which torque terms matter (book Table 2.22), what culling the
//! rest costs (Table 2.24), and the spread of the coefficients (Fig. 2.32).

use std::io::Write;
use std::path::PathBuf;

use symdyn_compiler::{
    MissingLimits, Peaks, RankedTerm, Robot, SignificanceReport, SymbolicDynamics,
};

use crate::Error;

/// Arguments of `symdyn significance`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Random states for the Monte-Carlo error.
    #[arg(long, default_value_t = 10_000)]
    samples: usize,
    /// Seed of the random states (the same seed gives the same report).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Thresholds to report, comma-separated fractions (0.05 and 0.01 are always there).
    #[arg(long, value_delimiter = ',')]
    thresholds: Vec<f64>,
    /// How many of each joint's most significant terms to list.
    #[arg(long, default_value_t = 5)]
    top: usize,
    #[command(flatten)]
    culling: Culling,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Write the histogram of log10 |coefficient| (Fig. 2.32) as SVG.
    #[arg(long)]
    histogram: Option<PathBuf>,
}

/// The nominal state and the cull thresholds, shared with `symdyn build`.
#[derive(Debug, Clone, clap::Args)]
pub(crate) struct Culling {
    /// Nominal joint rates (instead of 80 % of the model's `limits.qd`), comma-separated.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    nominal_qd: Vec<f64>,
    /// Nominal joint accelerations (instead of 20 % of `limits.qdd`), comma-separated.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    nominal_qdd: Vec<f64>,
    /// Cull threshold for every joint (instead of the model's `cull.default`).
    #[arg(long)]
    cull: Option<f64>,
    /// Cull threshold of one joint, `J=F` with J 1-based; repeatable.
    #[arg(long, value_parser = parse_joint_threshold)]
    cull_joint: Vec<(usize, f64)>,
}

fn parse_joint_threshold(s: &str) -> Result<(usize, f64), String> {
    let (j, f) = s.split_once('=').ok_or_else(|| format!("expected J=F, found {s:?}"))?;
    let j: usize =
        j.trim().parse().map_err(|_| format!("expected a joint number before '=', found {j:?}"))?;
    let f: f64 =
        f.trim().parse().map_err(|_| format!("expected a fraction after '=', found {f:?}"))?;
    Ok((j, f))
}

impl Culling {
    /// The flags as given, for the generated crate's header.
    pub(crate) fn flags(&self) -> String {
        let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
        let mut s = String::new();
        if !self.nominal_qd.is_empty() {
            s += &format!(" --nominal-qd {}", list(&self.nominal_qd));
        }
        if !self.nominal_qdd.is_empty() {
            s += &format!(" --nominal-qdd {}", list(&self.nominal_qdd));
        }
        if let Some(c) = self.cull {
            s += &format!(" --cull {c}");
        }
        for (j, f) in &self.cull_joint {
            s += &format!(" --cull-joint {j}={f}");
        }
        s
    }

    /// The peaks: the nominal values if given, else the model's limits (`Ok(Err(_))`
    /// when it has none).
    pub(crate) fn peaks(&self, robot: &Robot) -> Result<Result<Peaks, MissingLimits>, Error> {
        Ok(match Peaks::nominal(robot, &self.nominal_qd, &self.nominal_qdd)? {
            Some(p) => Ok(p),
            None => Peaks::from_limits(robot),
        })
    }

    /// Each joint's threshold: command line, else the model's `cull`, else 5 %.
    pub(crate) fn thresholds(&self, robot: &Robot) -> Result<Vec<f64>, Error> {
        Ok(symdyn_compiler::thresholds(robot, self.cull, &self.cull_joint)?)
    }
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load()?;
    let n = robot.dof();
    let peaks = args.culling.peaks(&robot)?.map_err(|e| Error::msg(e.to_string()))?;
    let chosen = args.culling.thresholds(&robot)?;
    let thresholds = symdyn_compiler::report_thresholds(&args.thresholds, &chosen)?;

    let dynamics = SymbolicDynamics::new(&robot).map_err(|e| Error::msg(e.to_string()))?;
    let expansion = symdyn_compiler::expand(&dynamics.arena, &dynamics.torque, n)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let ranked: Vec<Vec<RankedTerm>> =
        expansion.iter().map(|p| symdyn_compiler::rank(&robot, p, &peaks)).collect();

    let bar = (args.samples >= 20_000).then(|| {
        let b = indicatif::ProgressBar::new(args.samples as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} states ({eta})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b.set_message("Monte-Carlo");
        b
    });
    let progress = |done: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let mc = symdyn_compiler::monte_carlo(
        &robot,
        &ranked,
        &peaks,
        &thresholds,
        args.samples,
        args.seed,
        &progress,
    );
    if let Some(b) = &bar {
        b.finish_and_clear();
    }

    if let Some(file) = &args.histogram {
        let title = format!("{}: log10 |coefficient| of the torque terms", robot.name);
        let coeffs: Vec<f64> = ranked.iter().flatten().map(|t| t.coeff).collect();
        symdyn_experiments::figure::histogram(file, &title, &coeffs)?;
    }
    let report = SignificanceReport {
        model: &robot.name,
        ranked: &ranked,
        monte_carlo: &mc,
        chosen: &chosen,
        top: args.top,
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        writeln!(out, "{}", report.json())?;
    } else {
        write!(out, "{report}")?;
    }
    out.flush()?;
    Ok(())
}
