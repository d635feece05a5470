//! State feedback with a predictive state estimator for the fixation loop (book §7.3.4,
//! eqs. 7.20–7.22 and 7.25–7.26, Fig. 7.7), designed by pole placement (Ackermann's
//! formula) or as LQG (Kalman's dynamic-programming recurrence), and collapsed into the
//! transfer function `D(z) = S/R` that [`SingleRate`](crate::SingleRate) runs.
//!
//! The plant `V(z)R(z) = Klens/(z²(z − 1))` in the state-space form of eqs. 7.20–7.21,
//! with the state `x = [xr, w, y]` — the robot's bearing, the move it is executing (one
//! field of integration delay) and the pixel value the vision system will report (one field
//! of vision delay):
//!
//! ```text
//!     ⎡1 1 0⎤     ⎡0⎤
//! Φ = ⎢0 0 0⎥ Δ = ⎢1⎥ C = [0 0 1],   y = −e when the target is still.
//!     ⎣K 0 0⎦     ⎣0⎦
//! ```
//!
//! `Φ` is singular — the two delay states put two eigenvalues at 0 — which is why the book
//! computes the LQG gains by the recurrence (7.25–7.26) instead of an eigenvector-based
//! Riccati solver. The estimator is predictive, `x̂_{k+1} = Φ x̂_k + Δ u_k + Ke (y_k − C x̂_k)`,
//! `u_k = −K x̂_k`, so the compensator is strictly proper (one full field to compute `u`,
//! Fig. 7.7), and by the separation principle the closed loop's poles are the eigenvalues of
//! `Φ − ΔK` (controller) together with those of `Φ − Ke C` (estimator, eq. 7.22).
//!
//! **Type 2.** The plant holds one integrator, so state feedback on it is Type 1. For zero
//! error to a constant-velocity target the plant is augmented with the integral of the
//! measured error, `q_{k+1} = q_k + y_k` ([`StateSpace::with_error_integral`]), the
//! controller `u = −Kx x̂ − kq q` is designed on the augmented 4-state model, and the
//! estimator stays on the 3-state plant (`q` is computed, not estimated). The compensator
//! then has a pole at `z = 1`, as the pole-placement design of eq. 7.24 does.
//!
//! **What we found (the book's remark, §7.3.4, that "stable compensators" were hard to get
//! for Type 2).** Counting unknowns shows the observer compensator is the unique
//! strictly-proper solution of the Diophantine equation for the *union* of controller and
//! estimator poles, so only that union matters, not how it is split. With the reference
//! poles `0.6 ± 0.4j, 0.4, 0` for the controller and a deadbeat estimator the closed loop
//! is stable (33 pixel peak-to-peak on the standard motion) but the compensator has a pair
//! of poles at |z| ≈ 1.08: an unstable compensator, which runs away whenever the target is
//! lost and the loop is opened. Slower pole sets give stable compensators (e.g.
//! [`STABLE_TYPE2_POLES`], 44 pixel). Likewise the aggressive Type-2 LQG weights
//! ([`LqgWeights::TYPE2_FAST`], 25 pixel) give an unstable compensator and only a slower
//! weighting ([`LqgWeights::TYPE2_STABLE`], 57 pixel) a stable one. Type 1 designs give
//! stable compensators readily (as the book says), but those track the sinusoid worse
//! than the PID: ≥ 95 pixel peak-to-peak in our search, 123 for the reference poles.

use crate::linalg::{Complex, dot, identity, mat_mul, mat_vec, solve, transpose};
use crate::vision::{Compensator, MAX_ORDER};

/// A single-input single-output discrete state-space model of order `N` (eqs. 7.20–7.21):
/// `x_{k+1} = Φ x_k + Δ u_k`, `y_k = C x_k` (no direct feedthrough).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace<const N: usize> {
    /// The state transition matrix `Φ`.
    pub phi: [[f64; N]; N],
    /// The input vector `Δ`.
    pub delta: [f64; N],
    /// The output row `C`.
    pub c: [f64; N],
}

