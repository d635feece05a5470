//! `symdyn ops`: operation counts of every generated function (book Table 2.23).

use serde_json::json;
use symdyn_compiler::{FunctionCounts, OpCount};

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

fn op_json(c: OpCount) -> serde_json::Value {
    json!({"mul": c.mul, "add": c.add, "trig": c.trig})
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load_any()?;
    let FunctionCounts { counts, general, terms, expand_seconds, build_seconds } =
        symdyn_compiler::function_counts(&robot).map_err(Error::msg)?;
    let n = robot.dof() as i64;
    if let Err(e) = &terms {
        eprintln!("note: {}: no sum-of-products term counts: {e}", args.file.model.display());
    }
    let reference = (150 * n - 48, 131 * n - 48);
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        let functions: serde_json::Map<String, serde_json::Value> =
            counts.iter().map(|(f, c)| (f.to_string(), op_json(*c))).collect();
        let v = json!({
            "functions": functions,
            "terms": terms.as_ref().ok(),
            "reference": {
                "rne_general": {"mul": reference.0, "add": reference.1},
                "torque_general": op_json(general[0].1),
                "gravity_general": op_json(general[1].1),
                "coriolis_general": op_json(general[2].1),
                "inertia_general": op_json(general[3].1),
            },
        });
        outln!(out, "{v}");
        out.flush()?;
        return Ok(());
    }
    let base = if robot.floating.is_some() { " and a floating base" } else { "" };
    outln!(
        out,
        "{}: {} joints{base}, every family compiled in {:.1} ms",
        robot.name,
        n,
        build_seconds * 1e3
    );
    outln!(out);
    outln!(out, "{:<23} {:>8} {:>8} {:>8} {:>8}", "function", "mul", "add", "mul+add", "sin/cos");
    for (f, c) in &counts {
        outln!(out, "{:<23} {:>8} {:>8} {:>8} {:>8}", f, c.mul, c.add, c.mul + c.add, c.trig);
    }
    outln!(
        out,
        "{:<23} {:>8} {:>8} {:>8} {:>8}   (general RNE, Luh-Walker-Paul: 150n-48, 131n-48)",
        "ref. RNE",
        reference.0,
        reference.1,
        reference.0 + reference.1,
        ""
    );
    let folded = "the above folds in its base parameters";
    for (f, c) in general {
        outln!(
            out,
            "{:<23} {:>8} {:>8} {:>8} {:>8}   (this model's general recursion; {folded})",
            format!("{f} (general)"),
            c.mul,
            c.add,
            c.mul + c.add,
            c.trig
        );
    }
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
