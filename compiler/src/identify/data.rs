//! Measured data: the CSV file `symdyn identify --data` reads, and the rates and
//! accelerations derived when it has only positions.
//!
//! The first non-blank line is a header of comma-separated column names; every later
//! non-blank line is one sample with as many cells. The columns `q1..qN` and `tau1..tauN`
//! are required, `qd1..qdN` and `qdd1..qddN` optional (all of a kind or none), `t` (the
//! sample time in seconds) optional unless something must be derived; they may come in any
//! order, and other columns are ignored (their cells are not read). Every cell of a column
//! that is read must be a finite number. Each rejection is an [`InputError`] that starts
//! with the file and, where one is at fault, its line and column (`data.csv:12:31: …`).
//!
//! **Derivation** ([`Data::samples`]). Without `qd` columns the rates are the central
//! differences of the positions after a zero-phase Butterworth low-pass ([`Butterworth`],
//! order [`FILTER_ORDER`], forward and backward); without `qdd` columns the accelerations
//! are the second differences of the filtered positions, or the central differences of the
//! filtered rates when those are given. Both need `t`, strictly increasing and uniformly
//! spaced (to 0.1 % of the step). The filter and the one-sided differences disturb the first
//! and last few samples, so when anything is derived the first and last
//! `⌈2 · rate / cutoff⌉` samples (two periods of the cut-off) are left out. Torques are used
//! as measured.

use std::path::Path;

use super::State;
use super::filter::{Butterworth, derivative, second_derivative};
use crate::input::InputError;

/// The Butterworth order used to derive rates and accelerations.
pub const FILTER_ORDER: usize = 4;

/// The default cut-off (Hz) of that filter.
pub const DEFAULT_CUTOFF: f64 = 10.0;

/// The columns of a data file, as read (per sample, joint-indexed vectors).
#[derive(Debug, Clone, PartialEq)]
pub struct Data {
    /// The file's name, for messages.
    pub file: String,
    /// Number of joints the columns were read for.
    pub dof: usize,
    /// The `t` column, when present.
    pub t: Option<Vec<f64>>,
    /// Per sample the positions.
    pub q: Vec<Vec<f64>>,
    /// Per sample the rates, when the file has them.
    pub qd: Option<Vec<Vec<f64>>>,
    /// Per sample the accelerations, when the file has them.
    pub qdd: Option<Vec<Vec<f64>>>,
    /// Per sample the joint torques (forces).
    pub tau: Vec<Vec<f64>>,
    /// Per sample its line in the file (1-based).
    pub lines: Vec<usize>,
}

/// Samples ready for estimation: every state complete.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// Per sample its state.
    pub states: Vec<State>,
    /// Per sample the torques.
    pub tau: Vec<Vec<f64>>,
    /// Whether the rates were derived from the positions.
    pub derived_qd: bool,
    /// Whether the accelerations were derived.
    pub derived_qdd: bool,
    /// Samples left out at each end (non-zero only when something was derived).
    pub trimmed: usize,
    /// The derivation filter's cut-off (Hz), when something was derived.
    pub cutoff: Option<f64>,
}

impl Samples {
    /// Samples from complete states and torques (nothing derived).
    pub fn new(states: Vec<State>, tau: Vec<Vec<f64>>) -> Samples {
        Samples { states, tau, derived_qd: false, derived_qdd: false, trimmed: 0, cutoff: None }
    }
}

fn err(message: String) -> InputError {
    InputError { message }
}

/// Reads and parses a data file (see [`parse_data`]).
pub fn read_data(path: &Path, dof: usize) -> Result<Data, InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| err(format!("{}: cannot read the data file: {e}", path.display())))?;
    parse_data(&text, path, dof)
}