impl StateSpace<3> {
    /// The fixation plant `V(z)R(z) = Klens/(z²(z − 1))` from the robot's per-field move
    /// `u` (rad) to the reported pixel value `y` (eqs. 6.28, 6.31, 7.20–7.21), in the state
    /// `[xr, w, y]` of the module docs. `None` unless `klens` is finite and non-zero.
    pub fn fixation(klens: f64) -> Option<StateSpace<3>> {
        if !klens.is_finite() || klens == 0.0 {
            return None;
        }
        Some(StateSpace {
            phi: [[1.0, 1.0, 0.0], [0.0, 0.0, 0.0], [klens, 0.0, 0.0]],
            delta: [0.0, 1.0, 0.0],
            c: [0.0, 0.0, 1.0],
        })
    }

    /// The plant augmented with the integral of the measured output, `q_{k+1} = q_k + y_k`:
    /// `Φa = [[Φ, 0], [C, 1]]`, `Δa = [Δ; 0]`, `Ca = [C, 0]`. Feedback of `q` adds the
    /// second integrator of a Type 2 loop.
    pub fn with_error_integral(&self) -> StateSpace<4> {
        let mut a = StateSpace { phi: [[0.0; 4]; 4], delta: [0.0; 4], c: [0.0; 4] };
        for i in 0..3 {
            a.phi[i][..3].copy_from_slice(&self.phi[i]);
            a.phi[3][i] = self.c[i];
            a.delta[i] = self.delta[i];
            a.c[i] = self.c[i];
        }
        a.phi[3][3] = 1.0;
        a
    }
}

impl<const N: usize> StateSpace<N> {
    /// The transfer function `C adj(zI − Φ) Δ / det(zI − Φ)` by the Faddeev–LeVerrier
    /// recurrence (`N₀ = I`, `c_k = −tr(Φ N_{k−1})/k`, `N_k = Φ N_{k−1} + c_k I`,
    /// `adj(zI − Φ) = Σ N_k z^{N−1−k}`): `(num, den)` in positive powers, `num[i]` and
    /// `den[i]` the coefficients of `z^{N−i}` for `i ≤ N` (`num[0] = 0`, `den[0] = 1`).
    /// `None` if `N` exceeds [`MAX_ORDER`] or a number is not finite.
    pub fn transfer_function(&self) -> Option<([f64; MAX_ORDER + 1], [f64; MAX_ORDER + 1])> {
        if N == 0 || N > MAX_ORDER {
            return None;
        }
        let (mut num, mut den) = ([0.0; MAX_ORDER + 1], [0.0; MAX_ORDER + 1]);
        den[0] = 1.0;
        let mut nk = identity::<N>();
        for k in 1..=N {
            num[k] = dot(&self.c, &mat_vec(&nk, &self.delta));
            let am = mat_mul(&self.phi, &nk);
            let ck = -(0..N).map(|i| am[i][i]).sum::<f64>() / k as f64;
            den[k] = ck;
            nk = am;
            for (i, row) in nk.iter_mut().enumerate() {
                row[i] += ck;
            }
        }
        num.iter().chain(den.iter()).all(|x| x.is_finite()).then_some((num, den))
    }

    /// This model read as a compensator — input the pixel error `e`, output the move `u` —
    /// as the [`Compensator`] `S/R` of [`StateSpace::transfer_function`].
    pub fn to_compensator(&self) -> Option<Compensator> {
        let (num, den) = self.transfer_function()?;
        Compensator::from_polynomials(&num[..=N], &den[..=N])
    }

    /// The dual model `(Φᵀ, Cᵀ, Δᵀ)`: estimator design is controller design on it.
    fn dual(&self) -> StateSpace<N> {
        StateSpace { phi: transpose(&self.phi), delta: self.c, c: self.delta }
    }
}

/// Controller poles for the Type-2 design whose compensator is stable: `0.7 ± 0.4j, 0.2, 0`
/// (with estimator poles `0.6, 0, 0`). Found by a coarse search over pole sets for the
/// smallest standard-motion error with every compensator pole but the integrator's inside
/// |z| < 0.95; the reference set `0.6 ± 0.4j, 0.4, 0` gives an unstable compensator.
pub const STABLE_TYPE2_POLES: ([Complex; 4], [Complex; 3]) = (
    [
        Complex { re: 0.7, im: 0.4 },
        Complex { re: 0.7, im: -0.4 },
        Complex { re: 0.2, im: 0.0 },
        Complex { re: 0.0, im: 0.0 },
    ],
    [Complex { re: 0.6, im: 0.0 }, Complex { re: 0.0, im: 0.0 }, Complex { re: 0.0, im: 0.0 }],
);

