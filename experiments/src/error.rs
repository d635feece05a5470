//! The one error type of the experiments.

/// Why an experiment could not run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The robot model failed to load.
    #[error(transparent)]
    Model(#[from] symdyn_compiler::ModelError),
    /// The set-up cannot be run (a joint out of range, a drive without the fields the loop
    /// needs, a design with no solution, a value out of its range).
    #[error("{0}")]
    Setup(String),
    /// One value of the set-up is out of its range, or does not apply to this run: the
    /// field's name as the set-up spells it (`peak_velocity`) and what was expected of it.
    /// Where the CLI has a flag of that name (`--peak-velocity`) it reports the error as
    /// the flag's; the CLI checks the values it converts (`--exposure` in ms, the servo's
    /// `--amplitude` for `volts`, `amps` and `speed`) before they reach a set-up.
    #[error("{field}: {message}")]
    Field {
        /// The set-up's field.
        field: &'static str,
        /// What was expected, and what was found.
        message: String,
    },
    /// The simulation met a non-positive-definite inertia matrix or a non-finite value.
    #[error("the simulation met a non-positive-definite M or a non-finite value")]
    Fault,
    /// A figure could not be written.
    #[error("{}: cannot write the {what}: {message}", file.display())]
    Figure {
        /// The SVG file.
        file: std::path::PathBuf,
        /// What it was to hold: `plot` or `histogram`.
        what: &'static str,
        /// What plotters said.
        message: String,
    },
}

impl Error {
    /// A set-up error with this message.
    pub(crate) fn setup(message: impl Into<String>) -> Error {
        Error::Setup(message.into())
    }

    /// A field error: `field` and what was expected of it.
    pub(crate) fn field(field: &'static str, message: impl Into<String>) -> Error {
        Error::Field { field, message: message.into() }
    }
}
