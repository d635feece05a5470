//! The §7.3 compensator designs (Smith's predictor, state feedback with a predictive
//! estimator, LQG) checked against facts independent of their code: the separation
//! principle, the discrete algebraic Riccati equation, the predictor's factored
//! characteristic polynomial and delayed step response, the final-value theorem for ramps,
//! and the book's ranking of the designs on the standard motion.

// The test's own matrix algebra reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use symdyn_runtime::{
    Camera, Compensator, Complex, FeedbackGain, LoopType, LqgWeights, SMITH_PRIMARY_POLES,
    STABLE_TYPE2_POLES, SingleRate, StateSpace, ackermann, ackermann_estimator, kalman_predictor,
    lqg, lqr, observer_compensator, place, smith, smith_place, state_feedback,
};

mod common;
use common::{Z, poly_add, poly_eval, poly_from_roots, poly_mul, zabs, zdiv, zmul};

const KLENS: f64 = 708.0;

fn c(re: f64, im: f64) -> Complex {
    Complex { re, im }
}

/// `(S, R)` of a compensator, highest power first, trimmed to its order.
fn sr(d: &Compensator) -> (Vec<f64>, Vec<f64>) {
    let (s, r, n) = d.polynomials();
    (s[..=n].to_vec(), r[..=n].to_vec())
}

/// The closed loop over the fixation plant: `R·z²(z − 1) + Klens·S`, highest power first.
fn closed_loop(d: &Compensator) -> Vec<f64> {
    let (s, r) = sr(d);
    poly_add(&poly_mul(&r, &[1.0, -1.0, 0.0, 0.0]), &poly_mul(&s, &[KLENS]))
}

fn assert_poly_eq(got: &[f64], want: &[f64], tol: f64, what: &str) {
    let lead = |p: &[f64]| p.iter().position(|x| x.abs() > 1e-12).unwrap_or(p.len());
    let (g, w) = (&got[lead(got)..], &want[lead(want)..]);
    assert_eq!(g.len(), w.len(), "{what}: degree, got {got:?}, want {want:?}");
    let scale = g[0];
    for (x, y) in g.iter().zip(w) {
        assert!((x / scale - y / w[0]).abs() < tol, "{what}: got {got:?}, want {want:?}");
    }
}

/// `det(zI − M)` at `z` by complex Gaussian elimination.
fn det_zi_minus<const N: usize>(m: &[[f64; N]; N], z: Z) -> Z {
    let mut a = [[(0.0, 0.0); N]; N];
    for i in 0..N {
        for j in 0..N {
            a[i][j] = (-m[i][j], 0.0);
        }
        a[i][i].0 += z.0;
        a[i][i].1 += z.1;
    }
    let mut det = (1.0, 0.0);
    for col in 0..N {
        let p = (col..N).max_by(|&i, &j| zabs(a[i][col]).total_cmp(&zabs(a[j][col]))).unwrap();
        if p != col {
            a.swap(p, col);
            det = (-det.0, -det.1);
        }
        det = zmul(det, a[col][col]);
        for row in col + 1..N {
            let f = zdiv(a[row][col], a[col][col]);
            for k in col..N {
                let m = zmul(f, a[col][k]);
                a[row][k].0 -= m.0;
                a[row][k].1 -= m.1;
            }
        }
    }
    det
}

fn closed_loop_matrix<const N: usize>(ss: &StateSpace<N>, k: &[f64; N]) -> [[f64; N]; N] {
    let mut m = ss.phi;
    for i in 0..N {
        for j in 0..N {
            m[i][j] -= ss.delta[i] * k[j];
        }
    }
    m
}

fn estimator_matrix(ss: &StateSpace<3>, ke: &[f64; 3]) -> [[f64; 3]; 3] {
    let mut m = ss.phi;
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] -= ke[i] * ss.c[j];
        }
    }
    m
}

/// Sample points off the real axis and off the unit circle.
const PROBES: [Z; 4] = [(0.3, 0.7), (-0.8, 0.2), (1.3, -0.4), (0.05, -1.1)];

// ---- The loop. ----

fn rig(d: Compensator, camera: Camera) -> SingleRate {
    let mut lp = SingleRate::new(camera, 0.0);
    lp.compensator = d;
    lp
}

