//! The target-velocity tracking filters of book §7.5.2 against facts derived here, not
//! against their own output: steady-state errors on ramps and parabolas, the defining gain
//! relations (eqs. 7.50, 7.51), characteristic polynomials, the discrete Riccati equation,
//! Kalata's steady-state relations and noise-variance reduction ratios.

use symdyn_runtime::{Estimate, FilterKind, TargetMotion, Tracker};

mod common;
use common::within;

/// The visual loop's field period, s.
const T: f64 = 0.02;

const ALL: [FilterKind; 5] = [
    FilterKind::AlphaBetaCritical,
    FilterKind::AlphaBetaBenedictBordner,
    FilterKind::AlphaBetaGamma,
    FilterKind::Kalman,
    FilterKind::KalmanAcceleration,
];

const FIXED: [FilterKind; 3] = [
    FilterKind::AlphaBetaCritical,
    FilterKind::AlphaBetaBenedictBordner,
    FilterKind::AlphaBetaGamma,
];

/// `|a − b| ≤ tol`, with a message.
/// The dimensionless gains `(α, β, γ)` a fixed-gain tracker applies, identified from its
/// behaviour: initiate it on zeros, then one measurement of 1 is an innovation of 1, so the
/// correction is `x̂ = α`, `v̂ = β/T`, `â = γ/2T²`.
fn identify(kind: FilterKind, alpha: f64) -> (f64, f64, f64) {
    let mut tracker = Tracker::new(kind, T, alpha);
    while !tracker.initiated() {
        tracker.update(0.0);
    }
    let e = tracker.update(1.0);
    (e.position, e.velocity * T, e.acceleration * 2.0 * T * T)
}

/// xorshift64* with Box–Muller: a deterministic standard-normal sequence.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        let bits = x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        (bits as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn gaussian(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

type Mat = [[f64; 3]; 3];

fn mat_mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                out[i][j] += a[i][k] * b[k][j];
            }
        }
    }
    out
}

fn mat_t(a: &Mat) -> Mat {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[j][i];
        }
    }
    out
}

#[test]
fn every_kind_tracks_constant_velocity_with_no_lag() {
    // A target at rest for 10 fields that then moves at constant velocity: every filter here
    // has a double integrator in its model, so once the transient has decayed the velocity
    // and position errors are zero (a type-2 loop follows a ramp exactly).
    let (x0, v) = (0.3, 0.8);
    for kind in ALL {
        for alpha in [0.3, Tracker::DEFAULT_ALPHA, 0.9] {
            let mut tracker = Tracker::new(kind, T, alpha);
            let mut truth = 0.0;
            for k in 0..1500 {
                let t = (k as f64 - 10.0).max(0.0) * T;
                truth = x0 + v * t;
                tracker.update(truth);
            }
            let e = tracker.estimate();
            within(&format!("{kind:?} α = {alpha}: velocity"), e.velocity, v, 1e-9);
            within(&format!("{kind:?} α = {alpha}: position"), e.position, truth, 1e-9);
            within(&format!("{kind:?} α = {alpha}: acceleration"), e.acceleration, 0.0, 1e-9);
        }
    }
}

