//! Significance analysis and term culling (book §2.4, §2.6.3, Tables 2.22 and 2.24).
//!
//! Each torque term of the sum-of-products form is ranked by its size at a nominal state —
//! every rate at 80 % and every acceleration at 20 % of the joint's peak, trigonometric
//! factors bounded by 1 — and terms below a fraction of their joint's largest are dropped.
//! The Monte-Carlo report measures what dropping them costs over random states.

mod monte_carlo;
mod refactor;
mod report;

pub use monte_carlo::{CullStats, MonteCarlo, monte_carlo, states};
pub use refactor::horner;
pub use report::SignificanceReport;

use crate::InputError;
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

    /// The peaks from nominal rates and accelerations as `--nominal-qd` and
    /// `--nominal-qdd` give them: `None` when both are empty (the model's limits then
    /// apply: [`Peaks::from_limits`]), else both checked, one finite value ≥ 0 per joint.
    pub fn nominal(robot: &Robot, qd: &[f64], qdd: &[f64]) -> Result<Option<Peaks>, InputError> {
        let n = robot.dof();
        match (qd.is_empty(), qdd.is_empty()) {
            (true, true) => Ok(None),
            (false, false) => {
                for (flag, v) in [("--nominal-qd", qd), ("--nominal-qdd", qdd)] {
                    if v.len() != n {
                        let found = v.len();
                        return Err(input(format!(
                            "{flag}: expected {n} values (one per joint), found {found}"
                        )));
                    }
                    if v.iter().any(|x| !x.is_finite() || *x < 0.0) {
                        return Err(input(format!("{flag}: expected finite values >= 0")));
                    }
                }
                Ok(Some(Peaks::from_nominal(qd, qdd)))
            }
            _ => Err(input("give both --nominal-qd and --nominal-qdd, or neither")),
        }
    }

    /// The peaks from nominal values given directly (nominal = 80 % / 20 % of peak).
    pub fn from_nominal(qd: &[f64], qdd: &[f64]) -> Peaks {
        Peaks {
            qd: qd.iter().map(|v| v / 0.8).collect(),
            qdd: qdd.iter().map(|v| v / 0.2).collect(),
        }
    }
}

/// Each joint's cull threshold: `every` (`--cull`) for all joints if given, else the
/// model's `cull` (5 % without one), then the `(joint, fraction)` pairs of `--cull-joint`
/// (joints 1-based). Every fraction is checked to lie in [0, 1].
pub fn thresholds(
    robot: &Robot,
    every: Option<f64>,
    joints: &[(usize, f64)],
) -> Result<Vec<f64>, InputError> {
    let n = robot.dof();
    let check = |flag: &str, f: f64| {
        if (0.0..=1.0).contains(&f) {
            Ok(f)
        } else {
            Err(input(format!("{flag}: expected a fraction between 0 and 1, found {f}")))
        }
    };
    let mut t: Vec<f64> = match (every, &robot.cull) {
        (Some(f), _) => vec![check("--cull", f)?; n],
        (None, Some(c)) => (1..=n).map(|j| c.threshold(j)).collect(),
        (None, None) => vec![0.05; n],
    };
    for &(j, f) in joints {
        if j == 0 || j > n {
            return Err(input(format!("--cull-joint: expected a joint from 1 to {n}, found {j}")));
        }
        t[j - 1] = check("--cull-joint", f)?;
    }
    Ok(t)
}

/// The thresholds a report lists: 5 % and 1 % (Table 2.24's), the `extra` ones asked for
/// (`--thresholds`, checked to lie in [0, 1]) and each joint's `chosen` one, largest first,
/// each once.
pub fn report_thresholds(extra: &[f64], chosen: &[f64]) -> Result<Vec<f64>, InputError> {
    if let Some(t) = extra.iter().find(|t| !(0.0..=1.0).contains(*t)) {
        return Err(input(format!("--thresholds: expected fractions between 0 and 1, found {t}")));
    }
    let mut all: Vec<f64> = [0.05, 0.01].iter().chain(extra).chain(chosen).copied().collect();
    all.sort_by(|a, b| b.total_cmp(a));
    all.dedup();
    Ok(all)
}

fn input(message: impl Into<String>) -> InputError {
    InputError { message: message.into() }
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
        Var::Tau(_) | Var::Param(_) => 1.0,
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
