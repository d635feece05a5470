//! Target-state estimation for velocity feed-forward (book §7.5.2): a [`Tracker`] turns the
//! noisy target-bearing measurement `yₖ` (rad, one per field, `T` = 20 ms) into estimates of
//! the target's position, velocity and — for the constant-acceleration kinds — acceleration.
//! α–β filters with critical damping (eq. 7.50) or Benedict–Bordner gains (eq. 7.51), an
//! α–β–γ filter, and Kalman filters (eqs. 7.53–7.61) for a constant-velocity target (the
//! book's) and a constant-acceleration one; the equations are on [`Tracker`].
//!
//! What the book's text (as extracted) gives and what was filled in:
//! - Eqs. 7.47–7.51 and 7.53–7.54 survive. The prediction `x̂ᵖₖ₊₁ = x̂ₖ + T v̂ₖ` that 7.47
//!   uses (eq. 7.46), eq. 7.52, the Kalman equations 7.55–7.61, the α–β–γ equations and
//!   Kalata's Λ formulas are lost; they are re-derived here (the Kalman filter in its
//!   standard form, Kalata's relations checked against the Riccati solution). Eq. 7.49
//!   follows from 7.47–7.48 as printed; eq. 7.50 reads `β = 2 − α − 2√(1 − α)`, the value
//!   that zeroes the discriminant of 7.49's denominator.
//! - The book labels its α–β–γ filter "(BB)" (Fig. 7.31) without printing its relation; the
//!   steady-state Kalman one is used (see [`FilterKind::AlphaBetaGamma`]).
//! - Neither the α of the experiments nor the Kalman noise values are in the text: see
//!   [`Tracker::DEFAULT_ALPHA`] and [`Tracker::MEASUREMENT_NOISE`].
//! - The book's Kalman filter assumes constant velocity ("all the estimators apart from the
//!   2nd order difference and α–β–γ filters assume constant target velocity"), yet it is the
//!   filter of the thrown-ball experiment (Fig. 7.38, constant acceleration in Y). On a
//!   parabola a constant-velocity filter settles to a constant lag, `(1 − α) a T²/β` in
//!   position and `a T (α/β − ½)` in velocity — consistent with the "approximately constant
//!   centroid error" the book reports in Y — so [`FilterKind::KalmanAcceleration`] is offered
//!   too: it tracks a parabola with no steady-state lag.

use crate::linalg::{all_finite, mat_mul, mat_vec, transpose};

/// The visual loop's field period, s: what an unusable `period` is replaced by.
const FIELD: f64 = 0.02;
/// Smallest and largest accepted α.
const ALPHA_RANGE: (f64, f64) = (1e-3, 0.999);
/// Accepted periods, s.
const PERIOD_RANGE: (f64, f64) = (1e-6, 1e3);
/// Accepted standard deviations (rad, rad/s²).
const NOISE_RANGE: (f64, f64) = (1e-12, 1e6);

/// Which tracking filter (book §7.5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FilterKind {
    /// α–β, critically damped: `β = 2 − α − 2√(1 − α)` (eq. 7.50).
    AlphaBetaCritical,
    /// α–β, Benedict–Bordner: `β = α²/(2 − α)` (eq. 7.51).
    AlphaBetaBenedictBordner,
    /// α–β–γ: `β = 2(2 − α) − 4√(1 − α)`, `γ = β²/α`. These are Kalata's steady-state
    /// relations of the constant-acceleration Kalman filter, so this filter is exactly what
    /// [`FilterKind::KalmanAcceleration`] settles to for the same α. (The book's Fig. 7.31
    /// labels its α–β–γ "(BB)"; that relation is not in the text.)
    AlphaBetaGamma,
    /// Kalman filter, constant-velocity target (the book's, eqs. 7.53–7.61), time-varying gain.
    Kalman,
    /// Kalman filter, constant-acceleration target: tracks a parabola without lag.
    KalmanAcceleration,
}

impl FilterKind {
    /// The target motion the kind assumes.
    pub fn motion(self) -> TargetMotion {
        match self {
            FilterKind::AlphaBetaCritical
            | FilterKind::AlphaBetaBenedictBordner
            | FilterKind::Kalman => TargetMotion::ConstantVelocity,
            FilterKind::AlphaBetaGamma | FilterKind::KalmanAcceleration => {
                TargetMotion::ConstantAcceleration
            }
        }
    }

