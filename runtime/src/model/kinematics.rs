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
