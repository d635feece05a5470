//! [`Kinematics`]: where the tool is and how it moves with the joints.

/// The forward kinematics of a robot's tool (no defaults: both are the model's
/// own). They do not depend on inertial parameters, so
/// [`WithParameters`](crate::WithParameters) passes them through.
pub trait Kinematics<const N: usize, const NQ: usize = N> {
    /// The manipulator Jacobian of the tool origin in world axes, rows `vx vy vz wx wy wz`.
    fn jacobian0(&self, q: &[f64; NQ]) -> [[f64; N]; 6];

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    fn fkine(&self, q: &[f64; NQ]) -> [[f64; 4]; 4];
}

/// The axes (and the point) a frame's Jacobian, velocity and acceleration are expressed in:
/// Pinocchio's `ReferenceFrame`, with its meanings. The frame functions of a crate from
/// `symdyn build` take its own copy of this enum; the derive's take this one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ReferenceFrame {
    /// The frame's own axes, at its origin (the body twist).
    Local,
    /// The world's axes, at the world's origin (the spatial twist: the velocity of the body
    /// point passing through the world's origin).
    World,
    /// The world's axes, at the frame's origin: the linear part is the origin's velocity in
    /// the world (what `jacobian0` gives of the tool).
    #[default]
    LocalWorldAligned,
}
