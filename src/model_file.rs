//! The model-file arguments every command that reads a robot shares, and the one place the
//! CLI loads a model (printing the front end's warnings on stderr).

use std::path::PathBuf;

use symdyn_compiler::{ChainSelection, Robot};

use crate::Error;

/// A model file and, for URDF, which part of its tree to load.
#[derive(Debug, clap::Args)]
pub(crate) struct ModelFile {
    /// The robot: a DH YAML model or a URDF file.
    pub(crate) model: PathBuf,
    /// URDF only: the link the model starts from (default: the root link). Poses and
    /// gravity stay in the root link's frame.
    #[arg(long)]
    pub(crate) base: Option<String>,
    /// URDF only, repeatable (`--tip a --tip b`): keep only the joints that support these
    /// links, the others locked at zero; one --tip is a serial chain. Default: the whole
    /// tree below the base.
    #[arg(long = "tip", value_name = "LINK")]
    pub(crate) tips: Vec<String>,
    /// URDF only: accept inertias that break the triangle inequality of principal moments.
    #[arg(long)]
    pub(crate) allow_nonphysical: bool,
    /// URDF only: a floating base (a free-flyer joint at the base link: `q` starts with
    /// `x y z qx qy qz qw`, `qd` with the base's linear and angular velocity in its frame).
    /// `symdyn eval`, `build`, `ops` and `regressor` only, so far.
    #[arg(long)]
    pub(crate) floating: bool,
}

impl ModelFile {
    /// The chain selection these arguments describe.
    pub(crate) fn selection(&self) -> ChainSelection {
        ChainSelection {
            base: self.base.clone(),
            tips: self.tips.clone(),
            allow_nonphysical: self.allow_nonphysical,
            floating: self.floating,
        }
    }

    /// Loads the model for a command that computes fixed bases only (every one but `eval`,
    /// `build`, `ops` and `regressor`): `--floating` is refused, clearly.
    pub(crate) fn load(&self) -> Result<Robot, Error> {
        if self.floating {
            return Err(Error::msg(
                "--floating: only `symdyn eval`, `build`, `ops` and `regressor` take a floating base so far",
            ));
        }
        let robot = self.load_any()?;
        if robot.floating.is_some() {
            return Err(Error::msg(format!(
                "{}: `base: floating`: only `symdyn eval`, `build`, `ops` and `regressor` take a floating base so far",
                self.model.display()
            )));
        }
        Ok(robot)
    }

    /// Loads the model, a floating base included; warnings go to stderr as
    /// `warning: file:line:col: …` lines.
    pub(crate) fn load_any(&self) -> Result<Robot, Error> {
        let (robot, warnings) =
            symdyn_compiler::load_with_warnings(&self.model, &self.selection())?;
        for w in warnings {
            eprintln!("warning: {w}");
        }
        Ok(robot)
    }
}

/// A floating base's orientation is a unit quaternion: one far from unit norm (more than
/// 1e-6) is a mistake, not a rotation (the engines normalise what rounding leaves), and an
/// error naming the state (`which`).
pub(crate) fn unit_quaternion(
    robot: &Robot,
    q: &[f64],
    which: impl Fn() -> String,
) -> Result<(), Error> {
    let Some(quaternion) = q.get(3..7).filter(|_| robot.floating.is_some()) else {
        return Ok(());
    };
    let norm = quaternion.iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm.is_nan() || (norm - 1.0).abs() > 1e-6 {
        return Err(Error::msg(format!(
            "{}: q[3..7] = (qx, qy, qz, qw) has norm {norm}, expected a unit quaternion (within 1e-6)",
            which()
        )));
    }
    Ok(())
}
