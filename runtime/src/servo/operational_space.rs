//! Operational-space control (Khatib 1987): the origin of one frame driven along a straight
//! line to a Cartesian target as a task-space impedance, and the joints' remaining freedom
//! held at a posture through the dynamically consistent null space. Beyond the book; built
//! on the model's frame functions ([`Frames`]) and `M`, `M⁻¹` and the bias of [`Dynamics`].
//!
//! With `J` the frame's linear Jacobian in world axes (`LocalWorldAligned`), `x` its origin
//! and `J̇ q̇` the drift, each sample computes
//!
//! ```text
//! ẍ* = ẍ_d + Kp (x_d − x) + Kd (ẋ_d − J q̇)           the task's demanded acceleration
//! Λ  = (J M⁻¹ Jᵀ)⁻¹,   J̄ = M⁻¹ Jᵀ Λ                    task inertia, consistent inverse
//! F  = Λ (ẍ* − J̇ q̇)                                   the task force
//! τ₀ = M (Kp₀ (q₀ − q) − Kd₀ q̇)                        the posture law
//! τ  = Jᵀ F + (I − Jᵀ J̄ᵀ) τ₀ + C(q, q̇) q̇ + G(q) + friction feed-forward
//! ```
//!
//! on encoder-quantised angles and the λ-filtered velocity estimate of computed torque.
//!
//! so that, on an exact model, the frame's acceleration `J q̈ + J̇ q̇` is `ẍ*` whatever `τ₀`
//! is: the posture law acts only in the task's null space.

use crate::linalg::{all_finite, clamp, inverse_spd};
use crate::model::{Dynamics, Frames, ReferenceFrame};
use crate::plant::{Arm, Friction};
use crate::servo::Quintic;
use crate::servo::measurement::{VelocityFilter, quantised};
use crate::sim::Block;

/// The controller for an `N`-joint arm moving one frame's origin along a quintic straight
/// line. A singular task ([`task_inertia`](OperationalSpace::task_inertia) `None`: `J M⁻¹
/// Jᵀ` not positive definite or nearly singular, or anything not finite) drops the task
/// for that sample: the torque is the posture law's and the bias alone.
#[derive(Debug, Clone, Copy)]
pub struct OperationalSpace<const N: usize> {
    /// Sample period, s (2 ms, as computed torque's §8.1.5).
    pub period: f64,
    /// The frame, its index in the model's [`Frames`].
    pub frame: usize,
    /// The origin's path, per world axis `x, y, z` (m): one quintic each, all of the same
    /// duration, so the path is the straight line between their starts and ends.
    pub path: [Quintic; 3],
    /// Task stiffness, 1/s² (the acceleration per metre of error; `Λ` makes it a force).
    pub kp: f64,
    /// Task damping, 1/s.
    pub kd: f64,
    /// The posture the null space holds, rad (or m).
    pub posture: [f64; N],
    /// Posture stiffness, 1/s².
    pub null_kp: f64,
    /// Posture damping, 1/s.
    pub null_kd: f64,
    /// Velocity filter pole λ (eq. 8.37: 0.85).
    pub lambda: f64,
    /// Fraction of the friction fed forward (0.8 as in §8.1.5).
    pub friction_scale: f64,
    /// Below this speed (rad/s) the joint velocity `J̄ (ẋ_d + Kp/Kd (x_d − x))` that the path
    /// and the error ask for, rather than the estimate, drives the friction feed-forward (as
    /// computed torque's θ̇min): at rest it pushes towards the target, so stiction leaves
    /// a smaller error.
    pub min_speed: [f64; N],
    /// Encoder resolution per joint (link units per count; 0 for none).
    pub resolution: [f64; N],
    /// Per joint: gear ratio and motor friction for the feed-forward.
    pub friction: [(f64, Friction); N],
    /// Torque limit per joint (the output is clamped to ±limit).
    pub limit: [f64; N],
    filter: VelocityFilter<N>,
}

impl<const N: usize> OperationalSpace<N> {
    /// A controller of frame `frame` along `path`, holding `posture` in the null space, with
    /// critically damped gains (task: Kp 2e3 1/s² as computed torque's, Kd 2√Kp ≈ 89 1/s;
    /// posture: Kp₀ 100, Kd₀ 20), 2 ms, λ 0.85, 80 % friction fed forward.
    pub fn new(
        frame: usize,
        path: [Quintic; 3],
        posture: [f64; N],
        friction: [(f64, Friction); N],
        resolution: [f64; N],
        limit: [f64; N],
    ) -> OperationalSpace<N> {
        let kp: f64 = 2e3;
        OperationalSpace {
            period: 0.002,
            frame,
            path,
            kp,
            kd: 2.0 * libm::sqrt(kp),
            posture,
            null_kp: 100.0,
            null_kd: 20.0,
            lambda: 0.85,
            friction_scale: 0.8,
            min_speed: core::array::from_fn(|i| 2.0 * resolution[i] / 0.002),
            resolution,
            friction,
            limit,
            filter: VelocityFilter::new(),
        }
    }

    /// The filtered velocity estimate.
    pub fn velocity(&self) -> [f64; N] {
        self.filter.velocity()
    }

    /// The demanded position, velocity and acceleration of the origin at time `t`.
    pub fn demand(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let at = self.path.map(|p| p.at(t));
        (at.map(|a| a.0), at.map(|a| a.1), at.map(|a| a.2))
    }

