//! The book's joint servos (§2.3.5–2.3.6, §7.5.1, chapter 8): the analog and digital
//! velocity loops, the Unimate position loop, the quintic trajectory and computed-torque
//! control; and, beyond the book, operational-space control of a frame.

mod computed_torque;
mod measurement;
mod operational_space;
mod trajectory;
mod unimate;
mod velocity;

pub use computed_torque::ComputedTorque;
pub use operational_space::OperationalSpace;
pub use trajectory::Quintic;
pub use unimate::{PositionLoop, T_SERVO};
pub use velocity::{
    DigitalVelocityLoop, VelocityLoop, dvl_gain_for_real_pole, dvl_poles, dvl_response,
};
