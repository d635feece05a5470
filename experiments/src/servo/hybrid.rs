//! Hybrid visual control of joint 1 (§8.1.6): the computed-torque swing until the target is
//! in view, then a 20 ms visual PD(+I) law over the computed-torque velocity loop.

use symdyn_compiler::Robot;
use symdyn_runtime::{Arm, Camera, ComputedTorque, Hybrid, Kinematics, Quintic};

use super::check_duration;
use crate::plant::{ArmDrives, Puma, QN};
use crate::series::{columns, merit};
use crate::{Error, Series, num};

/// The §8.1.6 experiment's set-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HybridSetup {
    /// The target's lateral offset from the swing's end, m, at the camera's radius (None:
    /// where the book's arm came to rest, θ1 = −0.0884 rad).
    pub target: Option<f64>,
    /// Simulated time, s (default 0.8).
    pub duration: f64,
}

impl Default for HybridSetup {
    fn default() -> Self {
        HybridSetup { target: None, duration: 0.8 }
    }
}

/// What a hybrid run did.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridRun {
    /// Time, s; joint-1 demand and angle, rad; velocity, rad/s; centroid, pixel (NaN when
    /// not reported); torque, N·m.
    pub rows: Vec<Vec<f64>>,
    /// When control passed to vision, s.
    pub switched_at: f64,
    /// When the target first came into view, s.
    pub seen_at: f64,
    /// From when the centroid stays within a pixel of the goal, s.
    pub settled_at: f64,
    /// The radius of camera rotation, m.
    pub radius: f64,
    /// The target's lateral offset from the swing's end, m.
    pub target: f64,
    /// The visual gains iKp (rad/s per pixel), iKv (rad/s per pixel/s), iKi (rad/s per
    /// pixel·s).
    pub gains: (f64, f64, f64),
    /// The linear design's spectral radius.
    pub spectral_radius: f64,
}

/// The §8.1.6 experiment: joint 1 swings from 0.5 rad to 0 in 0.5 s under computed torque
/// at the nominal pose; the target sits `target` m (laterally, at the camera's radius) from
/// where the swing ends — by default where the book's arm came to rest, θ1 = −0.0884 rad
/// (the book also says "approximately 20 mm", which at this pose's radius would be
/// −0.033 rad: the two printed numbers disagree). Klens = 0.766 mm/pixel; the visual PD
/// gains (set "empirically" in the book) are those of [`hybrid_gains`]. The arm is the
/// committed generated Puma with `robot`'s drives; an error if one is incomplete.
pub fn hybrid(robot: &Robot, setup: &HybridSetup) -> Result<HybridRun, Error> {
    check_duration(setup.duration)?;
    if setup.target.is_some_and(|t| !(t.is_finite() && t.abs() <= 1.0)) {
        return Err(Error::setup("hybrid: the target's offset must be finite, at most 1 m"));
    }
    let (target, duration) = (setup.target, setup.duration);
    let q0 = QN;
    let ArmDrives { friction, limit, resolution } = ArmDrives::<6>::of(robot)?;
    // Every drive complete (the limits are the current limits), as the book's arm's are.
    for j in 0..6 {
        crate::plant::drive(robot, j)?;
    }
    let start = 0.5;
    let trajectory: [Quintic; 6] = core::array::from_fn(|i| Quintic {
        start: q0[i] + if i == 0 { start } else { 0.0 },
        end: q0[i],
        duration: 0.5,
    });
    let t = Puma.fkine(&q0);
    let radius = t[0][3].hypot(t[1][3]);
    let target = target.unwrap_or(-0.0884 * radius);
    let klens = 1.0 / 0.766e-3; // pixel per metre
    let field = 0.02;
    let gains = hybrid_gains(radius * klens, field, 30.0);
    let spectral_radius = hybrid_spectral_radius(radius * klens, field, 30.0, gains);
    let mut start_q = q0;
    start_q[0] += start;
    let mut arm: Arm<6, Puma> = Arm::new(Puma, start_q, friction);
    let ct = ComputedTorque::new(trajectory, friction, resolution, limit);
    let camera = Camera { klens, ..Camera::BOOK };
    let mut hy = Hybrid::new(ct, 0, (camera, radius, target), (gains.0, gains.1));
    hy.ki = gains.2;
    let mut tau = [0.0; 6];
    let mut rows = Vec::new();
    let mut seen_at = f64::NAN;
    let mut k = 0;
    let report = symdyn_runtime::run(
        &mut arm,
        &mut [&mut hy],
        &mut tau,
        2e-4,
        duration,
        &mut |t, plant, input| {
            k += 1;
            if k % 5 == 0 {
                let (qd, _, _) = trajectory[0].at(t);
                rows.push(vec![t, qd, plant.state.q[0], plant.state.qd[0], f64::NAN, input[0]]);
            }
        },
    );
    if report.fault {
        return Err(Error::Fault);
    }
    // The centroid the vision system would report each field, from the logged angle (the
    // controller's own view is one field older).
    for r in rows.iter_mut() {
        let at_field = ((r[0] / field).round() * field - r[0]).abs() < 1e-9;
        if at_field {
            r[4] = camera.measure(target - radius * r[2], 0.0).map_or(f64::NAN, |m| m.0);
            if seen_at.is_nan() && r[4].is_finite() {
                seen_at = r[0];
            }
        }
    }
    let fields: Vec<&Vec<f64>> = rows.iter().filter(|r| r[4].is_finite()).collect();
    let settled_at = fields
        .iter()
        .rposition(|r| r[4].abs() > 1.0)
        .map_or(seen_at, |i| fields.get(i + 1).map_or(f64::NAN, |r| r[0]));
    Ok(HybridRun {
        switched_at: hy.switched_at().unwrap_or(f64::NAN),
        seen_at,
        settled_at,
        radius,
        target,
        gains,
        spectral_radius,
        rows,
    })
}

