//! The analog velocity loop (§2.3.5, eq. 2.77): step and frequency responses; and current
//! mode (Fig. 2.27), the host setting the motor current directly.

use symdyn_compiler::Robot;
use symdyn_runtime::{Axis, VelocityLoop};

use super::frequency::{Correlator, corner};
use super::{check_amplitude, check_duration};
use crate::plant::{joint_motor, velocity_loop};
use crate::series::{columns, merit};
use crate::{Error, Series};

/// A step of the velocity demand (§2.3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityStepSetup {
    /// The joint, 1-based (default 6, whose loop the book measured).
    pub joint: usize,
    /// The demand step, V (default 1; the demand saturates at ±10 V).
    pub volts: f64,
    /// Simulated time, s (default 0.1).
    pub duration: f64,
}

impl Default for VelocityStepSetup {
    fn default() -> Self {
        VelocityStepSetup { joint: 6, volts: 1.0, duration: 0.1 }
    }
}

/// The analog velocity loop (eq. 2.77) on `axis`, driven from rest by a `volts` demand step
/// for `duration` at step `dt`, the current through the drive's limits; `log(t, ω, i)` sees
/// every step. Returns the final motor speed and the time to 63 % of it (NaN if the motor
/// never moved).
pub fn step_response(
    (axis, vl): (&mut Axis, VelocityLoop),
    volts: f64,
    (dt, duration): (f64, f64),
    log: &mut dyn FnMut(f64, f64, f64),
) -> (f64, f64) {
    let d = axis.drive;
    let steps = (duration / dt).round() as usize;
    let mut trace = Vec::with_capacity(steps);
    for k in 0..steps {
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

/// The joint's analog velocity loop stepped from rest (motor inertia with the link's at the
/// rest pose, Table 2.12 friction): final speed, gain per volt demanded, time constant and
/// pole.
pub fn velocity_step(robot: &Robot, setup: &VelocityStepSetup) -> Result<Series, Error> {
    check_duration(setup.duration)?;
    check_amplitude("volts", setup.volts, false)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    let vl = velocity_loop(robot, j, &d)?;
    let volts = setup.volts;
    let mut axis = Axis::new(inertia, d);
    let mut rows = Vec::new();
    let mut k = 0;
    let (last, rise) =
        step_response((&mut axis, vl), volts, (1e-5, setup.duration), &mut |t, w, i| {
            k += 1;
            if k % 10 == 0 {
                rows.push(vec![t, volts, w, i]);
            }
        });
    Ok(Series {
        title: format!(
            "joint {} analog velocity loop, {volts} V step (motor inertia incl. link at q0, Table 2.12 friction){}",
            j + 1,
            if rise.is_nan() {
                " — the motor never moved: stiction holds it against this demand"
            } else {
                ""
            }
        ),
        x: "t_s",
        columns: columns(&["demand_V", "motor_speed_radm_s", "current_A"]),
        rows,
        summary: vec![
            merit("final_speed", last, "radm/s"),
            merit("gain", last / vl.demand_limit.min(volts.abs()).copysign(volts), "radm/s per V"),
            merit("time_constant", rise, "s"),
            merit("pole", 1.0 / rise, "rad/s"),
        ],
    })
}

/// Sinusoidal velocity demands over 0.3–300 Hz (§2.3.5, Fig. 2.20).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocityFrequencySetup {
    /// The joint, 1-based (default 6).
    pub joint: usize,
    /// The sine's amplitude, V (default 0.1), on a 2 V bias that keeps the motor moving one
    /// way (away from stiction: the book's effective-B linearisation).
    pub volts: f64,
}

impl Default for VelocityFrequencySetup {
    fn default() -> Self {
        VelocityFrequencySetup { joint: 6, volts: 0.1 }
    }
}

/// The analog velocity loop's frequency response: gain (dB) and phase (degrees) per
/// frequency, the low-frequency gain and the −3 dB point.
pub fn velocity_frequency(robot: &Robot, setup: &VelocityFrequencySetup) -> Result<Series, Error> {
    check_amplitude("volts", setup.volts, true)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    let vl = velocity_loop(robot, j, &d)?;
    let volts = setup.volts;
    let mut rows = Vec::new();
    for k in 0..25 {
        let f = 10f64.powf(-0.5 + 3.0 * k as f64 / 24.0); // 0.3 Hz .. 300 Hz
        let w = std::f64::consts::TAU * f;
        let mut axis = Axis::new(inertia, d);
        let bias = 2.0;
        let duration = 20.0 / f;
        let dt = (1.0 / (f * 400.0)).min(1e-4);
        let mut c = Correlator::new(f);
        for s in 0..(duration / dt).round() as usize {
            let t = s as f64 * dt;
            let v = bias + volts * (w * t).sin();
            let i = d.current(vl.current_demand(&axis, v), axis.omega);
            axis.step(dt, i, 0.0);
            // Over whole periods the bias's mean drops out of the correlation.
            if t >= duration / 2.0 {
                c.add(t + dt, axis.omega);
            }
        }
        let (db, phase) = c.result(volts);
        rows.push(vec![f, db, phase]);
    }
    let dc = rows.first().map_or(f64::NAN, |r| r[1]);
    let corner = corner(&rows, dc - 3.0);
    Ok(Series {
        title: format!(
            "joint {} analog velocity loop, frequency response ({volts} V sine on a 2 V bias)",
            j + 1
        ),
        x: "f_Hz",
        columns: columns(&["gain_dB", "phase_deg"]),
        rows,
        summary: vec![merit("low_frequency_gain", dc, "dB"), merit("minus_3dB", corner, "Hz")],
    })
}

/// A current demand step in current mode (Fig. 2.27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentStepSetup {
    /// The joint, 1-based (default 6).
    pub joint: usize,
    /// The current demand, A (default 1).
    pub amps: f64,
    /// Simulated time, s (default 1).
    pub duration: f64,
}

impl Default for CurrentStepSetup {
    fn default() -> Self {
        CurrentStepSetup { joint: 6, amps: 1.0, duration: 1.0 }
    }
}

/// The joint in current mode: the current through its limit, back EMF and the amplifier's
/// voltage saturation, the motor speeding up against its friction.
pub fn current_step(robot: &Robot, setup: &CurrentStepSetup) -> Result<Series, Error> {
    check_duration(setup.duration)?;
    check_amplitude("amps", setup.amps, false)?;
    let (j, d, inertia) = joint_motor(robot, setup.joint)?;
    let amps = setup.amps;
    let mut axis = Axis::new(inertia, d);
    let dt = 1e-4;
    let mut rows = Vec::new();
    for k in 0..(setup.duration / dt).round() as usize {
        let i = d.current(amps, axis.omega);
        axis.step(dt, i, 0.0);
        if k % 10 == 9 {
            rows.push(vec![(k + 1) as f64 * dt, amps, i, axis.omega]);
        }
    }
    let last = |k: usize| rows.last().map_or(f64::NAN, |r| r[k]);
    let summary =
        vec![merit("final_speed", last(3), "radm/s"), merit("final_current", last(2), "A")];
    Ok(Series {
        title: format!(
            "joint {} in current mode, {amps} A demand (current limit, back EMF and voltage saturation, Table 2.12 friction)",
            j + 1
        ),
        x: "t_s",
        columns: columns(&["demand_A", "current_A", "motor_speed_radm_s"]),
        rows,
        summary,
    })
}
