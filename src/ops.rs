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

fn op_json(c: OpCount) -> serde_json::Value {
    json!({"mul": c.mul, "add": c.add, "trig": c.trig})
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load()?;
    let general = SymbolicDynamics::new(&robot).map_err(|e| Error::msg(e.to_string()))?;
    let n = robot.dof() as i64;
    let regressor = symdyn_compiler::regressor::Regressor::new(&robot, false)
        .map_err(|e| Error::msg(e.to_string()))?;
    // What `symdyn build` emits: the customised recursion where it is cheaper.
    let dynamics = symdyn_compiler::regressor::group(&general, &regressor);
    let mut counts: Vec<(&str, OpCount)> =
        FUNCTIONS.iter().map(|f| (*f, dynamics.ops(f))).collect();
    // The identification family (rigid-body parts, without friction columns).
    let (y, with) = regressor.ops();
    counts.push(("regressor", y));
    counts.push(("torque_with", with));
    // The derivative family: DAGs, and the unrolled LDLᵀ on top (its divisions, one per
    // joint, are not in the counts).
    let mut family = dynamics.clone();
    let der = symdyn_compiler::Derivatives::new(&mut family, &robot);
    let flat =
        |m: &Vec<Vec<symdyn_compiler::ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let mut pair = flat(&der.torque_dq);
    pair.extend(flat(&der.torque_dqd));
    counts.push(("torque_derivatives", symdyn_compiler::count_ops(&family.arena, &pair)));
    counts.push((
        "coriolis_matrix",
        symdyn_compiler::count_ops(&family.arena, &flat(&der.coriolis_matrix)),
    ));
    let n_ = robot.dof();
    let upper: Vec<symdyn_compiler::ExprId> = (0..n_)
        .flat_map(|i| (i..n_).map(move |j| (i, j)))
        .map(|(i, j)| family.inertia[i][j])
        .chain(der.bias.iter().copied())
        .collect();
    let [factor, solve, inverse] = symdyn_compiler::linear_algebra_counts(n_);
    let plus = |c: OpCount, a: (usize, usize, usize), b: (usize, usize, usize)| OpCount {
        mul: c.mul + a.0 + b.0,
        add: c.add + a.1 + b.1,
        trig: c.trig,
    };
    counts.push((
        "forward_dynamics",
        plus(symdyn_compiler::count_ops(&family.arena, &upper), factor, solve),
    ));
    counts.push(("inverse_inertia", plus(dynamics.ops("inertia"), factor, inverse)));
    let start = std::time::Instant::now();
    // The expansion is combinatorial: a long chain may not fit. The counts of the factored
    // functions stand without it, so that is a note, not a failure.
    let terms: Result<Vec<usize>, String> =
        symdyn_compiler::expand(&general.arena, &general.torque, robot.dof())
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
        let functions: serde_json::Map<String, serde_json::Value> =
            counts.iter().map(|(f, c)| (f.to_string(), op_json(*c))).collect();
        let v = json!({
            "functions": functions,
            "terms": terms.as_ref().ok(),
            "reference": {
                "rne_general": {"mul": reference.0, "add": reference.1},
                "torque_general": op_json(general.ops("torque")),
                "gravity_general": op_json(general.ops("gravity")),
            },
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
    outln!(out, "{:<18} {:>8} {:>8} {:>8} {:>8}", "function", "mul", "add", "mul+add", "sin/cos");
    for (f, c) in &counts {
        outln!(out, "{:<18} {:>8} {:>8} {:>8} {:>8}", f, c.mul, c.add, c.mul + c.add, c.trig);
    }
    outln!(
        out,
        "{:<18} {:>8} {:>8} {:>8} {:>8}   (general RNE, Luh-Walker-Paul: 150n-48, 131n-48)",
        "ref. RNE",
        reference.0,
        reference.1,
        reference.0 + reference.1,
        ""
    );
    for f in ["torque", "gravity"] {
        let c = general.ops(f);
        outln!(
            out,
            "{:<18} {:>8} {:>8} {:>8} {:>8}   (this model's general recursion; the above folds in its base parameters)",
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
