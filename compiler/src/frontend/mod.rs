//! Front ends: model files → [`Robot`]. DH/MDH YAML in `dh.rs`, URDF in `urdf/`; every
//! number either reads is checked against its quantity's bound (`bounds.rs`) where it
//! enters, so every later stage gets values whose products stay finite.

mod bounds;
mod dh;
pub use dh::valid_name;
mod pose;
mod urdf;

use std::path::Path;

use crate::error::ModelError;
use crate::model::Robot;

/// Which part of a URDF tree to load: the `--base` link and the `--tip` links. The default
/// is the whole tree below the root link; tips keep only the joints that support them (one
/// tip: a serial chain), the others locked at zero.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ChainSelection {
    /// The base link (`None`: the root link).
    pub base: Option<String>,
    /// The tip links (empty: every joint below the base).
    pub tips: Vec<String>,
    /// Accept URDF inertias that break the triangle inequality of the principal moments
    /// (`--allow-nonphysical`); every other check still applies.
    pub allow_nonphysical: bool,
    /// A floating base (`--floating`): a free-flyer joint between the world and the base
    /// link, which becomes a body with its inertial data and everything fixed to it.
    pub floating: bool,
}

/// Reads a robot from a file: URDF when the name ends in `.urdf` (or the text starts with
/// `<`), the DH YAML format otherwise. Warnings are dropped: see [`load_with_warnings`].
pub fn load(path: &Path, selection: &ChainSelection) -> Result<Robot, ModelError> {
    load_with_warnings(path, selection).map(|(robot, _)| robot)
}

/// [`load`], and the warnings of a model that loads but deserves a look (a DH inertia that
/// no rigid body has, say), each placed as an error would be.
pub fn load_with_warnings(
    path: &Path,
    selection: &ChainSelection,
) -> Result<(Robot, Vec<ModelError>), ModelError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        ModelError::new(path, "", "a readable model file", format!("an error: {e}"))
    })?;
    let is_urdf = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
        || text.trim_start().starts_with('<');
    if is_urdf {
        let mut warnings = Vec::new();
        return urdf::load(&text, path, selection, &mut warnings).map(|r| (r, warnings));
    }
    if selection.base.is_some() || !selection.tips.is_empty() {
        return Err(ModelError::new(
            path,
            "",
            "--base/--tip only with a URDF model (a DH file is already one chain)",
            "a DH YAML model",
        ));
    }
    if selection.floating {
        return Err(ModelError::new(
            path,
            "",
            "--floating only with a URDF model (a DH model says `base: floating`)",
            "a DH YAML model",
        ));
    }
    let mut warnings = Vec::new();
    let robot = dh::load(&text, path, &mut warnings)?;
    Ok((robot, warnings))
}

/// Reads a robot from DH YAML text; `file` names it in error messages.
pub fn load_str(text: &str, file: impl AsRef<Path>) -> Result<Robot, ModelError> {
    dh::load(text, file.as_ref(), &mut Vec::new())
}

/// Reads a robot from URDF text; `file` names it in error messages.
pub fn load_urdf_str(
    text: &str,
    file: impl AsRef<Path>,
    selection: &ChainSelection,
) -> Result<Robot, ModelError> {
    urdf::load(text, file.as_ref(), selection, &mut Vec::new())
}

/// The principal moments `(a, b, c)` with `a + b < c` beyond rounding, if any: no rigid
/// body has them (each moment is `∫ (r² − x_k²) dm`, so any two add to at least the third).
fn triangle_violation(moments: &nalgebra::Vector3<f64>) -> Option<(f64, f64, f64)> {
    let mut m = [moments[0], moments[1], moments[2]];
    m.sort_by(f64::total_cmp);
    let [a, b, c] = m;
    // Rounding, relative and absolute (as for the PSD test): iCub's zero inertias carry
    // products of 1e-20 whose eigenvalues are ±1e-20.
    let tolerance = 1e-6 * (a.abs() + b.abs() + c.abs()) + 1e-15;
    (a + b < c - tolerance).then_some((a, b, c))
}

/// A number for a message: four significant digits.
fn short(x: f64) -> String {
    if x == 0.0 || (1e-3..1e4).contains(&x.abs()) {
        let s = format!("{:.4}", x);
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" { "0".into() } else { s.into() }
    } else {
        format!("{x:.3e}")
    }
}

/// The most negative principal moment of an inertia, when it is negative beyond rounding:
/// relative to its size, with an absolute floor of 1e-15 kg·m² (files that print products
/// of inertia of 1e-20 on zero moments, as iCub's do, are rounding, not a claim).
fn negative_moment(inertia: &nalgebra::Matrix3<f64>) -> Option<f64> {
    let min = crate::model::Inertial::min_eigenvalue(inertia);
    let scale = inertia.abs().max();
    (min < -(1e-12 * scale + 1e-15)).then_some(min)
}
