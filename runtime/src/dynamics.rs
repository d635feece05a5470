//! The rigid-body model of an `N`-joint robot, as generated code provides it.

/// The dynamics and kinematics of an `N`-joint serial robot. Units are SI; joint
/// coordinates in radians or metres.
///
/// Every function takes `&self`, so a model whose parameters are known only at run time
/// (identified ones, through [`WithParameters`](crate::WithParameters)) implements it as well
/// as a fixed one. The models `symdyn build` writes ([`impl_dynamics!`](crate::impl_dynamics))
/// and the derive provide are zero-sized types whose methods ignore `self` and call
/// straight-line code: passing `&self` costs them nothing.
pub trait Dynamics<const N: usize> {
    /// Number of joints.
    const DOF: usize = N;

    /// Joint torques `M(q) qdd + C(q, qd) qd + G(q)`, motor armature included, no friction.
    fn torque(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];

    /// Gravity torques `G(q)`.
    fn gravity(&self, q: &[f64; N]) -> [f64; N];

    /// The joint-space inertia matrix `M(q)` (symmetric, armature included).
    fn inertia(&self, q: &[f64; N]) -> [[f64; N]; N];

    /// Coriolis and centripetal torques `C(q, qd) qd`.
    fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> [f64; N];

    /// The manipulator Jacobian of the tool origin in world axes, rows `vx vy vz wx wy wz`.
    fn jacobian0(&self, q: &[f64; N]) -> [[f64; N]; 6];

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    fn fkine(&self, q: &[f64; N]) -> [[f64; 4]; 4];

    /// `torque` under the name controllers use: the inverse dynamics.
    fn inverse_dynamics(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        self.torque(q, qd, qdd)
    }

    /// `M(q) v`: the inertia matrix applied to a vector, without forming more than `M`.
    fn inertia_times(&self, q: &[f64; N], v: &[f64; N]) -> [f64; N] {
        let m = self.inertia(q);
        let mut out = [0.0; N];
        for (o, row) in out.iter_mut().zip(m.iter()) {
            *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
        }
        out
    }

    /// The kinetic energy `½ qdᵀ M(q) qd`.
    fn kinetic_energy(&self, q: &[f64; N], qd: &[f64; N]) -> f64 {
        let mv = self.inertia_times(q, qd);
        0.5 * mv.iter().zip(qd).map(|(a, b)| a * b).sum::<f64>()
    }
}
