//! §7.4: the axis as a torque, velocity or position source under a synchronous 20 ms
//! visual loop.

use symdyn_runtime::{Axis, Camera, Compensator};

use super::run::Run;
use super::setup::{AxisMode, Controller, FixationSetup, LoopModel, TV};
use crate::Error;

/// The §7.4 experiments: joint 6 as a torque, velocity or position source (or position
/// behind an integrator) under a synchronous 20 ms visual loop, with the proportional gain
/// for ζ = 0.7 (Fig. 7.18) or Type-2 pole placement at 0.6 ± 0.4j, 0.4, 0 (§7.4.5), on the
/// linear model (`--model single-rate`) or the non-linear drive (`--model nonlinear`).
pub(crate) fn axis_mode(
    pan: &Axis,
    setup: &FixationSetup,
    camera: Camera,
    mode: AxisMode,
) -> Result<Run, Error> {
    use symdyn_runtime::{AxisMode as M, Complex, DriveAxis, LinearAxis, ModeLoop};
    let mode = match mode {
        AxisMode::Torque => M::Torque,
        AxisMode::Velocity => M::Velocity,
        AxisMode::Position => M::Position,
        AxisMode::PositionIntegral => M::PositionIntegral,
    };
    let axis = *pan;
    let d = axis.drive;
    let g2 = d.gear * d.gear;
    let linear = symdyn_runtime::AxisLinear {
        inertia: axis.inertia * g2,
        damping: d.friction.viscous.pos * g2,
        velocity_pole: symdyn_runtime::VelocityLoop::PUMA
            .linear(d.ki, d.km, axis.inertia, d.friction.viscous.pos)
            .1,
        period: TV,
    };
    // The design model: the analytic R(z) of eqs. 7.28–7.34, except that on the non-linear
    // drive the position modes are designed on R(z) identified from the drive itself: the
    // Unimate loop is not the pure delay of eq. 7.34 at 20 ms (it reaches 80 % of a step in
    // one field and overshoots), and the Type-2 designs made on the pure delay go unstable.
    let position = matches!(mode, M::Position | M::PositionIntegral);
    let model = if setup.model == LoopModel::Nonlinear && position {
        let amplitude = if mode == M::Position { 0.01 } else { 0.2 };
        symdyn_runtime::identify(&mut DriveAxis::new(mode, axis), amplitude, TV, 300)
            .ok_or_else(|| Error::setup("the position-loop identification failed"))?
    } else {
        mode.model(&linear)
    };
    let (a, b) = symdyn_runtime::visual_plant(model, setup.design_klens);
    let comp = match setup.controller {
        Controller::Poleplace => {
            let poles = [
                Complex { re: 0.6, im: 0.4 },
                Complex { re: 0.6, im: -0.4 },
                Complex { re: 0.4, im: 0.0 },
                Complex { re: 0.0, im: 0.0 },
            ];
            symdyn_runtime::place(&a, &b, mode.integrators_for_type2(), &poles).ok_or_else(
                || Error::setup("the Type-2 pole-placement design failed for this axis"),
            )?
        }
        _ => Compensator::proportional(
            symdyn_runtime::gain_for_damping(&a, &b, 0.7)
                .ok_or_else(|| Error::setup("no proportional gain gives ζ = 0.7 for this axis"))?,
        ),
    };
    let mut out = [symdyn_runtime::Complex::default(); 15];
    // The poles of the loop as built: the design on the camera's own lens gain.
    let (a, b) = symdyn_runtime::visual_plant(model, camera.klens);
    let n = symdyn_runtime::closed_loop_poles(&a, &b, &comp, &mut out);
    let dominant = out[..n]
        .iter()
        .copied()
        .fold(Complex::default(), |x, y| if y.abs() > x.abs() { y } else { x });
    let dominant_pole_hz = (dominant.abs().ln().powi(2) + dominant.im.atan2(dominant.re).powi(2))
        .sqrt()
        / (std::f64::consts::TAU * TV);
    let fields = (setup.duration / TV).round() as usize;
    fn series<X: symdyn_runtime::Actuator>(
        mut lp: ModeLoop<X>,
        setup: &FixationSetup,
        fields: usize,
    ) -> (Vec<[f64; 6]>, f64) {
        let mut rows = Vec::with_capacity(fields);
        for k in 0..fields {
            let t = k as f64 * TV;
            let xt = setup.target_at(t);
            let xr = lp.actuator.angle();
            let e = lp.field(xt).unwrap_or(f64::NAN);
            rows.push([t, xt, xr, e, f64::NAN, f64::NAN]);
        }
        (rows, f64::NAN)
    }
    fn latency<X: symdyn_runtime::Actuator>(mut lp: ModeLoop<X>) -> f64 {
        for k in 0..50 {
            lp.field(0.02);
            if lp.actuator.angle().abs() > 1e-9 {
                return (k + 1) as f64 * TV * 1e3;
            }
        }
        f64::NAN
    }
    let (rows, latency_ms) = if setup.model == LoopModel::Nonlinear {
        let make = || ModeLoop::new(camera, comp.reset(), DriveAxis::new(mode, axis), TV);
        (series(make(), setup, fields).0, latency(make()))
    } else {
        let make = || ModeLoop::new(camera, comp.reset(), LinearAxis::new(mode, &linear), TV);
        (series(make(), setup, fields).0, latency(make()))
    };
    Ok(Run { rows, latency_ms, dominant_pole_hz, dominant_pole_abs: dominant.abs(), phase: None })
}
