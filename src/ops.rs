//! `symdyn ops`: operation counts of every generated function (book Table 2.23).

use serde_json::json;
use symdyn_compiler::{FUNCTIONS, OpCount, SymbolicDynamics};

use std::io::Write;

use crate::Error;

macro_rules! outln {
    ($out:expr) => { writeln!($out)? };
    ($out:expr, $($arg:tt)*) => { writeln!($out, $($arg)*)? };
}

/// Arguments of `symdyn ops`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load()?;
    let dynamics = SymbolicDynamics::new(&robot).map_err(|e| Error::msg(e.to_string()))?;
    let n = robot.dof() as i64;
    let mut counts: Vec<(&str, OpCount)> =
        FUNCTIONS.iter().map(|f| (*f, dynamics.ops(f))).collect();
    // The identification family (rigid-body parts, without friction columns).
    let regressor = symdyn_compiler::regressor::Regressor::new(&robot, false)
        .map_err(|e| Error::msg(e.to_string()))?;
    let (y, with) = regressor.ops();
    counts.push(("regressor", y));
    counts.push(("torque_with", with));
    let start = std::time::Instant::now();
    // The expansion is combinatorial: a long chain may not fit. The counts of the factored
    // functions stand without it, so that is a note, not a failure.
    let terms: Result<Vec<usize>, String> =
        symdyn_compiler::expand(&dynamics.arena, &dynamics.torque, robot.dof())
            .map(|e| e.iter().map(|p| p.len()).collect())
            .map_err(|e| e.to_string());
    let expand_seconds = start.elapsed().as_secs_f64();
    if let Err(e) = &terms {
        eprintln!("note: {}: no sum-of-products term counts: {e}", args.file.model.display());
    }
    let reference = (150 * n - 48, 131 * n - 48);
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        let functions: serde_json::Map<String, serde_json::Value> = counts
            .iter()
            .map(|(f, c)| (f.to_string(), json!({"mul": c.mul, "add": c.add, "trig": c.trig})))
            .collect();
        let v = json!({
            "functions": functions,
            "terms": terms.as_ref().ok(),
            "reference": {"rne_general": {"mul": reference.0, "add": reference.1}},
        });
        outln!(out, "{v}");
        out.flush()?;
        return Ok(());
    }
    outln!(
        out,
        "{}: {} joints, symbolic model built in {:.1} ms",
        robot.name,
        n,
        dynamics.build_seconds * 1e3
    );
    outln!(out);
    outln!(out, "{:<12} {:>8} {:>8} {:>8} {:>8}", "function", "mul", "add", "mul+add", "sin/cos");
    for (f, c) in &counts {
        outln!(out, "{:<12} {:>8} {:>8} {:>8} {:>8}", f, c.mul, c.add, c.mul + c.add, c.trig);
    }
    outln!(
        out,
        "{:<12} {:>8} {:>8} {:>8} {:>8}   (general RNE, Luh-Walker-Paul: 150n-48, 131n-48)",
        "ref. RNE",
        reference.0,
        reference.1,
        reference.0 + reference.1,
        ""
    );
    outln!(out);
    match &terms {
        Ok(terms) => outln!(
            out,
            "sum-of-products terms per joint: {} (expanded in {:.1} ms)",
            terms.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(", "),
            expand_seconds * 1e3
        ),
        Err(e) => outln!(out, "sum-of-products terms: not expanded ({e})"),
    }
    out.flush()?;
    Ok(())
}
