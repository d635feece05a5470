//! The state inputs of `symdyn eval`: the comma-separated numbers of `--q`, `--qd` and
//! `--qdd`, and the JSON states file of `--states FILE`.
//!
//! Every rejection is an [`InputError`] whose message starts with what was being read (the
//! flag, or the file name), so the CLI prints it as it stands.
//!
//! ```
//! use symdyn_compiler::{parse_csv, parse_states};
//!
//! let q = parse_csv("--q", "0, 90 deg, -pi/2")?;
//! assert_eq!(q.len(), 3);
//! let states = parse_states(r#"[{"q": [0, 1]}, {"q": [0, 1], "qd": [2, 3]}]"#, "states.json")?;
//! assert_eq!(states[1].qd.as_deref(), Some(&[2.0, 3.0][..]));
//! let err = parse_csv("--qd", "1,,2").unwrap_err();
//! assert!(err.to_string().starts_with("--qd: "));
//! # Ok::<(), symdyn_compiler::InputError>(())
//! ```

use std::fmt;
use std::path::Path;

use serde::Deserialize;

/// A state input that could not be read. Displayed as its message, which starts with the
/// flag (`--q: …`) or the file (`states.json:2:7: …`) it came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The whole message, source first.
    pub message: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for InputError {}

/// One state of a states file: joint coordinates, and optionally rates, accelerations and torques
/// (`None` where the file leaves them out; `symdyn eval` then uses zeros). Lengths are not
/// checked here: the engines check them against the robot.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointState {
    /// Joint coordinates (rad or m).
    pub q: Vec<f64>,
    /// Joint rates.
    #[serde(default)]
    pub qd: Option<Vec<f64>>,
    /// Joint accelerations.
    #[serde(default)]
    pub qdd: Option<Vec<f64>>,
    /// Joint torques, for forward dynamics (`symdyn eval` then reports `forward`).
    #[serde(default)]
    pub tau: Option<Vec<f64>>,
}

/// Parses a comma-separated list of finite numbers or angle strings (`"90 deg"`, `"pi/2"`:
/// see [`parse_angle`](crate::parse_angle)), as `--q`, `--qd` and `--qdd` take them; `flag`
/// names the list in the error.
pub fn parse_csv(flag: &str, text: &str) -> Result<Vec<f64>, InputError> {
    text.split(',')
        .map(|item| {
            let t = item.trim();
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .or_else(|| crate::parse_angle(t))
                .ok_or_else(|| InputError {
                    message: format!(
                        "{flag}: expected comma-separated finite numbers (or angles like \"90 deg\", \"pi/2\"), found {t:?}"
                    ),
                })
        })
        .collect()
}

/// Parses the text of a states file: a JSON array of `{"q": [...], "qd": [...], "qdd":
/// [...]}` objects (`qd` and `qdd` optional, no other keys); `file` names it in the error,
/// with the line and column of the failure.
pub fn parse_states(text: &str, file: impl AsRef<Path>) -> Result<Vec<JointState>, InputError> {
    serde_json::from_str(text).map_err(|e| InputError {
        message: format!(
            "{}:{}:{}: expected a JSON array of {{\"q\": [...], \"qd\": [...], \"qdd\": [...]}}: {e}",
            file.as_ref().display(),
            e.line(),
            e.column()
        ),
    })
}

/// Reads and parses a states file (see [`parse_states`]).
pub fn read_states(path: &Path) -> Result<Vec<JointState>, InputError> {
    let text = std::fs::read_to_string(path).map_err(|e| InputError {
        message: format!("{}: cannot read the states file: {e}", path.display()),
    })?;
    parse_states(&text, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_take_numbers_and_angles_and_name_the_flag() {
        let v = parse_csv("--q", " 1.5 ,90 deg,-pi/2, 0").unwrap();
        assert_eq!(v, [1.5, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2, 0.0]);
        for bad in ["", "1,", "nan", "inf", "1e309", "x", "1 2"] {
            let e = parse_csv("--qdd", bad).unwrap_err().to_string();
            assert!(e.starts_with("--qdd: expected comma-separated finite numbers"), "{e}");
        }
    }

    #[test]
    fn states_files_are_strict_and_positioned() {
        let s = parse_states(r#"[{"q": [1], "qdd": [2]}]"#, "s.json").unwrap();
        assert_eq!(s, [JointState { q: vec![1.0], qd: None, qdd: Some(vec![2.0]), tau: None }]);
        let e = parse_states("[{\"q\": [0]},\n {\"q\": oops}]", "s.json").unwrap_err();
        assert!(e.to_string().starts_with("s.json:2:"), "{e}");
        let e = parse_states(r#"[{"q": [0], "qx": []}]"#, "s.json").unwrap_err();
        assert!(e.to_string().contains("unknown field"), "{e}");
        let e = read_states(Path::new("/nonexistent/s.json")).unwrap_err();
        assert!(e.to_string().starts_with("/nonexistent/s.json: cannot read the states file"));
    }
}