#[test]
fn fixed_gain_filters_obey_their_characteristic_polynomials() {
    // Eqs. 7.47–7.48 with zero input: the state obeys s' = (I − K C) Φ s, whose
    // characteristic polynomial (worked out by hand) is
    //   α–β:   z² + (α + β − 2) z + (1 − α)
    //   α–β–γ: z³ + (α + β + γ/4 − 3) z² + (3 − 2α − β + γ/4) z + (α − 1).
    // After an impulse every state component obeys that recurrence.
    for kind in FIXED {
        for alpha in [0.2, 0.5, Tracker::DEFAULT_ALPHA, 0.8] {
            let (a, b, g) = identify(kind, alpha);
            let poly: Vec<f64> = if kind == FilterKind::AlphaBetaGamma {
                vec![a + b + g / 4.0 - 3.0, 3.0 - 2.0 * a - b + g / 4.0, a - 1.0]
            } else {
                vec![a + b - 2.0, 1.0 - a]
            };
            let mut tracker = Tracker::new(kind, T, alpha);
            while !tracker.initiated() {
                tracker.update(0.0);
            }
            let mut seq = vec![tracker.update(1.0)];
            for _ in 0..30 {
                seq.push(tracker.update(0.0));
            }
            let fields: [fn(&Estimate) -> f64; 2] = [|e| e.position, |e| e.velocity * T];
            for w in seq.windows(poly.len() + 1) {
                for field in fields {
                    let n = poly.len();
                    let residual: f64 =
                        field(&w[n]) + (0..n).map(|i| poly[i] * field(&w[n - 1 - i])).sum::<f64>();
                    within(&format!("{kind:?} α = {alpha}: recurrence"), residual, 0.0, 1e-12);
                }
            }
        }
    }
}

#[test]
fn critical_damping_gives_a_repeated_real_pole_pair() {
    for alpha in [0.1, 0.3, 0.5, Tracker::DEFAULT_ALPHA, 0.8, 0.95] {
        let (a, b, g) = identify(FilterKind::AlphaBetaCritical, alpha);
        within("α", a, alpha, 1e-12);
        assert_eq!(g, 0.0);
        // Roots of z² + p z + q by the quadratic formula.
        let (p, q) = (a + b - 2.0, 1.0 - a);
        let discriminant = p * p - 4.0 * q;
        within(&format!("α = {alpha}: discriminant"), discriminant, 0.0, 1e-13);
        let spread = discriminant.abs().sqrt() / 2.0;
        let centre = -p / 2.0;
        assert!(spread < 1e-6, "α = {alpha}: poles {centre} ± {spread} not repeated");
        assert!(centre > 0.0 && centre < 1.0, "α = {alpha}: pole {centre} not stable and real");
        // A repeated pole c: the product of the roots c² is q.
        within(&format!("α = {alpha}: c² = 1 − α"), centre * centre, q, 1e-12);
    }
}

#[test]
fn benedict_bordner_gains_obey_eq_7_51() {
    for alpha in [0.1, 0.3, 0.5, Tracker::DEFAULT_ALPHA, 0.8, 0.95] {
        let (a, b, g) = identify(FilterKind::AlphaBetaBenedictBordner, alpha);
        within("α", a, alpha, 1e-12);
        within(&format!("α = {alpha}: β = α²/(2 − α)"), b, a * a / (2.0 - a), 1e-12);
        assert_eq!(g, 0.0);
    }
}

#[test]
fn alpha_beta_gamma_gains_obey_the_steady_kalman_relations() {
    for alpha in [0.1, 0.3, 0.5, Tracker::DEFAULT_ALPHA, 0.8, 0.95] {
        let (a, b, g) = identify(FilterKind::AlphaBetaGamma, alpha);
        within("α", a, alpha, 1e-12);
        within("β = 2(2 − α) − 4√(1 − α)", b, 2.0 * (2.0 - a) - 4.0 * (1.0 - a).sqrt(), 1e-12);
        within("γ = β²/α", g, b * b / a, 1e-10);
        // Jury's conditions for the cubic of the α–β–γ filter: stable.
        let (c2, c1, c0) = (a + b + g / 4.0 - 3.0, 3.0 - 2.0 * a - b + g / 4.0, a - 1.0);
        assert!(1.0 + c2 + c1 + c0 > 0.0 && 1.0 - c2 + c1 - c0 > 0.0 && c0.abs() < 1.0);
        assert!((1.0 - c0 * c0).abs() > (c1 - c0 * c2).abs(), "α = {alpha}: unstable");
    }
}