/// Pixel errors reported from `t ≥ from` over `seconds` of target `xt(t)`.
fn errors(lp: &mut SingleRate, xt: impl Fn(f64) -> f64, seconds: f64, from: f64) -> Vec<f64> {
    let fields = (seconds / lp.period).round() as usize;
    let mut out = Vec::new();
    for k in 0..fields {
        let t = k as f64 * lp.period;
        if let Some(e) = lp.field(xt(t))
            && t >= from - 1e-9
        {
            out.push(e);
        }
    }
    out
}

fn pkpk_rms(e: &[f64]) -> (f64, f64) {
    let max = e.iter().cloned().fold(f64::MIN, f64::max);
    let min = e.iter().cloned().fold(f64::MAX, f64::min);
    (max - min, (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt())
}

fn standard(d: Compensator) -> (f64, f64) {
    let mut lp = rig(d, Camera::BOOK);
    pkpk_rms(&errors(&mut lp, |t| 0.2 * (4.2 * t).sin(), 5.0, 1.0))
}

fn max_pole(d: &Compensator) -> f64 {
    let lp = rig(*d, Camera::BOOK);
    let (p, n) = lp.poles();
    p[..n].iter().map(|z| z.abs()).fold(0.0, f64::max)
}

/// The largest compensator pole modulus, leaving out one pole at `z = 1` if it has one.
fn compensator_max_pole(d: &Compensator) -> f64 {
    let (_, r) = sr(d);
    let mut out = [Complex::default(); 15];
    let n = symdyn_runtime::roots(&r, &mut out);
    let mut m: Vec<Complex> = out[..n].to_vec();
    if let Some(i) = m.iter().position(|z| (z.re - 1.0).abs() < 1e-6 && z.im.abs() < 1e-6) {
        m.remove(i);
    }
    m.iter().map(|z| z.abs()).fold(0.0, f64::max)
}

// ---- Separation principle. ----

#[test]
fn state_feedback_closed_loop_poles_are_controller_and_estimator_poles() {
    let est = [c(0.5, 0.0), c(0.3, 0.0), c(0.2, 0.0)];
    let cases: [(LoopType, &[Complex]); 2] = [
        (LoopType::Type1, &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0)]),
        (LoopType::Type2, &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0), c(0.1, 0.0)]),
    ];
    for (ty, ctrl) in cases {
        let d = state_feedback(KLENS, ty, ctrl, &est).expect("design");
        let union: Vec<Complex> = ctrl.iter().chain(&est).copied().collect();
        assert_poly_eq(&closed_loop(&d), &poly_from_roots(&union), 1e-9, "closed loop");
        // And through SingleRate's own root finder: every designed pole is a loop pole.
        let lp = rig(d, Camera::BOOK);
        let (p, n) = lp.poles();
        assert_eq!(n, union.len(), "{ty:?}: loop order");
        for want in &union {
            assert!(
                p[..n].iter().any(|z| (z.re - want.re).hypot(z.im - want.im) < 1e-6),
                "{ty:?}: pole {want:?} not among {:?}",
                &p[..n]
            );
        }
    }
}

#[test]
fn reference_poles_with_deadbeat_estimator() {
    // Controller 0.6 ± 0.4j, 0.4, 0 (the eq. 7.23 set) and a deadbeat estimator: the loop is
    // z³ · (z² − 1.2z + 0.52)(z − 0.4) · z, multiple roots at 0 so compared by coefficients.
    let ctrl = [c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0), c(0.0, 0.0)];
    let d = state_feedback(KLENS, LoopType::Type2, &ctrl, &[]).expect("design");
    let want = poly_mul(&poly_from_roots(&ctrl), &[1.0, 0.0, 0.0, 0.0]);
    assert_poly_eq(&closed_loop(&d), &want, 1e-9, "closed loop");
    // Type 2: the compensator has a pole at 1 (R(1) = 0).
    let (_, r) = sr(&d);
    assert!(poly_eval(&r, (1.0, 0.0)).0.abs() < 1e-9, "R(1) = {:?}", poly_eval(&r, (1.0, 0.0)));
}

