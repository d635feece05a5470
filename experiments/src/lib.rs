//! # symdyn-experiments
//!
//! The experiments of Corke's *Visual Control of Robots* as a library: each is a function
//! from a typed set-up (whose `Default` is the book's) to a typed result (a [`Series`] of
//! samples with its figures of merit, or a run's own record), so a program or a test calls
//! one without the `symdyn` binary, which only parses flags, calls these and prints.
//!
//! - [`servo`]: a joint's analog velocity loop, current mode, the Unimate position loop,
//!   the digital axis-velocity loop, computed torque on any `Dynamics<N>` model, hybrid
//!   visual control of joint 1.
//! - [`fixation`]: the visual fixation loop of chapters 6–7 on a robot's joint drive, every
//!   compensator, the axis modes, feed-forward, two axes.
//! - [`reproduce`]: the book's numbers beside what these models compute.
//! - [`figure`]: every figure in the book's style (SVG).
//!
//! ```
//! use symdyn_experiments::servo::{VelocityStepSetup, velocity_step};
//!
//! let puma = symdyn_experiments::puma()?;
//! let run = velocity_step(&puma, &VelocityStepSetup::default())?; // joint 6, 1 V, 0.1 s
//! let gain = run.merit("gain").unwrap_or(f64::NAN);
//! assert!(gain > 10.0 && gain < 20.0, "near eq. 2.79's 12.8 radm/s per V: {gain}");
//! # Ok::<(), symdyn_experiments::Error>(())
//! ```
#![deny(missing_docs)]

mod error;
pub mod figure;
pub mod fixation;
mod plant;
pub mod reproduce;
mod series;
pub mod servo;

pub use error::Error;
pub use plant::{
    ArmDrives, J1_VELOCITY_LIMIT, PUMA_MODEL, Puma, QN, drive, is_puma, joint_axis, motor_inertia,
    nominal_pose, puma, rest_pose, velocity_loop,
};
pub use series::{Merit, Series, csv};
pub use symdyn_compiler::num;

/// A value's name as the command line and the JSON spell it: `SingleRate` is
/// `single-rate` (clap's `ValueEnum` and serde's `kebab-case` agree).
pub(crate) fn kebab(value: impl std::fmt::Debug) -> String {
    let mut s = String::new();
    for (i, c) in format!("{value:?}").chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            s.push('-');
        }
        s.extend(c.to_lowercase());
    }
    s
}

/// `Ok` if `ok` and `found` is finite, else the field error "expected …, found …": the one
/// range check of every set-up.
pub(crate) fn require(
    ok: bool,
    field: &'static str,
    expected: impl std::fmt::Display,
    found: f64,
) -> Result<(), Error> {
    if ok && found.is_finite() {
        Ok(())
    } else {
        Err(Error::field(field, format!("expected {expected}, found {found}")))
    }
}