/// Steady-state errors of a constant-velocity α–β filter on `x = x0 + v0 t + ½ a t²`,
/// derived from eqs. 7.47–7.48: with errors `ex = x̂ − x`, `ev = v̂ − v` constant, the
/// velocity correction must supply the acceleration, `(β/T) r = a T`, so `r = a T²/β`;
/// `ex' = (1 − α)(ex + T ev − ½aT²)` and `r = −(ex + T ev − ½aT²)` give
/// `ex = −(1 − α) a T²/β` and `ev = a T (½ − α/β)`.
fn parabola_lag(alpha: f64, beta: f64, a: f64) -> (f64, f64) {
    (-(1.0 - alpha) * a * T * T / beta, a * T * (0.5 - alpha / beta))
}

#[test]
fn constant_velocity_filters_lag_a_parabola_by_the_predicted_amount() {
    let (x0, v0, a) = (0.1, -0.5, 3.0);
    let cases = [
        Tracker::new(FilterKind::AlphaBetaCritical, T, 0.4),
        Tracker::book(FilterKind::AlphaBetaCritical, T),
        Tracker::new(FilterKind::AlphaBetaBenedictBordner, T, 0.4),
        Tracker::book(FilterKind::AlphaBetaBenedictBordner, T),
        Tracker::book(FilterKind::Kalman, T),
        Tracker::book(FilterKind::Kalman, T).steady_state(),
    ];
    for mut tracker in cases {
        let mut truth = (0.0, 0.0);
        for k in 0..500 {
            let t = k as f64 * T;
            truth = (x0 + v0 * t + 0.5 * a * t * t, v0 + a * t);
            tracker.update(truth.0);
        }
        let g = tracker.gains();
        let (ex, ev) = parabola_lag(g.alpha, g.beta, a);
        let e = tracker.estimate();
        let what = format!("{:?} α = {}", tracker.kind(), g.alpha);
        within(&format!("{what}: position lag"), e.position - truth.0, ex, 1e-9 * ex.abs());
        within(&format!("{what}: velocity lag"), e.velocity - truth.1, ev, 1e-9 * ev.abs());
        assert!(ex < 0.0 && ev < 0.0, "{what}: the estimate trails the target");
    }
}

#[test]
fn constant_acceleration_filters_track_a_thrown_target_with_no_lag() {
    // At rest for 5 fields, then thrown: x = x0 + v0 τ + ½ a τ² (τ from the throw).
    let (x0, v0, a) = (0.2, 1.5, -9.81 / 2.0);
    let cases = [
        Tracker::new(FilterKind::AlphaBetaGamma, T, 0.3),
        Tracker::book(FilterKind::AlphaBetaGamma, T),
        Tracker::new(FilterKind::KalmanAcceleration, T, 0.3),
        Tracker::book(FilterKind::KalmanAcceleration, T),
        Tracker::book(FilterKind::KalmanAcceleration, T).steady_state(),
        Tracker::kalman(TargetMotion::ConstantAcceleration, T, 0.05, 2e-3),
    ];
    for mut tracker in cases {
        let mut truth = (0.0, 0.0);
        for k in 0..600 {
            let tau = (k as f64 - 5.0).max(0.0) * T;
            truth = (x0 + v0 * tau + 0.5 * a * tau * tau, v0 + a * tau);
            tracker.update(truth.0);
        }
        let e = tracker.estimate();
        let what = format!("{:?} α = {}", tracker.kind(), tracker.gains().alpha);
        within(&format!("{what}: position"), e.position, truth.0, 1e-9);
        within(&format!("{what}: velocity"), e.velocity, truth.1, 1e-9);
        within(&format!("{what}: acceleration"), e.acceleration, a, 1e-8);
        // And the motion model extrapolates the parabola.
        let h = 0.1;
        let ahead = tracker.predict(h);
        let tau = (599.0 - 5.0) * T + h;
        within("predicted position", ahead.position, x0 + v0 * tau + 0.5 * a * tau * tau, 1e-8);
        within("predicted velocity", ahead.velocity, v0 + a * tau, 1e-8);
    }
}

