//! `symdyn reproduce`'s table: the book's numbers beside what the models here compute, at
//! run time (no result is stored).

mod arm;
mod drives;
mod fixation;
mod position_loop;

use serde::Serialize;
use symdyn_compiler::{NumericEngine, Robot};
use symdyn_runtime::{Drive, Dynamics};

use crate::Error;
use crate::plant::{Puma, drive, puma};

/// One reproduced number.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// A stable id (`gravity-qn-j2`, `fix-pid-pkpk-px`).
    pub id: String,
    /// The book's value (NaN where the text extraction lost it; JSON `null`).
    pub book: f64,
    /// What the models here compute.
    pub ours: f64,
    /// The unit of both.
    pub unit: &'static str,
    /// Where in the book.
    pub source: &'static str,
    /// How `ours` was computed, and what a disagreement means.
    pub note: String,
}

/// What to reproduce from.
#[derive(Debug, Clone, Default)]
pub struct ReproduceSetup {
    /// A Puma model to compute from (to see how the numbers move with the parameters; it
    /// must keep the Puma's six joints), through the numeric engine; `None` (the default):
    /// the compiled-in `robots/puma560.yaml` through the generated code.
    pub robot: Option<Robot>,
    /// Only the rows whose id starts with this.
    pub only: Option<String>,
}

/// The table's rows, in the book's order (the drives, the position loop and joint 1, the
/// fixation loop, the arm, encoders and current loops).
pub fn reproduce(setup: &ReproduceSetup) -> Result<Vec<Row>, Error> {
    let compiled;
    let robot = match &setup.robot {
        Some(r) => r,
        None => {
            compiled = puma()?;
            &compiled
        }
    };
    if robot.dof() != 6 {
        return Err(Error::setup(format!(
            "reproduce needs the Puma's six joints, the model has {}",
            robot.dof()
        )));
    }
    let c = Context {
        robot,
        given: setup.robot.is_some(),
        engine: NumericEngine::new(robot),
        d1: drive(robot, 0)?,
        d6: drive(robot, 5)?,
    };
    let mut t = Table::default();
    drives::rows(&c, &mut t)?;
    position_loop::rows(&c, &mut t)?;
    fixation::rows(&c, &mut t)?;
    arm::rows(&c, &mut t)?;
    drives::encoders(&c, &mut t);
    let mut rows = t.rows;
    if let Some(p) = &setup.only {
        rows.retain(|r| r.id.starts_with(p.as_str()));
    }
    Ok(rows)
}

/// What every part of the table computes from.
struct Context<'a> {
    robot: &'a Robot,
    /// A model given instead of the compiled-in one.
    given: bool,
    engine: NumericEngine<'a>,
    /// Joints 1 and 6's drives.
    d1: Drive,
    d6: Drive,
}

impl Context<'_> {
    /// Gravity at `q`: from the generated code for the compiled-in model, else the numeric
    /// engine (the generated crate is the committed Puma's).
    fn gravity(&self, q: &[f64; 6]) -> [f64; 6] {
        if self.given {
            self.engine.gravity(q).map_or([f64::NAN; 6], |g| core::array::from_fn(|i| g[i]))
        } else {
            Puma.gravity(q)
        }
    }

    /// `M11` at `q`, likewise.
    fn m11(&self, q: &[f64; 6]) -> f64 {
        if self.given {
            self.engine.inertia(q).map_or(f64::NAN, |m| m[(0, 0)])
        } else {
            Puma.inertia(q)[0][0]
        }
    }
}

/// The rows as they are computed.
#[derive(Default)]
struct Table {
    rows: Vec<Row>,
}

impl Table {
    fn row(
        &mut self,
        id: &str,
        book: f64,
        ours: f64,
        unit: &'static str,
        source: &'static str,
        note: String,
    ) {
        self.rows.push(Row { id: id.into(), book, ours, unit, source, note });
    }
}
