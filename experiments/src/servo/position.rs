//! The Unimate digital position loop (§2.3.6) over the analog velocity loop: moves (a step
//! or the joint-1 swing of Fig. 8.3) and the frequency response.

use symdyn_compiler::Robot;
use symdyn_runtime::{Axis, Drive, PositionLoop, Quintic, T_SERVO, VelocityLoop};

use super::check_duration;
use super::frequency::{Correlator, corner, sweep, whole_periods};
use crate::plant::{joint_motor, velocity_loop};
use crate::series::{columns, merit};
use crate::{Error, Series, num};

/// What one Unimate position-loop move ended with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnimateMove {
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
/// quintic of `move_time` (a step when 0), host setpoints every 16 servo periods (14.8 ms),
/// simulated at 10 µs for `duration`; `log(t, demand, axis, loop)` sees every 100th step.
pub fn unimate_move(
    (d, vl): (&Drive, VelocityLoop),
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
    let period = 16.0 * T_SERVO;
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

/// A move under the Unimate position loop with its on-station integral (§2.3.6, §8.1.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnimateMoveSetup {
    /// The joint, 1-based.
    pub joint: usize,
    /// Where the move starts, link rad.
    pub from: f64,
    /// Where it ends, link rad.
    pub to: f64,
    /// The quintic's duration, s (0: a step).
    pub move_time: f64,
    /// Simulated time, s.
    pub duration: f64,
}

impl Default for UnimateMoveSetup {
    /// Fig. 8.3's swing: joint 1 from 0.5 rad to 0 in 0.5 s, 0.8 s simulated.
    fn default() -> Self {
        UnimateMoveSetup { joint: 1, from: 0.5, to: 0.0, move_time: 0.5, duration: 0.8 }
    }
}

impl UnimateMoveSetup {
    /// A step of `to` rad from 0 on `joint`, 1 s simulated.
    pub fn step(joint: usize, to: f64) -> UnimateMoveSetup {
        UnimateMoveSetup { joint, from: 0.0, to, move_time: 0.0, duration: 1.0 }
    }
}

/// The move simulated (the motor with the link's inertia at the rest pose): demand, angle,
/// speed, the DAC voltage and the velocity demand over time; the peak speed and the final
/// error in encoder counts.
pub fn position_move(robot: &Robot, setup: &UnimateMoveSetup) -> Result<Series, Error> {
    check_duration(setup.duration)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    if d.encoder <= 0.0 {
        return Err(Error::setup(format!("joint {} has no encoder in the model", j + 1)));
    }
    let vl = velocity_loop(robot, j, &d)?;
    let (from, to, g) = (setup.from, setup.to, d.gear);
    let mut rows = Vec::new();
    let result = unimate_move(
        (&d, vl),
        inertia,
        (from, to, setup.move_time),
        (setup.duration, true),
        &mut |t, demand, axis, pl| {
            rows.push(vec![
                t,
                demand,
                axis.theta / g,
                axis.omega / g,
                pl.dac(),
                pl.velocity_demand(),
            ]);
        },
    );
    Ok(Series {
        title: format!(
            "joint {} under the Unimate position loop (924 µs, setpoints every 14.8 ms, on-station integral), {} to {} rad",
            j + 1,
            num(from),
            num(to)
        ),
        x: "t_s",
        columns: columns(&["q_demand_rad", "q_rad", "qd_rad_s", "v_dac_V", "velocity_demand_V"]),
        rows,
        summary: vec![
            merit("peak_speed", result.peak_speed, "rad/s"),
            merit("final_error", result.final_error, "encoder counts"),
        ],
    })
}

/// The position loop's response to a sinusoidal setpoint (Fig. 2.24's loop, integral off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionFrequencySetup {
    /// The joint, 1-based (default 6).
    pub joint: usize,
    /// The setpoint sine's amplitude, link rad (default 0.2°), on a 0.2 rad/s ramp that
    /// keeps the joint moving one way (stiction aside, as the book's linear analysis is).
    pub amplitude: f64,
}

impl Default for PositionFrequencySetup {
    fn default() -> Self {
        PositionFrequencySetup { joint: 6, amplitude: 0.2f64.to_radians() }
    }
}

/// The Unimate position loop's frequency response over 0.5–30 Hz, host setpoints every
/// 14.8 ms: gain (dB), phase (degrees) and the −3 dB point.
pub fn position_frequency(robot: &Robot, setup: &PositionFrequencySetup) -> Result<Series, Error> {
    super::check_amplitude("amplitude", setup.amplitude, true)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    if d.encoder <= 0.0 {
        return Err(Error::setup(format!("joint {} has no encoder in the model", j + 1)));
    }
    let vl = velocity_loop(robot, j, &d)?;
    let amplitude = setup.amplitude;
    let g = d.gear;
    let counts = |q: f64| q * g / d.count();
    let period = 16.0 * T_SERVO;
    let mut rows = Vec::new();
    for f in sweep(0.5, 30.0, 16) {
        let mut axis = Axis::new(inertia, d);
        let mut pl = PositionLoop::new(16, false);
        pl.velocity_loop = vl;
        pl.hold(0.0);
        let (dt, duration) = (1e-5, whole_periods(f, 1.0, 12.0, 3.0));
        let ramp = 0.2; // rad/s
        let w = std::f64::consts::TAU * f;
        let mut c = Correlator::new(f);
        for k in 0..(duration / dt).round() as usize {
            let t = k as f64 * dt;
            let i = pl.step(dt, &axis, &mut |n| {
                let ts = n as f64 * period;
                counts(ramp * ts + amplitude * (w * ts).sin())
            });
            axis.step(dt, d.current(i, axis.omega), 0.0);
            if t >= duration / 3.0 {
                c.add(t + dt, axis.theta / g - ramp * (t + dt));
            }
        }
        let (db, phase) = c.result(amplitude);
        rows.push(vec![f, db, phase]);
    }
    let corner = corner(&rows, -3.0);
    Ok(Series {
        title: format!(
            "joint {} Unimate position loop (no integral), frequency response ({} rad setpoint sine on a 0.2 rad/s ramp)",
            j + 1,
            num(amplitude)
        ),
        x: "f_Hz",
        columns: columns(&["gain_dB", "phase_deg"]),
        rows,
        summary: vec![merit("minus_3dB", corner, "Hz")],
    })
}
