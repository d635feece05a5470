//! The 50 Hz digital axis-velocity loop (§7.5.1): the 3-point velocity estimator (eq. 7.37)
//! and the PI `Kv (z − 0.85)/(z − 1)` on the motor, its step and frequency responses.

use symdyn_compiler::Robot;
use symdyn_runtime::{Axis, DigitalVelocityLoop, Drive};

use super::frequency::{Correlator, corner, sweep, whole_periods};
use super::{check_amplitude, check_duration};
use crate::plant::{joint_motor, joint_motor_at, rest_pose};
use crate::series::{columns, merit};
use crate::{Error, Series};

/// The loop's sample period, s (the 50 Hz field rate).
const PERIOD: f64 = 0.02;

/// The PI gain `Kv` (A per motor rad/s) of the digital axis-velocity loop (§7.5.1) for
/// drive `d` and motor-side `inertia`, sampled every `period`: the book's closed-loop real
/// pole at 0.384 (eq. 7.41, loop gain K = 0.4833) mapped to this motor through the
/// zero-order-hold discretised `Km/(s(Js + B))` times the 3-point estimator's `3/(2T)`
/// (the book's 6.02e-4 scale is for its own units).
pub fn dvl_gain(d: &Drive, inertia: f64, period: f64) -> f64 {
    let b = d.friction.viscous.pos.max(1e-9);
    let p = b / inertia;
    let a = (-p * period).exp();
    let lead = d.km / b * (period - (1.0 - a) / p);
    let k = symdyn_runtime::dvl_gain_for_real_pole(0.384, 0.1, 1.0).unwrap_or(0.4833);
    k / (lead * 3.0 / (2.0 * period))
}

/// The motor angle the loop reads: quantised to whole encoder counts where there is one.
fn measured(axis: &Axis, count: f64) -> f64 {
    if count > 0.0 { (axis.theta / count).floor() * count } else { axis.theta }
}

/// A step of the speed demand (§7.5.1, Fig. 7.26).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DigitalStepSetup {
    /// The joint, 1-based (default 6).
    pub joint: usize,
    /// The demand, motor rad/s (default 10).
    pub speed: f64,
    /// Simulated time, s (default 1).
    pub duration: f64,
}

impl Default for DigitalStepSetup {
    fn default() -> Self {
        DigitalStepSetup { joint: 6, speed: 10.0, duration: 1.0 }
    }
}

/// The loop stepped from rest: the gain Kv, the mean speed over the last quarter and the
/// overshoot.
pub fn digital_velocity_step(robot: &Robot, setup: &DigitalStepSetup) -> Result<Series, Error> {
    check_duration(setup.duration)?;
    check_amplitude("speed", setup.speed, false)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    let (speed, duration) = (setup.speed, setup.duration);
    let kv = dvl_gain(&d, inertia, PERIOD);
    let mut axis = Axis::new(inertia, d);
    let mut dvl = DigitalVelocityLoop::new(PERIOD, kv, 0.85);
    let dt = 1e-4;
    let mut current = 0.0;
    let mut rows = Vec::new();
    let every = (PERIOD / dt).round() as usize;
    for s in 0..(duration / dt).round() as usize {
        if s % every == 0 {
            current = d.current(dvl.update(measured(&axis, d.count()), speed), axis.omega);
        }
        axis.step(dt, current, 0.0);
        if s % 10 == 9 {
            rows.push(vec![(s + 1) as f64 * dt, speed, axis.omega, current]);
        }
    }
    let tail: Vec<f64> = rows.iter().filter(|r| r[0] > 0.75 * duration).map(|r| r[2]).collect();
    let mean = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    let peak = rows.iter().map(|r| r[2]).fold(f64::NEG_INFINITY, f64::max);
    Ok(Series {
        title: format!(
            "joint {} digital axis-velocity loop (50 Hz, 3-point estimator, PI Kv (z-0.85)/(z-1)), {speed} radm/s step",
            j + 1
        ),
        x: "t_s",
        columns: columns(&["demand_radm_s", "motor_speed_radm_s", "current_A"]),
        rows,
        summary: vec![
            merit("kv", kv, "A per radm/s"),
            merit("mean_final_speed", mean, "radm/s"),
            merit("overshoot", (peak - speed) / speed * 100.0, "%"),
        ],
    })
}

