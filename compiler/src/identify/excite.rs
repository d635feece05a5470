//! Periodic excitation trajectories: finite Fourier series per joint (Swevers, Ganseman,
//! Tükel, De Schutter, Van Brussel, "Optimal robot excitation and identification", IEEE
//! Trans. Robotics and Automation 13(5), 1997), chosen to minimise the condition number of
//! the stacked base regressor within the joints' limits.
//!
//! Joint `i` follows
//!
//! ```text
//! q_i(t) = q0_i + Σ_{l=1..L} (a_il / (ω_f l)) sin(ω_f l t) − (b_il / (ω_f l)) cos(ω_f l t),   ω_f = 2π / T
//! ```
//!
//! so `qd_i = Σ a_il cos(ω_f l t) + b_il sin(ω_f l t)` and `qdd_i = Σ ω_f l (b_il cos − a_il sin)`:
//! periodic with period `T`, band-limited to `L / T` Hz.
//!
//! **Start at rest.** The coefficients are projected onto `Σ_l a_il = 0` and
//! `Σ_l l b_il = 0`, so `qd(0) = qdd(0) = 0` (and the same at every multiple of the
//! period): the robot can be brought to `q(0)` and started from standstill. This takes one
//! degree of freedom from each of the `a` and the `b` of a joint, so `L ≥ 2` is needed.
//!
//! **Limits.** Each joint's [`Envelope`] (the model's `limits.q`, `limits.qd`,
//! `limits.qdd`, or the stated defaults [`DEFAULT_REVOLUTE`] and [`DEFAULT_PRISMATIC`]) is
//! narrowed by a safety margin (5 % by default: speeds and accelerations to 95 % of their
//! limits, the range to its central 95 %). Each joint's coefficients are then scaled by the
//! one factor that makes its tightest limit exactly reached on a dense grid of the period
//! (at least 64 points per period of the highest harmonic, so between grid points the
//! trajectory overshoots by less than 0.2 % of its amplitude, well inside the margin):
//! every candidate is feasible by construction, and uses the whole envelope.
//!
//! **Criterion.** The 2-norm condition number (largest over smallest singular value) of
//! the base regressor stacked over the samples, rows = samples × joints, after scaling
//! every column to unit norm ([`condition`]): the parameters' units (kg, kg·m²) then do not
//! enter it. The optimisation evaluates it on `grid` points of one period (from the
//! eigenvalues of the scaled Gram matrix).
//!
//! **Optimiser.** `restarts` random coefficient sets (ChaCha8 from the seed; `a`, `b`
//! uniform in ±1 before scaling, `q0` uniform in the central half of the range), then an
//! adaptive coordinate search on the logarithm of the condition number from the best of
//! them: each coordinate (in a seeded random order per sweep) is stepped by its own step
//! `h`, the opposite direction tried on failure; a success grows the step by 1.5, a failure
//! halves it; it stops after `evaluations` evaluations or when every step is below 10⁻⁴.
//! Everything is deterministic for a given seed.

use nalgebra::{DMatrix, SymmetricEigen};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{IdentifyError, State};
use crate::model::{JointKind, Robot};
use crate::regressor::Regressor;

/// A joint's limits as the excitation uses them: range, peak speed, peak acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    /// `[min, max]` (rad or m).
    pub q: (f64, f64),
    /// Peak speed (rad/s or m/s).
    pub qd: f64,
    /// Peak acceleration (rad/s² or m/s²).
    pub qdd: f64,
    /// Which of `q`, `qd`, `qdd` are defaults (the model gives no such limit).
    pub defaulted: [bool; 3],
}

/// The defaults for a revolute joint without limits: ±π rad, 2 rad/s, 5 rad/s².
pub const DEFAULT_REVOLUTE: Envelope = Envelope {
    q: (-std::f64::consts::PI, std::f64::consts::PI),
    qd: 2.0,
    qdd: 5.0,
    defaulted: [true; 3],
};

