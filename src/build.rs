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
    /// Friction columns (viscous and Coulomb per motor) in `regressor` and `torque_with`.
    #[arg(long)]
    friction: bool,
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
    if args.friction {
        command += " --friction";
    }
    let opts =
        PackageOptions { source, name: name.clone(), command, culling, friction: args.friction };
    let krate = symdyn_compiler::package(&robot, &dynamics, &opts).map_err(Error::msg)?;
    write_atomically(&out, &krate.files)?;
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

/// Test hook: fail after writing this many files (checks that nothing is lost).
const FAIL_AFTER: &str = "SYMDYN_BUILD_FAIL_AFTER";

/// Writes the crate into `.NAME.symdyn-partial` beside `out`, and only when every file is
/// written swaps it into place: a failed or interrupted build leaves the earlier crate as it
/// was. Top-level entries of the old directory that the crate does not write (`target/`,
/// `Cargo.lock`, a user's notes) move into the new one; the rest is replaced whole.
fn write_atomically(out: &Path, files: &[(String, String)]) -> Result<(), Error> {
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let base = out.file_name().map_or_else(|| "crate".into(), |n| n.to_string_lossy().into_owned());
    let partial = parent.join(format!(".{base}.symdyn-partial"));
    let old = parent.join(format!(".{base}.symdyn-old"));
    let io = |what: &str, p: &Path, e: std::io::Error| {
        Error::msg(format!("{}: cannot {what}: {e}", p.display()))
    };
    for leftover in [&partial, &old] {
        if leftover.exists() {
            std::fs::remove_dir_all(leftover).map_err(|e| io("remove", leftover, e))?;
        }
    }
    std::fs::create_dir_all(&partial).map_err(|e| io("create", &partial, e))?;
    let fail_after: Option<usize> = std::env::var(FAIL_AFTER).ok().and_then(|v| v.parse().ok());
    let staged = (|| {
        for (k, (path, contents)) in files.iter().enumerate() {
            if fail_after == Some(k) {
                return Err(Error::msg(format!("{FAIL_AFTER}={k}: build stopped on purpose")));
            }
            let file = partial.join(path);
            if let Some(dir) = file.parent() {
                std::fs::create_dir_all(dir).map_err(|e| io("create", dir, e))?;
            }
            std::fs::write(&file, contents).map_err(|e| io("write", &file, e))?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        let _ = std::fs::remove_dir_all(&partial);
        return Err(e);
    }
    if !out.exists() {
        return std::fs::rename(&partial, out).map_err(|e| io("move the new crate into", out, e));
    }
    // Keep what the crate does not write: move it into the new directory first.
    let written: std::collections::BTreeSet<_> = files
        .iter()
        .filter_map(|(p, _)| Path::new(p).components().next())
        .map(|c| c.as_os_str().to_owned())
        .collect();
    let mut kept = Vec::new();
    let entries = std::fs::read_dir(out).map_err(|e| io("read", out, e))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !written.contains(&name) {
            kept.push(name);
        }
    }
    let restore = |moved: &[std::ffi::OsString]| {
        for name in moved {
            let _ = std::fs::rename(partial.join(name), out.join(name));
        }
        let _ = std::fs::remove_dir_all(&partial);
    };
    for (k, name) in kept.iter().enumerate() {
        if let Err(e) = std::fs::rename(out.join(name), partial.join(name)) {
            restore(&kept[..k]);
            return Err(io("keep", &out.join(name), e));
        }
    }
    if let Err(e) = std::fs::rename(out, &old) {
        restore(&kept);
        return Err(io("move aside", out, e));
    }
    if let Err(e) = std::fs::rename(&partial, out) {
        let _ = std::fs::rename(&old, out);
        restore(&kept);
        return Err(io("move the new crate into", out, e));
    }
    std::fs::remove_dir_all(&old).map_err(|e| io("remove the old crate", &old, e))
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