    fn is_kalman(self) -> bool {
        matches!(self, FilterKind::Kalman | FilterKind::KalmanAcceleration)
    }
}

/// The target model of a filter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TargetMotion {
    /// `ẍ = 0`: states `[x v]`, `Φ = [1 T; 0 1]`.
    ConstantVelocity,
    /// `x⃛ = 0`: states `[x v a]`, `Φ = [1 T ½T²; 0 1 T; 0 0 1]`.
    ConstantAcceleration,
}

/// A tracker's estimate of the target's state at the time of its latest measurement.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Estimate {
    /// Position `x̂` (the measurement's unit: rad for a bearing).
    pub position: f64,
    /// Velocity `v̂`, per second.
    pub velocity: f64,
    /// Acceleration `â`, per second² (0 for the constant-velocity kinds).
    pub acceleration: f64,
}

/// The dimensionless gains of the correction step:
/// `x̂ += α r`, `v̂ += (β/T) r`, `â += (γ/2T²) r`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrackingGains {
    /// Position gain α.
    pub alpha: f64,
    /// Velocity gain β.
    pub beta: f64,
    /// Acceleration gain γ (0 for the constant-velocity kinds).
    pub gamma: f64,
}

type Mat = [[f64; 3]; 3];

/// A one-dimensional target tracker (book §7.5.2). A fixed-size `Copy` value; nothing
/// allocates and no input panics.
///
/// Every kind is the same predictor–corrector (eqs. 7.46–7.48, extended by an acceleration
/// state that is 0 for the constant-velocity kinds):
///
/// ```text
/// prediction   x̂ᵖ = x̂ + T v̂ + ½ T² â        v̂ᵖ = v̂ + T â        âᵖ = â
/// innovation   r  = y − x̂ᵖ
/// correction   x̂ = x̂ᵖ + α r                 v̂ = v̂ᵖ + (β/T) r     â = âᵖ + (γ/2T²) r
/// ```
///
/// For an α–β filter the velocity estimate is (eq. 7.49)
/// `V̂(z)/Y(z) = (β/T)·z(z − 1) / (z² + (α + β − 2) z + (1 − α))`: a first difference
/// smoothed by a second-order system; the α–β–γ filter's characteristic polynomial is
/// `z³ + (α + β + γ/4 − 3) z² + (3 − 2α − β + γ/4) z + (α − 1)`. The fixed-gain kinds take β
/// and γ from α ([`FilterKind`]). The Kalman kinds compute the gain from the target model
///
/// ```text
/// Xₖ₊₁ = Φ Xₖ + ωₖ   (7.53)         yₖ = C Xₖ + eₖ   (7.54)         C = [1 0 (0)]
/// constant velocity      X = [x v]ᵀ     Φ = [1 T; 0 1]                 G = [½T² T]ᵀ
/// constant acceleration  X = [x v a]ᵀ   Φ = [1 T ½T²; 0 1 T; 0 0 1]    G = [½T² T 1]ᵀ
/// ```
///
/// with process noise `ωₖ = G wₖ`, `E wₖ² = σw²` (a random acceleration held over a period,
/// or a random acceleration increment per period), so `Q = σw² G Gᵀ`, and measurement noise
/// `E eₖ² = R = σe²`. With `P` the covariance of the prediction `X̂ₖ₊₁|ₖ = Φ X̂ₖ`:
///
/// ```text
/// L = P Cᵀ (C P Cᵀ + R)⁻¹                     gains α = L₁, β = T L₂, γ = 2T² L₃
/// P ← Φ [(I − L C) P (I − L C)ᵀ + L R Lᵀ] Φᵀ + Q   (Joseph form)
///   = Φ P Φᵀ + Q − Φ P Cᵀ (C P Cᵀ + R)⁻¹ C P Φᵀ    (the discrete Riccati recursion)
/// ```
///
/// This is the correction above with time-varying gains; in one-step predictor form,
/// `X̂ₖ₊₁|ₖ = Φ X̂ₖ|ₖ₋₁ + Φ L (yₖ − C X̂ₖ|ₖ₋₁)`, it is the same filter: [`Tracker::estimate`]
/// is `X̂ₖ|ₖ` and [`Tracker::predict`]`(T)` is `X̂ₖ₊₁|ₖ`.
///
/// The gain varies until `P` converges ([`Tracker::steady_state`] freezes it there). The
/// steady gains obey Kalata's relations in his tracking index `Λ = σw T²/σe` (the ratio of
/// manoeuvre to measurement uncertainty the book mentions): `β = 2(2 − α) − 4√(1 − α)` for
/// both models (twice the critically damped β), `Λ² = β²/(1 − α)` for constant velocity,
/// `γ = β²/α` and `Λ = γ/(2√(1 − α))` for constant acceleration.
///
/// Initiation (§7.5.2: no motion "until the target has been in view for at least two
/// consecutive fields"): the first measurement sets the position (velocity 0), the second
/// the velocity by first difference; for the constant-acceleration kinds the third sets
/// `x̂ = y₂`, `v̂ = (3y₂ − 4y₁ + y₀)/2T`, `â = (y₂ − 2y₁ + y₀)/T²`. The Kalman covariance
/// starts as that estimate's (`R` times the Gram matrix of the difference coefficients). A
/// non-finite measurement before initiation restarts it; after initiation a non-finite
/// measurement, or one that would overflow the state, is a missed field: the filter coasts
/// on its model (prediction, no correction).
///
/// ```
/// use symdyn_runtime::{FilterKind, Tracker};
///
/// let mut tracker = Tracker::book(FilterKind::AlphaBetaBenedictBordner, 0.02);
/// for k in 0..200 {
///     let bearing = 0.1 + 0.5 * (k as f64 * 0.02); // 0.5 rad/s
///     tracker.update(bearing);
/// }
/// assert!((tracker.estimate().velocity - 0.5).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tracker {
    kind: FilterKind,
    period: f64,
    /// The gain vector `[α, β/T, γ/2T²]` of the fixed-gain kinds and of a frozen Kalman.
    fixed: [f64; 3],
    /// A Kalman filter whose gain has been frozen at the Riccati solution.
    steady: bool,
    /// Process covariance `Q`.
    q: Mat,
    /// Measurement variance `R`.
    r: f64,
    /// Covariance of the next prediction (Kalman kinds).
    p: Mat,
    /// `[x̂, v̂, â]`.
    state: [f64; 3],
    /// The latest and the previous measurement, during initiation.
    history: [f64; 2],
    /// Consecutive measurements seen, up to the number initiation needs.
    seen: u8,
}

