//! `symdyn build`: a model file in, a standalone Rust crate of its dynamics out.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use symdyn_compiler::{FUNCTIONS, MARKER, PackageOptions, SymbolicDynamics};

use crate::Error;

/// Arguments of `symdyn build`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Where to write the crate (default: `./<name>`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// The package name (default: the model's `name`).
    #[arg(long)]
    name: Option<String>,
    /// Overwrite a directory that symdyn did not generate.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    culling: crate::significance::Culling,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let start = Instant::now();
    let robot = args.file.load()?;
    let name = args.name.clone().unwrap_or_else(|| robot.name.clone());
    if !valid_name(&name) {
        return Err(Error::msg(format!(
            "--name: expected a package name matching [a-z][a-z0-9_]*, found {name:?}"
        )));
    }
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from(&name));
    check_target(&out, args.force)?;

    let dynamics = SymbolicDynamics::new(&robot)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let source = args.file.model.display().to_string().replace('\\', "/");
    let mut command = format!("symdyn build {source}");
    if args.name.is_some() {
        command += &format!(" --name {name}");
    }
    if let Some(b) = &args.file.base {
        command += &format!(" --base {b}");
    }
    if let Some(t) = &args.file.tip {
        command += &format!(" --tip {t}");
    }
    if args.file.allow_nonphysical {
        command += " --allow-nonphysical";
    }
    // torque_culled needs peaks to rank terms by; without limits (or --nominal-*) it is left out.
    let culling = match args.culling.peaks(&robot) {
        Ok(peaks) => Some((peaks, args.culling.thresholds(&robot)?)),
        Err(e) => {
            eprintln!("note: no torque_culled: {e}");
            None
        }
    };
    command += &args.culling.flags();
    let opts = PackageOptions { source, name: name.clone(), command, culling };
    let krate = symdyn_compiler::package(&robot, &dynamics, &opts).map_err(Error::msg)?;
    for (path, contents) in &krate.files {
        let file = out.join(path);
        if let Some(dir) = file.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| Error::msg(format!("{}: cannot create: {e}", dir.display())))?;
        }
        std::fs::write(&file, contents)
            .map_err(|e| Error::msg(format!("{}: cannot write: {e}", file.display())))?;
    }
    let seconds = start.elapsed().as_secs_f64();

    let stdout = std::io::stdout();
    let mut o = std::io::BufWriter::new(stdout.lock());
    writeln!(o, "{name}: {} joints, from {}", robot.dof(), args.file.model.display())?;
    writeln!(o, "{:<12} {:>8} {:>8} {:>8}", "function", "mul", "add", "sin/cos")?;
    for f in FUNCTIONS {
        let c = dynamics.ops(f);
        writeln!(o, "{f:<12} {:>8} {:>8} {:>8}", c.mul, c.add, c.trig)?;
    }
    writeln!(
        o,
        "wrote {} files to {} in {:.0} ms",
        krate.files.len(),
        out.display(),
        seconds * 1e3
    )?;
    o.flush()?;
    Ok(())
}

/// Names the generated crate cannot take: Rust keywords and the crates it links with.
const RESERVED: &[&str] = &[
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "gen",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "std",
    "core",
    "alloc",
    "libm",
    "test",
    "proc_macro",
];

fn valid_name(name: &str) -> bool {
    symdyn_compiler::valid_name(name) && !RESERVED.contains(&name)
}

/// Refuses to write into an existing directory that holds anything but a crate symdyn
/// generated (its `Cargo.toml` carries the marker), unless forced.
fn check_target(out: &Path, force: bool) -> Result<(), Error> {
    if !out.exists() {
        return Ok(());
    }
    if !out.is_dir() {
        return Err(Error::msg(format!("{}: exists and is not a directory", out.display())));
    }
    let empty = std::fs::read_dir(out).map(|mut d| d.next().is_none()).unwrap_or(false);
    let generated =
        std::fs::read_to_string(out.join("Cargo.toml")).is_ok_and(|t| t.contains(MARKER));
    if empty || generated || force {
        return Ok(());
    }
    Err(Error::msg(format!(
        "{}: the directory exists and was not generated by symdyn (no {MARKER} in its Cargo.toml); pass --force to overwrite it",
        out.display()
    )))
}
