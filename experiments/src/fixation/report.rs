//! A fixation run's summary as `symdyn fixate` prints it: text ([`Display`]) or JSON
//! (`Serialize`, its fields the keys).

use std::fmt::{self, Display};

use serde::Serialize;

use super::run::Run;
use super::setup::{AxisMode, Controller, Filter, FixationSetup, LoopModel, TV, WINDOW_START};
use super::two_axis::{TwoAxisRun, TwoAxisSetup};

/// One run's figures of merit and what it ran.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The compensator.
    pub controller: Controller,
    /// The loop model.
    pub model: LoopModel,
    /// The feed-forward controller's estimator (`None` for the others).
    pub filter: Option<Filter>,
    /// RMS pixel error over the window (eq. 7.9).
    pub rms_px: f64,
    /// Peak-to-peak pixel error over the window.
    pub pkpk_px: f64,
    /// From a target step to the camera's first motion, ms.
    pub latency_ms: f64,
    /// The dominant closed-loop pole, Hz, on the single-rate model (`None` on the others).
    pub dominant_pole_hz: Option<f64>,
    /// The single-rate model's dominant pole with the same compensator, Hz.
    pub single_rate_dominant_pole_hz: f64,
    /// That pole's modulus.
    pub dominant_pole_abs: f64,
    /// Whether that pole lies inside the unit circle (`None` where there is no pole).
    pub linear_model_stable: Option<bool>,
    /// Whether the loop model is linear.
    pub linear: bool,
    /// The robot clock's phase against the camera's, ms (multi-rate models).
    pub robot_clock_phase_ms: Option<f64>,
    /// The RMS window, s.
    pub window_s: [f64; 2],
    /// Fields of the window where the target was out of view.
    pub lost_fields: usize,
    /// The seed of the robot clock's phase.
    pub seed: u64,
    /// The axis control mode, if any (not in the JSON).
    #[serde(skip)]
    pub axis: Option<AxisMode>,
}

impl Report {
    /// The report of `run`, which ran `setup`.
    pub fn new(setup: &FixationSetup, run: &Run) -> Report {
        let m = run.merits(setup.duration, setup.klens);
        let (model, abs) = (setup.model, run.dominant_pole_abs);
        Report {
            controller: setup.controller,
            model,
            filter: (setup.controller == Controller::Feedforward).then_some(setup.filter),
            rms_px: m.rms_px,
            pkpk_px: m.pkpk_px,
            latency_ms: run.latency_ms,
            dominant_pole_hz: (model == LoopModel::SingleRate).then_some(run.dominant_pole_hz),
            single_rate_dominant_pole_hz: run.dominant_pole_hz,
            dominant_pole_abs: abs,
            linear_model_stable: abs.is_finite().then_some(abs < 1.0),
            linear: model != LoopModel::Nonlinear,
            robot_clock_phase_ms: run.phase.map(|p| p * 1e3),
            window_s: [WINDOW_START, setup.duration],
            lost_fields: m.lost_fields,
            seed: setup.seed,
            axis: setup.axis,
        }
    }
}

impl Display for Report {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [from, to] = self.window_s;
        writeln!(
            out,
            "fixation: {} controller, {} model",
            crate::kebab(self.controller),
            crate::kebab(self.model)
        )?;
        writeln!(
            out,
            "  rms error        {:>10.2} px  (eq. 7.9, t in [{from}, {to}] s)",
            self.rms_px
        )?;
        writeln!(out, "  peak-to-peak     {:>10.2} px", self.pkpk_px)?;
        lost(out, self.lost_fields)?;
        writeln!(out, "  latency          {:>10.1} ms", self.latency_ms)?;
        let hz = self.single_rate_dominant_pole_hz;
        if hz.is_finite() {
            let of = match (self.model, self.axis) {
                (LoopModel::SingleRate, _) => "",
                (_, Some(_)) => "  (of the linear model it was designed on)",
                _ => "  (of the single-rate model)",
            };
            writeln!(out, "  dominant pole    {hz:>10.2} Hz{of}")?;
            let verdict = if self.dominant_pole_abs < 1.0 { "stable" } else { "UNSTABLE" };
            writeln!(out, "  its |z|          {:>10.3}     ({verdict})", self.dominant_pole_abs)?;
        }
        if let Some(p) = self.robot_clock_phase_ms {
            writeln!(out, "  robot clock      {p:>10.2} ms after the camera's (from --seed)")?;
        }
        Ok(())
    }
}