    /// One control sample at time `t` from measured joint positions, with `model` as the
    /// controller's model of the arm.
    pub fn control<D: Dynamics<N> + Frames<N>>(
        &mut self,
        model: &D,
        t: f64,
        measured: &[f64; N],
    ) -> [f64; N] {
        let v = self.filter.update(measured, self.period, self.lambda);
        let q = measured;
        let lwa = ReferenceFrame::LocalWorldAligned;
        let pose = model.frame_pose(self.frame, q);
        let j6 = model.frame_jacobian(self.frame, q, lwa);
        let drift = model.frame_jdot_qd(self.frame, q, &v, lwa);
        let j = [j6[0], j6[1], j6[2]];
        let mut tau = model.bias(q, &v);
        // The posture law.
        let a0: [f64; N] =
            core::array::from_fn(|c| self.null_kp * (self.posture[c] - q[c]) - self.null_kd * v[c]);
        let tau0 = model.inertia_times(q, &a0);
        let (xd, vd, ad) = self.demand(t);
        let mut demand_v = [0.0; N];
        let task = task_inertia(&j, &model.inverse_inertia(q));
        if let Some((b, lambda)) = task.filter(|_| all_finite(&[drift])) {
            let jbar: [[f64; 3]; N] = core::array::from_fn(|i| {
                core::array::from_fn(|c| (0..3).map(|k| b[i][k] * lambda[k][c]).sum())
            });
            let (mut acc, mut wanted) = ([0.0; 3], [0.0; 3]);
            for k in 0..3 {
                let e = xd[k] - pose[k][3];
                let xdot: f64 = (0..N).map(|m| j[k][m] * v[m]).sum();
                acc[k] = ad[k] + self.kp * e + self.kd * (vd[k] - xdot) - drift[k];
                // The velocity that would close the error at the loop's own rate.
                wanted[k] = vd[k] + if self.kd > 0.0 { self.kp / self.kd * e } else { 0.0 };
            }
            let force: [f64; 3] =
                core::array::from_fn(|r| (0..3).map(|c| lambda[r][c] * acc[c]).sum());
            // J̄ᵀ τ₀, the posture law's part in the task, taken out of it.
            let leak: [f64; 3] =
                core::array::from_fn(|k| (0..N).map(|i| jbar[i][k] * tau0[i]).sum());
            for i in 0..N {
                tau[i] += tau0[i] + (0..3).map(|k| j[k][i] * (force[k] - leak[k])).sum::<f64>();
                demand_v[i] = (0..3).map(|k| jbar[i][k] * wanted[k]).sum();
            }
        } else {
            for i in 0..N {
                tau[i] += tau0[i];
            }
        }
        for i in 0..N {
            let speed = if libm::fabs(v[i]) < self.min_speed[i] { demand_v[i] } else { v[i] };
            let (g, f) = self.friction[i];
            let s = tau[i] + self.friction_scale * g * f.moving(g * speed);
            tau[i] = clamp(s, -self.limit[i], self.limit[i]);
        }
        tau
    }
}

impl<const N: usize> OperationalSpace<N> {
    /// The task-space inertia `Λ` (3 × 3) of the frame's position at `q` (`J` the linear
    /// rows of its `LocalWorldAligned` Jacobian), or `None` where the task is singular —
    /// `J M⁻¹ Jᵀ` not positive definite, or nearly singular (its determinant over its
    /// largest entry cubed at most 1e-9): what [`control`](OperationalSpace::control) runs
    /// on, and where it drops the task.
    pub fn task_inertia<D: Dynamics<N> + Frames<N>>(
        &self,
        model: &D,
        q: &[f64; N],
    ) -> Option<[[f64; 3]; 3]> {
        let j6 = model.frame_jacobian(self.frame, q, ReferenceFrame::LocalWorldAligned);
        task_inertia(&[j6[0], j6[1], j6[2]], &model.inverse_inertia(q)).map(|(_, lambda)| lambda)
    }
}

/// `N` × 3, a task's `M⁻¹ Jᵀ` or `J̄`.
type Columns<const N: usize> = [[f64; 3]; N];

/// `(B, Λ)` of the task with Jacobian rows `j` and `M⁻¹ = minv`: `B = M⁻¹ Jᵀ`, `A = J B`,
/// `Λ = A⁻¹`; `None` unless `A` is positive definite with its determinant over its largest
/// entry cubed above 1e-9 (`A` is positive semi-definite by construction, so that is its
/// conditioning) and everything is finite.
fn task_inertia<const N: usize>(
    j: &[[f64; N]; 3],
    minv: &[[f64; N]; N],
) -> Option<(Columns<N>, [[f64; 3]; 3])> {
    let b: [[f64; 3]; N] = core::array::from_fn(|i| {
        core::array::from_fn(|k| (0..N).map(|c| minv[i][c] * j[k][c]).sum())
    });
    let a: [[f64; 3]; 3] =
        core::array::from_fn(|r| core::array::from_fn(|c| (0..N).map(|m| j[r][m] * b[m][c]).sum()));
    let scale = a.iter().flatten().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
    let s = a.map(|row| row.map(|x| x / scale));
    let det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1])
        - s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0])
        + s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
    if !(scale > 0.0 && scale.is_finite() && det > 1e-9 && all_finite(&b)) {
        return None;
    }
    let lambda = inverse_spd(&a);
    all_finite(&lambda).then_some((b, lambda))
}

impl<const N: usize, D: Dynamics<N> + Frames<N>> Block<Arm<N, D>> for OperationalSpace<N> {
    fn period(&self) -> f64 {
        self.period
    }

    fn update(&mut self, t: f64, plant: &Arm<N, D>, input: &mut [f64; N]) {
        let measured = quantised(&plant.state.q, &self.resolution);
        *input = self.control(&plant.model, t, &measured);
    }
}
