//! The feedback compensators' runs: the single-rate model, the linear multi-rate model
//! (vision 20 ms, setpoints 14 ms on the robot's own clock) and the non-linear one (the
//! Unimate position loop on the stick–slip axis).

use symdyn_runtime::{
    Axis, Camera, DelayAxis, HostAxis, MultiRate, PositionLoop, SingleRate, UnimateAxis,
};

use super::compensators::compensator;
use super::run::Run;
use super::setup::{FixationSetup, LoopModel, TR, TV};
use crate::Error;

/// A feedback compensator's run on the single-rate, multi-rate or non-linear model.
pub(crate) fn feedback(pan: &Axis, setup: &FixationSetup) -> Result<Run, Error> {
    let camera = Camera { klens: setup.klens, ..Camera::BOOK };
    let comp = compensator(setup, Camera { klens: setup.design_klens, ..Camera::BOOK })?;
    let mut single = SingleRate::new(camera, setup.kp * TV / TR);
    single.compensator = comp;
    let (dominant_pole_hz, dominant_pole_abs) =
        (single.dominant_pole_hz(), single.dominant_pole().abs());
    let fields = (setup.duration / TV).round() as usize;
    let mut rows = Vec::with_capacity(fields);
    match setup.model {
        LoopModel::SingleRate => {
            let latency_ms = single.latency_fields().map_or(f64::NAN, |k| k as f64 * TV * 1e3);
            for k in 0..fields {
                let t = k as f64 * TV;
                let xt = setup.target_at(t);
                let reported = single.field(xt);
                rows.push([t, xt, single.xr, reported.unwrap_or(f64::NAN), f64::NAN, f64::NAN]);
            }
            Ok(Run { rows, latency_ms, dominant_pole_hz, dominant_pole_abs, phase: None })
        }
        // The two clocks are unsynchronised: the seed picks the robot clock's phase.
        LoopModel::MultiRate => {
            let phase = robot_phase(setup.seed);
            let dt = 1e-4;
            let make = || MultiRate::new(camera, comp.reset(), DelayAxis::new(TR), (TV, phase), dt);
            let latency_ms = latency(make(), dt) * 1e3;
            multirate_rows(make(), setup, &mut rows);
            Ok(Run { rows, latency_ms, dominant_pole_hz, dominant_pole_abs, phase: Some(phase) })
        }
        LoopModel::Nonlinear => {
            let phase = robot_phase(setup.seed);
            let dt = 1e-5;
            let axis = *pan;
            let make = || {
                let pl = PositionLoop::new(16, true);
                MultiRate::new(camera, comp.reset(), UnimateAxis::new(axis, pl), (TV, phase), dt)
            };
            let latency_ms = latency(make(), dt) * 1e3;
            multirate_rows(make(), setup, &mut rows);
            Ok(Run { rows, latency_ms, dominant_pole_hz, dominant_pole_abs, phase: Some(phase) })
        }
    }
}

/// The robot clock's phase against the camera's, s: uniform over a setpoint period,
/// from the seed.
fn robot_phase(seed: u64) -> f64 {
    (splitmix(seed) >> 11) as f64 / (1u64 << 53) as f64 * TR
}

/// The field rows of a multi-rate run.
fn multirate_rows<A: HostAxis>(
    mut lp: MultiRate<A>,
    setup: &FixationSetup,
    rows: &mut Vec<[f64; 6]>,
) {
    lp.exposure = setup.exposure;
    let steps = (setup.duration / lp.dt).round() as usize;
    for _ in 0..steps {
        let t = lp.time();
        let field = lp.field_due();
        let xt = setup.target_at(t);
        let reported = lp.step(xt);
        if field {
            let e = reported.unwrap_or(f64::NAN);
            rows.push([t, xt, lp.axis.angle(), e, f64::NAN, f64::NAN]);
        }
    }
}

/// Seconds from a small target step at the first field to the camera's first motion
/// (NaN if it does not move within 1 s).
fn latency<A: HostAxis>(mut lp: MultiRate<A>, dt: f64) -> f64 {
    while !lp.field_due() {
        lp.step(0.0);
    }
    let start = lp.time();
    let rest = lp.axis.angle();
    while lp.time() < start + 1.0 {
        lp.step(2e-2);
        if (lp.axis.angle() - rest).abs() > 1e-7 {
            return lp.time() - dt - start;
        }
    }
    f64::NAN
}

/// splitmix64: one well-mixed 64-bit value from the seed.
fn splitmix(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
