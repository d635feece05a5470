//! What `symdyn excite` and `symdyn identify` print: an excitation's and an
//! identification's summary as text ([`Display`]) or JSON (`json()`, the keys their long
//! help lists).

use std::fmt::{self, Display};
use std::path::Path;

use serde_json::json;

use super::{Excitation, FILTER_ORDER, Identification, Samples};
use crate::num;

/// An optimised excitation, conditioned at the samples of one period.
#[derive(Debug, Clone, Copy)]
pub struct ExcitationReport<'a> {
    /// The model's name.
    pub model: &'a str,
    /// Per joint its name.
    pub joints: &'a [String],
    /// The optimiser's result.
    pub excitation: &'a Excitation,
    /// The base parameters conditioned.
    pub parameters: usize,
    /// Whether friction columns were in the regressor.
    pub friction: bool,
    /// The optimiser's seed.
    pub seed: u64,
    /// Samples per second.
    pub rate: f64,
    /// Samples written (every period).
    pub samples: usize,
    /// Samples of one period, which the condition numbers are at.
    pub one_period: usize,
    /// Condition number, optimised and of the first random coefficients, columns scaled to
    /// unit norm; then both unscaled.
    pub conditions: [f64; 4],
    /// Per joint `(min q, max q, max |qd|, max |qdd|)` over a period.
    pub peaks: &'a [(f64, f64, f64, f64)],
    /// Where the samples were written.
    pub out: Option<&'a Path>,
    /// Seconds the whole run took.
    pub seconds: f64,
}

impl ExcitationReport<'_> {
    /// The JSON of `symdyn excite --json`.
    pub fn json(&self) -> serde_json::Value {
        let f = &self.excitation.trajectory;
        let coefficients: Vec<_> = (0..f.dof())
            .map(|i| {
                json!({"joint": i + 1, "name": self.joints[i], "q0": f.q0[i], "a": f.a[i], "b": f.b[i]})
            })
            .collect();
        let limits: Vec<_> = self
            .excitation
            .envelopes
            .iter()
            .map(|e| {
                let defaulted: Vec<&str> = ["q", "qd", "qdd"]
                    .iter()
                    .zip(e.defaulted)
                    .filter_map(|(n, d)| d.then_some(*n))
                    .collect();
                json!({"q": [e.q.0, e.q.1], "qd": e.qd, "qdd": e.qdd, "defaulted": defaulted})
            })
            .collect();
        let peaks: Vec<_> =
            self.peaks.iter().map(|p| json!({"q": [p.0, p.1], "qd": p.2, "qdd": p.3})).collect();
        let [condition, initial, unscaled, initial_unscaled] = self.conditions;
        json!({
            "model": self.model,
            "joints": f.dof(),
            "parameters": self.parameters,
            "friction": self.friction,
            "harmonics": f.harmonics(),
            "period": f.period,
            "omega": f.omega(),
            "seed": self.seed,
            "rate": self.rate,
            "samples": self.samples,
            "evaluations": self.excitation.evaluations,
            "condition": condition,
            "condition_initial": initial,
            "condition_unscaled": unscaled,
            "condition_initial_unscaled": initial_unscaled,
            "coefficients": coefficients,
            "limits": limits,
            "peaks": peaks,
            "out": self.out.map(|p| p.display().to_string()),
        })
    }
}

impl Display for ExcitationReport<'_> {
    fn fmt(&self, o: &mut fmt::Formatter<'_>) -> fmt::Result {
        let f = &self.excitation.trajectory;
        let [condition, initial, unscaled, initial_unscaled] = self.conditions;
        writeln!(
            o,
            "{}: {} joints, {} base parameters{}; {} harmonics, period {} s (ω_f = {} rad/s), seed {}",
            self.model,
            f.dof(),
            self.parameters,
            if self.friction { " (friction included)" } else { "" },
            f.harmonics(),
            num(f.period),
            num(f.omega()),
            self.seed
        )?;
        writeln!(
            o,
            "condition number of the stacked base regressor at {} samples of one period, columns scaled to unit norm:",
            self.one_period
        )?;
        writeln!(
            o,
            "  random coefficients {:>10}   (unscaled {})",
            num(initial),
            num(initial_unscaled)
        )?;
        writeln!(
            o,
            "  optimised           {:>10}   (unscaled {}), {} evaluations, {:.1} s",
            num(condition),
            num(unscaled),
            self.excitation.evaluations,
            self.seconds
        )?;
        let head = ["joint", "q0", "q min", "q max", "range min", "range max"];
        let head2 = ["|qd| max", "limit", "|qdd| max", "limit"];
        writeln!(
            o,
            "{:>5} {}",
            head[0],
            row(head[1..].iter().map(|s| s.to_string()), head2.map(String::from))
        )?;
        for (i, (p, env)) in self.peaks.iter().zip(&self.excitation.envelopes).enumerate() {
            let left = [f.q0[i], p.0, p.1, env.q.0, env.q.1].map(num);
            writeln!(o, "{:>5} {}", i + 1, row(left, [p.2, env.qd, p.3, env.qdd].map(num)))?;
        }
        match self.out {
            Some(out) => {
                writeln!(
                    o,
                    "wrote {} samples at {} Hz to {}",
                    self.samples,
                    num(self.rate),
                    out.display()
                )
            }
            None => writeln!(o, "(no --out: samples not written)"),
        }
    }
}