#[test]
fn gains_place_the_eigenvalues_they_were_asked_for() {
    let plant = StateSpace::fixation(KLENS).unwrap();
    let aug = plant.with_error_integral();
    let ctrl = [c(0.7, 0.2), c(0.7, -0.2), c(0.5, 0.0), c(0.3, 0.0)];
    let k = ackermann(&aug, &ctrl).unwrap();
    let ke = ackermann_estimator(&plant, &[c(0.4, 0.1), c(0.4, -0.1)]).unwrap();
    for z in PROBES {
        let got = det_zi_minus(&closed_loop_matrix(&aug, &k), z);
        let want = poly_eval(&poly_from_roots(&ctrl), z);
        assert!(zabs((got.0 - want.0, got.1 - want.1)) < 1e-9 * (1.0 + zabs(want)));
        let got = det_zi_minus(&estimator_matrix(&plant, &ke), z);
        let want = poly_eval(&poly_from_roots(&[c(0.4, 0.1), c(0.4, -0.1), c(0.0, 0.0)]), z);
        assert!(zabs((got.0 - want.0, got.1 - want.1)) < 1e-9 * (1.0 + zabs(want)));
    }
}

// ---- LQG. ----

/// `‖P − (Q + ΦᵀPΦ − ΦᵀPΔ (r + ΔᵀPΔ)⁻¹ ΔᵀPΦ)‖ / ‖P‖` and the gain's own residual.
fn dare_residual<const N: usize>(
    ss: &StateSpace<N>,
    q: &[[f64; N]; N],
    r: f64,
    p: &[[f64; N]; N],
    k: &[f64; N],
) -> (f64, f64) {
    let pd: Vec<f64> = (0..N).map(|i| (0..N).map(|j| p[i][j] * ss.delta[j]).sum()).collect();
    let s = r + (0..N).map(|i| ss.delta[i] * pd[i]).sum::<f64>();
    // ΦᵀPΔ
    let g: Vec<f64> = (0..N).map(|i| (0..N).map(|j| ss.phi[j][i] * pd[j]).sum()).collect();
    let (mut worst, mut size, mut kerr) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..N {
        for j in 0..N {
            let mut ptp = 0.0;
            for a in 0..N {
                for b in 0..N {
                    ptp += ss.phi[a][i] * p[a][b] * ss.phi[b][j];
                }
            }
            let rhs = q[i][j] + ptp - g[i] * g[j] / s;
            worst = worst.max((p[i][j] - rhs).abs());
            size = size.max(p[i][j].abs());
        }
        kerr = kerr.max((k[i] - g[i] / s).abs() / k.iter().fold(0.0f64, |m, x| m.max(x.abs())));
    }
    (worst / size, kerr)
}

#[test]
fn lqg_gains_satisfy_the_riccati_equation_and_separate() {
    let plant = StateSpace::fixation(KLENS).unwrap();
    let aug = plant.with_error_integral();
    for w in [LqgWeights::TYPE2_FAST, LqgWeights::TYPE2_STABLE] {
        let mut q = [[0.0; 4]; 4];
        q[2][2] = w.output;
        q[3][3] = w.integral;
        let ctrl = lqr(&aug, &q, w.input).expect("controller recurrence converges");
        let (res, kerr) = dare_residual(&aug, &q, w.input, &ctrl.m, &ctrl.gain);
        assert!(res < 1e-9 && kerr < 1e-12, "controller DARE residual {res}, gain {kerr}");

        let mut v1 = [[0.0; 3]; 3];
        v1[0][0] = w.process;
        let est = kalman_predictor(&plant, &v1, w.measurement).expect("estimator converges");
        let dual = StateSpace {
            phi: std::array::from_fn(|i| std::array::from_fn(|j| plant.phi[j][i])),
            delta: plant.c,
            c: plant.delta,
        };
        let (res, kerr) = dare_residual(&dual, &v1, w.measurement, &est.m, &est.gain);
        assert!(res < 1e-9 && kerr < 1e-12, "estimator DARE residual {res}, gain {kerr}");

        let d = observer_compensator(&plant, &FeedbackGain::Type2(ctrl.gain), &est.gain)
            .expect("compensator");
        assert_eq!(Some(d), lqg(KLENS, LoopType::Type2, &w));
        // Separation: R z²(z − 1) + Klens S = det(zI − Φa + ΔaK) · det(zI − Φ + KeC).
        let cl = closed_loop(&d);
        for z in PROBES {
            let want = zmul(
                det_zi_minus(&closed_loop_matrix(&aug, &ctrl.gain), z),
                det_zi_minus(&estimator_matrix(&plant, &est.gain), z),
            );
            let got = poly_eval(&cl, z);
            assert!(zabs((got.0 - want.0, got.1 - want.1)) < 1e-8 * (1.0 + zabs(want)));
        }
        assert!(max_pole(&d) < 1.0, "closed loop stable: {}", max_pole(&d));
    }
    let d = lqg(KLENS, LoopType::Type1, &LqgWeights::TYPE1).expect("type 1");
    assert!(max_pole(&d) < 1.0);
}