/// The defaults for a prismatic joint without limits: ±0.5 m, 0.5 m/s, 2 m/s².
pub const DEFAULT_PRISMATIC: Envelope =
    Envelope { q: (-0.5, 0.5), qd: 0.5, qdd: 2.0, defaulted: [true; 3] };

impl Envelope {
    /// The envelope narrowed by `margin` (0.05: speed and acceleration to 95 %, the range to
    /// its central 95 %).
    pub fn narrowed(&self, margin: f64) -> Envelope {
        let keep = 1.0 - margin;
        let (lo, hi) = self.q;
        let mid = 0.5 * (lo + hi);
        let half = 0.5 * (hi - lo) * keep;
        Envelope { q: (mid - half, mid + half), qd: self.qd * keep, qdd: self.qdd * keep, ..*self }
    }
}

impl Envelope {
    /// What the defaulted limits are, for a note to the user (`q in [-3.14159, 3.14159] rad,
    /// |qd| <= 2 rad/s, |qdd| <= 5 rad/s^2` for a revolute joint without limits); `None`
    /// when the model gives every limit.
    pub fn defaults_used(&self, kind: JointKind) -> Option<String> {
        let unit = match kind {
            JointKind::Revolute => "rad",
            JointKind::Prismatic => "m",
        };
        let g = crate::num;
        let used: Vec<String> = [
            format!("q in [{}, {}] {unit}", g(self.q.0), g(self.q.1)),
            format!("|qd| <= {} {unit}/s", g(self.qd)),
            format!("|qdd| <= {} {unit}/s^2", g(self.qdd)),
        ]
        .into_iter()
        .zip(self.defaulted)
        .filter_map(|(s, d)| d.then_some(s))
        .collect();
        (!used.is_empty()).then(|| used.join(", "))
    }
}

/// The most samples [`sample_count`] allows.
pub const MAX_SAMPLES: usize = 10_000_000;

/// How many samples `periods` periods of `period` s give at `rate` per second (as `symdyn
/// excite --out` writes them), checked: a positive rate and period, 1 to 1000 periods, 2
/// to [`MAX_SAMPLES`] samples, so a run's work and output stay finite.
pub fn sample_count(rate: f64, period: f64, periods: usize) -> Result<usize, IdentifyError> {
    let bad = |what: String| Err(IdentifyError::Options(what));
    if !(rate.is_finite() && rate > 0.0) {
        return bad(format!(
            "--rate: expected a positive number of samples per second, found {rate}"
        ));
    }
    match periods {
        0 => return bad("--periods: expected at least 1, found 0".into()),
        1001.. => return bad(format!("--periods: expected at most 1000, found {periods}")),
        _ => {}
    }
    if !(period.is_finite() && period > 0.0) {
        return bad(format!("--period: expected a positive number of seconds, found {period}"));
    }
    let total = (period * rate).round() * periods as f64;
    if total > MAX_SAMPLES as f64 {
        return bad(format!(
            "--rate {rate} over --period {period} × --periods {periods} gives {total} samples: at most {:e}",
            MAX_SAMPLES as f64
        ));
    }
    if total < 2.0 {
        return bad(format!(
            "--rate {rate} over --period {period} gives {total} samples: need at least 2"
        ));
    }
    Ok(total as usize)
}

/// Per independent joint its envelope: the model's limits, defaults where it has none.
pub fn envelopes(robot: &Robot) -> Vec<Envelope> {
    robot
        .independent()
        .iter()
        .map(|j| {
            let d = match j.kind {
                JointKind::Revolute => DEFAULT_REVOLUTE,
                JointKind::Prismatic => DEFAULT_PRISMATIC,
            };
            let l = &j.limits;
            Envelope {
                q: l.q.unwrap_or(d.q),
                qd: l.qd.unwrap_or(d.qd),
                qdd: l.qdd.unwrap_or(d.qdd),
                defaulted: [l.q.is_none(), l.qd.is_none(), l.qdd.is_none()],
            }
        })
        .collect()
}

