//! The model contract: what generated code and user code share. [`Dynamics`] (required
//! `torque` and `inertia`, everything else provided exactly), [`Kinematics`], the
//! [`Derivatives`] family (no defaults; [`FiniteDifferences`] is the explicit
//! approximation), [`Parameterised`] models and the [`WithParameters`] adapter, the `&D`
//! impls, and [`impl_dynamics!`](crate::impl_dynamics) for crates from `symdyn build`.

mod borrowed;
pub mod configuration;
mod derivatives;
mod dynamics;
mod finite_differences;
mod generated;
mod kinematics;
mod parameters;

pub use derivatives::{Derivatives, ForwardDerivatives, TorqueDerivatives, coriolis_matrix_from};
pub use dynamics::Dynamics;
pub use finite_differences::FiniteDifferences;
pub use kinematics::{Frames, Kinematics, ReferenceFrame};
pub use parameters::{Parameterised, WithParameters};