#[test]
fn lqr_matches_a_hand_solved_scalar_riccati_equation() {
    // x' = x + u, cost x² + u²: P = 1 + P − P²/(1 + P) → P² − P − 1 = 0, P = golden ratio,
    // K = P/(1 + P) = 1/φ.
    let ss = StateSpace { phi: [[1.0]], delta: [1.0], c: [1.0] };
    let sol = lqr(&ss, &[[1.0]], 1.0).unwrap();
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    assert!((sol.m[0][0] - phi).abs() < 1e-10 && (sol.gain[0] - 1.0 / phi).abs() < 1e-10);
}

// ---- Smith's predictor. ----

#[test]
fn smith_characteristic_polynomial_is_the_primary_design_times_origin_poles() {
    // d = 2, H = Klens/(z − 1), PI primary by place: z⁴ (R (z − 1) + Klens S), and that is
    // z⁴ ((z − 0.6)² + 0.16).
    let primary = place(&[1.0, -1.0], &[KLENS], 1, &SMITH_PRIMARY_POLES).unwrap();
    let d = smith(KLENS, 2, &primary).unwrap();
    assert_eq!(Some(d), smith_place(KLENS, 1, &SMITH_PRIMARY_POLES));
    let (s, r) = sr(&primary);
    let primary_cl = poly_add(&poly_mul(&r, &[1.0, -1.0]), &poly_mul(&s, &[KLENS]));
    let z4 = [1.0, 0.0, 0.0, 0.0, 0.0];
    assert_poly_eq(&closed_loop(&d), &poly_mul(&primary_cl, &z4), 1e-9, "d = 2");
    let want = poly_mul(&poly_from_roots(&SMITH_PRIMARY_POLES), &z4);
    assert_poly_eq(&closed_loop(&d), &want, 1e-9, "d = 2 poles");

    // d = 3, H = Klens z/(z − 1), a gain primary: z⁴ ((z − 1) + Klens k z).
    let k = 1.0 / KLENS;
    let d = smith(KLENS, 3, &Compensator::proportional(k)).unwrap();
    assert_poly_eq(&closed_loop(&d), &poly_mul(&[1.0 + KLENS * k, -1.0], &z4), 1e-9, "d = 3");

    // d = 1, H = Klens/(z(z − 1)), primary from place: z³ (z(z − 1) R + Klens S). (Not
    // deadbeat: that primary has S(0) = 0, and the common z then cancels from D_smith.)
    let poles = [c(0.5, 0.0), c(0.3, 0.0), c(0.2, 0.0)];
    let primary = place(&[1.0, -1.0, 0.0], &[KLENS], 0, &poles).unwrap();
    let d = smith(KLENS, 1, &primary).unwrap();
    let (s, r) = sr(&primary);
    let primary_cl = poly_add(&poly_mul(&r, &[1.0, -1.0, 0.0]), &poly_mul(&s, &[KLENS]));
    assert_poly_eq(&closed_loop(&d), &poly_mul(&primary_cl, &[1.0, 0.0, 0.0, 0.0]), 1e-9, "d = 1");
}