/// `Φ` and `G` of the target model, written out from the model's definition.
fn model(motion: TargetMotion) -> (Mat, [f64; 3]) {
    match motion {
        TargetMotion::ConstantVelocity => {
            ([[1.0, T, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]], [T * T / 2.0, T, 0.0])
        }
        TargetMotion::ConstantAcceleration => {
            ([[1.0, T, T * T / 2.0], [0.0, 1.0, T], [0.0, 0.0, 1.0]], [T * T / 2.0, T, 1.0])
        }
    }
}

#[test]
fn kalman_covariance_converges_to_the_riccati_solution() {
    let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
    for (motion, sw, se) in [
        (TargetMotion::ConstantVelocity, 2.0, 1.0 / 708.0),
        (TargetMotion::ConstantVelocity, 0.3, 5e-3),
        (TargetMotion::ConstantAcceleration, 5.0, 1.0 / 708.0),
        (TargetMotion::ConstantAcceleration, 0.2, 1e-3),
    ] {
        let mut tracker = Tracker::kalman(motion, T, sw, se);
        assert!(tracker.covariance().is_none(), "no covariance before initiation");
        for k in 0..3000 {
            tracker.update((k as f64 * 0.03).sin() + se * noise.gaussian());
        }
        let p = tracker.covariance().expect("initiated");
        let (phi, g) = model(motion);
        let r = se * se;
        let n = if motion == TargetMotion::ConstantVelocity { 2 } else { 3 };
        // P = Φ P Φᵀ + Q − Φ P Cᵀ (C P Cᵀ + R)⁻¹ C P Φᵀ with C = [1 0 0].
        let fpf = mat_mul(&mat_mul(&phi, &p), &mat_t(&phi));
        let fpc: Vec<f64> = (0..3).map(|i| (0..3).map(|k| phi[i][k] * p[k][0]).sum()).collect();
        let s = p[0][0] + r;
        for i in 0..3 {
            for j in 0..3 {
                let rhs = fpf[i][j] + sw * sw * g[i] * g[j] - fpc[i] * fpc[j] / s;
                let scale = (p[i][i] * p[j][j]).sqrt();
                if i >= n || j >= n {
                    assert_eq!(p[i][j], 0.0, "{motion:?}: unused state has covariance");
                    continue;
                }
                within(&format!("{motion:?}: Riccati P[{i}][{j}]"), p[i][j], rhs, 1e-10 * scale);
                within("P symmetric", p[i][j], p[j][i], 1e-15 * scale);
            }
            assert!(p[i][i] >= 0.0);
        }
        // The gain is P Cᵀ / (C P Cᵀ + R), and it is what the next update applies.
        let gains = tracker.gains();
        within("α = P₀₀/S", gains.alpha, p[0][0] / s, 1e-12);
        within("β = T P₁₀/S", gains.beta, T * p[1][0] / s, 1e-12);
        within("γ = 2T² P₂₀/S", gains.gamma, 2.0 * T * T * p[2][0] / s, 1e-12);
        let (mut a, mut b) = (tracker, tracker);
        let (ea, eb) = (a.update(0.5), b.update(0.5 + 1e-3));
        within("applied α", (eb.position - ea.position) / 1e-3, gains.alpha, 1e-9);
        within("applied β", (eb.velocity - ea.velocity) * T / 1e-3, gains.beta, 1e-9);
        within("γ", (eb.acceleration - ea.acceleration) * 2.0 * T * T / 1e-3, gains.gamma, 1e-9);
    }
}

