//! What the CLI's simulation commands share: the generated Puma as a runtime type, the
//! Puma model compiled in, and a model joint's drive in the runtime's terms.

use symdyn_compiler::Robot;
use symdyn_runtime::{Axis, Drive, Friction, PositionLoop, Quintic};

use crate::Error;

/// The committed generated Puma 560 crate as a `Dynamics<6>` type.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

/// The Puma's nominal pose qn (book §2.2.4): the arm out horizontally, the wrist bent.
pub(crate) const QN: [f64; 6] = [
    0.0,
    std::f64::consts::FRAC_PI_4,
    -std::f64::consts::PI,
    0.0,
    std::f64::consts::FRAC_PI_4,
    0.0,
];

/// `robots/puma560.yaml`, compiled in so the commands run from anywhere.
pub(crate) const PUMA_MODEL: &str = include_str!("../robots/puma560.yaml");

/// Joint `j`'s motor, amplifier and friction from the model.
pub(crate) fn drive(robot: &Robot, j: usize) -> Result<Drive, Error> {
    let joint = &robot.joints[j];
    let m = joint
        .motor
        .ok_or_else(|| Error::msg(format!("joint {} has no motor in the model", j + 1)))?;
    let need = |v: Option<f64>, what: &str| {
        v.ok_or_else(|| {
            Error::msg(format!(
                "joint {}'s motor gives no {what}, which the servo models need",
                j + 1
            ))
        })
    };
    let friction = joint.friction.map_or(Friction::NONE, |f| Friction {
        b_pos: f.viscous.pos,
        b_neg: f.viscous.neg,
        tc_pos: f.coulomb.pos,
        tc_neg: f.coulomb.neg,
        ts_pos: f.stiction.pos,
        ts_neg: f.stiction.neg,
    });
    Ok(Drive {
        jm: m.jm,
        gear: m.gear,
        km: need(m.km, "Km")?,
        rm: need(m.rm, "Rm")?,
        ki: need(m.ki, "Ki")?,
        imax: need(m.imax, "imax")?,
        vmax: need(m.vmax, "vmax")?,
        encoder: m.encoder.unwrap_or(0) as f64,
        friction,
    })
}

/// Table 2.20's θ̇max for joint 1: the link speed its velocity loop holds at the ±10 V
/// demand limit, rad/s (the one entry of that table the text keeps for joint 1, §8.1.3).
pub(crate) const J1_VELOCITY_LIMIT: f64 = 1.42;

/// Joint `j`'s analog velocity loop (eq. 2.77), its motor `d`. The gains are measured on
/// the Puma's joint 6 only (Kgain 2.26, Kvel 1.75, §2.3.5) and each axis's loop gain is
/// trimmed separately (R29): for joint 1 of a Puma 560 model (its name starts with
/// `puma560`, as the YAML, MDH and URDF files' do), `Kvel` is set so that the saturated
/// demand holds the link at Table 2.20's 1.42 rad/s against its friction. Every other joint
/// keeps joint 6's gains (the Puma's other rows of Table 2.20 are lost; joint 6's measured
/// transfer function is eq. 2.79's). An error if a Puma's joint-1 drive cannot hold that
/// speed (other friction or amplifier limits).
pub(crate) fn velocity_loop(
    robot: &Robot,
    j: usize,
    d: &Drive,
) -> Result<symdyn_runtime::VelocityLoop, Error> {
    let vl = symdyn_runtime::VelocityLoop::PUMA;
    match j {
        0 if robot.name.starts_with("puma560") => vl.with_saturated_speed(d, J1_VELOCITY_LIMIT * d.gear.abs()).ok_or_else(|| {
            Error::msg(format!(
                "joint 1's velocity loop cannot be trimmed to hold Table 2.20's {J1_VELOCITY_LIMIT} rad/s: the model's friction, current limit or amplifier voltage do not allow that speed"
            ))
        }),
        _ => Ok(vl),
    }
}

/// What one Unimate position-loop move ended with.
pub(crate) struct UnimateMove {
    /// The largest link speed reached (signed), rad/s.
    pub peak_speed: f64,
    /// The final error, encoder counts.
    pub final_error: f64,
    /// The largest excursion past the destination, rad (positive; 0 if none).
    pub overshoot: f64,
    /// When the velocity demand last came off its ±10 V limit (the axis starting to
    /// decelerate), s; NaN if it never saturated.
    pub desaturated_at: f64,
}

