//! # symdyn-compiler
//!
//! Robot models in, dynamics out. This crate reads a robot — a serial chain or a kinematic
//! tree on a fixed base — from a Denavit–Hartenberg YAML file (standard or modified) or from
//! URDF, lowers it into one internal tree ([`Robot`]), and computes its dynamics.
//!
//! ```
//! use symdyn_compiler::{NumericEngine, load_str};
//!
//! let robot = load_str(
//!     "name: pendulum\nconvention: standard\nlinks:\n  - {joint: revolute, a: 1.0, mass: 2.0, com: [0, 0, 0]}\n",
//!     "pendulum.yaml",
//! )?;
//! let engine = NumericEngine::new(&robot);
//! // Gravity along -z, joint axis along z: a horizontal pendulum feels no gravity torque.
//! let g = engine.gravity(&[0.3])?;
//! assert!(g[0].abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod angle;
mod counts;
mod derivatives;
mod derive;
mod emit;
pub use angle::parse as parse_angle;
mod error;
mod expr;
mod format;
mod frontend;
pub mod identify;
mod input;
mod interpreted;
mod model;
mod numeric;
mod package_dir;
mod pipeline;
mod record;
pub mod regressor;
mod significance;
mod sop;
mod svd;
mod symbolic;
mod yaml;

pub use counts::{FunctionCounts, function_counts};
pub use derivatives::Derivatives;
pub use derive::expand_derive;
pub use emit::{Culled, GeneratedCrate, MARKER, PackageOptions, Style, package};
pub use error::{ModelError, Span};
pub use expr::{
    Arena, ExprId, Node, NodeLimit, OpCount, Tape, TapeState, Var, count_ops, derivative,
};
pub use format::num;
pub use frontend::{ChainSelection, load, load_str, load_urdf_str, load_with_warnings, valid_name};
pub use input::{InputError, JointState, parse_csv, parse_states, read_states};
pub use interpreted::{
    Interpreted, InterpretedError, MAX_DISPATCH_DOF, WithDof, dispatch, dispatch_with,
};
pub use model::{
    Angle, Convention, Coupling, Cull, Directional, Frame, FrameSelection, Friction, Inertial,
    Joint, JointKind, Limits, Mimic, Motor, Pose, Reference, Robot, UnknownFrame,
};
pub use numeric::{
    CentroidalMomentum, Evaluation, Family, Forward, FrameKinematics, MassProperties,
    NumericEngine, OperationalInertia, StateError,
};
pub use package_dir::{Target, target, valid_package_name, write_crate};
pub use pipeline::{CompileError, CompileOptions, Compiled, Dags, FAMILY};
pub use record::{EvaluationRecord, FrameRecord, TaskRecord};
pub use significance::{
    CullStats, MissingLimits, MonteCarlo, Peaks, RankedTerm, SignificanceReport, culled, horner,
    kept, monte_carlo, rank, report_thresholds, states, thresholds,
};
pub use sop::{ExpandError, MAX_JOINTS, Monomial, Poly, Split, expand, split};
pub use symbolic::{
    Centroidal, Elimination, FUNCTIONS, ForwardProgram, FrameDags, SymbolicDynamics,
    SymbolicEngine, TaskInertia,
};