#[test]
fn kalman_steady_gain_obeys_kalata_and_can_be_frozen() {
    for motion in [TargetMotion::ConstantVelocity, TargetMotion::ConstantAcceleration] {
        for (sw, se) in [(1.0, 1.0 / 708.0), (40.0, 1e-3), (0.01, 1e-2)] {
            let mut tracker = Tracker::kalman(motion, T, sw, se);
            let mut previous = tracker.gains();
            for _ in 0..100_000 {
                tracker.update(0.0);
                let now = tracker.gains();
                if tracker.initiated() && now == previous {
                    break;
                }
                previous = now;
            }
            let g = tracker.gains();
            let (a, b) = (g.alpha, g.beta);
            // Kalata's relations for the steady state, with Λ = σw T²/σe.
            let index = sw * T * T / se;
            let what = format!("{motion:?} Λ = {index}");
            within(&format!("{what}: β(α)"), b, 2.0 * (2.0 - a) - 4.0 * (1.0 - a).sqrt(), 1e-9);
            match motion {
                TargetMotion::ConstantVelocity => {
                    within(&format!("{what}: Λ"), b / (1.0 - a).sqrt(), index, 1e-8 * index);
                    assert_eq!(g.gamma, 0.0);
                }
                TargetMotion::ConstantAcceleration => {
                    within(&format!("{what}: γ = β²/α"), g.gamma, b * b / a, 1e-9);
                    within("Λ", g.gamma / (2.0 * (1.0 - a).sqrt()), index, 1e-8 * index);
                }
            }
            // Freezing gives the same gain, which then no longer changes.
            let mut frozen = Tracker::kalman(motion, T, sw, se).steady_state();
            let h = frozen.gains();
            within("frozen α", h.alpha, a, 1e-9);
            within("frozen β", h.beta, b, 1e-9);
            within("frozen γ", h.gamma, g.gamma, 1e-9);
            for k in 0..10 {
                frozen.update(k as f64);
                assert_eq!(frozen.gains(), h);
            }
        }
    }
    // The book's Kalman trackers settle to the default α.
    for kind in [FilterKind::Kalman, FilterKind::KalmanAcceleration] {
        let steady = Tracker::book(kind, T).steady_state().gains();
        within(&format!("{kind:?}: α"), steady.alpha, Tracker::DEFAULT_ALPHA, 1e-9);
    }
}

#[test]
fn velocity_noise_is_reduced_against_differencing() {
    // A constant-velocity target seen through white Gaussian noise. First differencing has
    // velocity-error variance 2σ²/T²; an α–β filter's is 2β²σ²/(α(4 − 2α − β)T²) (the sum of
    // the squared impulse response of eq. 7.49), so the ratio is β²/(α(4 − 2α − β)).
    let (x0, v, sigma) = (0.2, 0.5, 1e-3);
    let n = 200_000;
    let mut noise = Noise(0x2545_f491_4f6c_dd1d);
    let measurements: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let x = x0 + v * k as f64 * T;
            (x, x + sigma * noise.gaussian())
        })
        .collect();
    let differencing: f64 =
        measurements.windows(2).map(|w| ((w[1].1 - w[0].1) / T - v).powi(2)).sum::<f64>()
            / (n - 1) as f64;
    within("differencing variance", differencing / (2.0 * sigma * sigma / (T * T)), 1.0, 0.02);
    for kind in ALL {
        let mut tracker = Tracker::book(kind, T);
        let mut sum = 0.0;
        let mut count = 0;
        for (k, (_, y)) in measurements.iter().enumerate() {
            let e = tracker.update(*y);
            if k >= 500 {
                sum += (e.velocity - v).powi(2);
                count += 1;
            }
        }
        let ratio = sum / count as f64 / differencing;
        assert!(ratio < 0.2, "{kind:?}: velocity-noise variance ratio {ratio}");
        if kind.motion() == TargetMotion::ConstantVelocity {
            let g = tracker.gains();
            let (a, b) = (g.alpha, g.beta);
            let theory = b * b / (a * (4.0 - 2.0 * a - b));
            within(&format!("{kind:?}: ratio {ratio} vs {theory}"), ratio / theory, 1.0, 0.05);
        }
    }
}

