//! `symdyn`: robot model files in, dynamics out.

mod build;
mod eval;
mod excite;
mod fixate;
mod format;
mod identify;
mod model_file;
mod ops;
mod regressor;
mod reproduce;
mod servo;
mod significance;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Symbolic-to-code robot dynamics compiler.
#[derive(Debug, Parser)]
#[command(name = "symdyn", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Generate a standalone no_std Rust crate of the robot's dynamics.
    Build(build::Args),
    /// Evaluate torque, gravity, inertia, Coriolis, Jacobian and forward kinematics.
    Eval(eval::Args),
    /// Count the multiplications, additions and sin/cos of every generated function.
    Ops(ops::Args),
    /// Rank the torque terms, and report what culling the insignificant ones costs.
    Significance(significance::Args),
    /// The standard and base parameters of the torque's regressor, and their groupings.
    Regressor(regressor::Args),
    /// The book's numbers beside what the models compute.
    Reproduce(reproduce::Args),
    /// Simulate a joint's servo loop: step and frequency responses, the joint-1 swing.
    Servo(servo::Args),
    /// Simulate the fixation visual loop on a moving target.
    Fixate(fixate::Args),
    /// An optimised Fourier excitation trajectory for parameter identification.
    Excite(excite::Args),
    /// Estimate the base parameters from measured joint data (weighted least squares).
    Identify(identify::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Build(args) => build::run(&args),
        Command::Eval(args) => eval::run(&args),
        Command::Ops(args) => ops::run(&args),
        Command::Significance(args) => significance::run(&args),
        Command::Regressor(args) => regressor::run(&args),
        Command::Reproduce(args) => reproduce::run(&args),
        Command::Servo(args) => servo::run(&args),
        Command::Fixate(args) => fixate::run(&args),
        Command::Excite(args) => excite::run(&args),
        Command::Identify(args) => identify::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`symdyn ops … | head`): not an error of ours.
        Err(err) if err.broken_pipe => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err}");
            let mut source = err.source();
            while let Some(cause) = source {
                eprintln!("  caused by: {cause}");
                source = cause.source();
            }
            ExitCode::FAILURE
        }
    }
}

/// A CLI failure: a message, and perhaps the error behind it.
#[derive(Debug)]
pub(crate) struct Error {
    message: String,
    source: Option<Box<dyn std::error::Error + Send + Sync>>,
    broken_pipe: bool,
}

impl Error {
    pub(crate) fn msg(message: impl Into<String>) -> Error {
        Error { message: message.into(), source: None, broken_pipe: false }
    }

    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.source.as_deref().map(|e| e as &(dyn std::error::Error + 'static))
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl From<symdyn_compiler::ModelError> for Error {
    fn from(e: symdyn_compiler::ModelError) -> Error {
        Error::msg(e.to_string())
    }
}

impl From<symdyn_compiler::InputError> for Error {
    fn from(e: symdyn_compiler::InputError) -> Error {
        Error::msg(e.message)
    }
}

impl From<symdyn_compiler::identify::IdentifyError> for Error {
    fn from(e: symdyn_compiler::identify::IdentifyError) -> Error {
        Error::msg(e.to_string())
    }
}

impl From<symdyn_experiments::Error> for Error {
    /// A field error names its flag: `peak_velocity` is `--peak-velocity`.
    fn from(e: symdyn_experiments::Error) -> Error {
        match e {
            symdyn_experiments::Error::Field { field, message } => {
                Error::msg(format!("--{}: {message}", field.replace('_', "-")))
            }
            e => Error::msg(e.to_string()),
        }
    }
}

/// Writes `text` to `file`, or says which file could not be written.
pub(crate) fn write_file(file: &std::path::Path, text: &str) -> Result<(), Error> {
    std::fs::write(file, text)
        .map_err(|e| Error::msg(format!("{}: cannot write: {e}", file.display())))
}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Error {
        let broken_pipe = e.kind() == std::io::ErrorKind::BrokenPipe;
        Error { message: "cannot write the output".into(), source: Some(Box::new(e)), broken_pipe }
    }
}
