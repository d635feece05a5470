//! Significance analysis and term culling (book §2.4, §2.6.3, Tables 2.22 and 2.24).
//!
//! Each torque term of the sum-of-products form is ranked by its size at a nominal state —
//! every rate at 80 % and every acceleration at 20 % of the joint's peak, trigonometric
//! factors bounded by 1 — and terms below a fraction of their joint's largest are dropped.
//! The Monte-Carlo report measures what dropping them costs over random states.

mod monte_carlo;
mod refactor;

pub use monte_carlo::{CullStats, MonteCarlo, monte_carlo, states};
pub use refactor::horner;

use crate::expr::Var;
use crate::model::{JointKind, Robot};
use crate::sop::{Monomial, Poly};

/// Peak rates and accelerations per joint (the nominal state is 80 % and 20 % of them).
#[derive(Debug, Clone, PartialEq)]
pub struct Peaks {
    /// Peak joint rates (rad/s or m/s).
    pub qd: Vec<f64>,
    /// Peak joint accelerations (rad/s² or m/s²).
    pub qdd: Vec<f64>,
}

/// The model lacks the limits significance analysis needs.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "significance analysis needs each joint's peak rate and acceleration; missing: {} (add them to the model, or give --nominal-qd and --nominal-qdd)",
    list(.missing)
)]
pub struct MissingLimits {
    /// The missing fields, as YAML paths (`links[0].limits.qd`).
    pub missing: Vec<String>,
}

/// The first few names, and how many more.
fn list(names: &[String]) -> String {
    const SHOWN: usize = 6;
    let mut s = names.iter().take(SHOWN).cloned().collect::<Vec<_>>().join(", ");
    if names.len() > SHOWN {
        s += &format!(" and {} more", names.len() - SHOWN);
    }
    s
}

impl Peaks {
    /// The peaks from the model's `limits.qd` and `limits.qdd`.
    pub fn from_limits(robot: &Robot) -> Result<Peaks, MissingLimits> {
        let mut missing = Vec::new();
        let (mut qd, mut qdd) = (Vec::new(), Vec::new());
        for (i, j) in robot.independent().into_iter().enumerate() {
            match j.limits.qd {
                Some(v) => qd.push(v),
                None => missing.push(format!("links[{i}].limits.qd")),
            }
            match j.limits.qdd {
                Some(v) => qdd.push(v),
                None => missing.push(format!("links[{i}].limits.qdd")),
            }
        }
        if missing.is_empty() { Ok(Peaks { qd, qdd }) } else { Err(MissingLimits { missing }) }
    }

    /// The peaks from nominal values given directly (nominal = 80 % / 20 % of peak).
    pub fn from_nominal(qd: &[f64], qdd: &[f64]) -> Peaks {
        Peaks {
            qd: qd.iter().map(|v| v / 0.8).collect(),
            qdd: qdd.iter().map(|v| v / 0.2).collect(),
        }
    }
}

/// One ranked term of a joint's torque.
#[derive(Debug, Clone, PartialEq)]
pub struct RankedTerm {
    /// The product of variables.
    pub monomial: Monomial,
    /// Its coefficient.
    pub coeff: f64,
    /// `|coeff × monomial|` at the nominal state, trig factors at 1 (N·m or N).
    pub nominal: f64,
}

/// The bound of `|q|` for a prismatic joint (its range), 1 without one.
fn q_bound(robot: &Robot, j: usize) -> f64 {
    let joint = robot.independent()[j];
    match (joint.kind, joint.limits.q) {
        (JointKind::Prismatic, Some((lo, hi))) => {
            (lo + joint.offset).abs().max((hi + joint.offset).abs())
        }
        _ => 1.0,
    }
}

/// The terms of one torque, most significant first (ties in monomial order).
pub fn rank(robot: &Robot, torque: &Poly, peaks: &Peaks) -> Vec<RankedTerm> {
    let size = |v: Var| match v {
        Var::Sin(_) | Var::Cos(_) => 1.0,
        Var::Q(j) => q_bound(robot, j as usize),
        Var::Qd(j) => 0.8 * peaks.qd[j as usize],
        Var::Qdd(j) => 0.2 * peaks.qdd[j as usize],
        Var::Param(_) => 1.0,
    };
    let mut terms: Vec<RankedTerm> = torque
        .terms
        .iter()
        .map(|&(m, c)| RankedTerm { monomial: m, coeff: c, nominal: (c * m.eval(&size)).abs() })
        .collect();
    terms.sort_by(|a, b| b.nominal.total_cmp(&a.nominal).then(a.monomial.cmp(&b.monomial)));
    terms
}

/// How many of the ranked terms a threshold keeps: those at least `threshold` times the
/// largest (a prefix of the ranking). Threshold 0 keeps every term.
pub fn kept(ranked: &[RankedTerm], threshold: f64) -> usize {
    let Some(top) = ranked.first() else { return 0 };
    let cut = threshold * top.nominal;
    ranked.iter().take_while(|t| t.nominal >= cut).count()
}

/// The culled torque: the kept prefix as a polynomial.
pub fn culled(ranked: &[RankedTerm], threshold: f64) -> Poly {
    let mut terms: Vec<(Monomial, f64)> =
        ranked[..kept(ranked, threshold)].iter().map(|t| (t.monomial, t.coeff)).collect();
    terms.sort_unstable_by_key(|t| t.0);
    Poly { terms }
}