#[test]
fn initiation_needs_consecutive_measurements() {
    for kind in ALL {
        let mut tracker = Tracker::book(kind, T);
        let e = tracker.update(1.0);
        assert_eq!((e.position, e.velocity, e.acceleration), (1.0, 0.0, 0.0));
        assert!(!tracker.initiated());
        tracker.update(f64::NAN);
        let e = tracker.update(1.5);
        assert!(!tracker.initiated(), "{kind:?}: a gap restarts initiation");
        assert_eq!(e.velocity, 0.0);
        let e = tracker.update(1.52);
        within("first-difference velocity", e.velocity, 0.02 / T, 1e-12);
        assert_eq!(e.position, 1.52);
        assert_eq!(tracker.initiated(), kind.motion() == TargetMotion::ConstantVelocity);
    }
    // The constant-acceleration kinds start exactly on a parabola from three samples.
    let (x0, v0, a) = (0.4, -1.0, 6.0);
    let x = |k: f64| x0 + v0 * k * T + 0.5 * a * (k * T).powi(2);
    for kind in [FilterKind::AlphaBetaGamma, FilterKind::KalmanAcceleration] {
        let mut tracker = Tracker::book(kind, T);
        tracker.update(x(0.0));
        tracker.update(x(1.0));
        let e = tracker.update(x(2.0));
        assert!(tracker.initiated());
        within("3-point position", e.position, x(2.0), 1e-12);
        within("3-point velocity", e.velocity, v0 + a * 2.0 * T, 1e-10);
        within("3-point acceleration", e.acceleration, a, 1e-7);
        assert_eq!(tracker.covariance().is_some(), kind == FilterKind::KalmanAcceleration);
    }
}

#[test]
fn dropouts_coast_and_bad_values_never_poison_the_estimate() {
    let junk = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e308,
        -1e308,
        f64::MAX,
        f64::MIN,
        5e-324,
        1e300,
        0.0,
        -1e300,
        f64::NAN,
    ];
    let finite = |t: &Tracker, what: &str| {
        let e = t.estimate();
        let p = t.predict(T);
        let g = t.gains();
        let values = [
            e.position,
            e.velocity,
            e.acceleration,
            p.position,
            p.velocity,
            p.acceleration,
            g.alpha,
            g.beta,
            g.gamma,
        ];
        assert!(values.iter().all(|x| x.is_finite()), "{what}: {values:?}");
        if let Some(c) = t.covariance() {
            assert!(c.iter().flatten().all(|x| x.is_finite()), "{what}: covariance {c:?}");
        }
    };
    for kind in ALL {
        // Every junk value in every phase: before, during and after initiation.
        for start in 0..4 {
            let mut tracker = Tracker::book(kind, T);
            for k in 0..start {
                tracker.update(k as f64 * 0.01);
            }
            for (i, y) in junk.iter().enumerate() {
                let e = tracker.update(*y);
                assert!(!e.position.is_nan() && !e.velocity.is_nan());
                finite(&tracker, &format!("{kind:?} start {start} junk {i}"));
                if i % 3 == 0 {
                    tracker.update(0.1 * i as f64);
                    finite(&tracker, &format!("{kind:?} start {start} after junk {i}"));
                }
            }
            finite(&tracker.steady_state(), "steady state after junk");
        }
        // Dropouts in a ramp: the filter coasts on its model, which is exact for a ramp.
        let mut tracker = Tracker::book(kind, T);
        for k in 0..800 {
            let y = 0.1 + 0.7 * k as f64 * T;
            let y = match k % 7 {
                3 => f64::NAN,
                5 if k > 100 => f64::INFINITY,
                _ => y,
            };
            tracker.update(y);
        }
        within(
            &format!("{kind:?}: velocity after dropouts"),
            tracker.estimate().velocity,
            0.7,
            1e-9,
        );
        within("position after dropouts", tracker.estimate().position, 0.1 + 0.7 * 799.0 * T, 1e-9);
    }
    // Unusable parameters are replaced or clamped, never propagated.
    let mut odd = Vec::new();
    for kind in ALL {
        for (period, alpha) in [(f64::NAN, f64::NAN), (-1.0, 5.0), (0.0, -3.0), (1e300, 1.0)] {
            odd.push(Tracker::new(kind, period, alpha));
        }
    }
    for motion in [TargetMotion::ConstantVelocity, TargetMotion::ConstantAcceleration] {
        for (period, sw, se) in [
            (f64::INFINITY, f64::NAN, -1.0),
            (1e-300, 1e300, 0.0),
            (T, 0.0, f64::NAN),
            (T, -5.0, 1e-300),
        ] {
            odd.push(Tracker::kalman(motion, period, sw, se));
        }
    }
    for mut tracker in odd {
        assert!(tracker.period().is_finite() && tracker.period() > 0.0);
        for k in 0..200 {
            tracker.update(0.3 * k as f64 * T);
            finite(&tracker, &format!("odd {:?}", tracker.kind()));
        }
        finite(&tracker.steady_state(), "odd steady state");
    }
}

