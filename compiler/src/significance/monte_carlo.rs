//! The Monte-Carlo error of culling (book §2.6.3, Table 2.24): random states, joint angles
//! uniform over their range, rates and accelerations normal with 2σ at the peaks.
//!
//! Deterministic for a seed whatever the number of threads: samples come in fixed chunks,
//! each with its own generator seeded from (seed, chunk), and chunk results are combined
//! in chunk order.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{Peaks, RankedTerm, kept};
use crate::model::Robot;

const CHUNK: usize = 250;

/// One joint at one threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct CullStats {
    /// The threshold (fraction of the joint's largest term).
    pub threshold: f64,
    /// Terms kept.
    pub kept: usize,
    /// Terms in all.
    pub total: usize,
    /// Mean of `full − culled`.
    pub err_mean: f64,
    /// Standard deviation of `full − culled`.
    pub err_std: f64,
    /// Largest `|full − culled|`.
    pub err_max: f64,
    /// RMS of the full torque.
    pub tau_rms: f64,
}

/// The report: `joints[i][t]` for joint `i` and threshold `t`.
#[derive(Debug, Clone, PartialEq)]
pub struct MonteCarlo {
    /// Number of random states.
    pub samples: usize,
    /// Per joint, per threshold.
    pub joints: Vec<Vec<CullStats>>,
}

#[derive(Clone, Default)]
struct Sums {
    err: Vec<Vec<f64>>,
    err2: Vec<Vec<f64>>,
    max: Vec<Vec<f64>>,
    tau2: Vec<f64>,
}

/// A term compiled for evaluation: coefficient and (variable slot, exponent) factors.
struct Term {
    coeff: f64,
    factors: Vec<(usize, usize)>,
}

/// States evaluated together.
const LANES: usize = 8;

/// One standard normal number (Box–Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>(); // (0, 1]
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// One random state: angles uniform over the joint range (±π, or ±0.5 m for a prismatic
/// joint, without one), rates and accelerations normal with 2σ at the peaks.
fn sample(robot: &Robot, peaks: &Peaks, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = robot.dof();
    let (mut q, mut qd, mut qdd) =
        (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for (j, joint) in robot.independent().into_iter().enumerate() {
        let (lo, hi) = joint.range();
        q.push(lo + (hi - lo) * rng.random::<f64>());
        qd.push(normal(rng) * peaks.qd[j] / 2.0);
        qdd.push(normal(rng) * peaks.qdd[j] / 2.0);
    }
    (q, qd, qdd)
}

fn chunk_rng(seed: u64, c: usize) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed ^ (c as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15))
}

/// The states [`monte_carlo`] draws for `samples` and `seed`, in order: for checking its
/// statistics against a direct recomputation.
pub fn states(
    robot: &Robot,
    peaks: &Peaks,
    samples: usize,
    seed: u64,
) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    (0..samples.div_ceil(CHUNK))
        .flat_map(|c| {
            let mut rng = chunk_rng(seed, c);
            let count = CHUNK.min(samples - c * CHUNK);
            (0..count).map(move |_| sample(robot, peaks, &mut rng)).collect::<Vec<_>>()
        })
        .collect()
}