impl Tracker {
    /// The default α of every kind: 0.65. The book sweeps α from 0.2 to 0.8 (Figs.
    /// 7.30–7.31) but the value used in its experiments is not in the text. At 0.65 the
    /// Benedict–Bordner filter's velocity estimate lags the standard target motion (eq. 7.10,
    /// 4.2 rad/s) by about 32 ms (1.6 fields), and its velocity-noise variance
    /// `2β²σ²/(α(4 − 2α − β)T²)` is ≈ 1/16 of first differencing's `2σ²/T²` (a quarter of the
    /// standard deviation). The Kalman kinds get the process noise whose steady gain is this α.
    pub const DEFAULT_ALPHA: f64 = 0.65;

    /// The default measurement noise σe of the Kalman kinds, rad: one pixel of bearing at the
    /// book's lens gain Klens = 708 pixel/rad (§6.3). The estimates depend only on the ratio of
    /// process to measurement noise; this value sets the scale of [`Tracker::covariance`].
    pub const MEASUREMENT_NOISE: f64 = 1.0 / 708.0;

    /// The tracker of `kind` with the default α ([`Tracker::DEFAULT_ALPHA`]) and, for the
    /// Kalman kinds, the default measurement noise ([`Tracker::MEASUREMENT_NOISE`]), for
    /// measurements every `period` seconds (0.02 in the visual loop).
    pub fn book(kind: FilterKind, period: f64) -> Tracker {
        Tracker::new(kind, period, Tracker::DEFAULT_ALPHA)
    }

