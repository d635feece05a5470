//! The book's plant (chapter 2, §8.1.4): motor-referenced [`Friction`], the [`Drive`]
//! (current loop, amplifier), a stick–slip [`Axis`], the rigid-body [`Arm`] on any
//! [`Dynamics`](crate::Dynamics) model, and the joint-1 structural mode ([`TwoInertia`]).

mod arm;
mod axis;
mod drive;
mod friction;
mod two_inertia;

pub use arm::{Arm, ArmState};
pub use axis::Axis;
pub use drive::Drive;
pub use friction::{Directional, Friction};
pub use two_inertia::TwoInertia;