#[test]
fn reset_forgets_the_target_and_book_uses_the_defaults() {
    for kind in ALL {
        let mut tracker = Tracker::book(kind, T);
        assert_eq!(tracker.kind(), kind);
        assert_eq!(tracker.period(), T);
        for k in 0..50 {
            tracker.update(2.0 + 0.5 * k as f64 * T);
        }
        assert!(tracker.initiated());
        tracker.reset();
        assert!(!tracker.initiated());
        assert_eq!(tracker.estimate(), Default::default());
        let e = tracker.update(-1.0);
        assert_eq!((e.position, e.velocity, e.acceleration), (-1.0, 0.0, 0.0));
        if !matches!(kind, FilterKind::Kalman | FilterKind::KalmanAcceleration) {
            within("default α", tracker.gains().alpha, 0.65, 0.0);
        }
    }
}

#[test]
fn kalman_covariance_is_the_actual_prediction_error_covariance() {
    // Monte Carlo: targets driven by the filter's own process model, x' = Φ x + G w, seen
    // through white noise. From initiation on, the covariance the filter reports for its
    // next prediction must be the covariance of that prediction's actual error — which
    // checks the initiation covariance (that of the difference estimates) and every
    // recursion step. (Initiation ignores the process noise over its 2–3 samples; at
    // Λ = 0.05 that is far inside the statistical tolerance.)
    let (se, index, trials, steps) = (1e-3, 0.05, 20_000, 8);
    let sw = index * se / (T * T);
    for motion in [TargetMotion::ConstantVelocity, TargetMotion::ConstantAcceleration] {
        let (phi, g) = model(motion);
        let n = if motion == TargetMotion::ConstantVelocity { 2 } else { 3 };
        let mut noise = Noise(0x1234_5678_9abc_def1);
        let mut sums = vec![[[0.0; 3]; 3]; steps];
        let mut reported = vec![[[0.0; 3]; 3]; steps];
        for _ in 0..trials {
            let mut tracker = Tracker::kalman(motion, T, sw, se);
            let mut truth = [0.1, 0.5, if n == 3 { 2.0 } else { 0.0 }];
            let mut step = 0;
            while step < steps {
                tracker.update(truth[0] + se * noise.gaussian());
                let w = sw * noise.gaussian();
                let mut next = [0.0; 3];
                for i in 0..3 {
                    next[i] = (0..3).map(|k| phi[i][k] * truth[k]).sum::<f64>() + g[i] * w;
                }
                truth = next;
                if tracker.initiated() {
                    let p = tracker.predict(T);
                    let e =
                        [p.position - truth[0], p.velocity - truth[1], p.acceleration - truth[2]];
                    for i in 0..n {
                        for j in 0..n {
                            sums[step][i][j] += e[i] * e[j];
                        }
                    }
                    reported[step] = tracker.covariance().expect("initiated");
                    step += 1;
                }
            }
        }
        for (step, (sum, p)) in sums.iter().zip(&reported).enumerate() {
            for i in 0..n {
                for j in 0..n {
                    let actual = sum[i][j] / trials as f64;
                    let scale = (p[i][i] * p[j][j]).sqrt();
                    within(
                        &format!("{motion:?} step {step} P[{i}][{j}]"),
                        actual,
                        p[i][j],
                        0.06 * scale,
                    );
                }
            }
        }
    }
}