/// Parses the text of a data file for a robot of `dof` joints; `file` names it in errors.
pub fn parse_data(text: &str, file: impl AsRef<Path>, dof: usize) -> Result<Data, InputError> {
    let file = file.as_ref().display().to_string();
    let mut lines =
        text.lines().enumerate().map(|(k, l)| (k + 1, l.strip_suffix('\r').unwrap_or(l)));
    let Some((header_line, header)) = lines.by_ref().find(|(_, l)| !l.trim().is_empty()) else {
        return Err(err(format!(
            "{file}: expected a header row naming the columns (q1..q{dof}, tau1..tau{dof}, optionally t, qd1..qd{dof}, qdd1..qdd{dof}), found an empty file"
        )));
    };
    let cells = split(header);
    let names: Vec<&str> = cells.iter().map(|c| c.1).collect();
    for (k, (col, name)) in cells.iter().enumerate() {
        if name.is_empty() {
            return Err(err(format!(
                "{file}:{header_line}:{col}: expected a column name, found an empty header cell"
            )));
        }
        if let Some(first) = names[..k].iter().position(|n| n == name) {
            return Err(err(format!(
                "{file}:{header_line}:{col}: column {name:?} appears twice (first as column {})",
                first + 1
            )));
        }
    }
    let find = |name: &str| names.iter().position(|n| *n == name);
    let group = |prefix: &str, required: bool| -> Result<Option<Vec<usize>>, InputError> {
        let found: Vec<Option<usize>> = (1..=dof).map(|j| find(&format!("{prefix}{j}"))).collect();
        if !required && found.iter().all(Option::is_none) {
            return Ok(None);
        }
        match found.iter().position(Option::is_none) {
            None => Ok(Some(found.into_iter().flatten().collect())),
            Some(j) => {
                let why = if required {
                    "is required".to_string()
                } else {
                    let have = found.iter().position(Option::is_some).map_or(0, |k| k + 1);
                    format!(
                        "is missing while {prefix}{have} is given (give all of {prefix}1..{prefix}{dof} or none)"
                    )
                };
                Err(err(format!(
                    "{file}:{header_line}: column {prefix}{} {why}; the header has {}",
                    j + 1,
                    names.join(",")
                )))
            }
        }
    };
    let q_cols = group("q", true)?.unwrap_or_default();
    let qd_cols = group("qd", false)?;
    let qdd_cols = group("qdd", false)?;
    let tau_cols = group("tau", true)?.unwrap_or_default();
    let t_col = find("t");

    let mut data = Data {
        file: file.clone(),
        dof,
        t: t_col.map(|_| Vec::new()),
        q: Vec::new(),
        qd: qd_cols.as_ref().map(|_| Vec::new()),
        qdd: qdd_cols.as_ref().map(|_| Vec::new()),
        tau: Vec::new(),
        lines: Vec::new(),
    };
    for (line, text) in lines {
        if text.trim().is_empty() {
            continue;
        }
        let row = split(text);
        if row.len() != names.len() {
            return Err(err(format!(
                "{file}:{line}: expected {} comma-separated values (as the header has), found {}",
                names.len(),
                row.len()
            )));
        }
        let cell = |c: usize| -> Result<f64, InputError> {
            let (col, s) = row[c];
            s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                err(format!(
                    "{file}:{line}:{col}: expected a finite number in column {:?}, found {s:?}",
                    names[c]
                ))
            })
        };
        let vector =
            |cols: &[usize]| cols.iter().map(|&c| cell(c)).collect::<Result<Vec<f64>, _>>();
        if let (Some(t), Some(c)) = (data.t.as_mut(), t_col) {
            t.push(cell(c)?);
        }
        data.q.push(vector(&q_cols)?);
        if let (Some(v), Some(c)) = (data.qd.as_mut(), &qd_cols) {
            v.push(vector(c)?);
        }
        if let (Some(v), Some(c)) = (data.qdd.as_mut(), &qdd_cols) {
            v.push(vector(c)?);
        }
        data.tau.push(vector(&tau_cols)?);
        data.lines.push(line);
    }
    if data.q.is_empty() {
        return Err(err(format!("{file}: expected rows of samples after the header, found none")));
    }
    Ok(data)
}

/// Splits a line at commas: per cell its 1-based column and its trimmed text.
fn split(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    for piece in line.split(',') {
        let lead = piece.len() - piece.trim_start().len();
        out.push((line[..start + lead].chars().count() + 1, piece.trim()));
        start += piece.len() + 1;
    }
    out
}