    /// The tracker of `kind` tuned by its one free parameter α (clamped to [0.001, 0.999];
    /// NaN gives the default). For the Kalman kinds α is the steady-state position gain: the
    /// measurement noise is [`Tracker::MEASUREMENT_NOISE`] and the process noise is chosen by
    /// Kalata's relations so that the gain converges to α. A NaN `period` is replaced by 0.02 s,
    /// any other is clamped to [1 µs, 1000 s].
    pub fn new(kind: FilterKind, period: f64, alpha: f64) -> Tracker {
        let period = sane(period, PERIOD_RANGE, FIELD);
        let alpha = sane(alpha, ALPHA_RANGE, Tracker::DEFAULT_ALPHA);
        if kind.is_kalman() {
            let process = kalata_process(kind.motion(), alpha, period, Tracker::MEASUREMENT_NOISE);
            return Tracker::kalman(kind.motion(), period, process, Tracker::MEASUREMENT_NOISE);
        }
        let root = libm::sqrt(1.0 - alpha);
        let (beta, gamma) = match kind {
            FilterKind::AlphaBetaCritical => (2.0 - alpha - 2.0 * root, 0.0),
            FilterKind::AlphaBetaBenedictBordner => (alpha * alpha / (2.0 - alpha), 0.0),
            _ => {
                let beta = 2.0 * (2.0 - alpha) - 4.0 * root;
                (beta, beta * beta / alpha)
            }
        };
        let mut tracker = Tracker::empty(kind, period);
        tracker.fixed = [alpha, beta / period, gamma / (2.0 * period * period)];
        tracker
    }

    /// A Kalman tracker (time-varying gain) for the target model `motion`: process noise
    /// `process` = σw (rad/s², the random acceleration of the constant-velocity model, the
    /// random acceleration increment per period of the constant-acceleration model) and
    /// measurement noise `measurement` = σe (rad). Both are clamped to [1e-12, 1e6] (σw may
    /// also be 0; NaN gives the defaults); `period` as for [`Tracker::new`].
    pub fn kalman(motion: TargetMotion, period: f64, process: f64, measurement: f64) -> Tracker {
        let period = sane(period, PERIOD_RANGE, FIELD);
        let measurement = sane(measurement, NOISE_RANGE, Tracker::MEASUREMENT_NOISE);
        let process = if process == 0.0 {
            0.0
        } else {
            let default = kalata_process(motion, Tracker::DEFAULT_ALPHA, period, measurement);
            sane(process, NOISE_RANGE, default)
        };
        let kind = match motion {
            TargetMotion::ConstantVelocity => FilterKind::Kalman,
            TargetMotion::ConstantAcceleration => FilterKind::KalmanAcceleration,
        };
        let mut tracker = Tracker::empty(kind, period);
        let t = period;
        let g = match motion {
            TargetMotion::ConstantVelocity => [0.5 * t * t, t, 0.0],
            TargetMotion::ConstantAcceleration => [0.5 * t * t, t, 1.0],
        };
        for (i, row) in tracker.q.iter_mut().enumerate() {
            for (j, qij) in row.iter_mut().enumerate() {
                *qij = process * process * g[i] * g[j];
            }
        }
        tracker.r = measurement * measurement;
        tracker
    }

    fn empty(kind: FilterKind, period: f64) -> Tracker {
        Tracker {
            kind,
            period,
            fixed: [0.0; 3],
            steady: false,
            q: [[0.0; 3]; 3],
            r: 0.0,
            p: [[0.0; 3]; 3],
            state: [0.0; 3],
            history: [0.0; 2],
            seen: 0,
        }
    }

    /// This Kalman tracker with its gain frozen at the steady state: the covariance is
    /// iterated by the Riccati recursion (from the initiation covariance) until it stops
    /// changing, and every later update uses that gain — an α–β(–γ) filter with Kalata's
    /// gains. The state is kept. A fixed-gain kind is returned unchanged.
    #[must_use]
    pub fn steady_state(mut self) -> Tracker {
        if !self.kind.is_kalman() || self.steady {
            return self;
        }
        let mut p = self.propagate(self.initial_covariance());
        for _ in 0..200_000 {
            let next = self.propagate(self.posterior(&p).1);
            if !all_finite(&next) {
                break;
            }
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            for (row, old) in next.iter().zip(p.iter()) {
                for (a, b) in row.iter().zip(old.iter()) {
                    change = change.max(libm::fabs(a - b));
                    size = size.max(libm::fabs(*a));
                }
            }
            p = next;
            if change <= 1e-15 * size {
                break;
            }
        }
        self.p = p;
        self.fixed = self.posterior(&p).0;
        self.steady = true;
        self
    }