/// The visual gains `(iKp, iKv, iKi)` of eq. 8.38 plus the integral the book found
/// "helpful in the longer term in bringing the robot to the destination" against friction,
/// chosen to make the linear loop's slowest pole as fast as it can be (least spectral
/// radius, by a refined grid search). The loop, per field `T`: the centroid `x = −G θ`
/// (`G` pixel/rad) reported one field late; `v = iKp x + iKv (x − x₋₁)/T + iKi T Σ x`; the
/// computed-torque velocity loop a first-order lag of rate `a` (its Kv = 30/s) before the
/// integrator, zero-order-hold discretised: `θ/v = (b1 z + b0)/((z − 1)(z − p))`,
/// `p = e^(−aT)`. Characteristic polynomial, with `g1 = G·iKp`, `g2 = G·iKv/T`,
/// `g3 = G·iKi·T`: `z²(z − 1)²(z − p) + (b1 z + b0)(g1 z(z − 1) + g2 (z − 1)² + g3 z²)`.
pub fn hybrid_gains(g: f64, t: f64, a: f64) -> (f64, f64, f64) {
    let radius = |k: [f64; 3]| hybrid_radius(t, a, k);
    let (mut best, mut k) = (f64::INFINITY, [0.0; 3]);
    let (mut lo, mut hi) = ([0.0; 3], [2.0 / t, 2.0 / t, 0.4 / t]);
    for _ in 0..6 {
        for i in 0..=12 {
            for j in 0..=12 {
                for l in 0..=12 {
                    let x = [
                        lo[0] + (hi[0] - lo[0]) * i as f64 / 12.0,
                        lo[1] + (hi[1] - lo[1]) * j as f64 / 12.0,
                        lo[2] + (hi[2] - lo[2]) * l as f64 / 12.0,
                    ];
                    let r = radius(x);
                    if r < best {
                        (best, k) = (r, x);
                    }
                }
            }
        }
        for i in 0..3 {
            let w = (hi[i] - lo[i]) / 5.0;
            (lo[i], hi[i]) = ((k[i] - w).max(0.0), k[i] + w);
        }
    }
    (k[0] / g, k[1] * t / g, k[2] / (g * t))
}

/// The spectral radius of the [`hybrid_gains`] loop model for gains `(iKp, iKv, iKi)`.
pub fn hybrid_spectral_radius(g: f64, t: f64, a: f64, k: (f64, f64, f64)) -> f64 {
    hybrid_radius(t, a, [k.0 * g, k.1 * g / t, k.2 * g * t])
}

