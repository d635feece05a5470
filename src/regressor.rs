//! `symdyn regressor`: the standard and base parameters of a model, and how they group.

use std::io::Write;

use serde_json::json;
use symdyn_compiler::regressor::{Grouping, Regressor, format_coefficient};

use crate::Error;

/// Arguments of `symdyn regressor`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Include the friction columns (viscous and Coulomb per motor; by direction when the
    /// model's friction is asymmetric).
    #[arg(long)]
    friction: bool,
    /// Print JSON: {"standard": [names], "base": [{"name", "expression", "value"}], "dof", "params"}.
    #[arg(long)]
    json: bool,
    /// Also evaluate the base regressor at the states of this JSON file (the format of
    /// `symdyn eval --states`): JSON key "at", one {"q", "qd", "qdd", "regressor"} per state.
    #[arg(long, value_name = "FILE")]
    states: Option<std::path::PathBuf>,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load_any()?;
    let start = std::time::Instant::now();
    let reg = Regressor::new(&robot, args.friction)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let seconds = start.elapsed().as_secs_f64();
    let (n, nq) = (reg.dof(), reg.nq());
    let mut at = Vec::new();
    if args.states.is_some() && !args.json {
        return Err(Error::msg("--states prints its regressors as JSON: add --json"));
    }
    if let Some(file) = &args.states {
        for (i, st) in symdyn_compiler::read_states(file)?.into_iter().enumerate() {
            let zeros = vec![0.0; n];
            let (qd, qdd) = (st.qd.unwrap_or_else(|| zeros.clone()), st.qdd.unwrap_or(zeros));
            for (what, v, len) in [("q", &st.q, nq), ("qd", &qd, n), ("qdd", &qdd, n)] {
                if v.len() != len {
                    return Err(Error::msg(format!(
                        "{}: state {}: expected {len} values of {what}, found {}",
                        file.display(),
                        i + 1,
                        v.len()
                    )));
                }
            }
            crate::model_file::unit_quaternion(&robot, &st.q, || {
                format!("{}: state {}", file.display(), i + 1)
            })?;
            let y = reg.matrix(&st.q, &qd, &qdd);
            let rows: Vec<Vec<f64>> = y.row_iter().map(|r| r.iter().copied().collect()).collect();
            at.push(json!({"q": st.q, "qd": qd, "qdd": qdd, "regressor": rows}));
        }
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        let base: Vec<_> = reg
            .base
            .iter()
            .map(|b| json!({"name": b.name, "expression": reg.expression(b), "value": b.value}))
            .collect();
        let v = json!({
            "standard": reg.standard.iter().map(|p| &p.name).collect::<Vec<_>>(),
            "base": base,
            "dof": reg.dof(),
            "params": reg.base.len(),
            "unidentifiable": reg.unidentifiable.iter().map(|&k| &reg.standard[k].name).collect::<Vec<_>>(),
            "grouping": match reg.grouping { Grouping::Symbolic => "symbolic", Grouping::Sampled => "sampled" },
        });
        let mut v = v;
        if args.states.is_some() {
            v["at"] = serde_json::Value::Array(at);
        }
        writeln!(out, "{v}")?;
        out.flush()?;
        return Ok(());
    }
    writeln!(
        out,
        "{}: {} joints{}, {} standard parameters, {} base parameters ({:.0} ms)",
        robot.name,
        robot.dof(),
        if robot.floating.is_some() { " and a floating base" } else { "" },
        reg.standard.len(),
        reg.base.len(),
        seconds * 1e3
    )?;
    writeln!(
        out,
        "standard: {}per link XX XY XZ YY YZ ZZ (about the frame origin) MX MY MZ (m·c) M, in the link's frame; per joint Ia{}",
        if robot.floating.is_some() { "the floating base's ten as link 0, " } else { "" },
        if args.friction { " and friction" } else { "" }
    )?;
    writeln!(
        out,
        "grouping: {}",
        match reg.grouping {
            Grouping::Symbolic => "exact, from the sum-of-products coefficients",
            Grouping::Sampled if robot.floating.is_some() =>
                "from the regressor sampled at random states (a floating base's rotation is no polynomial)",
            Grouping::Sampled =>
                "from the regressor sampled at random states (the model is too large to expand)",
        }
    )?;
    writeln!(out)?;
    writeln!(out, "{:<8} {:>16}  expression", "base", "value")?;
    for b in &reg.base {
        writeln!(out, "{:<8} {:>16}  {}", b.name, format_coefficient(b.value), reg.expression(b))?;
    }
    if !reg.unidentifiable.is_empty() {
        let names: Vec<&str> =
            reg.unidentifiable.iter().map(|&k| reg.standard[k].name.as_str()).collect();
        writeln!(out)?;
        writeln!(out, "no effect on the torque: {}", names.join(" "))?;
    }
    out.flush()?;
    Ok(())
}