    /// One field: the measured position `measured` in (a non-finite value is a missed
    /// measurement), the estimate at this field's time out.
    pub fn update(&mut self, measured: f64) -> Estimate {
        if !measured.is_finite() {
            if self.initiated() {
                self.coast();
            } else {
                self.seen = 0;
            }
            return self.estimate();
        }
        let t = self.period;
        let [latest, previous] = self.history;
        match self.seen {
            0 => self.restart(measured),
            1 => {
                let v = (measured - latest) / t;
                if v.is_finite() {
                    self.state = [measured, v, 0.0];
                    self.history = [measured, latest];
                    self.seen = 2;
                    if self.initiated() {
                        self.initiate_covariance();
                    }
                } else {
                    self.restart(measured);
                }
            }
            2 if !self.initiated() => {
                let v = (3.0 * measured - 4.0 * latest + previous) / (2.0 * t);
                let a = (measured - 2.0 * latest + previous) / (t * t);
                if v.is_finite() && a.is_finite() {
                    self.state = [measured, v, a];
                    self.seen = 3;
                    self.initiate_covariance();
                } else {
                    self.restart(measured);
                }
            }
            _ => self.correct(measured),
        }
        self.estimate()
    }

    /// The estimate at the time of the latest measurement (zero before any).
    pub fn estimate(&self) -> Estimate {
        let [position, velocity, acceleration] = self.state;
        Estimate { position, velocity, acceleration }
    }

    /// The estimate extrapolated `horizon` seconds ahead on the filter's motion model
    /// (`x̂ + v̂ h + ½ â h²`, `v̂ + â h`, `â`); the current estimate if that is not finite.
    pub fn predict(&self, horizon: f64) -> Estimate {
        let [x, v, a] = self.state;
        let h = horizon;
        let out = [x + v * h + 0.5 * a * h * h, v + a * h, a];
        if out.iter().all(|e| e.is_finite()) {
            Estimate { position: out[0], velocity: out[1], acceleration: out[2] }
        } else {
            self.estimate()
        }
    }

    /// Forget the target: the next measurement starts initiation again. TrackingGains, noise
    /// parameters and a frozen steady-state covariance are kept.
    pub fn reset(&mut self) {
        self.state = [0.0; 3];
        self.history = [0.0; 2];
        self.seen = 0;
        if !self.steady {
            self.p = [[0.0; 3]; 3];
        }
    }

    /// Whether initiation is complete: two consecutive measurements seen (three for the
    /// constant-acceleration kinds). The book's controller does not move before this.
    pub fn initiated(&self) -> bool {
        self.seen >= self.needed()
    }

    /// The filter kind.
    pub fn kind(&self) -> FilterKind {
        self.kind
    }

    /// The measurement period `T`, s.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The gains the next correction applies. For a recursive Kalman filter they come from
    /// the current covariance (zero before initiation, when no correction happens).
    pub fn gains(&self) -> TrackingGains {
        let k = if self.recursive() { self.posterior(&self.p).0 } else { self.fixed };
        let t = self.period;
        TrackingGains { alpha: k[0], beta: k[1] * t, gamma: k[2] * 2.0 * t * t }
    }

    /// The Kalman kinds' covariance `P` of the next prediction, over `[x v a]` (the `a` row
    /// and column are zero for the constant-velocity model); `None` for the fixed-gain kinds
    /// and before initiation.
    pub fn covariance(&self) -> Option<[[f64; 3]; 3]> {
        (self.kind.is_kalman() && (self.steady || self.initiated())).then_some(self.p)
    }

    fn needed(&self) -> u8 {
        match self.kind.motion() {
            TargetMotion::ConstantVelocity => 2,
            TargetMotion::ConstantAcceleration => 3,
        }
    }

    fn recursive(&self) -> bool {
        self.kind.is_kalman() && !self.steady
    }

    fn restart(&mut self, measured: f64) {
        self.state = [measured, 0.0, 0.0];
        self.history = [measured, 0.0];
        self.seen = 1;
    }

    /// `Φ`.
    fn phi(&self) -> Mat {
        let t = self.period;
        match self.kind.motion() {
            TargetMotion::ConstantVelocity => [[1.0, t, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]],
            TargetMotion::ConstantAcceleration => {
                [[1.0, t, 0.5 * t * t], [0.0, 1.0, t], [0.0, 0.0, 1.0]]
            }
        }
    }

