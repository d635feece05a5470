//! Weighted least squares on the stacked base regressor.
//!
//! The equations `Y π = τ` of every sample are stacked (row `k·n + j`: joint `j` at sample
//! `k`). An ordinary least-squares pass gives the residuals `r` and per joint the variance
//! `σ_j² = ‖r_j‖² / (K − tr_j H)` (`K` samples; `tr_j H`, the joint's rows' share of the hat
//! matrix's trace, the parameters' use of its degrees of freedom: `Σ_j tr_j H = p`). The
//! weighted pass solves `min ‖Σ^{-1/2} (Y π − τ)‖` with `Σ = diag(σ_j²)` repeated over the
//! samples, and its covariance is `(Yᵀ Σ⁻¹ Y)⁻¹` (the reported `std` is the square root of
//! its diagonal).
//!
//! **Re-weighting.** The ordinary residuals of a joint with little noise carry some of the
//! noisy joints' noise through the parameters they share (the Puma's wrist joints, at 2 %
//! noise each, inflate joint 1's `σ` by half), which would make the weights and the `std`
//! of the parameters seen mostly through the quiet joints too pessimistic. So the `σ_j` are
//! re-estimated from the weighted fit's residuals, with the weighted hat matrix's trace,
//! and the weighted fit repeated, until they change by less than 10⁻⁶ (two or three
//! rounds; at most 20).
//!
//! Every solve is an SVD of the (weighted) regressor with its columns scaled to unit norm,
//! so the solution does not depend on the parameters' units. A `σ_j` of zero (noise-free
//! data) is floored at `10⁻¹²` of the joint's torque RMS.
//!
//! **Identifiability.** Before solving, the column-scaled (unweighted) regressor must have
//! full rank: a zero column, or singular values below `10⁻⁹` of the largest, is an
//! [`IdentifyError::RankDeficient`] naming the parameters involved (a zero column, or a row
//! of the null-space basis larger than 0.01: those whose columns are dependent in these
//! data, for instance every parameter of a joint that never moves).

use nalgebra::{DMatrix, DVector};

use super::IdentifyError;
use super::data::Samples;
use super::excite::scale_columns;
use crate::regressor::Regressor;

/// Relative singular value below which the data do not determine a direction.
pub const RANK_TOLERANCE: f64 = 1e-9;

/// One estimated base parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// The base parameter's name.
    pub name: String,
    /// Its weighted least-squares estimate.
    pub estimate: f64,
    /// Its standard deviation from the covariance `(Yᵀ Σ⁻¹ Y)⁻¹`.
    pub std: f64,
    /// Its value in the model file.
    pub model: f64,
}

/// The outcome of [`identify`].
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    /// Per base parameter its estimate.
    pub parameters: Vec<Estimate>,
    /// 2-norm condition number of the weighted, column-scaled stacked regressor.
    pub condition: f64,
    /// Per joint the RMS of the weighted fit's residual torque.
    pub residual_rms: Vec<f64>,
    /// Per joint the noise level `σ_j` the final weights are from.
    pub sigma: Vec<f64>,
    /// Samples used.
    pub samples: usize,
}

impl Identification {
    /// The estimates, in base-parameter order (for `Regressor::torque_with`).
    pub fn values(&self) -> Vec<f64> {
        self.parameters.iter().map(|p| p.estimate).collect()
    }
}

/// A least-squares solve: the solution, its scaled covariance's diagonal, the condition,
/// and per row its leverage (the hat matrix's diagonal).
struct Solve {
    x: DVector<f64>,
    var: Vec<f64>,
    condition: f64,
    leverage: Vec<f64>,
}

/// Solves `min ‖a x − b‖` by SVD of `a` with unit-norm columns.
fn solve(mut a: DMatrix<f64>, b: &DVector<f64>) -> Solve {
    let norms = scale_columns(&mut a);
    let svd = crate::svd::svd(&a);
    let (u, v) = (&svd.u, &svd.v);
    let s = &svd.singular_values;
    let utb = u.tr_mul(b);
    let p = norms.len();
    let mut x = DVector::zeros(p);
    let mut var = vec![0.0; p];
    for i in 0..s.len() {
        let c = utb[i] / s[i];
        for k in 0..p {
            x[k] += v[(k, i)] * c;
            var[k] += (v[(k, i)] / s[i]).powi(2);
        }
    }
    for k in 0..p {
        x[k] /= norms[k];
        var[k] /= norms[k] * norms[k];
    }
    let leverage = (0..u.nrows()).map(|r| u.row(r).norm_squared()).collect();
    Solve { x, var, condition: s.max() / s.min(), leverage }
}

/// Per joint `σ_j² = ‖r_j‖² / (K − tr_j H)`: the residual of the joint's rows over their
/// degrees of freedom (the joint's share of the hat matrix's trace taken out), floored.
fn noise(residual: &DVector<f64>, leverage: &[f64], floor: &[f64], k: usize, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| {
            let rss: f64 = (0..k).map(|i| residual[i * n + j].powi(2)).sum();
            let used: f64 = (0..k).map(|i| leverage[i * n + j]).sum();
            (rss / (k as f64 - used).max(1.0)).sqrt().max(floor[j])
        })
        .collect()
}

