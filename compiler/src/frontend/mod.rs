//! Front ends: model files → [`Robot`]. DH/MDH YAML in `dh.rs`, URDF in `urdf.rs`.

mod dh;
mod pose;
mod urdf;

use std::path::Path;

use crate::error::ModelError;
use crate::model::Robot;

/// Which serial chain to take out of a URDF tree: `--base` and `--tip` link names.
/// `None` means the default (the root link; the deepest leaf).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ChainSelection {
    /// The base link.
    pub base: Option<String>,
    /// The tip link.
    pub tip: Option<String>,
}

/// Reads a robot from a file: URDF when the name ends in `.urdf` (or the text starts with
/// `<`), the DH YAML format otherwise.
pub fn load(path: &Path, selection: &ChainSelection) -> Result<Robot, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        ModelError::new(path, "", "a readable model file", format!("an error: {e}"))
    })?;
    let is_urdf = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
        || text.trim_start().starts_with('<');
    if is_urdf {
        return urdf::load(&text, path, selection);
    }
    if selection.base.is_some() || selection.tip.is_some() {
        return Err(ModelError::new(
            path,
            "",
            "--base/--tip only with a URDF model (a DH file is already one chain)",
            "a DH YAML model",
        ));
    }
    dh::load(&text, path)
}

/// Reads a robot from DH YAML text; `file` names it in error messages.
pub fn load_str(text: &str, file: impl AsRef<Path>) -> Result<Robot, ModelError> {
    dh::load(text, file.as_ref())
}

/// Reads a robot from URDF text; `file` names it in error messages.
pub fn load_urdf_str(
    text: &str,
    file: impl AsRef<Path>,
    selection: &ChainSelection,
) -> Result<Robot, ModelError> {
    urdf::load(text, file.as_ref(), selection)
}