    /// The covariance of the initiating difference estimate: `R` times the Gram matrix of
    /// the coefficients of the measurements in `x̂`, `v̂` (and `â`).
    fn initial_covariance(&self) -> Mat {
        let (t, r) = (self.period, self.r);
        match self.kind.motion() {
            TargetMotion::ConstantVelocity => {
                [[r, r / t, 0.0], [r / t, 2.0 * r / (t * t), 0.0], [0.0, 0.0, 0.0]]
            }
            TargetMotion::ConstantAcceleration => {
                let (t2, t3) = (t * t, t * t * t);
                [
                    [r, 1.5 * r / t, r / t2],
                    [1.5 * r / t, 6.5 * r / t2, 6.0 * r / t3],
                    [r / t2, 6.0 * r / t3, 6.0 * r / (t2 * t2)],
                ]
            }
        }
    }

    fn initiate_covariance(&mut self) {
        if self.recursive() {
            self.p = self.propagate(self.initial_covariance());
        }
    }

    /// `Φ P Φᵀ + Q`, symmetrised.
    fn propagate(&self, p: Mat) -> Mat {
        let phi = self.phi();
        let fpf = mat_mul(&mat_mul(&phi, &p), &transpose(&phi));
        let mut out = [[0.0; 3]; 3];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, o) in row.iter_mut().enumerate() {
                *o = 0.5 * (fpf[i][j] + fpf[j][i]) + self.q[i][j];
            }
        }
        out
    }

    /// The gain `L = P Cᵀ/(C P Cᵀ + R)` for prior covariance `p` and the posterior
    /// covariance in Joseph form, `(I − L C) P (I − L C)ᵀ + L R Lᵀ`.
    fn posterior(&self, p: &Mat) -> ([f64; 3], Mat) {
        let s = p[0][0] + self.r;
        if !(s > 0.0 && s.is_finite()) {
            return ([0.0; 3], *p);
        }
        let l = [p[0][0] / s, p[1][0] / s, p[2][0] / s];
        let mut a = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        for (row, li) in a.iter_mut().zip(l) {
            row[0] -= li;
        }
        let mut post = mat_mul(&mat_mul(&a, p), &transpose(&a));
        for (row, li) in post.iter_mut().zip(l) {
            for (x, lj) in row.iter_mut().zip(l) {
                *x += li * self.r * lj;
            }
        }
        (l, post)
    }

    fn correct(&mut self, measured: f64) {
        let prior = mat_vec(&self.phi(), &self.state);
        let innovation = measured - prior[0];
        let (gain, p) = if self.recursive() {
            let (gain, post) = self.posterior(&self.p);
            (gain, self.propagate(post))
        } else {
            (self.fixed, self.p)
        };
        let mut next = prior;
        for (x, k) in next.iter_mut().zip(gain) {
            *x += k * innovation;
        }
        if next.iter().all(|x| x.is_finite()) && all_finite(&p) {
            self.state = next;
            self.p = p;
        } else {
            self.coast();
        }
    }

    /// A field without a usable measurement: predict, do not correct.
    fn coast(&mut self) {
        let state = mat_vec(&self.phi(), &self.state);
        let p = if self.recursive() { self.propagate(self.p) } else { self.p };
        if state.iter().all(|x| x.is_finite()) && all_finite(&p) {
            self.state = state;
            self.p = p;
        } else {
            self.reset();
        }
    }
}

/// The process noise σw whose steady-state Kalman gain is `alpha` (Kalata): the tracking
/// index `Λ = σw T²/σe` is `β/√(1 − α)` (constant velocity) or `γ/(2√(1 − α))` (constant
/// acceleration), with `β = 2(2 − α) − 4√(1 − α)` and `γ = β²/α`.
fn kalata_process(motion: TargetMotion, alpha: f64, period: f64, measurement: f64) -> f64 {
    let root = libm::sqrt(1.0 - alpha);
    let beta = 2.0 * (2.0 - alpha) - 4.0 * root;
    let index = match motion {
        TargetMotion::ConstantVelocity => beta / root,
        TargetMotion::ConstantAcceleration => beta * beta / alpha / (2.0 * root),
    };
    index * measurement / (period * period)
}

/// `x` clamped to `range`; `default` for NaN.
fn sane(x: f64, range: (f64, f64), default: f64) -> f64 {
    if x.is_nan() { default } else { x.clamp(range.0, range.1) }
}