/// Runs `samples` random states; `progress(done)` is called from worker threads after
/// each chunk.
pub fn monte_carlo(
    robot: &Robot,
    ranked: &[Vec<RankedTerm>],
    peaks: &Peaks,
    thresholds: &[f64],
    samples: usize,
    seed: u64,
    progress: &(dyn Fn(usize) + Sync),
) -> MonteCarlo {
    let n = robot.dof();
    let terms: Vec<Vec<Term>> = ranked
        .iter()
        .map(|joint| {
            joint
                .iter()
                .map(|t| Term {
                    coeff: t.coeff,
                    factors: t.monomial.slots().map(|(s, e)| (s, usize::from(e))).collect(),
                })
                .collect()
        })
        .collect();
    // Powers 0..stride of every variable, tabulated per block.
    let stride =
        1 + terms.iter().flatten().flat_map(|t| t.factors.iter().map(|f| f.1)).max().unwrap_or(0);
    let keep: Vec<Vec<usize>> =
        ranked.iter().map(|r| thresholds.iter().map(|&t| kept(r, t)).collect()).collect();
    let chunks = samples.div_ceil(CHUNK);
    let threads = std::thread::available_parallelism().map_or(1, |p| p.get()).min(chunks.max(1));
    let done = std::sync::atomic::AtomicUsize::new(0);

    let run_chunk = |c: usize| -> Sums {
        let mut rng = chunk_rng(seed, c);
        let nt = thresholds.len();
        let mut s = Sums {
            err: vec![vec![0.0; nt]; n],
            err2: vec![vec![0.0; nt]; n],
            max: vec![vec![0.0; nt]; n],
            tau2: vec![0.0; n],
        };
        // States in blocks of LANES: each term is evaluated for the whole block with
        // fixed-length loops that vectorise; per sample the arithmetic is the scalar's
        // (`coeff · Π powi`, accumulated in ranking order) and the sums take the samples
        // in order, so the report does not depend on the block size.
        let count = CHUNK.min(samples - c * CHUNK);
        let mut powers = vec![[0.0; LANES]; 5 * n * stride];
        let mut prefix: Vec<[f64; LANES]> = Vec::new();
        for block in (0..count).step_by(LANES) {
            let lanes = LANES.min(count - block);
            // Lane `l` of every power is written, so `l` indexes.
            #[allow(clippy::needless_range_loop)]
            for l in 0..lanes {
                let (q, qd, qdd) = sample(robot, peaks, &mut rng);
                for (j, joint) in robot.independent().into_iter().enumerate() {
                    let (sn, cs) = (q[j] + joint.offset).sin_cos();
                    for (k, v) in [sn, cs, q[j], qd[j], qdd[j]].into_iter().enumerate() {
                        for e in 0..stride {
                            powers[(5 * j + k) * stride + e][l] = v.powi(e as i32);
                        }
                    }
                }
            }
            for i in 0..n {
                // Terms in ranking order: the culled torque is a prefix, the error the rest.
                prefix.clear();
                let mut acc = [0.0; LANES];
                prefix.push(acc);
                for t in &terms[i] {
                    let mut p = [1.0; LANES];
                    for &(slot, e) in &t.factors {
                        let v = &powers[slot * stride + e];
                        for (x, y) in p.iter_mut().zip(v) {
                            *x *= y;
                        }
                    }
                    for (a, x) in acc.iter_mut().zip(p) {
                        *a += t.coeff * x;
                    }
                    prefix.push(acc);
                }
                for (l, &full) in acc.iter().enumerate().take(lanes) {
                    s.tau2[i] += full * full;
                    for (k, &kept) in keep[i].iter().enumerate() {
                        let err = full - prefix[kept][l];
                        s.err[i][k] += err;
                        s.err2[i][k] += err * err;
                        s.max[i][k] = s.max[i][k].max(err.abs());
                    }
                }
            }
        }
        let d = done.fetch_add(count, std::sync::atomic::Ordering::Relaxed) + count;
        progress(d);
        s
    };

    let mut results: Vec<Option<Sums>> = vec![None; chunks];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|w| {
                let run = &run_chunk;
                scope.spawn(move || {
                    (w..chunks).step_by(threads).map(|c| (c, run(c))).collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            // A worker cannot panic on valid data; if it did, its chunks stay empty.
            if let Ok(list) = h.join() {
                for (c, s) in list {
                    results[c] = Some(s);
                }
            }
        }
    });

    let nt = thresholds.len();
    let mut total = Sums {
        err: vec![vec![0.0; nt]; n],
        err2: vec![vec![0.0; nt]; n],
        max: vec![vec![0.0; nt]; n],
        tau2: vec![0.0; n],
    };
    for s in results.into_iter().flatten() {
        for i in 0..n {
            total.tau2[i] += s.tau2[i];
            for k in 0..nt {
                total.err[i][k] += s.err[i][k];
                total.err2[i][k] += s.err2[i][k];
                total.max[i][k] = total.max[i][k].max(s.max[i][k]);
            }
        }
    }
    let m = samples.max(1) as f64;
    let joints = (0..n)
        .map(|i| {
            (0..nt)
                .map(|k| {
                    let mean = total.err[i][k] / m;
                    let var = (total.err2[i][k] / m - mean * mean).max(0.0);
                    CullStats {
                        threshold: thresholds[k],
                        kept: keep[i][k],
                        total: ranked[i].len(),
                        err_mean: mean,
                        err_std: var.sqrt(),
                        err_max: total.max[i][k],
                        tau_rms: (total.tau2[i] / m).sqrt(),
                    }
                })
                .collect()
        })
        .collect();
    MonteCarlo { samples, joints }
}
