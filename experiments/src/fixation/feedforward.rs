//! The velocity feed-forward controller of §7.5 (eq. 7.62) over the 50 Hz digital
//! axis-velocity loop, and the lag of its target-velocity estimate.

use symdyn_runtime::{Axis, Camera};

use super::run::Run;
use super::setup::{Filter, FixationSetup, TV};
use crate::Error;

/// The §7.5 experiment: the feed-forward controller over the 50 Hz digital axis-velocity
/// loop of joint 6 at the nominal pose.
pub(crate) fn feedforward(pan: &Axis, setup: &FixationSetup, camera: Camera) -> Result<Run, Error> {
    use symdyn_runtime::{DigitalVelocityLoop, Feedforward, FeedforwardLoop, Tracker};
    let kind = filter_kind(setup.filter);
    let axis = *pan;
    let kv = crate::servo::dvl_gain(&axis.drive, axis.inertia, TV);
    let make = || {
        let ff = Feedforward::book(Tracker::new(kind, TV, setup.alpha), setup.design_klens);
        FeedforwardLoop::new(camera, ff, DigitalVelocityLoop::new(TV, kv, 0.85), axis)
    };
    // Latency: a step of the target (seen from the first field), to the first motion.
    let mut probe = make();
    let mut latency_ms = f64::NAN;
    for k in 0..50 {
        probe.field(0.02);
        if probe.angle() != 0.0 {
            latency_ms = (k + 1) as f64 * TV * 1e3;
            break;
        }
    }
    let mut lp = make();
    let fields = (setup.duration / TV).round() as usize;
    let mut rows = Vec::with_capacity(fields);
    for k in 0..fields {
        let t = k as f64 * TV;
        let xt = setup.target_at(t);
        let xr = lp.angle();
        let report = lp.field(xt);
        rows.push([
            t,
            xt,
            xr,
            report.centroid.unwrap_or(f64::NAN),
            report.demand,
            report.target_velocity,
        ]);
    }
    Ok(Run {
        rows,
        latency_ms,
        dominant_pole_hz: f64::NAN,
        dominant_pole_abs: f64::NAN,
        phase: None,
    })
}

/// How far the target-velocity estimate (column 5) lags the axis velocity (the central
/// difference of column 2) over the rows with `t ≥ from`, s: the whole-field shift of least
/// squared difference, refined by a parabola through its neighbours.
pub fn feedforward_lag(rows: &[[f64; 6]], from: f64) -> f64 {
    let v: Vec<(f64, f64)> = rows
        .windows(3)
        .filter(|w| w[1][0] >= from)
        .map(|w| ((w[2][2] - w[0][2]) / (2.0 * TV), w[1][5]))
        .collect();
    let cost = |lag: usize| {
        let n = v.len().saturating_sub(lag);
        (0..n).map(|k| (v[k + lag].1 - v[k].0).powi(2)).sum::<f64>() / n.max(1) as f64
    };
    let costs: Vec<f64> = (0..15).map(cost).collect();
    let best = (1..14).min_by(|&a, &b| costs[a].total_cmp(&costs[b])).unwrap_or(1);
    let (a, b, c) = (costs[best - 1], costs[best], costs[best + 1]);
    let shift = if a - 2.0 * b + c > 0.0 { 0.5 * (a - c) / (a - 2.0 * b + c) } else { 0.0 };
    (best as f64 + shift) * TV
}

/// The filter kind of `f`.
pub(crate) fn filter_kind(f: Filter) -> symdyn_runtime::FilterKind {
    use symdyn_runtime::FilterKind;
    match f {
        Filter::AbCd => FilterKind::AlphaBetaCritical,
        Filter::AbBb => FilterKind::AlphaBetaBenedictBordner,
        Filter::Abg => FilterKind::AlphaBetaGamma,
        Filter::Kalman => FilterKind::Kalman,
    }
}
