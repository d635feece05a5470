//! `symdyn reproduce`: the book's numbers next to what the models here compute, at run time
//! (`symdyn_experiments::reproduce`), as a table or JSON.

use std::io::Write;

use symdyn_experiments::reproduce::{ReproduceSetup, reproduce};

use crate::Error;
use crate::format::num;

/// Arguments of `symdyn reproduce`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Print the rows as a JSON array.
    #[arg(long)]
    json: bool,
    /// Only the rows whose id starts with this.
    #[arg(long)]
    only: Option<String>,
    /// A Puma model to compute from instead of the compiled-in robots/puma560.yaml (to see
    /// how the numbers move with the parameters); it must keep the Puma's six joints.
    #[arg(long)]
    model: Option<std::path::PathBuf>,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot =
        args.model.as_deref().map(|p| symdyn_compiler::load(p, &Default::default())).transpose()?;
    let rows = reproduce(&ReproduceSetup { robot, only: args.only.clone() })?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        serde_json::to_writer_pretty(&mut out, &rows).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "{:<28} {:>12} {:>12} {:<14} {:<22} note",
            "id", "book", "ours", "unit", "source"
        )?;
        for r in &rows {
            writeln!(
                out,
                "{:<28} {:>12} {:>12} {:<14} {:<22} {}",
                r.id,
                if r.book.is_nan() { "lost".into() } else { num(r.book) },
                num(r.ours),
                r.unit,
                r.source,
                r.note
            )?;
        }
    }
    out.flush()?;
    Ok(())
}
