//! The one error type of model loading: where in which file, what was expected, what was found.

use std::fmt;
use std::path::PathBuf;

/// A position in a source file, 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Span {
    /// Line, counting from 1.
    pub line: usize,
    /// Column, counting from 1.
    pub col: usize,
}

/// Why a model file could not be turned into a [`Robot`](crate::Robot).
///
/// Displayed as `file:line:col: path: expected …, found …`, the form editors jump to.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    /// The file the model came from (as given by the caller).
    pub file: PathBuf,
    /// Where in the file, when the parser knows it.
    pub span: Option<Span>,
    /// The path of the offending value inside the document, e.g. `links[2].inertia`
    /// (for URDF, e.g. `joint "elbow"`); empty for the whole document.
    pub path: String,
    /// What a valid value would have been.
    pub expected: String,
    /// What the file holds instead.
    pub found: String,
}

impl ModelError {
    /// An error at `path`, with no position.
    pub fn new(
        file: impl Into<PathBuf>,
        path: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> ModelError {
        ModelError {
            file: file.into(),
            span: None,
            path: path.into(),
            expected: expected.into(),
            found: found.into(),
        }
    }

    /// The same error, placed at `span`.
    pub fn at(mut self, span: Span) -> ModelError {
        self.span = Some(span);
        self
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(span) = self.span {
            write!(f, ":{}:{}", span.line, span.col)?;
        }
        if !self.path.is_empty() {
            write!(f, ": {}", self.path)?;
        }
        write!(f, ": expected {}, found {}", self.expected, self.found)
    }
}

impl std::error::Error for ModelError {}