/// Ackermann's formula: the state-feedback gain `K = [0 … 0 1] W⁻¹ α(Φ)`, with
/// `W = [Δ, ΦΔ, …, Φ^{N−1}Δ]` the controllability matrix and `α` the polynomial with roots
/// `poles` (complex ones with their conjugates; any poles not given are put at the origin),
/// so that the eigenvalues of `Φ − ΔK` are `poles`. `None` for more than `N` poles, a set
/// that is not closed under conjugation, non-finite numbers or an uncontrollable model.
pub fn ackermann<const N: usize>(ss: &StateSpace<N>, poles: &[Complex]) -> Option<[f64; N]> {
    let alpha = poly_from_poles(poles, N)?;
    // α(Φ) by Horner's rule.
    let mut a_phi = [[0.0; N]; N];
    for &coef in &alpha[..=N] {
        a_phi = mat_mul(&a_phi, &ss.phi);
        for (i, row) in a_phi.iter_mut().enumerate() {
            row[i] += coef;
        }
    }
    // Rows of Wᵀ are Δ, ΦΔ, …; solve Wᵀ v = e_N so vᵀ = e_Nᵀ W⁻¹.
    let mut wt = [[0.0; N]; N];
    let mut col = ss.delta;
    for row in wt.iter_mut() {
        *row = col;
        col = mat_vec(&ss.phi, &col);
    }
    let mut e = [0.0; N];
    *e.last_mut()? = 1.0;
    let v = solve(wt, e)?;
    let mut k = [0.0; N];
    for (j, kj) in k.iter_mut().enumerate() {
        *kj = (0..N).map(|i| v[i] * a_phi[i][j]).sum();
    }
    k.iter().all(|x| x.is_finite()).then_some(k)
}

/// The predictive estimator's gain `Ke` placing the eigenvalues of `Φ − Ke C` at `poles`
/// (the rest at the origin): Ackermann's formula on the dual model,
/// `Ke = α(Φ) Wo⁻¹ [0 … 0 1]ᵀ` with `Wo = [C; CΦ; …; CΦ^{N−1}]`. `None` as for
/// [`ackermann`] (here for an unobservable model).
pub fn ackermann_estimator<const N: usize>(
    ss: &StateSpace<N>,
    poles: &[Complex],
) -> Option<[f64; N]> {
    ackermann(&ss.dual(), poles)
}

/// The steady state of a Riccati recurrence: the gain and the matrix it converged to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Riccati<const N: usize> {
    /// The steady-state gain: `K` of `u = −K x` ([`lqr`]) or `Ke` ([`kalman_predictor`]).
    pub gain: [f64; N],
    /// The steady-state `M` of eq. 7.25 (cost-to-go), or the prediction-error covariance.
    pub m: [[f64; N]; N],
    /// Iterations to convergence.
    pub iterations: usize,
}

/// Iteration cap of the recurrences.
const MAX_ITERATIONS: usize = 100_000;

