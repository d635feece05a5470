//! The computed-torque controller (book §2.5, eqs. 2.84–2.87; §8.1.5, eqs. 8.35–8.37):
//! `tau = M(q)(qdd_d + Kp e + Kv ė) + C(q, q̇̂) q̇̂ + G(q) + F(q̇̂)`, run at its own period on
//! measured (encoder-quantised) angles, with a filtered velocity estimate and friction
//! feed-forward scaled down.

use crate::model::Dynamics;
use crate::plant::Arm;
use crate::plant::Friction;
use crate::servo::Quintic;
use crate::servo::measurement::{VelocityFilter, quantised};
use crate::sim::Block;

/// The controller for an `N`-joint arm following one quintic per joint.
#[derive(Debug, Clone, Copy)]
pub struct ComputedTorque<const N: usize> {
    /// Sample period, s (2 ms in §8.1.5).
    pub period: f64,
    /// Position gain per joint, 1/s² (Fig. 8.10: 2e3).
    pub kp: [f64; N],
    /// Velocity gain per joint, 1/s (Fig. 8.10: 30).
    pub kv: [f64; N],
    /// Velocity filter pole λ (eq. 8.37: 0.85): `v̂ ← λ v̂ + (1 − λ) Δq/T`.
    pub lambda: f64,
    /// Fraction of the friction fed forward (0.8 in §8.1.5).
    pub friction_scale: f64,
    /// Below this speed (rad/s), the demanded rather than the estimated velocity drives the
    /// friction feed-forward (θ̇min = 2Δω, eq. 8.36).
    pub min_speed: [f64; N],
    /// Encoder resolution per joint (link radians per count; 0 for none).
    pub resolution: [f64; N],
    /// The trajectory per joint.
    pub trajectory: [Quintic; N],
    /// Per joint: gear ratio and motor friction for the feed-forward.
    pub friction: [(f64, Friction); N],
    /// Torque limit per joint (the output is clamped to ±limit).
    pub limit: [f64; N],
    /// The feed-forward form (Fig. 2.30): the model evaluated along the demanded trajectory
    /// (so it can be computed ahead) instead of at the measured state (Fig. 2.29).
    pub model_at_demand: bool,
    /// Per joint, a velocity demand (rad/s) that replaces the trajectory: the joint's
    /// position error and trajectory acceleration are dropped and it is driven as a
    /// velocity loop, `M Kv (θ̇d − θ̇̂) + …` (eq. 8.39, the hybrid visual control of §8.1.6).
    pub velocity_demand: [Option<f64>; N],
    filter: VelocityFilter<N>,
}

impl<const N: usize> ComputedTorque<N> {
    /// A controller with the book's gains (Kp 2e3, Kv 30, λ 0.85, 80 % friction) for the
    /// given trajectories, friction, resolution and limits.
    pub fn new(
        trajectory: [Quintic; N],
        friction: [(f64, Friction); N],
        resolution: [f64; N],
        limit: [f64; N],
    ) -> ComputedTorque<N> {
        let min_speed = core::array::from_fn(|i| 2.0 * resolution[i] / 0.002);
        ComputedTorque {
            period: 0.002,
            kp: [2e3; N],
            kv: [30.0; N],
            lambda: 0.85,
            friction_scale: 0.8,
            min_speed,
            resolution,
            trajectory,
            friction,
            limit,
            model_at_demand: false,
            velocity_demand: [None; N],
            filter: VelocityFilter::new(),
        }
    }

    /// The filtered velocity estimate.
    pub fn velocity(&self) -> [f64; N] {
        self.filter.velocity()
    }

    /// One control sample at time `t` from measured angles, with `model` as the controller's
    /// model of the arm.
    pub fn control<D: Dynamics<N>>(&mut self, model: &D, t: f64, measured: &[f64; N]) -> [f64; N] {
        let velocity = self.filter.update(measured, self.period, self.lambda);
        let mut acc = [0.0; N];
        let mut demand_v = [0.0; N];
        let mut demand_q = [0.0; N];
        for i in 0..N {
            let (qd, vd, ad) = self.trajectory[i].at(t);
            demand_q[i] = qd;
            demand_v[i] = vd;
            acc[i] = ad + self.kp[i] * (qd - measured[i]) + self.kv[i] * (vd - velocity[i]);
            if let Some(v) = self.velocity_demand[i] {
                let v = if v.is_finite() { v } else { 0.0 };
                demand_q[i] = measured[i];
                demand_v[i] = v;
                acc[i] = self.kv[i] * (v - velocity[i]);
            }
        }
        let (mq, mv) =
            if self.model_at_demand { (&demand_q, &demand_v) } else { (measured, &velocity) };
        let m = model.inertia(mq);
        let h = model.torque(mq, mv, &[0.0; N]);
        let mut tau = [0.0; N];
        for i in 0..N {
            let mut s = h[i];
            for j in 0..N {
                s += m[i][j] * acc[j];
            }
            let v =
                if libm::fabs(velocity[i]) < self.min_speed[i] { demand_v[i] } else { velocity[i] };
            let (g, f) = self.friction[i];
            s += self.friction_scale * g * f.moving(g * v);
            tau[i] = crate::linalg::clamp(s, -self.limit[i], self.limit[i]);
        }
        tau
    }
}

impl<const N: usize, D: Dynamics<N>> Block<Arm<N, D>> for ComputedTorque<N> {
    fn period(&self) -> f64 {
        self.period
    }

    fn update(&mut self, t: f64, plant: &Arm<N, D>, input: &mut [f64; N]) {
        let measured = quantised(&plant.state.q, &self.resolution);
        *input = self.control(&plant.model, t, &measured);
    }
}
