//! Identification: the torque linear in the parameters, `τ = Y(q, q̇, q̈) π`.
//!
//! The one Newton–Euler (`symbolic::rne`) runs with every inertial and armature parameter
//! a [`Var::Param`] (`symbolic::inertials::Inertials::symbols`); each standard column is its derivative with respect to one
//! parameter (exact: the torque is linear in them). The base parameters (`base.rs`) are the
//! kept columns with the dependent ones folded in, and `torque_with` is the same recursion
//! with the kept parameters as inputs and the dependent ones zero: `Y_B π_B` without
//! forming `Y_B`. Friction columns (`params.rs`) involve `sign` and are not expressions of
//! the arena; they are always independent of the rigid-body ones (no rigid-body term is
//! linear in the rates) and of each other, so each is its own base parameter.
//!
//! The pipeline (`crate::pipeline::group`) runs the same recursion at the model's
//! base-parameter values: the customised Newton–Euler the emitters write (fewer operations
//! than the general one).

mod base;
mod params;

use nalgebra::{DMatrix, DVector};

pub use base::Grouping;
pub use params::{INERTIAL, Kind, Law, Parameter};
pub(crate) use params::{Piecewise, Term, motor_rows, standard};

use crate::expr::{Arena, ExprId, NodeLimit, Tape, TapeState, Var, derivative};
use crate::model::{JointKind, Robot};
use crate::symbolic::chain;
use crate::symbolic::inertials::Inertials;
use crate::symbolic::rne::{self, Inputs};

/// Why [`Regressor::new`] refused a robot.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegressorError {
    /// The expressions grew past the arena's node limit.
    #[error(transparent)]
    NodeLimit(#[from] NodeLimit),
    /// A column of the regressor, or a base parameter's value, is not finite: the model's
    /// values are so large that their products overflow (the front ends refuse such values;
    /// a `Robot` built in code can hold them).
    #[error(
        "the regressor's {what} `{parameter}` is not finite: the model's values are too large for their products to stay finite (a length, mass or gravity no robot has)"
    )]
    NotFinite {
        /// `column of` or `base parameter`.
        what: &'static str,
        /// The standard or base parameter's name.
        parameter: String,
    },
}

/// A base parameter: a linear combination of standard parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseParameter {
    /// The kept parameter's name, with `R` before its joint number when others are folded
    /// in (`ZZR1`, `MXR2`), as Khalil writes them.
    pub name: String,
    /// `(standard index, coefficient)`, the kept parameter first with coefficient 1.
    pub terms: Vec<(usize, f64)>,
    /// Its value for the model.
    pub value: f64,
}

/// The regressor of a robot: standard and base parameters, their columns and `torque_with`.
#[derive(Debug, Clone)]
pub struct Regressor {
    /// Every node.
    pub arena: Arena,
    /// The standard parameters, in order.
    pub standard: Vec<Parameter>,
    /// The base parameters, in order (each named after its first standard term).
    pub base: Vec<BaseParameter>,
    /// Standard parameters whose column is zero: nothing in the torque depends on them.
    pub unidentifiable: Vec<usize>,
    /// How the grouping was found.
    pub grouping: Grouping,
    /// Per standard parameter its column (one root per joint); `None` for friction.
    pub columns: Vec<Option<Vec<ExprId>>>,
    /// The rigid-body and armature part of `Y_B π_B`, in [`Var::Param`]`(b)` of base `b`.
    pub torque_with: Vec<ExprId>,
    /// `r_k`: each motor's gear row over its diagonal (see `params.rs`).
    pub rows: Vec<Vec<f64>>,
    /// The angles `Var::Sin(k)`/`Var::Cos(k)` are of ([`Robot::angles`]).
    pub angles: Vec<crate::model::Angle>,
    kinds: Vec<JointKind>,
    /// Where the joints' rates start in `qd` (after a floating base's six).
    first_v: usize,
    /// The configuration's length (a floating base's seven and the joints).
    nq: usize,
    /// Every rigid standard column (for `standard_matrix`).
    columns_tape: Tape,
    /// The base parameters' rigid columns only, in base order (for `matrix`, `stacked`).
    base_tape: Tape,
    with_tape: Tape,
}