/// The steady-state LQ state-feedback gain for the cost `Σ xᵀQx + r u²`, by Kalman's
/// dynamic-programming recurrence (eqs. 7.25–7.26), started from `M₀ = Q`:
///
/// `K_k = (r + ΔᵀM_kΔ)⁻¹ ΔᵀM_kΦ`, `M_{k+1} = Q + K_kᵀ r K_k + (Φ − ΔK_k)ᵀ M_k (Φ − ΔK_k)`,
///
/// iterated until `M` changes by less than 1e-13 of its size (the gain is then recomputed
/// from the final `M`, so it satisfies the discrete algebraic Riccati equation to that
/// accuracy). This works for a singular `Φ`, where eigenvector-based solvers fail (§7.3.4).
/// (Eq. 7.26 as printed computes `K_{k+1}` from `M_k`; using the same step's `M` makes the
/// pair the Riccati difference equation in Joseph form. The fixed point is the same.)
///
/// `None` unless `Q` is finite and symmetric, `r > 0`, and the recurrence converges within
/// 100 000 steps (it diverges when `(Φ, Δ)` is not stabilisable).
pub fn lqr<const N: usize>(ss: &StateSpace<N>, q: &[[f64; N]; N], r: f64) -> Option<Riccati<N>> {
    if N == 0 || !(r > 0.0 && r.is_finite()) || !finite_model(ss) {
        return None;
    }
    let symmetric = q
        .iter()
        .enumerate()
        .all(|(i, row)| row.iter().enumerate().all(|(j, x)| x.is_finite() && *x == q[j][i]));
    if !symmetric {
        return None;
    }
    let mut m = *q;
    for iterations in 1..=MAX_ITERATIONS {
        let k = lq_gain(ss, &m, r)?;
        let mut acl = ss.phi;
        for (i, row) in acl.iter_mut().enumerate() {
            for (j, a) in row.iter_mut().enumerate() {
                *a -= ss.delta[i] * k[j];
            }
        }
        let mam = mat_mul(&transpose(&acl), &mat_mul(&m, &acl));
        let mut next = *q;
        let mut change: f64 = 0.0;
        let mut size: f64 = 0.0;
        for i in 0..N {
            for j in 0..N {
                let (a, b) = (mam[i][j], mam[j][i]);
                next[i][j] += k[i] * r * k[j] + 0.5 * (a + b);
                if !next[i][j].is_finite() {
                    return None;
                }
                change = change.max(libm::fabs(next[i][j] - m[i][j]));
                size = size.max(libm::fabs(next[i][j]));
            }
        }
        m = next;
        if iterations > 1 && change <= 1e-13 * size {
            let gain = lq_gain(ss, &m, r)?;
            return Some(Riccati { gain, m, iterations });
        }
    }
    None
}

/// The steady-state gain of the predictive (one-step) Kalman estimator
/// `x̂_{k+1} = Φx̂_k + Δu_k + Ke(y_k − Cx̂_k)` for process-noise covariance `v1` and
/// measurement-noise variance `v2`: the dual of [`lqr`] (`Φ → Φᵀ`, `Δ → Cᵀ`, `Q → v1`,
/// `r → v2`), so `Ke = ΦPCᵀ/(v2 + CPCᵀ)` with `P` (returned as `m`) the steady prediction-
/// error covariance. `None` as for [`lqr`].
pub fn kalman_predictor<const N: usize>(
    ss: &StateSpace<N>,
    v1: &[[f64; N]; N],
    v2: f64,
) -> Option<Riccati<N>> {
    lqr(&ss.dual(), v1, v2)
}

/// `(r + ΔᵀMΔ)⁻¹ ΔᵀMΦ` (eq. 7.26).
fn lq_gain<const N: usize>(ss: &StateSpace<N>, m: &[[f64; N]; N], r: f64) -> Option<[f64; N]> {
    let mut dm = [0.0; N]; // ΔᵀM
    for (j, x) in dm.iter_mut().enumerate() {
        *x = (0..N).map(|i| ss.delta[i] * m[i][j]).sum();
    }
    let s = r + dot(&dm, &ss.delta);
    if s.is_nan() || s <= 0.0 {
        return None;
    }
    let mut k = [0.0; N];
    for (j, kj) in k.iter_mut().enumerate() {
        *kj = (0..N).map(|i| dm[i] * ss.phi[i][j]).sum::<f64>() / s;
    }
    k.iter().all(|x| x.is_finite()).then_some(k)
}

/// The Type of the loop a design is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoopType {
    /// Feedback of the estimated plant state only: the plant's own integrator makes the
    /// loop Type 1 (zero error to a still target, a constant error to a moving one).
    Type1,
    /// Feedback also of the error's integral: Type 2 (zero error to a constant velocity).
    Type2,
}

/// A state-feedback gain for [`observer_compensator`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FeedbackGain {
    /// `u = −K x̂` on the plant state `[xr, w, y]`.
    Type1([f64; 3]),
    /// `u = −Kx x̂ − kq q` on `[xr, w, y, q]`, `q` the error integral.
    Type2([f64; 4]),
}