/// Five cells of width 10, then four of width 9.
fn row(wide: impl IntoIterator<Item = String>, narrow: [String; 4]) -> String {
    let wide = wide.into_iter().map(|c| format!("{c:>10}"));
    let narrow = narrow.iter().map(|c| format!("{c:>9}"));
    wide.chain(narrow).collect::<Vec<_>>().join(" ")
}

/// An identification: the estimates, from which data and how.
#[derive(Debug, Clone, Copy)]
pub struct IdentificationReport<'a> {
    /// The model's name.
    pub model: &'a str,
    /// The data file.
    pub data: &'a Path,
    /// The samples as used (what was derived, what trimmed).
    pub samples: &'a Samples,
    /// The estimate.
    pub fit: &'a Identification,
    /// Whether friction was identified too.
    pub friction: bool,
    /// Where the estimates were written.
    pub out: Option<&'a Path>,
}

impl IdentificationReport<'_> {
    /// The JSON of `symdyn identify --json`.
    pub fn json(&self) -> serde_json::Value {
        let (fit, samples) = (self.fit, self.samples);
        let parameters: Vec<_> = fit
            .parameters
            .iter()
            .map(
                |p| json!({"name": p.name, "estimate": p.estimate, "std": p.std, "model": p.model}),
            )
            .collect();
        json!({
            "parameters": parameters,
            "condition": fit.condition,
            "residual_rms": fit.residual_rms,
            "sigma": fit.sigma,
            "samples": fit.samples,
            "trimmed": samples.trimmed,
            "derived": {"qd": samples.derived_qd, "qdd": samples.derived_qdd},
            "cutoff": samples.cutoff,
            "friction": self.friction,
        })
    }
}

impl Display for IdentificationReport<'_> {
    fn fmt(&self, o: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (fit, samples) = (self.fit, self.samples);
        writeln!(
            o,
            "{}: {} base parameters{} from {} samples of {}",
            self.model,
            fit.parameters.len(),
            if self.friction { " (friction included)" } else { "" },
            fit.samples,
            self.data.display()
        )?;
        let derived: Vec<&str> = [(samples.derived_qd, "qd"), (samples.derived_qdd, "qdd")]
            .iter()
            .filter_map(|d| d.0.then_some(d.1))
            .collect();
        if let (false, Some(cutoff)) = (derived.is_empty(), samples.cutoff) {
            writeln!(
                o,
                "{} derived from q (Butterworth order {FILTER_ORDER}, {} Hz, zero phase); {} samples left out at each end",
                derived.join(" and "),
                num(cutoff),
                samples.trimmed
            )?;
        }
        writeln!(
            o,
            "condition number (weighted regressor, columns scaled to unit norm): {}",
            num(fit.condition)
        )?;
        let list = |v: &[f64]| v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ");
        writeln!(o, "residual rms per joint: {}", list(&fit.residual_rms))?;
        writeln!(
            o,
            "{:<10} {:>14} {:>12} {:>14} {:>10}",
            "parameter", "estimate", "std", "model", "std %"
        )?;
        for p in &fit.parameters {
            let rel = 100.0 * p.std / p.estimate.abs();
            writeln!(
                o,
                "{:<10} {:>14} {:>12} {:>14} {:>10}",
                p.name,
                num(p.estimate),
                num(p.std),
                num(p.model),
                if rel.is_finite() { num(rel) } else { "inf".into() }
            )?;
        }
        match self.out {
            Some(out) => writeln!(o, "wrote the estimates to {}", out.display()),
            None => Ok(()),
        }
    }
}