fn hybrid_radius(t: f64, a: f64, k: [f64; 3]) -> f64 {
    let p = (-a * t).exp();
    let (b1, b0) = (t - (1.0 - p) / a, (1.0 - p) / a - p * t);
    // Controller numerator, highest power first: z², z, 1.
    let c = [k[0] + k[1] + k[2], -k[0] - 2.0 * k[1], k[1]];
    // z²(z − 1)²(z − p) = z⁵ − (2 + p) z⁴ + (1 + 2p) z³ − p z².
    let mut ch = [1.0, -(2.0 + p), 1.0 + 2.0 * p, -p, 0.0, 0.0];
    for (i, ci) in c.iter().enumerate() {
        ch[2 + i] += b1 * ci;
        ch[3 + i] += b0 * ci;
    }
    let mut out = [symdyn_runtime::Complex::default(); 15];
    let n = symdyn_runtime::roots(&ch, &mut out);
    out[..n].iter().map(|z| z.abs()).fold(0.0, f64::max)
}

impl HybridRun {
    /// The run as a series: demand, angle, speed, centroid and torque of joint 1, with the
    /// times, gains and final angle as figures of merit.
    pub fn series(&self) -> Series {
        Series {
            title: format!(
                "joint 1 hybrid visual control (§8.1.6): 0.5 rad to 0 quintic in 0.5 s under computed torque, then θ̇d = iKp iX + iKv iẊ̂ + iKi ∫iX every 20 ms (gains for the least spectral radius); target {} mm past the swing's end, r = {} m, Klens 0.766 mm/pixel",
                num(self.target * 1e3),
                num(self.radius)
            ),
            x: "t_s",
            columns: columns(&["q_demand_rad", "q_rad", "qd_rad_s", "centroid_px", "torque_Nm"]),
            summary: vec![
                merit("seen_at", self.seen_at, "s"),
                merit("switched_at", self.switched_at, "s"),
                merit("settled_within_1px_at", self.settled_at, "s"),
                merit("final_angle", self.final_angle(), "rad"),
                merit("iKp", self.gains.0, "rad/s per pixel"),
                merit("iKv", self.gains.1, "rad/s per pixel/s"),
                merit("iKi", self.gains.2, "rad/s per pixel·s"),
                merit("design_spectral_radius", self.spectral_radius, ""),
            ],
            rows: self.rows.clone(),
        }
    }

    /// Joint 1's angle at the end of the run, rad.
    pub fn final_angle(&self) -> f64 {
        self.rows.last().map_or(f64::NAN, |r| r[2])
    }
}

#[cfg(test)]
mod tests {
    /// The visual loop of [`super::hybrid_gains`] simulated directly: the first-order
    /// velocity lag and the integrator integrated finely between 20 ms controller samples,
    /// the centroid reported a field late. The error must decay at the design's spectral
    /// radius, which must be well inside the unit circle.
    #[test]
    fn the_hybrid_gains_make_the_linear_loop_decay_at_their_spectral_radius() {
        let (g, t, a) = (1000.0, 0.02, 30.0);
        let (kp, kv, ki) = super::hybrid_gains(g, t, a);
        assert!(kp > 0.0 && kv > 0.0 && ki > 0.0);
        let (mut theta, mut vel) = (-0.1, 0.0); // x = −G θ = 100 px
        let (mut exposed, mut previous, mut integral) = (None, None, 0.0);
        let mut demand = 0.0;
        let mut peaks = Vec::new();
        for field in 0..120 {
            let x: f64 = -g * theta;
            let r: Option<f64> = exposed;
            exposed = Some(x);
            if let Some(xr) = r {
                integral += xr * t;
                let rate = previous.map_or(0.0, |p: f64| (xr - p) / t);
                demand = kp * xr + kv * rate + ki * integral;
                previous = Some(xr);
            }
            for _ in 0..2000 {
                let h = t / 2000.0;
                vel += h * a * (demand - vel);
                theta += h * vel;
            }
            if field % 20 == 19 {
                peaks.push(x.abs().max(1e-300));
            }
        }
        // Over 20 fields the error shrinks by about ρ²⁰ (ρ ≈ 0.7: 1e-3), a slower decay
        // would mean the design's polynomial is not this loop's.
        let rho = super::hybrid_spectral_radius(g, t, a, (kp, kv, ki));
        assert!(rho < 0.75, "{rho}");
        let measured = (peaks[4] / peaks[2]).powf(1.0 / 40.0);
        assert!(
            (measured - rho).abs() < 0.03,
            "decay {measured} per field vs ρ = {rho}: {peaks:?}"
        );
    }
}