#[test]
fn smith_step_response_is_the_delay_free_response_delayed() {
    let camera = Camera { target_radius: 40.0, ..Camera::BOOK };
    let primary = place(&[1.0, -1.0], &[KLENS], 1, &SMITH_PRIMARY_POLES).unwrap();
    let mut lp = rig(smith(KLENS, 2, &primary).unwrap(), camera);
    let step = 0.05;
    // The delay-free loop: ŷ_{k+1} = ŷ_k + Klens u_k, u_k = D(r_k − ŷ_k), with the reference
    // as the compensator sees it: r_0 = 0 (nothing seen yet), then Klens·step.
    let fields = 100;
    let mut d = primary.reset();
    let mut yhat = vec![0.0];
    for k in 0..fields {
        let r = if k == 0 { 0.0 } else { KLENS * step };
        let u = d.update(r - yhat[k]);
        yhat.push(yhat[k] + KLENS * u);
    }
    // The loop's output, the pixel value the vision system reports: y_k = Klens·xr_{k−1}.
    let mut xr = Vec::new();
    for _ in 0..fields {
        lp.field(step);
        xr.push(lp.xr);
    }
    let y = |k: usize| if k == 0 { 0.0 } else { KLENS * xr[k - 1] };
    let (mut delayed, mut undelayed) = (0.0f64, 0.0f64);
    for k in 2..fields {
        delayed = delayed.max((y(k) - yhat[k - 2]).abs());
        undelayed = undelayed.max((y(k) - yhat[k]).abs());
    }
    // Sub-pixel: the rasterised centroid of a 40-pixel disc is not exactly its centre.
    assert!(delayed < 0.3, "y_k = ŷ_(k−2) to {delayed} px");
    assert!(undelayed > 5.0, "but not ŷ_k: {undelayed} px");
    assert!((yhat[fields - 1] - KLENS * step).abs() < 1e-6, "the primary loop settles");
}

// ---- Ramps. ----

/// The mean pixel error over the last second of a 15 s ramp at `v` rad/s.
fn ramp_error(d: Compensator, v: f64) -> (f64, f64) {
    let mut lp = rig(d, Camera { target_radius: 40.0, ..Camera::BOOK });
    let e = errors(&mut lp, |t| v * t, 15.0, 14.0);
    let mean = e.iter().sum::<f64>() / e.len() as f64;
    let spread = e.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max);
    (mean, spread)
}

#[test]
fn type2_designs_follow_a_ramp_with_zero_error() {
    let v = 0.1;
    let designs = [
        ("state feedback, reference poles", {
            let ctrl = [c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0), c(0.0, 0.0)];
            state_feedback(KLENS, LoopType::Type2, &ctrl, &[])
        }),
        (
            "state feedback, stable compensator",
            state_feedback(KLENS, LoopType::Type2, &STABLE_TYPE2_POLES.0, &STABLE_TYPE2_POLES.1),
        ),
        ("LQG fast", lqg(KLENS, LoopType::Type2, &LqgWeights::TYPE2_FAST)),
        ("LQG stable", lqg(KLENS, LoopType::Type2, &LqgWeights::TYPE2_STABLE)),
    ];
    for (name, d) in designs {
        let (mean, spread) = ramp_error(d.expect(name), v);
        assert!(mean.abs() < 0.5 && spread < 1.0, "{name}: error {mean} ± {spread} px");
    }
}

#[test]
fn type1_and_smith_ramp_errors_are_the_final_value_theorem_s() {
    let v = 0.1;
    let slope = KLENS * v * 0.02; // pixels per field
    // Type 1: e_ss = slope / lim (z − 1) L(z) = slope / (Klens D(1)).
    let type1 = [
        state_feedback(KLENS, LoopType::Type1, &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0)], &[]),
        lqg(KLENS, LoopType::Type1, &LqgWeights::TYPE1),
    ];
    for d in type1 {
        let d = d.unwrap();
        let (s, r) = sr(&d);
        let want = slope / (KLENS * poly_eval(&s, (1.0, 0.0)).0 / poly_eval(&r, (1.0, 0.0)).0);
        let (mean, _) = ramp_error(d, v);
        assert!(want > 1.0 && (mean - want).abs() < 0.5, "type 1: {mean} px, expected {want}");
    }
    // Smith with a Type 2 primary: e = (1 − z⁻ᵈ T0) r, T0 Type 2, so e_ss = d · slope.
    let (mean, _) = ramp_error(smith_place(KLENS, 1, &SMITH_PRIMARY_POLES).unwrap(), v);
    assert!((mean - 2.0 * slope).abs() < 0.5, "smith: {mean} px, expected {}", 2.0 * slope);
}

