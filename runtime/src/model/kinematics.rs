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

/// A robot's named frames (the ones a crate was built with, `symdyn build --frames`), by
/// index: what a task-space controller needs of the frame it moves. No defaults: every
/// function is the model's own. They do not depend on inertial parameters, so
/// [`WithParameters`](crate::WithParameters) passes them through.
///
/// A frame index at or past [`frame_count`](Frames::frame_count) gives NaN everywhere,
/// never a panic.
pub trait Frames<const N: usize, const NQ: usize = N> {
    /// How many frames have functions.
    fn frame_count(&self) -> usize;

    /// Frame `frame`'s name, as the model file gives it (`None` past the last).
    fn frame_name(&self, frame: usize) -> Option<&str>;

    /// The index of the frame named `name`, if it has functions.
    fn frame_index(&self, name: &str) -> Option<usize> {
        (0..self.frame_count()).find(|&f| self.frame_name(f) == Some(name))
    }

    /// The world → frame transform, homogeneous.
    fn frame_pose(&self, frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4];

    /// The frame's Jacobian in `reference`, rows linear then angular: its spatial velocity
    /// is `J q̇`.
    fn frame_jacobian(
        &self,
        frame: usize,
        q: &[f64; NQ],
        reference: ReferenceFrame,
    ) -> [[f64; N]; 6];

    /// The drift `J̇ q̇`: the frame's classical acceleration at `q̈ = 0` (in
    /// [`LocalWorldAligned`](ReferenceFrame::LocalWorldAligned) its linear part is the
    /// origin's `p̈ − J q̈`), linear then angular.
    fn frame_jdot_qd(
        &self,
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; N],
        reference: ReferenceFrame,
    ) -> [f64; 6];
}