/// The compensator of Fig. 7.7 as one transfer function from the pixel error `e` (`= −y`)
/// to the move `u`, for the plant `plant`, the feedback `gain` and the estimator gain `ke`.
///
/// Type 1: the compensator's state is `x̂`, with `x̂_{k+1} = (Φ − ΔK − KeC) x̂_k − Ke e_k`,
/// `u_k = −K x̂_k`, so `D(z) = K (zI − Φ + ΔK + KeC)⁻¹ Ke` (its poles are the eigenvalues of
/// eq. 7.22's `Φ − ΔK − KeC`). Type 2: the state `[x̂, q]` with `q_{k+1} = q_k − e_k` and
/// `u_k = −Kx x̂_k − kq q_k`. `None` for non-finite numbers.
pub fn observer_compensator(
    plant: &StateSpace<3>,
    gain: &FeedbackGain,
    ke: &[f64; 3],
) -> Option<Compensator> {
    let (k, kq) = match *gain {
        FeedbackGain::Type1(k) => (k, None),
        FeedbackGain::Type2([k0, k1, k2, kq]) => ([k0, k1, k2], Some(kq)),
    };
    let mut ac = plant.phi;
    for i in 0..3 {
        for j in 0..3 {
            ac[i][j] -= plant.delta[i] * k[j] + ke[i] * plant.c[j];
        }
    }
    let b = ke.map(|x| -x);
    let c = k.map(|x| -x);
    match kq {
        None => StateSpace { phi: ac, delta: b, c }.to_compensator(),
        Some(kq) => {
            let mut s = StateSpace { phi: [[0.0; 4]; 4], delta: [0.0; 4], c: [0.0; 4] };
            for i in 0..3 {
                s.phi[i][..3].copy_from_slice(&ac[i]);
                s.phi[i][3] = -plant.delta[i] * kq;
                s.delta[i] = b[i];
                s.c[i] = c[i];
            }
            s.phi[3][3] = 1.0;
            s.delta[3] = -1.0;
            s.c[3] = -kq;
            s.to_compensator()
        }
    }
}

/// State feedback with a predictive estimator, both by pole placement (Ackermann): the
/// controller's poles (the eigenvalues of `Φ − ΔK`; 3 for Type 1, 4 for Type 2, any not
/// given at the origin) and the estimator's (of `Φ − KeC`; up to 3). By the separation
/// principle the closed loop `R·z²(z − 1) + Klens·S` has exactly their union as roots.
///
/// The reference poles `0.6 ± 0.4j, 0.4, 0` with a deadbeat estimator give, for Type 2, an
/// unstable compensator (poles at |z| ≈ 1.08, see the module docs); [`STABLE_TYPE2_POLES`]
/// gives a stable one. `None` for a bad `klens` or an impossible pole set.
pub fn state_feedback(
    klens: f64,
    loop_type: LoopType,
    controller_poles: &[Complex],
    estimator_poles: &[Complex],
) -> Option<Compensator> {
    let plant = StateSpace::fixation(klens)?;
    let ke = ackermann_estimator(&plant, estimator_poles)?;
    let gain = match loop_type {
        LoopType::Type1 => FeedbackGain::Type1(ackermann(&plant, controller_poles)?),
        LoopType::Type2 => {
            FeedbackGain::Type2(ackermann(&plant.with_error_integral(), controller_poles)?)
        }
    };
    observer_compensator(&plant, &gain, &ke)
}

/// The LQG weights: the controller's `Q = diag(0, 0, output, integral)` on
/// `[xr, w, y, q]` (pixel², pixel²·field²; `integral` unused for Type 1) and `r = input`
/// (per rad²), and the estimator's process noise `v1 = diag(process, 0, 0)` — a random walk
/// of the bearing, standing for the unmodelled target motion (rad² per field) — and
/// measurement noise `v2 = measurement` (pixel², the centroid's quantisation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqgWeights {
    /// Weight on the squared pixel error.
    pub output: f64,
    /// Weight on the squared error integral (Type 2).
    pub integral: f64,
    /// Weight on the squared move.
    pub input: f64,
    /// Variance of the bearing's random walk, rad² per field.
    pub process: f64,
    /// Variance of the measured pixel value, pixel².
    pub measurement: f64,
}