/// One joint (motor `d`, motor-side `inertia`, velocity loop `vl`) moved from `from` to `to`
/// (link rad) under the Unimate position loop, with on-station integral if `integral`: a
/// quintic of `move_time` (a step when 0),
/// host setpoints every 16 servo periods (14.8 ms), simulated at 10 µs for `duration`;
/// `log(t, demand, axis, loop)` sees every 100th step.
pub(crate) fn unimate_move(
    (d, vl): (&Drive, symdyn_runtime::VelocityLoop),
    inertia: f64,
    (from, to, move_time): (f64, f64, f64),
    (duration, integral): (f64, bool),
    log: &mut dyn FnMut(f64, f64, &Axis, &PositionLoop),
) -> UnimateMove {
    let g = d.gear;
    let mut axis = Axis::new(inertia, *d);
    let counts = |q: f64| q * g / d.count();
    axis.theta = counts(from) * d.count();
    let mut pl = PositionLoop::new(16, integral);
    pl.velocity_loop = vl;
    pl.hold(counts(from).floor());
    let path = Quintic { start: from, end: to, duration: move_time };
    let period = 16.0 * symdyn_runtime::T_SERVO;
    let dt = 1e-5;
    let mut peak: f64 = 0.0;
    let mut overshoot: f64 = 0.0;
    let dir = if to >= from { 1.0 } else { -1.0 };
    let (mut saturated, mut desaturated_at) = (false, f64::NAN);
    for k in 0..(duration / dt).round() as usize {
        let i = pl.step(dt, &axis, &mut |n| counts(path.at(n as f64 * period).0));
        let at_limit = pl.velocity_demand().abs() >= vl.demand_limit;
        if saturated && !at_limit {
            desaturated_at = k as f64 * dt;
        }
        saturated = at_limit;
        axis.step(dt, d.current(i, axis.omega), 0.0);
        let v = axis.omega / g;
        if v.abs() > peak.abs() {
            peak = v;
        }
        overshoot = overshoot.max(dir * (axis.theta / g - to));
        if k % 100 == 99 {
            let t = (k + 1) as f64 * dt;
            log(t, path.at(t).0, &axis, &pl);
        }
    }
    UnimateMove {
        peak_speed: peak,
        final_error: (axis.theta / d.count()).floor() - counts(to).floor(),
        overshoot,
        desaturated_at,
    }
}

/// The PI gain `Kv` (A per motor rad/s) of the digital axis-velocity loop (§7.5.1) for
/// drive `d` and motor-side `inertia`, sampled every `period`: the book's closed-loop real
/// pole at 0.384 (eq. 7.41, loop gain K = 0.4833) mapped to this motor through the
/// zero-order-hold discretised `Km/(s(Js + B))` times the 3-point estimator's `3/(2T)`
/// (the book's 6.02e-4 scale is for its own units).
pub(crate) fn dvl_gain(d: &Drive, inertia: f64, period: f64) -> f64 {
    let b = d.friction.b_pos.max(1e-9);
    let p = b / inertia;
    let a = (-p * period).exp();
    let lead = d.km / b * (period - (1.0 - a) / p);
    let k = symdyn_runtime::dvl_gain_for_real_pole(0.384, 0.1, 1.0).unwrap_or(0.4833);
    k / (lead * 3.0 / (2.0 * period))
}

/// The analog velocity loop (eq. 2.77) on `axis`, driven from rest by a `volts` demand step
/// for `duration` at step `dt`, the current through the drive's limits; `log(t, ω, i)` sees
/// every step. Returns the final motor speed and the time to 63 % of it.
pub(crate) fn velocity_step(
    (axis, vl): (&mut Axis, symdyn_runtime::VelocityLoop),
    volts: f64,
    (dt, duration): (f64, f64),
    log: &mut dyn FnMut(f64, f64, f64),
) -> (f64, f64) {
    let d = axis.drive;
    let mut trace = Vec::with_capacity((duration / dt).round() as usize);
    for k in 0..(duration / dt).round() as usize {
        let i = d.current(vl.current_demand(axis, volts), axis.omega);
        axis.step(dt, i, 0.0);
        let t = (k + 1) as f64 * dt;
        trace.push((t, axis.omega));
        log(t, axis.omega, i);
    }
    let last = trace.last().map_or(0.0, |p| p.1);
    if last.abs() < 1e-6 {
        // Held by stiction (or no demand): no step response to time.
        return (last, f64::NAN);
    }
    let target = (1.0 - (-1.0f64).exp()) * last;
    let rise = trace
        .iter()
        .find(|p| if last >= 0.0 { p.1 >= target } else { p.1 <= target })
        .map_or(f64::NAN, |p| p.0);
    (last, rise)
}