/// Most re-weightings of [`identify`] (they settle in two or three).
const REWEIGHTINGS: usize = 20;

/// Identifies `reg`'s base parameters from `samples` (module documentation).
pub fn identify(reg: &Regressor, samples: &Samples) -> Result<Identification, IdentifyError> {
    if reg.velocity_offset() > 0 {
        return Err(IdentifyError::Options(
            "identification takes a fixed base (a floating base's regressor is for `torque_with`)"
                .into(),
        ));
    }
    let n = reg.dof();
    let p = reg.base.len();
    let k = samples.states.len();
    let needed = p / n.max(1) + 2;
    if k < needed {
        return Err(IdentifyError::TooFewSamples { samples: k, needed, parameters: p, joints: n });
    }
    for (i, (s, tau)) in samples.states.iter().zip(&samples.tau).enumerate() {
        let lens = [s.q.len(), s.qd.len(), s.qdd.len(), tau.len()];
        if lens.iter().any(|&l| l != n) {
            return Err(IdentifyError::Options(format!(
                "sample {}: expected {n} values of q, qd, qdd and tau, found {lens:?}",
                i + 1
            )));
        }
    }
    let y = super::stacked(reg, &samples.states);
    let tau = DVector::from_iterator(k * n, samples.tau.iter().flatten().copied());
    // Finite inputs can still overflow (1e300 rad/s): the SVD must not see it.
    if let Some(row) =
        (0..k * n).find(|&r| !(tau[r].is_finite() && y.row(r).iter().all(|v| v.is_finite())))
    {
        return Err(IdentifyError::Options(format!(
            "sample {}: the regressor or the torque is not finite there (values too large?)",
            row / n + 1
        )));
    }

    // Identifiability: the unweighted, column-scaled regressor.
    let mut scaled = y.clone();
    let norms = scale_columns(&mut scaled);
    let mut involved: Vec<usize> =
        (0..p).filter(|&c| norms[c] == 0.0 || !norms[c].is_finite()).collect();
    let svd = crate::svd::svd(&scaled);
    let s = &svd.singular_values;
    let v = &svd.v;
    let top = s.max();
    let null: Vec<usize> =
        (0..s.len()).filter(|&i| s[i].is_nan() || s[i] <= RANK_TOLERANCE * top).collect();
    if !involved.is_empty() || !null.is_empty() {
        for c in 0..p {
            let weight: f64 = null.iter().map(|&i| v[(c, i)].powi(2)).sum::<f64>().sqrt();
            if weight > 0.01 && !involved.contains(&c) {
                involved.push(c);
            }
        }
        involved.sort_unstable();
        return Err(IdentifyError::RankDeficient {
            rank: p - null.len(),
            parameters: involved.iter().map(|&c| reg.base[c].name.clone()).collect(),
            total: p,
        });
    }

    // Ordinary least squares: the first per-joint noise levels.
    let floor: Vec<f64> = (0..n)
        .map(|j| {
            let rms = ((0..k).map(|i| tau[i * n + j].powi(2)).sum::<f64>() / k as f64).sqrt();
            (1e-12 * rms).max(f64::MIN_POSITIVE)
        })
        .collect();
    let ols = solve(y.clone(), &tau);
    let mut sigma = noise(&(&tau - &y * &ols.x), &ols.leverage, &floor, k, n);

    // Weighted least squares, re-weighted from its own residuals until the levels settle.
    let weighted = |sigma: &[f64]| {
        let mut a = y.clone();
        let mut b = tau.clone();
        for i in 0..k {
            for j in 0..n {
                let w = 1.0 / sigma[j];
                a.row_mut(i * n + j).scale_mut(w);
                b[i * n + j] *= w;
            }
        }
        solve(a, &b)
    };
    let mut wls = weighted(&sigma);
    for _ in 0..REWEIGHTINGS {
        let next = noise(&(&tau - &y * &wls.x), &wls.leverage, &floor, k, n);
        let change = next.iter().zip(&sigma).fold(0.0f64, |m, (a, b)| m.max((a / b - 1.0).abs()));
        sigma = next;
        wls = weighted(&sigma);
        if change < 1e-6 {
            break;
        }
    }
    let residual = &tau - &y * &wls.x;
    let residual_rms = (0..n)
        .map(|j| ((0..k).map(|i| residual[i * n + j].powi(2)).sum::<f64>() / k as f64).sqrt())
        .collect();
    let parameters = reg
        .base
        .iter()
        .enumerate()
        .map(|(c, base)| Estimate {
            name: base.name.clone(),
            estimate: wls.x[c],
            std: wls.var[c].sqrt(),
            model: base.value,
        })
        .collect();
    Ok(Identification { parameters, condition: wls.condition, residual_rms, sigma, samples: k })
}