impl Regressor {
    /// The regressor of `robot`, with friction columns when `friction`. Fails, never
    /// panics, when the arena's node limit is hit or the model's values overflow.
    pub fn new(robot: &Robot, friction: bool) -> Result<Regressor, RegressorError> {
        let standard = params::standard(robot, friction);
        let mut ar = Arena::default();
        let joints = chain::chain(&mut ar, robot);
        let rows = params::motor_rows(robot);
        let n = robot.nv();
        // The torque in standard parameters.
        let symbols = Inertials::symbols(&mut ar, robot, &standard);
        let tau = rne::torque(&mut ar, robot, &joints, &symbols, Inputs::ALL);
        let mut columns: Vec<Option<Vec<ExprId>>> = Vec::with_capacity(standard.len());
        for (s, p) in standard.iter().enumerate() {
            columns.push(match p.kind {
                Kind::Friction { .. } => None,
                _ => Some(derivative(&mut ar, &tau, Var::Param(s as u16))),
            });
        }
        ar.check()?;
        let angles = robot.angles();
        let kinds: Vec<JointKind> = robot.independent().iter().map(|j| j.kind).collect();
        let revolute: Vec<bool> = kinds.iter().map(|k| *k == JointKind::Revolute).collect();
        let rigid: Vec<usize> = (0..standard.len()).filter(|&s| columns[s].is_some()).collect();
        let rigid_columns: Vec<Vec<ExprId>> =
            rigid.iter().map(|&s| columns[s].clone().unwrap_or_default()).collect();
        let sample = |count: usize| random_states(robot, count, 0x5eed);
        let structure = base::Joints {
            dof: n,
            angles: &angles,
            revolute: &revolute,
            params: standard.len(),
            polynomial: robot.floating.is_none(),
        };
        let deps = base::dependencies(&ar, &rigid_columns, &structure, &sample).map_err(
            |base::NotFinite(c)| RegressorError::NotFinite {
                what: "column of",
                parameter: standard[rigid[c]].name.clone(),
            },
        )?;

        // Base parameters in standard order: a kept rigid column or a friction parameter.
        let mut groups: Vec<(usize, Vec<(usize, f64)>)> = Vec::new(); // (standard, terms)
        let kept_std: Vec<usize> = deps.kept.iter().map(|&k| rigid[k]).collect();
        for (s, p) in standard.iter().enumerate() {
            if kept_std.contains(&s) || matches!(p.kind, Kind::Friction { .. }) {
                groups.push((s, vec![(s, 1.0)]));
            }
        }
        let mut unidentifiable = Vec::new();
        for (c, terms) in &deps.dependent {
            let d = rigid[*c];
            if terms.is_empty() {
                unidentifiable.push(d);
            }
            for &(k, beta) in terms {
                let target = rigid[deps.kept[k]];
                if let Some(g) = groups.iter_mut().find(|g| g.0 == target) {
                    g.1.push((d, beta));
                }
            }
        }
        unidentifiable.sort_unstable();
        let base: Vec<BaseParameter> = groups
            .into_iter()
            .map(|(s, mut terms)| {
                terms[1..].sort_by_key(|t| t.0);
                let name = if terms.len() > 1 {
                    grouped_name(&standard[s].name)
                } else {
                    standard[s].name.clone()
                };
                let value = terms.iter().map(|&(k, b)| b * standard[k].value).sum();
                BaseParameter { name, terms, value }
            })
            .collect();
        if let Some(b) = base.iter().find(|b| !b.value.is_finite()) {
            return Err(RegressorError::NotFinite {
                what: "base parameter",
                parameter: b.name.clone(),
            });
        }

        // torque_with: kept parameters as inputs, dependent ones zero.
        let kept =
            Inertials::base(&mut ar, robot, &standard, &kept_as(standard.len(), &base), None);
        let torque_with = rne::torque(&mut ar, robot, &joints, &kept, Inputs::ALL);
        ar.check()?;

        let all: Vec<ExprId> = rigid_columns.iter().flatten().copied().collect();
        let columns_tape = Tape::new(&ar, &all);
        let kept: Vec<ExprId> =
            base.iter().filter_map(|b| columns[b.terms[0].0].as_ref()).flatten().copied().collect();
        let base_tape = Tape::new(&ar, &kept);
        let with_tape = Tape::new(&ar, &torque_with);
        Ok(Regressor {
            arena: ar,
            standard,
            base,
            unidentifiable,
            grouping: deps.grouping,
            columns,
            torque_with,
            rows,
            angles,
            kinds,
            first_v: robot.velocity_offset(),
            nq: robot.nq(),
            columns_tape,
            base_tape,
            with_tape,
        })
    }

