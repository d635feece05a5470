//! The significance report as `symdyn significance` prints it: Table 2.22's most
//! significant terms beside Table 2.24's culling errors, as text ([`Display`]) or JSON
//! ([`SignificanceReport::json`]).

use std::fmt::{self, Display};

use serde_json::json;

use super::{MonteCarlo, RankedTerm};
use crate::num;

/// One model's ranked torque terms and what culling them costs.
#[derive(Debug, Clone, Copy)]
pub struct SignificanceReport<'a> {
    /// The model's name.
    pub model: &'a str,
    /// Per joint, its terms most significant first ([`rank`](super::rank)).
    pub ranked: &'a [Vec<RankedTerm>],
    /// The Monte-Carlo culling errors ([`monte_carlo`](super::monte_carlo)).
    pub monte_carlo: &'a MonteCarlo,
    /// Per joint, the threshold chosen for it ([`thresholds`](super::thresholds)).
    pub chosen: &'a [f64],
    /// How many of each joint's terms to list.
    pub top: usize,
}

impl SignificanceReport<'_> {
    /// `{"samples", "joints": [{"joint", "terms", "threshold", "top": [{"term", "coeff",
    /// "nominal"}], "cull": [{"threshold", "kept", "err_mean", "err_std", "err_max",
    /// "tau_rms"}]}]}`.
    pub fn json(&self) -> serde_json::Value {
        let joints: Vec<serde_json::Value> = self
            .ranked
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let top: Vec<serde_json::Value> = r
                    .iter()
                    .take(self.top)
                    .map(|t| json!({"term": t.monomial.to_string(), "coeff": t.coeff, "nominal": t.nominal}))
                    .collect();
                let cull: Vec<serde_json::Value> = self.monte_carlo.joints[i]
                    .iter()
                    .map(|s| {
                        json!({"threshold": s.threshold, "kept": s.kept, "err_mean": s.err_mean,
                               "err_std": s.err_std, "err_max": s.err_max, "tau_rms": s.tau_rms})
                    })
                    .collect();
                json!({"joint": i + 1, "terms": r.len(), "threshold": self.chosen[i], "top": top, "cull": cull})
            })
            .collect();
        json!({"samples": self.monte_carlo.samples, "joints": joints})
    }
}

impl Display for SignificanceReport<'_> {
    /// The two tables side by side, a joint per block; the chosen threshold starred.
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        let total: usize = self.ranked.iter().map(Vec::len).sum();
        writeln!(
            out,
            "{}: {} torque terms; nominal state: rates at 80 %, accelerations at 20 % of peak; {} random states",
            self.model, total, self.monte_carlo.samples
        )?;
        writeln!(
            out,
            "left: most significant terms (Table 2.22); right: culling error, full - culled (Table 2.24)"
        )?;
        writeln!(out)?;
        let left_w = 44;
        writeln!(
            out,
            "{:<5}{:<left_w$}  {:>9} {:>11} {:>10} {:>10} {:>10} {:>10}",
            "joint",
            "   coeff       term                nominal",
            "threshold",
            "kept/total",
            "mean",
            "std",
            "max",
            "rms tau"
        )?;
        for (i, r) in self.ranked.iter().enumerate() {
            let left: Vec<String> = r
                .iter()
                .take(self.top)
                .map(|t| {
                    let term = t.monomial.to_string();
                    format!("{:>10}  {term:<18} {:>10}", num(t.coeff), num(t.nominal))
                })
                .collect();
            let right: Vec<String> = self.monte_carlo.joints[i]
                .iter()
                .map(|s| {
                    let mark = if s.threshold == self.chosen[i] { "*" } else { " " };
                    format!(
                        "{:>8}{mark} {:>11} {:>10} {:>10} {:>10} {:>10}",
                        format!("{}%", num(s.threshold * 100.0)),
                        format!("{}/{}", s.kept, s.total),
                        num(s.err_mean),
                        num(s.err_std),
                        num(s.err_max),
                        num(s.tau_rms)
                    )
                })
                .collect();
            for k in 0..left.len().max(right.len()) {
                let label = if k == 0 { format!("{}", i + 1) } else { String::new() };
                writeln!(
                    out,
                    "{label:<5}{:<left_w$}  {}",
                    left.get(k).map_or("", String::as_str),
                    right.get(k).map_or("", String::as_str)
                )?;
            }
            writeln!(out)?;
        }
        writeln!(
            out,
            "* the model's threshold for that joint (cull); errors in N·m (N for prismatic joints)"
        )
    }
}