impl LqgWeights {
    /// Type 1: `r = 1e5`, the estimator for a bearing random walk of 0.01 rad per field
    /// (about the standard motion's change per field) against 1 pixel² of measurement
    /// noise. A stable compensator (poles inside |z| < 0.96) and ≈ 99 pixel peak-to-peak on
    /// the standard motion — worse than the PID, as every Type 1 design here is.
    pub const TYPE1: LqgWeights =
        LqgWeights { output: 1.0, integral: 0.0, input: 1e5, process: 1e-4, measurement: 1.0 };
    /// Type 2, aggressive (`r = 1e4`): ≈ 25 pixel peak-to-peak, but the compensator is
    /// unstable (a pair at |z| ≈ 1.4): the book's difficulty with Type-2 LQG (§7.3.4).
    pub const TYPE2_FAST: LqgWeights =
        LqgWeights { output: 1.0, integral: 1.0, input: 1e4, process: 1e-4, measurement: 1.0 };
    /// Type 2 with a stable compensator (every pole but the integrator's inside
    /// |z| < 0.93): the move weighted 3000 times more (`r = 3e7`), ≈ 57 pixel peak-to-peak.
    /// Found by a coarse search over `r` and the integral weight for the smallest error with
    /// a compensator pole modulus below 0.95.
    pub const TYPE2_STABLE: LqgWeights =
        LqgWeights { output: 1.0, integral: 1.0, input: 3e7, process: 1e-4, measurement: 1.0 };
}

/// LQG: the state-feedback gain by [`lqr`] on the plant (Type 1) or the plant with the
/// error integral (Type 2), the estimator gain by [`kalman_predictor`], combined by
/// [`observer_compensator`]. `None` for a bad `klens` or weights (non-finite, negative,
/// `input` or `measurement` not positive) or a recurrence that does not converge.
pub fn lqg(klens: f64, loop_type: LoopType, w: &LqgWeights) -> Option<Compensator> {
    let plant = StateSpace::fixation(klens)?;
    let all = [w.output, w.integral, w.input, w.process, w.measurement];
    if !all.iter().all(|x| x.is_finite() && *x >= 0.0) {
        return None;
    }
    let mut v1 = [[0.0; 3]; 3];
    v1[0][0] = w.process;
    let ke = kalman_predictor(&plant, &v1, w.measurement)?.gain;
    let gain = match loop_type {
        LoopType::Type1 => {
            let mut q = [[0.0; 3]; 3];
            q[2][2] = w.output;
            FeedbackGain::Type1(lqr(&plant, &q, w.input)?.gain)
        }
        LoopType::Type2 => {
            let mut q = [[0.0; 4]; 4];
            q[2][2] = w.output;
            q[3][3] = w.integral;
            FeedbackGain::Type2(lqr(&plant.with_error_integral(), &q, w.input)?.gain)
        }
    };
    observer_compensator(&plant, &gain, &ke)
}

/// The coefficients (highest power first, `[..=n]`) of `Π (z − p)` over `poles`, times
/// `z^(n − poles.len())`. `None` for more than `n` poles, `n` above [`MAX_ORDER`], a
/// non-finite pole, or a set whose product has non-real coefficients.
fn poly_from_poles(poles: &[Complex], n: usize) -> Option<[f64; MAX_ORDER + 1]> {
    if poles.len() > n || n > MAX_ORDER {
        return None;
    }
    let mut c = [Complex::default(); MAX_ORDER + 1];
    c[0] = Complex { re: 1.0, im: 0.0 };
    for (k, p) in poles.iter().enumerate() {
        if !(p.re.is_finite() && p.im.is_finite()) {
            return None;
        }
        for i in (1..=k + 1).rev() {
            let prev = c[i - 1];
            c[i].re -= prev.re * p.re - prev.im * p.im;
            c[i].im -= prev.re * p.im + prev.im * p.re;
        }
    }
    let mut out = [0.0; MAX_ORDER + 1];
    for (o, ci) in out.iter_mut().zip(&c) {
        if libm::fabs(ci.im) > 1e-9 * (1.0 + libm::fabs(ci.re)) {
            return None;
        }
        *o = ci.re;
    }
    Some(out)
}

fn finite_model<const N: usize>(ss: &StateSpace<N>) -> bool {
    ss.phi.iter().flatten().chain(&ss.delta).chain(&ss.c).all(|x| x.is_finite())
}