/// A finite Fourier series per joint (see the module documentation for the formula).
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    /// The period `T` (s).
    pub period: f64,
    /// Per joint its offset `q0`.
    pub q0: Vec<f64>,
    /// Per joint its `a_l`, `l = 1..L` (rad/s or m/s).
    pub a: Vec<Vec<f64>>,
    /// Per joint its `b_l`, `l = 1..L` (rad/s or m/s).
    pub b: Vec<Vec<f64>>,
}

impl Fourier {
    /// The fundamental `ω_f = 2π / T` (rad/s).
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.period
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.q0.len()
    }

    /// Number of harmonics `L`.
    pub fn harmonics(&self) -> usize {
        self.a.first().map_or(0, Vec::len)
    }

    /// Positions, rates and accelerations at time `t`.
    pub fn state(&self, t: f64) -> State {
        let w = self.omega();
        let n = self.dof();
        let mut s = State { q: self.q0.clone(), qd: vec![0.0; n], qdd: vec![0.0; n] };
        for l in 1..=self.harmonics() {
            let wl = w * l as f64;
            let (sin, cos) = (wl * t).sin_cos();
            for i in 0..n {
                let (a, b) = (self.a[i][l - 1], self.b[i][l - 1]);
                s.q[i] += (a * sin - b * cos) / wl;
                s.qd[i] += a * cos + b * sin;
                s.qdd[i] += wl * (b * cos - a * sin);
            }
        }
        s
    }

    /// The times `k / rate`, `k = 0..count`.
    pub fn times(rate: f64, count: usize) -> Vec<f64> {
        (0..count).map(|k| k as f64 / rate).collect()
    }

    /// The states at `times`.
    pub fn states(&self, times: &[f64]) -> Vec<State> {
        times.iter().map(|&t| self.state(t)).collect()
    }

    /// Per joint the extremes on `points` evenly spaced points of one period: `(min q,
    /// max q, max |qd|, max |qdd|)`.
    pub fn peaks(&self, points: usize) -> Vec<(f64, f64, f64, f64)> {
        let mut out = vec![(f64::INFINITY, f64::NEG_INFINITY, 0.0f64, 0.0f64); self.dof()];
        for k in 0..points {
            let s = self.state(self.period * k as f64 / points as f64);
            for (i, o) in out.iter_mut().enumerate() {
                o.0 = o.0.min(s.q[i]);
                o.1 = o.1.max(s.q[i]);
                o.2 = o.2.max(s.qd[i].abs());
                o.3 = o.3.max(s.qdd[i].abs());
            }
        }
        out
    }
}

/// What [`optimise`] is asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Harmonics `L` per joint (at least 2).
    pub harmonics: usize,
    /// The period `T` (s).
    pub period: f64,
    /// The random generator's seed.
    pub seed: u64,
    /// The safety margin on every limit (0.05 = 5 %).
    pub margin: f64,
    /// Points of one period the condition number is evaluated on while optimising
    /// (0: `20 L`, and at least enough rows for the parameters).
    pub grid: usize,
    /// Random coefficient sets tried before the search.
    pub restarts: usize,
    /// The evaluation budget of the whole optimisation (restarts included).
    pub evaluations: usize,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            harmonics: 5,
            period: 10.0,
            seed: 1,
            margin: 0.05,
            grid: 0,
            restarts: 8,
            evaluations: 1500,
        }
    }
}

impl Options {
    /// The options checked, as [`optimise`] checks them before any work: 2 to 100
    /// harmonics, at most 100 000 evaluations, a positive period, a margin in [0, 1).
    pub fn check(&self) -> Result<(), IdentifyError> {
        let (options, l) = (self, self.harmonics);
        let bad = |what: String| Err(IdentifyError::Options(what));
        if !(2..=100).contains(&l) {
            return bad(format!(
                "--harmonics: expected at least 2 (one degree of freedom of each joint's a and b is spent on starting at rest) and at most 100, found {l}"
            ));
        }
        if options.evaluations > 100_000 {
            return bad(format!(
                "--evaluations: expected at most 100000, found {}",
                options.evaluations
            ));
        }
        if !(options.period.is_finite() && options.period > 0.0) {
            return bad(format!(
                "--period: expected a positive number of seconds, found {}",
                options.period
            ));
        }
        if !(0.0..1.0).contains(&options.margin) {
            return bad(format!(
                "--margin: expected a fraction in [0, 1), found {}",
                options.margin
            ));
        }
        Ok(())
    }
}