/// A two-axis run's figures of merit (§7.5.3).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TwoAxisReport {
    /// Always the feed-forward controller.
    pub controller: Controller,
    /// Always the non-linear axes.
    pub model: LoopModel,
    /// Always `true`.
    pub two_axis: bool,
    /// The estimator of both axes.
    pub filter: Filter,
    /// RMS radial pixel error over the window.
    pub rms_px: f64,
    /// Peak-to-peak of the pan (x) error.
    pub pkpk_px: f64,
    /// RMS of the pan (x) error.
    pub rms_pan_px: f64,
    /// RMS of the tilt (y) error.
    pub rms_tilt_px: f64,
    /// Peak-to-peak of the tilt (y) error.
    pub pkpk_tilt_px: f64,
    /// The feed-forward loop's latency, ms (three fields).
    pub latency_ms: f64,
    /// None: the loop is not the single-rate model's.
    pub dominant_pole_hz: Option<f64>,
    /// The wrist coupling corrected for, `G[pan][tilt]` (the Puma's G65).
    #[serde(rename = "coupling_G65")]
    pub coupling: f64,
    /// The RMS window, s.
    pub window_s: [f64; 2],
    /// Fields of the window where the target was out of view.
    pub lost_fields: usize,
    /// The seed (the two-axis run is deterministic).
    pub seed: u64,
    /// The pan joint, 1-based (not in the JSON).
    #[serde(skip)]
    pub pan_joint: usize,
}

impl TwoAxisReport {
    /// The report of `run`, which ran `setup`; `seed` as given.
    pub fn new(setup: &TwoAxisSetup, run: &TwoAxisRun, seed: u64) -> TwoAxisReport {
        let ((rms_pan_px, pkpk_px), (rms_tilt_px, pkpk_tilt_px)) = (run.pan_px, run.tilt_px);
        TwoAxisReport {
            controller: Controller::Feedforward,
            model: LoopModel::Nonlinear,
            two_axis: true,
            filter: setup.filter,
            rms_px: run.rms_px,
            pkpk_px,
            rms_pan_px,
            rms_tilt_px,
            pkpk_tilt_px,
            latency_ms: 3.0 * TV * 1e3,
            dominant_pole_hz: None,
            coupling: run.coupling,
            window_s: [WINDOW_START, setup.duration],
            lost_fields: run.lost_fields,
            seed,
            pan_joint: setup.pan_joint,
        }
    }
}

impl Display for TwoAxisReport {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (p, t, g) = (self.pan_joint, self.pan_joint - 1, self.coupling);
        let [from, to] = self.window_s;
        writeln!(
            out,
            "two-axis fixation (pan joint {p}, tilt joint {t}), feed-forward controller, coupling G{p}{t} = {g:.3} corrected"
        )?;
        writeln!(
            out,
            "  rms error        {:>10.2} px  (radial, t in [{from}, {to}] s)",
            self.rms_px
        )?;
        writeln!(out, "  rms pan / tilt   {:>10.2} / {:.2} px", self.rms_pan_px, self.rms_tilt_px)?;
        writeln!(out, "  peak-to-peak     {:>10.2} / {:.2} px", self.pkpk_px, self.pkpk_tilt_px)?;
        lost(out, self.lost_fields)
    }
}

/// The line for `lost` fields, if any.
fn lost(out: &mut fmt::Formatter<'_>, lost: usize) -> fmt::Result {
    if lost > 0 {
        writeln!(
            out,
            "  target lost      {lost:>10} of the window's fields (their error is an unbounded sensor's)"
        )?;
    }
    Ok(())
}
