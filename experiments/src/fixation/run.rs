//! A fixation run's record ([`Run`]) and its figures of merit over a window.

use super::setup::WINDOW_START;

/// One run's time series (one row per field: time, target bearing, camera bearing, the
/// pixel error reported that field, and for the feed-forward controller the axis velocity
/// demand and the target-velocity estimate, NaN otherwise) and what was measured.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// One row per field.
    pub rows: Vec<[f64; 6]>,
    /// From a target step to the camera's first motion, ms.
    pub latency_ms: f64,
    /// The dominant closed-loop pole of the single-rate model, Hz (exact for that model;
    /// for the others, the pole of the single-rate model with the same compensator).
    pub dominant_pole_hz: f64,
    /// That pole's modulus: at or above 1 the linear loop is unstable.
    pub dominant_pole_abs: f64,
    /// The robot clock's phase against the camera's (multi-rate models), s.
    pub phase: Option<f64>,
}

impl Run {
    /// The pixel errors reported with `t` in `[from, to]`, and how many of those fields
    /// lost the target from view: for them the error is the one an unbounded sensor of
    /// lens gain `klens` would have reported (the previous field's bearing error, the
    /// centroid arriving a field late), so a lost target raises the error rather than
    /// dropping out of it.
    pub fn errors(&self, (from, to): (f64, f64), klens: f64) -> (Vec<f64>, usize) {
        let mut lost = 0;
        let errors = self
            .rows
            .windows(2)
            .filter(|w| (from..=to).contains(&w[1][0]))
            .map(|w| field_error(w[1][3], w[0][1] - w[0][2], klens, &mut lost))
            .collect();
        (errors, lost)
    }
}

/// The pixel error a field reports, or, where the target was lost from view (`reported`
/// NaN), the one an unbounded sensor of lens gain `klens` would have reported: the previous
/// field's bearing error (rad), the centroid arriving a field late. A lost field is
/// counted in `lost`.
pub(crate) fn field_error(
    reported: f64,
    previous_bearing_error: f64,
    klens: f64,
    lost: &mut usize,
) -> f64 {
    if reported.is_finite() {
        reported
    } else {
        *lost += 1;
        klens * previous_bearing_error
    }
}

impl Run {
    /// The figures of merit over the window from [`WINDOW_START`] to `duration`, the lost
    /// fields counted with an unbounded sensor's error of lens gain `klens`.
    pub fn merits(&self, duration: f64, klens: f64) -> Merits {
        let (errors, lost_fields) = self.errors((WINDOW_START, duration), klens);
        let (rms_px, pkpk_px) = rms_pkpk(&errors);
        Merits { rms_px, pkpk_px, lost_fields }
    }
}

/// A run's image-plane error over its window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Merits {
    /// RMS pixel error (eq. 7.9).
    pub rms_px: f64,
    /// Peak-to-peak pixel error.
    pub pkpk_px: f64,
    /// Fields of the window where the target was out of view.
    pub lost_fields: usize,
}

/// RMS and peak-to-peak of `e`.
pub fn rms_pkpk(e: &[f64]) -> (f64, f64) {
    let rms = (e.iter().map(|e| e * e).sum::<f64>() / e.len().max(1) as f64).sqrt();
    let (lo, hi) =
        e.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &e| (a.min(e), b.max(e)));
    (rms, if hi >= lo { hi - lo } else { f64::NAN })
}