impl Data {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.q.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }

    /// The samples with rates and accelerations, derived where the file has none (module
    /// documentation), through a filter cut off at `cutoff` Hz.
    pub fn samples(&self, cutoff: f64) -> Result<Samples, InputError> {
        let file = &self.file;
        if let (Some(qd), Some(qdd)) = (&self.qd, &self.qdd) {
            let states = (0..self.len())
                .map(|k| State { q: self.q[k].clone(), qd: qd[k].clone(), qdd: qdd[k].clone() })
                .collect();
            return Ok(Samples::new(states, self.tau.clone()));
        }
        let missing = if self.qd.is_none() { "qd" } else { "qdd" };
        let Some(t) = &self.t else {
            return Err(err(format!(
                "{file}: column t is required to derive the missing {missing} columns from the positions (or give qd1..qd{n} and qdd1..qdd{n})",
                n = self.dof
            )));
        };
        let n = t.len();
        let minimum = 8;
        if n < minimum {
            return Err(err(format!(
                "{file}: deriving {missing} needs at least {minimum} samples, found {n}"
            )));
        }
        let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
        for k in 1..n {
            let step = t[k] - t[k - 1];
            if step.is_nan() || step <= 0.0 || (step - dt).abs() > 1e-3 * dt {
                return Err(err(format!(
                    "{file}:{}: deriving {missing} needs uniformly spaced, increasing times t (step {dt} s), found a step of {step} s from the line before",
                    self.lines[k]
                )));
            }
        }
        let rate = 1.0 / dt;
        let filter = Butterworth::lowpass(FILTER_ORDER, cutoff, rate)
            .map_err(|e| err(format!("--cutoff: {e}")))?;
        let column =
            |rows: &[Vec<f64>], j: usize| -> Vec<f64> { rows.iter().map(|r| r[j]).collect() };
        let mut qd = vec![vec![0.0; self.dof]; n];
        let mut qdd = vec![vec![0.0; self.dof]; n];
        for j in 0..self.dof {
            let q = filter.filtfilt(&column(&self.q, j));
            let rates = match &self.qd {
                Some(given) => column(given, j),
                None => derivative(&q, dt),
            };
            let accelerations = match (&self.qdd, &self.qd) {
                (Some(given), _) => column(given, j),
                (None, Some(_)) => derivative(&filter.filtfilt(&rates), dt),
                (None, None) => second_derivative(&q, dt),
            };
            for k in 0..n {
                qd[k][j] = rates[k];
                qdd[k][j] = accelerations[k];
            }
        }
        // Two cut-off periods (rounding in the rate taken out before rounding up).
        let trimmed = (2.0 * rate / cutoff * (1.0 - 1e-9)).ceil() as usize;
        if 2 * trimmed >= n {
            return Err(err(format!(
                "{file}: deriving {missing} leaves out {trimmed} samples at each end (two periods of the {cutoff} Hz cut-off at {} Hz), which leaves none of the {n}",
                (rate * 1e6).round() / 1e6
            )));
        }
        let keep = trimmed..n - trimmed;
        let states = keep
            .clone()
            .map(|k| State { q: self.q[k].clone(), qd: qd[k].clone(), qdd: qdd[k].clone() })
            .collect();
        Ok(Samples {
            states,
            tau: self.tau[keep].to_vec(),
            derived_qd: self.qd.is_none(),
            derived_qdd: self.qdd.is_none(),
            trimmed,
            cutoff: Some(cutoff),
        })
    }
}

/// The CSV text of a trajectory: a header `t,q1..qN,qd1..qdN,qdd1..qddN` (then
/// `tau1..tauN` when torques are given) and one row per sample, numbers in their shortest
/// form that reads back exactly (with an exponent below 10⁻⁴ and from 10¹⁶).
pub fn csv(times: &[f64], states: &[State], tau: Option<&[Vec<f64>]>) -> String {
    let n = states.first().map_or(0, |s| s.q.len());
    let mut header = vec!["t".to_string()];
    for prefix in ["q", "qd", "qdd"] {
        header.extend((1..=n).map(|j| format!("{prefix}{j}")));
    }
    if tau.is_some() {
        header.extend((1..=n).map(|j| format!("tau{j}")));
    }
    let mut out = header.join(",");
    out.push('\n');
    for (k, (t, s)) in times.iter().zip(states).enumerate() {
        let mut row = vec![number(*t)];
        row.extend(s.q.iter().chain(&s.qd).chain(&s.qdd).map(|v| number(*v)));
        if let Some(tau) = tau {
            row.extend(tau[k].iter().map(|v| number(*v)));
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// `x` in the shortest text that parses back to it: plain, or with an exponent when tiny or huge.
fn number(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-4..1e16).contains(&a) { x.to_string() } else { format!("{x:e}") }
}