/// An optimised excitation.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    /// The optimised trajectory.
    pub trajectory: Fourier,
    /// The first random coefficient set (scaled to the limits): what no optimisation gives.
    pub initial: Fourier,
    /// Column-scaled condition number of the optimised trajectory on the grid.
    pub condition: f64,
    /// The same for `initial`.
    pub initial_condition: f64,
    /// Condition-number evaluations spent.
    pub evaluations: usize,
    /// The envelopes used (the model's limits or defaults, before the margin).
    pub envelopes: Vec<Envelope>,
    /// Grid points per period used while optimising.
    pub grid: usize,
}

/// The base regressor stacked over `states`: row `k·n + j` is joint `j` at state `k`
/// ([`Regressor::stacked`]).
pub fn stacked(reg: &Regressor, states: &[State]) -> DMatrix<f64> {
    reg.stacked(states.iter().map(|s| (s.q.as_slice(), s.qd.as_slice(), s.qdd.as_slice())))
}

/// Scales every column of `w` to unit 2-norm; returns the norms (a zero column stays zero).
pub fn scale_columns(w: &mut DMatrix<f64>) -> Vec<f64> {
    (0..w.ncols())
        .map(|c| {
            let norm = w.column(c).norm();
            if norm > 0.0 {
                w.column_mut(c).unscale_mut(norm);
            }
            norm
        })
        .collect()
}

/// The 2-norm condition number of the stacked base regressor at `states` with its columns
/// scaled to unit norm (by SVD; infinite when a column is zero or the columns are
/// dependent to rounding).
pub fn condition(reg: &Regressor, states: &[State]) -> f64 {
    let mut w = stacked(reg, states);
    scale_columns(&mut w);
    matrix_condition(&w)
}

/// [`condition`] and the same without the column scaling, from one stacking.
pub fn conditions(reg: &Regressor, states: &[State]) -> (f64, f64) {
    let unscaled = stacked(reg, states);
    let mut scaled = unscaled.clone();
    scale_columns(&mut scaled);
    (matrix_condition(&scaled), matrix_condition(&unscaled))
}

/// `σ_max / σ_min` of `w` (infinite when `σ_min` is zero or `w` has more columns than rows).
pub fn matrix_condition(w: &DMatrix<f64>) -> f64 {
    if w.ncols() == 0 {
        return 1.0;
    }
    if w.nrows() < w.ncols() || !w.iter().all(|v| v.is_finite()) {
        return f64::INFINITY;
    }
    let s = w.singular_values();
    let max = s.max();
    let min = s.min();
    if min > 0.0 { max / min } else { f64::INFINITY }
}

/// The search's view of a joint: `[c, a_1..a_L, b_1..b_L]`, `q0` from `c`.
struct Problem<'r> {
    reg: &'r Regressor,
    inner: Vec<Envelope>,
    harmonics: usize,
    period: f64,
    /// `sin`, `cos` of `ω l t` on the dense check grid and on the optimisation grid.
    dense: Vec<(Vec<f64>, Vec<f64>)>,
    grid: Vec<f64>,
}