/// Sinusoidal speed demands over 0.1–20 Hz (Fig. 7.27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DigitalFrequencySetup {
    /// The joint, 1-based (default 6).
    pub joint: usize,
    /// The sine's amplitude, motor rad/s (default 5), on a bias of three times it.
    pub speed: f64,
}

impl Default for DigitalFrequencySetup {
    fn default() -> Self {
        DigitalFrequencySetup { joint: 6, speed: 5.0 }
    }
}

/// The loop's response `Ω/Ωd`: gain (dB) and phase (degrees) per frequency, the −3 dB
/// point, the phase lag at the standard motion's 0.67 Hz, and the loop's parameters (so its
/// linear model can be written down beside it).
pub fn digital_velocity_frequency(
    robot: &Robot,
    setup: &DigitalFrequencySetup,
) -> Result<Series, Error> {
    frequency_at(robot, setup, &rest_pose(robot))
}

/// [`digital_velocity_frequency`] with the link's inertia at the pose `q`.
pub(crate) fn frequency_at(
    robot: &Robot,
    setup: &DigitalFrequencySetup,
    q: &[f64],
) -> Result<Series, Error> {
    check_amplitude("speed", setup.speed, true)?;
    let (j, d, inertia) = joint_motor_at(robot, setup.joint, q)?;
    let speed = setup.speed;
    let kv = dvl_gain(&d, inertia, PERIOD);
    let mut rows = Vec::new();
    for f in sweep(0.1, 20.0, 16) {
        let mut axis = Axis::new(inertia, d);
        let mut dvl = DigitalVelocityLoop::new(PERIOD, kv, 0.85);
        let bias = 3.0 * speed;
        let (dt, duration) = (1e-4, whole_periods(f, 4.0, 10.0, 2.0));
        let every = (PERIOD / dt).round() as usize;
        let w = std::f64::consts::TAU * f;
        let mut current = 0.0;
        let mut c = Correlator::new(f);
        for k in 0..(duration / dt).round() as usize {
            let t = k as f64 * dt;
            if k % every == 0 {
                current = dvl.update(measured(&axis, d.count()), bias + speed * (w * t).sin());
            }
            axis.step(dt, d.current(current, axis.omega), 0.0);
            if t >= duration / 2.0 {
                c.add(t + dt, axis.omega - bias);
            }
        }
        let (db, phase) = c.result(speed);
        rows.push(vec![f, db, phase]);
    }
    let corner = corner(&rows, -3.0);
    let lag = rows.windows(2).find(|w| w[0][0] <= 0.668 && w[1][0] > 0.668).map_or(f64::NAN, |w| {
        -(w[0][2] + (w[1][2] - w[0][2]) * (0.668 - w[0][0]) / (w[1][0] - w[0][0]))
    });
    Ok(Series {
        title: format!(
            "joint {} digital axis-velocity loop (50 Hz), frequency response ({speed} radm/s sine on a {} radm/s bias)",
            j + 1,
            3.0 * speed
        ),
        x: "f_Hz",
        columns: columns(&["gain_dB", "phase_deg"]),
        rows,
        summary: vec![
            merit("minus_3dB", corner, "Hz"),
            merit("phase_lag_at_0.67_Hz", lag, "deg"),
            merit("kv", kv, "A per radm/s"),
            merit("inertia", inertia, "kg·m² (motor side)"),
            merit("viscous", d.friction.viscous.pos, "N·m·s/radm"),
            merit("km", d.km, "N·m/A"),
        ],
    })
}