// ---- The standard motion: the book's ranking. ----

/// The PID of eqs. 7.12–7.13, zeros 0.3 and 0.9, gain for the dominant pair's real part at
/// 0.85 (by bisection on the loop's poles).
fn pid() -> Compensator {
    let real = |k: f64| {
        let lp = rig(Compensator::pid(k / KLENS, 0.3, 0.9), Camera::BOOK);
        let (p, n) = lp.poles();
        p[..n]
            .iter()
            .filter(|z| z.im > 1e-9)
            .fold((0.0, 0.0), |a, z| if z.abs() > a.0 { (z.abs(), z.re) } else { a })
            .1
    };
    let (mut lo, mut hi) = (0.05, 0.38);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if real(mid) > 0.85 { lo = mid } else { hi = mid }
    }
    Compensator::pid(0.5 * (lo + hi) / KLENS, 0.3, 0.9)
}

#[test]
fn standard_motion_ranks_the_designs_as_the_book_does() {
    let pole_placement = place(
        &[1.0, -1.0, 0.0, 0.0],
        &[KLENS],
        1,
        &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0), c(0.0, 0.0)],
    )
    .unwrap();
    let designs = [
        ("PID", pid()),
        ("pole placement (7.23)", pole_placement),
        ("Smith, PI primary", smith_place(KLENS, 1, &SMITH_PRIMARY_POLES).unwrap()),
        (
            "state feedback T1",
            state_feedback(KLENS, LoopType::Type1, &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0)], &[])
                .unwrap(),
        ),
        (
            "state feedback T2 ref",
            state_feedback(
                KLENS,
                LoopType::Type2,
                &[c(0.6, 0.4), c(0.6, -0.4), c(0.4, 0.0), c(0.0, 0.0)],
                &[],
            )
            .unwrap(),
        ),
        (
            "state feedback T2 stable",
            state_feedback(KLENS, LoopType::Type2, &STABLE_TYPE2_POLES.0, &STABLE_TYPE2_POLES.1)
                .unwrap(),
        ),
        ("LQG T1", lqg(KLENS, LoopType::Type1, &LqgWeights::TYPE1).unwrap()),
        ("LQG T2 fast", lqg(KLENS, LoopType::Type2, &LqgWeights::TYPE2_FAST).unwrap()),
        ("LQG T2 stable", lqg(KLENS, LoopType::Type2, &LqgWeights::TYPE2_STABLE).unwrap()),
    ];
    let mut pk = Vec::new();
    for (name, d) in &designs {
        let (p, rms) = standard(*d);
        let lp = rig(*d, Camera::BOOK);
        let (poles, n) = lp.poles();
        let poles: Vec<String> = poles[..n]
            .iter()
            .map(|z| {
                if z.im.abs() < 1e-6 {
                    format!("{:.3}", z.re)
                } else {
                    format!("{:.3}{:+.3}j", z.re, z.im)
                }
            })
            .collect();
        println!(
            "{name:26} pk-pk {p:6.1} px  rms {rms:5.1} px  |loop| {:.3}  |comp| {:.3}  poles [{}]",
            max_pole(d),
            compensator_max_pole(d),
            poles.join(", ")
        );
        assert!(max_pole(d) < 1.0, "{name}: closed loop stable");
        pk.push(p);
    }
    // §7.3: the PID ≈ 90 pixel, pole placement ≈ 28, Smith better than PID with the delay
    // remaining (so worse than pole placement: at least the pure 3-field delay's error,
    // 0.2·708·|1 − e^(−j·3·4.2·0.02)|·2 ≈ 71 px … less the primary's lead).
    let (pid_pk, pp_pk, smith_pk) = (pk[0], pk[1], pk[2]);
    assert!(smith_pk < pid_pk && smith_pk > pp_pk, "PID {pid_pk}, PP {pp_pk}, Smith {smith_pk}");
    // Type 2 beats Type 1 on the sinusoid.
    assert!(pk[4] < pk[3] && pk[7] < pk[6]);
}