    /// The base regressor's entries, row-major (`DOF × base`); friction entries are zero
    /// here (they are not expressions of the arena).
    pub fn roots(&self) -> Vec<ExprId> {
        let (n, p) = (self.dof(), self.base.len());
        let mut roots = vec![self.arena.zero(); n * p];
        for (b, base) in self.base.iter().enumerate() {
            if let Some(col) = &self.columns[base.terms[0].0] {
                for (i, &r) in col.iter().enumerate() {
                    roots[i * p + b] = r;
                }
            }
        }
        roots
    }

    /// Operation counts of the base regressor and of `torque_with` (their rigid-body parts;
    /// friction adds a few per motor).
    pub fn ops(&self) -> (crate::expr::OpCount, crate::expr::OpCount) {
        (
            crate::expr::count_ops(&self.arena, &self.roots()),
            crate::expr::count_ops(&self.arena, &self.torque_with),
        )
    }

    /// Per standard parameter, the base parameter it is kept as (`None`: dependent or
    /// unidentifiable): `torque_with`'s inputs in the standard layout.
    pub(crate) fn kept_as(&self) -> Vec<Option<usize>> {
        kept_as(self.standard.len(), &self.base)
    }

    /// The torque's length: the independent joints, and a floating base's six.
    pub fn dof(&self) -> usize {
        self.first_v + self.kinds.len()
    }

    /// Where the joints' rates start in `qd` (and their torques): after a floating base's six.
    pub fn velocity_offset(&self) -> usize {
        self.first_v
    }

    /// The independent joints' kinds.
    pub(crate) fn kinds(&self) -> &[JointKind] {
        &self.kinds
    }

    /// The length of `q`: a floating base's seven and the joints.
    pub fn nq(&self) -> usize {
        self.nq
    }

    /// The base parameters' values for the given standard ones.
    pub fn base_values(&self, standard: &[f64]) -> Vec<f64> {
        self.base
            .iter()
            .map(|b| {
                b.terms.iter().map(|&(k, c)| c * standard.get(k).copied().unwrap_or(0.0)).sum()
            })
            .collect()
    }

    /// The base parameters' values for the model.
    pub fn values(&self) -> Vec<f64> {
        self.base.iter().map(|b| b.value).collect()
    }

    /// `expression` of a base parameter in standard names: `ZZ1 + Ia1 + 0.18645 M3`.
    pub fn expression(&self, b: &BaseParameter) -> String {
        let mut s = String::new();
        for (i, &(k, c)) in b.terms.iter().enumerate() {
            let name = &self.standard[k].name;
            let (sign, mag) = if c < 0.0 { ("-", -c) } else { ("+", c) };
            if i == 0 {
                if sign == "-" {
                    s.push('-');
                }
            } else {
                s.push_str(&format!(" {sign} "));
            }
            if mag == 1.0 {
                s.push_str(name);
            } else {
                s.push_str(&format!("{} {name}", format_coefficient(mag)));
            }
        }
        s
    }

    /// The standard regressor (DOF × standard parameters) at one state.
    pub fn standard_matrix(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let (sin, cos) = self.trig(q);
        let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
        let mut out = vec![0.0; self.columns_tape.outputs()];
        self.columns_tape.eval(&st, &mut Vec::new(), &mut out);
        let mut y = DMatrix::zeros(n, self.standard.len());
        let mut rigid = out.chunks(n.max(1));
        for (s, p) in self.standard.iter().enumerate() {
            match p.kind {
                Kind::Friction { joint, law } => {
                    let f = self.friction_factor(joint, law, qd);
                    for (i, r) in self.rows[joint].iter().enumerate() {
                        y[(self.first_v + i, s)] = r * f;
                    }
                }
                _ => {
                    for (i, v) in rigid.next().unwrap_or(&[]).iter().enumerate() {
                        y[(i, s)] = *v;
                    }
                }
            }
        }
        y
    }