impl Problem<'_> {
    fn width(&self) -> usize {
        2 * self.harmonics + 1
    }

    /// `q0` of joint `i` for the search's `c` (clamped to ±1: `q0` within the central 90 %
    /// of the narrowed range).
    fn q0(&self, i: usize, c: f64) -> f64 {
        let (lo, hi) = self.inner[i].q;
        0.5 * (lo + hi) + 0.45 * (hi - lo) * c.clamp(-1.0, 1.0)
    }

    /// Projects a joint's `a`, `b` onto the start-at-rest constraints, in place.
    fn rest(&self, ab: &mut [f64]) {
        let l = self.harmonics;
        let mean = ab[..l].iter().sum::<f64>() / l as f64;
        ab[..l].iter_mut().for_each(|a| *a -= mean);
        let num: f64 = ab[l..].iter().enumerate().map(|(k, b)| (k + 1) as f64 * b).sum();
        let den: f64 = (1..=l).map(|k| (k * k) as f64).sum();
        ab[l..].iter_mut().enumerate().for_each(|(k, b)| *b -= num / den * (k + 1) as f64);
    }

    /// The trajectory of search vector `x` (projected, scaled to the limits), and `x` put
    /// in normal form (each joint's `a`, `b` with largest magnitude 1).
    fn trajectory(&self, x: &mut [f64]) -> Fourier {
        let l = self.harmonics;
        let w = 2.0 * std::f64::consts::PI / self.period;
        let n = self.inner.len();
        let mut f = Fourier {
            period: self.period,
            q0: vec![0.0; n],
            a: vec![vec![0.0; l]; n],
            b: vec![vec![0.0; l]; n],
        };
        for i in 0..n {
            let xi = &mut x[i * self.width()..(i + 1) * self.width()];
            let q0 = self.q0(i, xi[0]);
            self.rest(&mut xi[1..]);
            let big = xi[1..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if !(big > 0.0 && big.is_finite()) {
                f.q0[i] = q0;
                continue;
            }
            xi[1..].iter_mut().for_each(|v| *v /= big);
            let (a, b) = xi[1..].split_at(l);
            let (mut up, mut down, mut v, mut acc) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for (sin, cos) in &self.dense {
                let (mut dq, mut dqd, mut dqdd) = (0.0, 0.0, 0.0);
                for k in 0..l {
                    let wl = w * (k + 1) as f64;
                    dq += (a[k] * sin[k] - b[k] * cos[k]) / wl;
                    dqd += a[k] * cos[k] + b[k] * sin[k];
                    dqdd += wl * (b[k] * cos[k] - a[k] * sin[k]);
                }
                up = up.max(dq);
                down = down.max(-dq);
                v = v.max(dqd.abs());
                acc = acc.max(dqdd.abs());
            }
            let e = &self.inner[i];
            let mut s = f64::INFINITY;
            for (room, need) in [(e.q.1 - q0, up), (q0 - e.q.0, down), (e.qd, v), (e.qdd, acc)] {
                if need > 0.0 {
                    s = s.min(room.max(0.0) / need);
                }
            }
            if !s.is_finite() {
                s = 0.0;
            }
            f.q0[i] = q0;
            f.a[i] = a.iter().map(|v| v * s).collect();
            f.b[i] = b.iter().map(|v| v * s).collect();
        }
        f
    }

    /// `ln` of the column-scaled condition number on the grid (the Gram matrix's
    /// eigenvalues; `+∞` when singular).
    fn cost(&self, f: &Fourier) -> f64 {
        let w = stacked(self.reg, &f.states(&self.grid));
        let mut g = w.transpose() * &w;
        if !g.iter().all(|v| v.is_finite()) {
            return f64::INFINITY;
        }
        let d: Vec<f64> = (0..g.ncols()).map(|c| g[(c, c)].sqrt()).collect();
        if d.iter().any(|v| !(*v > 0.0 && v.is_finite())) {
            return f64::INFINITY;
        }
        for r in 0..g.nrows() {
            for c in 0..g.ncols() {
                g[(r, c)] /= d[r] * d[c];
            }
        }
        let e = SymmetricEigen::new(g).eigenvalues;
        let (min, max) = (e.min(), e.max());
        if min > 0.0 && max.is_finite() { 0.5 * (max / min).ln() } else { f64::INFINITY }
    }
}