// ---- Bad inputs. ----

#[test]
fn bad_inputs_give_none() {
    let gain = Compensator::proportional(1e-3);
    let ok = [c(0.6, 0.4), c(0.6, -0.4)];
    assert!(smith(f64::NAN, 2, &gain).is_none());
    assert!(smith(f64::INFINITY, 2, &gain).is_none());
    assert!(smith(0.0, 2, &gain).is_none());
    assert!(smith(KLENS, 0, &gain).is_none());
    assert!(smith(KLENS, 4, &gain).is_none());
    let mut bad = gain;
    bad.b[1] = f64::NAN;
    assert!(smith(KLENS, 2, &bad).is_none());
    assert!(smith_place(f64::NAN, 1, &ok).is_none());
    assert!(smith_place(KLENS, 1, &[c(0.5, 0.0), c(0.5, 0.0), c(0.5, 0.0)]).is_none());

    for ty in [LoopType::Type1, LoopType::Type2] {
        assert!(state_feedback(f64::NAN, ty, &ok, &[]).is_none());
        assert!(state_feedback(0.0, ty, &ok, &[]).is_none());
        assert!(state_feedback(KLENS, ty, &[c(0.1, 0.0); 5], &[]).is_none(), "too many");
        assert!(state_feedback(KLENS, ty, &ok, &[c(0.1, 0.0); 4]).is_none(), "too many");
        assert!(state_feedback(KLENS, ty, &[c(0.6, 0.4)], &[]).is_none(), "no conjugate");
        assert!(state_feedback(KLENS, ty, &[c(f64::NAN, 0.0)], &[]).is_none());
        assert!(lqg(f64::NAN, ty, &LqgWeights::TYPE2_FAST).is_none());
        for f in [f64::NAN, -1.0, f64::INFINITY] {
            let mut w = LqgWeights::TYPE2_FAST;
            w.input = f;
            assert!(lqg(KLENS, ty, &w).is_none(), "input {f}");
            let mut w = LqgWeights::TYPE2_FAST;
            w.process = f;
            assert!(lqg(KLENS, ty, &w).is_none(), "process {f}");
        }
        let mut w = LqgWeights::TYPE2_FAST;
        w.input = 0.0;
        assert!(lqg(KLENS, ty, &w).is_none(), "r = 0");
        let mut w = LqgWeights::TYPE2_FAST;
        w.measurement = 0.0;
        assert!(lqg(KLENS, ty, &w).is_none(), "v2 = 0");
    }
    // Uncontrollable, unstabilisable, asymmetric.
    let dead = StateSpace { phi: [[2.0, 0.0], [0.0, 0.5]], delta: [0.0, 1.0], c: [1.0, 0.0] };
    assert!(ackermann(&dead, &[]).is_none());
    assert!(lqr(&dead, &[[1.0, 0.0], [0.0, 1.0]], 1.0).is_none());
    let live = StateSpace { phi: [[1.0, 1.0], [0.0, 1.0]], delta: [0.0, 1.0], c: [1.0, 0.0] };
    assert!(lqr(&live, &[[1.0, 0.5], [0.0, 1.0]], 1.0).is_none());
    assert!(lqr(&live, &[[1.0, 0.0], [0.0, 1.0]], 1.0).is_some());
    let plant = StateSpace::fixation(KLENS).unwrap();
    assert!(observer_compensator(&plant, &FeedbackGain::Type1([f64::NAN; 3]), &[0.0; 3]).is_none());
}

#[test]
fn degenerate_designs_are_refused_not_panicked_on() {
    let poles = [c(0.6, 0.4), c(0.6, -0.4)];
    assert!(place(&[1.0, -1.0], &[708.0], usize::MAX, &poles).is_none());
    assert!(smith_place(708.0, usize::MAX, &poles).is_none());
    let empty = StateSpace::<0> { phi: [], delta: [], c: [] };
    assert!(ackermann(&empty, &poles).is_none());
    assert!(ackermann_estimator(&empty, &poles).is_none());
}
