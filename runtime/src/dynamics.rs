//! The rigid-body model of an `N`-joint robot, as generated code provides it.

/// The dynamics and kinematics of an `N`-joint serial robot (all associated functions:
/// the model is the type). Units are SI; joint coordinates in radians or metres.
pub trait Dynamics<const N: usize> {
    /// Number of joints.
    const DOF: usize = N;

    /// Joint torques `M(q) qdd + C(q, qd) qd + G(q)`, motor armature included, no friction.
    fn torque(q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N];

    /// Gravity torques `G(q)`.
    fn gravity(q: &[f64; N]) -> [f64; N];

    /// The joint-space inertia matrix `M(q)` (symmetric, armature included).
    fn inertia(q: &[f64; N]) -> [[f64; N]; N];

    /// Coriolis and centripetal torques `C(q, qd) qd`.
    fn coriolis(q: &[f64; N], qd: &[f64; N]) -> [f64; N];

    /// The manipulator Jacobian of the tool origin in world axes, rows `vx vy vz wx wy wz`.
    fn jacobian0(q: &[f64; N]) -> [[f64; N]; 6];

    /// Forward kinematics, world → tool, as a homogeneous matrix.
    fn fkine(q: &[f64; N]) -> [[f64; 4]; 4];

    /// `torque` under the name controllers use: the inverse dynamics.
    fn inverse_dynamics(q: &[f64; N], qd: &[f64; N], qdd: &[f64; N]) -> [f64; N] {
        Self::torque(q, qd, qdd)
    }

    /// `M(q) v`: the inertia matrix applied to a vector, without forming more than `M`.
    fn inertia_times(q: &[f64; N], v: &[f64; N]) -> [f64; N] {
        let m = Self::inertia(q);
        let mut out = [0.0; N];
        for (o, row) in out.iter_mut().zip(m.iter()) {
            *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
        }
        out
    }

    /// The kinetic energy `½ qdᵀ M(q) qd`.
    fn kinetic_energy(q: &[f64; N], qd: &[f64; N]) -> f64 {
        let mv = Self::inertia_times(q, qd);
        0.5 * mv.iter().zip(qd).map(|(a, b)| a * b).sum::<f64>()
    }
}