/// Finds a Fourier excitation of `reg`'s robot (whose limits `envelopes` gives) with a small
/// condition number (see the module documentation).
pub fn optimise(
    reg: &Regressor,
    envelopes: &[Envelope],
    options: &Options,
) -> Result<Excitation, IdentifyError> {
    let n = reg.dof();
    let l = options.harmonics;
    options.check()?;
    let bad = |what: String| Err(IdentifyError::Options(what));
    if reg.velocity_offset() > 0 {
        return bad("an excitation is designed for a fixed base's joints".into());
    }
    if envelopes.len() != n {
        return bad(format!("{} envelopes for {n} joints", envelopes.len()));
    }
    for (i, e) in envelopes.iter().enumerate() {
        if !(e.q.0 < e.q.1 && e.qd > 0.0 && e.qdd > 0.0) {
            return bad(format!(
                "joint {}: its limits leave no room to move (range {:?}, qd {}, qdd {})",
                i + 1,
                e.q,
                e.qd,
                e.qdd
            ));
        }
    }
    let p = reg.base.len();
    let grid = if options.grid > 0 { options.grid } else { (20 * l).max(2 * p.div_ceil(n.max(1))) };
    let dense_points = (64 * l).max(256);
    let w = 2.0 * std::f64::consts::PI / options.period;
    let trig =
        |t: f64| -> (Vec<f64>, Vec<f64>) { (1..=l).map(|k| (w * k as f64 * t).sin_cos()).unzip() };
    let dense =
        (0..dense_points).map(|k| trig(options.period * k as f64 / dense_points as f64)).collect();
    let problem = Problem {
        reg,
        inner: envelopes.iter().map(|e| e.narrowed(options.margin)).collect(),
        harmonics: l,
        period: options.period,
        dense,
        grid: (0..grid).map(|k| options.period * k as f64 / grid as f64).collect(),
    };
    let width = problem.width();
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut evaluations = 0;
    let eval = |x: &mut Vec<f64>, evaluations: &mut usize| {
        *evaluations += 1;
        let f = problem.trajectory(x);
        let c = problem.cost(&f);
        (f, c)
    };

    // Random starts.
    let mut best: Option<(Vec<f64>, Fourier, f64)> = None;
    let mut initial: Option<(Fourier, f64)> = None;
    for _ in 0..options.restarts.max(1) {
        let mut x: Vec<f64> = (0..n * width)
            .map(|k| {
                if k % width == 0 {
                    rng.random_range(-0.5..0.5)
                } else {
                    rng.random_range(-1.0..1.0)
                }
            })
            .collect();
        let (f, c) = eval(&mut x, &mut evaluations);
        if initial.is_none() {
            initial = Some((f.clone(), c));
        }
        if best.as_ref().is_none_or(|b| c < b.2) {
            best = Some((x, f, c));
        }
    }
    let (initial, initial_cost) =
        initial.ok_or_else(|| IdentifyError::Options("no start".into()))?;
    let (mut x, mut traj, mut cost) =
        best.ok_or_else(|| IdentifyError::Options("no start".into()))?;

    // Adaptive coordinate search.
    let mut steps = vec![0.3; n * width];
    let mut order: Vec<usize> = (0..n * width).collect();
    'search: while evaluations < options.evaluations {
        for k in (1..order.len()).rev() {
            order.swap(k, rng.random_range(0..=k));
        }
        for &j in &order {
            let mut moved = false;
            for dir in [1.0, -1.0] {
                if evaluations >= options.evaluations {
                    break 'search;
                }
                let mut y = x.clone();
                y[j] += dir * steps[j];
                let (f, c) = eval(&mut y, &mut evaluations);
                if c < cost {
                    (x, traj, cost) = (y, f, c);
                    steps[j] = (dir * steps[j] * 1.5).clamp(-1.0, 1.0);
                    moved = true;
                    break;
                }
            }
            if !moved {
                steps[j] *= 0.5;
            }
        }
        if steps.iter().all(|s| s.abs() < 1e-4) {
            break;
        }
    }
    Ok(Excitation {
        trajectory: traj,
        initial,
        condition: cost.exp(),
        initial_condition: initial_cost.exp(),
        evaluations,
        envelopes: envelopes.to_vec(),
        grid,
    })
}
