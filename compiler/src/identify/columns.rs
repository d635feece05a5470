//! The base regressor stacked over many states, fast: one tape over the kept columns only.
//!
//! [`Regressor::matrix`] evaluates every standard column and selects the kept ones; the
//! excitation's optimiser evaluates the regressor at some 10⁵ states, so [`Columns`] builds
//! one [`Tape`] over the base parameters' rigid-body columns (the dependent ones are never
//! evaluated) and adds the friction columns as `Regressor::matrix` does. It gives the same
//! matrix (checked in the tests).

use nalgebra::DMatrix;

use super::State;
use crate::expr::{Tape, TapeState};
use crate::regressor::{Kind, Law, Regressor};

/// The base columns of a regressor as one tape.
#[derive(Debug, Clone)]
pub struct Columns {
    tape: Tape,
    /// Per base column where its values come from.
    source: Vec<Source>,
    rows: Vec<Vec<f64>>,
    offsets: Vec<f64>,
}

#[derive(Debug, Clone, Copy)]
enum Source {
    /// Block `k` (the joints' rows) of the tape's output.
    Rigid(usize),
    /// Friction of motor `joint` by its law.
    Friction(usize, Law),
    /// A rigid parameter without a column (none is kept; zero if there were).
    Zero,
}

impl Columns {
    /// The columns of `reg`'s base parameters.
    pub fn new(reg: &Regressor) -> Columns {
        let mut roots = Vec::new();
        let mut source = Vec::with_capacity(reg.base.len());
        for b in &reg.base {
            let s = b.terms[0].0;
            match (reg.standard[s].kind, &reg.columns[s]) {
                (Kind::Friction { joint, law }, _) => source.push(Source::Friction(joint, law)),
                (_, Some(col)) => {
                    source.push(Source::Rigid(roots.len() / reg.dof().max(1)));
                    roots.extend_from_slice(col);
                }
                (_, None) => source.push(Source::Zero),
            }
        }
        Columns {
            tape: Tape::new(&reg.arena, &roots),
            source,
            rows: reg.rows.clone(),
            offsets: reg.offsets.clone(),
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.offsets.len()
    }

    /// Number of base parameters (columns).
    pub fn len(&self) -> usize {
        self.source.len()
    }

    /// True when there are no base parameters.
    pub fn is_empty(&self) -> bool {
        self.source.is_empty()
    }

    /// The base regressor stacked over `states`: row `k·n + j` is joint `j` at state `k`.
    pub fn stacked(&self, states: &[State]) -> DMatrix<f64> {
        let n = self.dof();
        let p = self.len();
        let mut w = DMatrix::zeros(states.len() * n, p);
        let mut scratch = Vec::new();
        let mut out = vec![0.0; self.tape.outputs()];
        let (mut sin, mut cos) = (vec![0.0; n], vec![0.0; n]);
        for (k, s) in states.iter().enumerate() {
            // Prismatic joints' columns never read their sin/cos: computing them is harmless.
            for j in 0..n {
                (sin[j], cos[j]) = (s.q[j] + self.offsets[j]).sin_cos();
            }
            let st =
                TapeState { sin: &sin, cos: &cos, q: &s.q, qd: &s.qd, qdd: &s.qdd, params: &[] };
            self.tape.eval(&st, &mut scratch, &mut out);
            for (c, src) in self.source.iter().enumerate() {
                match *src {
                    Source::Rigid(block) => {
                        for j in 0..n {
                            w[(k * n + j, c)] = out[block * n + j];
                        }
                    }
                    Source::Friction(joint, law) => {
                        let r = &self.rows[joint];
                        let u: f64 = r.iter().zip(&s.qd).map(|(a, b)| a * b).sum();
                        let f = law.factor(u);
                        for j in 0..n {
                            w[(k * n + j, c)] = r[j] * f;
                        }
                    }
                    Source::Zero => {}
                }
            }
        }
        w
    }
}
