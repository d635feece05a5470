//! `symdyn build`: a model file in, a standalone Rust crate of its dynamics out.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use symdyn_compiler::{CompileOptions, Compiled, Dags, FrameSelection, MARKER, PackageOptions};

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
    /// The frames that get `pose_F`, `jacobian_F` and the rest: `tips` (the frames nothing
    /// hangs from: the DH tool, a URDF's end links), `all`, or names, comma-separated.
    #[arg(long, default_value = "tips")]
    frames: String,
    /// The C interface too: the feature `capi`, `include/<name>.h`, and the package `capi/`
    /// that builds the static and shared libraries (`cargo build --release --manifest-path
    /// <out>/capi/Cargo.toml`), with a C test program.
    #[arg(long)]
    c: bool,
    /// A Python package too: the feature `python` (PyO3 bindings on numpy arrays, batches
    /// across threads), `pyproject.toml` for maturin (`pip install <out>`), the type stubs
    /// and `tests/python/`.
    #[arg(long)]
    python: bool,
    #[command(flatten)]
    culling: crate::significance::Culling,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let start = Instant::now();
    let robot = args.file.load_any()?;
    let name = args.name.clone().unwrap_or_else(|| robot.name.clone());
    if !symdyn_compiler::valid_package_name(&name) {
        return Err(Error::msg(format!(
            "--name: expected a package name matching [a-z][a-z0-9_]*, found {name:?}"
        )));
    }
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from(&name));
    check_target(&out, args.force)?;

    let source = args.file.model.display().to_string().replace('\\', "/");
    let mut command = format!("symdyn build {source}");
    if args.name.is_some() {
        command += &format!(" --name {name}");
    }
    if let Some(b) = &args.file.base {
        command += &format!(" --base {b}");
    }
    for t in &args.file.tips {
        command += &format!(" --tip {t}");
    }
    if args.file.allow_nonphysical {
        command += " --allow-nonphysical";
    }
    if args.file.floating {
        command += " --floating";
    }
    // torque_culled needs peaks to rank terms by; without limits (or --nominal-*) it is left out.
    let culling = match args.culling.peaks(&robot)? {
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
    if args.c {
        command += " --c";
    }
    if args.python {
        command += " --python";
    }
    let frames = FrameSelection::parse(&args.frames);
    if frames != FrameSelection::Tips {
        command += &format!(" --frames {}", args.frames.trim());
    }
    let options = CompileOptions { dags: Dags::Grouped, friction: args.friction, frames };
    let compiled = Compiled::new(&robot, &options)
        .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?;
    let opts = PackageOptions {
        source,
        name: name.clone(),
        command,
        culling,
        friction: args.friction,
        c: args.c,
        python: args.python,
    };
    let krate = symdyn_compiler::package(&compiled, &opts).map_err(Error::msg)?;
    write_atomically(&out, &krate.files)?;
    let seconds = start.elapsed().as_secs_f64();

    let stdout = std::io::stdout();
    let mut o = std::io::BufWriter::new(stdout.lock());
    let base = if robot.floating.is_some() { " and a floating base" } else { "" };
    writeln!(o, "{name}: {} joints{base}, from {}", robot.dof(), args.file.model.display())?;
    writeln!(o, "{:<12} {:>8} {:>8} {:>8}", "function", "mul", "add", "sin/cos")?;
    for (f, c) in &krate.counts {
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

/// Writes the crate (`symdyn_compiler::write_crate`), honouring the test hook.
fn write_atomically(out: &Path, files: &[(String, String)]) -> Result<(), Error> {
    let fail_after: Option<usize> = std::env::var(FAIL_AFTER).ok().and_then(|v| v.parse().ok());
    symdyn_compiler::write_crate(out, files, fail_after).map_err(Error::msg)
}

/// Refuses to write into an existing directory that holds anything but a crate symdyn
/// generated (its `Cargo.toml` carries the marker), unless forced.
fn check_target(out: &Path, force: bool) -> Result<(), Error> {
    match symdyn_compiler::target(out) {
        symdyn_compiler::Target::NotADirectory => {
            Err(Error::msg(format!("{}: exists and is not a directory", out.display())))
        }
        symdyn_compiler::Target::Foreign if !force => Err(Error::msg(format!(
            "{}: the directory exists and was not generated by symdyn (no {MARKER} in its Cargo.toml); pass --force to overwrite it",
            out.display()
        ))),
        _ => Ok(()),
    }
}
