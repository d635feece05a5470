//! Experimental identification of the base parameters: an excitation trajectory to run on
//! the robot, and the estimate from what was measured along it.
//!
//! - [`excite`]: a periodic Fourier-series trajectory per joint within the model's limits,
//!   optimised for a small condition number of the stacked base regressor
//!   ([`optimise`], [`Fourier`], [`condition`]).
//! - [`data`]: the measured samples read from CSV ([`parse_data`], [`Data::samples`]), with
//!   rates and accelerations derived from the positions when the file has none.
//! - [`filter`]: the zero-phase Butterworth low-pass and the differences that derivation uses.
//! - [`estimate`]: weighted least squares with per-joint weights from an ordinary pass, the
//!   covariance of the estimates, and the identifiability check ([`identify`]).
//!
//! ```
//! use symdyn_compiler::identify::{self, Options, Samples};
//! use symdyn_compiler::load_str;
//! use symdyn_compiler::regressor::Regressor;
//!
//! let robot = load_str(
//!     "name: pendulum\nconvention: standard\ngravity: [0, -9.81, 0]\nlinks:\n  - {joint: revolute, a: 1.0, mass: 2.0, com: [-0.5, 0, 0], inertia: [0, 0, 0.1, 0, 0, 0]}\n",
//!     "pendulum.yaml",
//! )?;
//! let reg = Regressor::new(&robot, false)?;
//! let options = Options { evaluations: 50, ..Options::default() };
//! let e = identify::optimise(&reg, &identify::envelopes(&robot), &options)?;
//! let times = identify::Fourier::times(20.0, 200);
//! let states = e.trajectory.states(&times);
//! let tau = states.iter().map(|s| reg.torque_with(&reg.values(), &s.q, &s.qd, &s.qdd).as_slice().to_vec()).collect();
//! let fit = identify::identify(&reg, &Samples::new(states, tau))?;
//! for (p, truth) in fit.parameters.iter().zip(reg.values()) {
//!     assert!((p.estimate - truth).abs() < 1e-9 * truth.abs().max(1.0));
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod data;
pub mod estimate;
pub mod excite;
pub mod filter;
mod report;

pub use data::{DEFAULT_CUTOFF, Data, FILTER_ORDER, Samples, csv, parse_data, read_data};
pub use estimate::{Estimate, Identification, RANK_TOLERANCE, identify};
pub use excite::{
    DEFAULT_PRISMATIC, DEFAULT_REVOLUTE, Envelope, Excitation, Fourier, MAX_SAMPLES, Options,
    condition, conditions, envelopes, matrix_condition, optimise, sample_count, scale_columns,
    stacked,
};
pub use filter::Butterworth;
pub use report::{ExcitationReport, IdentificationReport};

use crate::input::InputError;

/// One joint state: positions, rates and accelerations, one value per independent joint.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Joint coordinates (rad or m).
    pub q: Vec<f64>,
    /// Joint rates.
    pub qd: Vec<f64>,
    /// Joint accelerations.
    pub qdd: Vec<f64>,
}

/// Why an excitation or an identification failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IdentifyError {
    /// The data file could not be read (positioned message).
    #[error("{0}")]
    Input(#[from] InputError),
    /// An option or input is out of range.
    #[error("{0}")]
    Options(String),
    /// Fewer samples than the parameters need.
    #[error(
        "{samples} samples give {rows} equations for {parameters} base parameters of {joints} joints: identification needs at least {needed} samples",
        rows = samples * joints
    )]
    TooFewSamples {
        /// Samples given (after trimming).
        samples: usize,
        /// Samples needed.
        needed: usize,
        /// Base parameters.
        parameters: usize,
        /// Joints.
        joints: usize,
    },
    /// The data leave some base parameters undetermined.
    #[error(
        "the data do not identify every base parameter: the regressor has rank {rank} of {total} (columns scaled to unit norm, singular values below {RANK_TOLERANCE:e} of the largest count as zero); not identifiable from these data: {}",
        parameters.join(", ")
    )]
    RankDeficient {
        /// The numerical rank of the column-scaled regressor.
        rank: usize,
        /// Number of base parameters.
        total: usize,
        /// The parameters whose columns are (near-)dependent in the data.
        parameters: Vec<String>,
    },
}