    /// The base regressor (DOF × base parameters) at one state.
    pub fn matrix(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DMatrix<f64> {
        self.stacked([(q, qd, qdd)])
    }

    /// The base regressor stacked over `states` (`(q, qd, qdd)` each): row `k·n + j` is
    /// joint `j` at state `k`. One tape over the base columns only, its scratch reused.
    pub fn stacked<'a, I>(&self, states: I) -> DMatrix<f64>
    where
        I: IntoIterator<Item = (&'a [f64], &'a [f64], &'a [f64])>,
        I::IntoIter: ExactSizeIterator,
    {
        let states = states.into_iter();
        let (n, p) = (self.dof(), self.base.len());
        let mut w = DMatrix::zeros(states.len() * n, p);
        let (mut scratch, mut out) = (Vec::new(), vec![0.0; self.base_tape.outputs()]);
        for (k, (q, qd, qdd)) in states.enumerate() {
            let (sin, cos) = self.trig(q);
            let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
            self.base_tape.eval(&st, &mut scratch, &mut out);
            let mut rigid = out.chunks(n.max(1));
            for (c, b) in self.base.iter().enumerate() {
                let s = b.terms[0].0;
                match (self.standard[s].kind, &self.columns[s]) {
                    (Kind::Friction { joint, law }, _) => {
                        let f = self.friction_factor(joint, law, qd);
                        for (i, r) in self.rows[joint].iter().enumerate() {
                            w[(k * n + self.first_v + i, c)] = r * f;
                        }
                    }
                    (_, Some(_)) => {
                        for (i, v) in rigid.next().unwrap_or(&[]).iter().enumerate() {
                            w[(k * n + i, c)] = *v;
                        }
                    }
                    (_, None) => {}
                }
            }
        }
        w
    }

    /// A friction column's factor at rates `qd`: `law` of motor `joint`'s `u = r · qd`.
    fn friction_factor(&self, joint: usize, law: Law, qd: &[f64]) -> f64 {
        let joints = qd.get(self.first_v..).unwrap_or(&[]);
        law.factor(self.rows[joint].iter().zip(joints).map(|(a, b)| a * b).sum())
    }

    /// `Y_B π_B` by the parameterised recursion (friction included when the regressor has it).
    pub fn torque_with(&self, p: &[f64], q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
        let n = self.dof();
        let (sin, cos) = self.trig(q);
        let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: p };
        let mut out = vec![0.0; n];
        self.with_tape.eval(&st, &mut Vec::new(), &mut out);
        let mut tau = DVector::from_vec(out);
        for (b, base) in self.base.iter().enumerate() {
            if let Kind::Friction { joint, law } = self.standard[base.terms[0].0].kind {
                let f = self.friction_factor(joint, law, qd) * p[b];
                for (t, r) in tau.iter_mut().skip(self.first_v).zip(&self.rows[joint]) {
                    *t += r * f;
                }
            }
        }
        tau
    }

    fn trig(&self, q: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let revolute: Vec<bool> = self.kinds.iter().map(|k| *k == JointKind::Revolute).collect();
        crate::model::trig(&self.angles, &revolute, q)
    }
}

/// Per standard parameter, the base parameter it is kept as (`None`: dependent, folded
/// into others, or unidentifiable).
fn kept_as(standard: usize, base: &[BaseParameter]) -> Vec<Option<usize>> {
    (0..standard).map(|s| base.iter().position(|b| b.terms[0].0 == s)).collect()
}

/// `ZZ1` → `ZZR1`, `M3` → `MR3`.
fn grouped_name(name: &str) -> String {
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    format!("{}R{}", &name[..split], &name[split..])
}

/// A coefficient for people: up to 10 significant digits, no trailing zeros.
pub fn format_coefficient(c: f64) -> String {
    let s = format!("{:.10e}", c);
    let v: f64 = s.parse().unwrap_or(c);
    let mut t = format!("{v}");
    if t.len() > 16 {
        t = format!("{v:.6e}");
    }
    t
}

/// Random joint states within the model's limits (`q` uniform in its range or ±π, `qd` and
/// `qdd` uniform within ±1 or the limit given), from a fixed seed. A floating base's
/// coordinates come first: its origin within ±1 m, a unit quaternion (four uniform numbers
/// normalised), its twist and acceleration within ±1.
pub fn random_states(
    robot: &Robot,
    count: usize,
    seed: u64,
) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let mut x = seed | 1;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let joints = robot.independent();
    (0..count)
        .map(|_| {
            let mut q = Vec::with_capacity(robot.nq());
            let mut qd = Vec::with_capacity(robot.nv());
            let mut qdd = Vec::with_capacity(robot.nv());
            if robot.floating.is_some() {
                let mut uniform =
                    |n: usize| -> Vec<f64> { (0..n).map(|_| 2.0 * next() - 1.0).collect() };
                q.extend(uniform(3));
                let r = uniform(4);
                let norm = r.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-3);
                q.extend(r.iter().map(|x| x / norm));
                qd.extend(uniform(6));
                qdd.extend(uniform(6));
            }
            for j in &joints {
                let (lo, hi) = j.range();
                q.push(lo + (hi - lo) * next());
                qd.push(j.limits.qd.unwrap_or(1.0) * (2.0 * next() - 1.0));
                qdd.push(j.limits.qdd.unwrap_or(1.0) * (2.0 * next() - 1.0));
            }
            (q, qd, qdd)
        })
        .collect()
}
