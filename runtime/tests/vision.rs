//! The camera, the centroid measurement and the single-rate fixation loop.

use symdyn_runtime::{Camera, SingleRate, disc};

mod common;
use common::{Z, poly_eval, zadd, zmul, zpow, zscale};

#[test]
fn the_centroid_of_a_rasterised_disc_is_unbiased_over_sub_pixel_offsets() {
    // Binary rasterisation quantises the blob, but averaged over sub-pixel positions the
    // centroid's error has no bias, and each single error is a small fraction of a pixel.
    for radius in [3.0, 6.5, 10.0, 25.0] {
        let (mut bias_x, mut bias_y, mut worst) = (0.0, 0.0, 0.0f64);
        let steps = 20;
        for a in 0..steps {
            for b in 0..steps {
                let (u, v) = (200.0 + a as f64 / steps as f64, 300.0 + b as f64 / steps as f64);
                let (x, y) = disc(u, v, radius).centroid().unwrap();
                bias_x += x - u;
                bias_y += y - v;
                worst = worst.max((x - u).abs()).max((y - v).abs());
            }
        }
        let n = (steps * steps) as f64;
        assert!(
            (bias_x / n).abs() < 0.01 && (bias_y / n).abs() < 0.01,
            "radius {radius}: bias {} {}",
            bias_x / n,
            bias_y / n
        );
        assert!(worst < 0.3, "radius {radius}: worst {worst}");
        // The area is the disc's to within the rim's pixels.
        let m = disc(256.3, 256.7, radius);
        assert!(
            (m.m00 - std::f64::consts::PI * radius * radius).abs()
                < 2.0 * std::f64::consts::TAU * radius
        );
    }
}

#[test]
fn a_target_off_the_sensor_is_not_seen() {
    let cam = Camera::BOOK;
    assert!(cam.measure(1.0, 0.0).is_none(), "708 px off axis is past the 512-pixel sensor");
    let (px, _) = cam.measure(0.01, 0.0).unwrap();
    assert!((px - 7.08).abs() < 0.3, "{px}");
}

#[test]
fn the_single_rate_poles_are_the_roots_of_its_characteristic_polynomial() {
    let lp = SingleRate::new(Camera::BOOK, 0.132 / 708.0);
    assert!((lp.gain() - 0.132).abs() < 1e-15);
    let (poles, n) = lp.poles();
    assert_eq!(n, 3);
    for p in &poles[..n] {
        // z³ − z² + K at the root.
        let (re, im) = (p.re, p.im);
        let z2 = (re * re - im * im, 2.0 * re * im);
        let z3 = (z2.0 * re - z2.1 * im, z2.0 * im + z2.1 * re);
        let (r, i) = (z3.0 - z2.0 + 0.132, z3.1 - z2.1);
        assert!(r.abs() < 1e-12 && i.abs() < 1e-12);
    }
    // §6.4: K = 0.132 puts the dominant pole at 1.9 Hz.
    assert!((lp.dominant_pole_hz() - 1.9).abs() < 0.05, "{}", lp.dominant_pole_hz());
}

#[test]
fn the_loop_answers_a_step_three_fields_late_and_settles_on_it() {
    let mut lp = SingleRate::new(Camera::BOOK, 0.132 / 708.0);
    assert_eq!(lp.latency_fields(), Some(3));
    let mut first = None;
    for k in 0..200 {
        lp.field(0.02);
        if first.is_none() && lp.xr != 0.0 {
            first = Some(k);
        }
    }
    // Motion shows at the third field after the step (60 ms: pixel transport, velocity
    // computation, servo response — §6.4).
    assert_eq!(first, Some(3));
    assert!((lp.xr - 0.02).abs() < 2.0 / 708.0, "settles within a couple of pixels: {}", lp.xr);
}

#[test]
fn the_simulation_follows_the_transfer_function() {
    // Against xr[k+3] = xr[k+2] − K xr[k] + K xt[k] on an ideal (unquantised) measurement:
    // the rasterised measurement differs by sub-pixel quantisation only.
    let k = 0.132;
    let mut lp = SingleRate::new(Camera { target_radius: 40.0, ..Camera::BOOK }, k / 708.0);
    let xt = |n: usize| 0.05 * (4.2 * 0.02 * n as f64).sin();
    let mut ideal = vec![0.0f64; 3];
    let mut worst = 0.0f64;
    for n in 0..300 {
        lp.field(xt(n));
        if n >= 3 {
            let next = ideal[n - 1] - k * ideal[n - 3] + k * xt(n - 3);
            ideal.push(next);
        }
        worst = worst.max((lp.xr - ideal[n]).abs());
    }
    assert!(worst * 708.0 < 1.0, "within a pixel of the transfer function: {} px", worst * 708.0);
}

#[test]
fn the_pid_loop_poles_are_those_of_its_characteristic_polynomial() {
    use symdyn_runtime::Compensator;
    // D(z) = g (z − 0.3)(z − 0.9)/(z (z − 1)) over Klens/(z²(z − 1)):
    // z³(z − 1)² + K (z − 0.3)(z − 0.9) with K = Klens g.
    let k = 0.33;
    let mut lp = SingleRate::new(Camera::BOOK, 0.0);
    lp.compensator = Compensator::pid(k / 708.0, 0.3, 0.9);
    let (poles, n) = lp.poles();
    assert_eq!(n, 5);
    for p in &poles[..n] {
        let z = (p.re, p.im);
        let val = zadd(
            zmul(zpow(z, 3), zpow(zadd(z, (-1.0, 0.0)), 2)),
            zscale(zmul(zadd(z, (-0.3, 0.0)), zadd(z, (-0.9, 0.0))), k),
        );
        assert!(val.0.abs() < 1e-12 && val.1.abs() < 1e-12, "{val:?}");
    }
    assert!(lp.dominant_pole().abs() < 1.0, "stable");
}

#[test]
fn the_multirate_delay_pattern_repeats_every_140_ms_with_a_6_to_8_ms_mean() {
    use symdyn_runtime::multirate_mean_delay;
    // In phase: vision results at 0, 20, 40 … ms wait 0, 8, 2, 10, 4, 12, 6 ms for the next
    // 14 ms setpoint: mean 6 ms, by hand.
    assert!((multirate_mean_delay(0.020, 0.014, 0.0) - 0.006).abs() < 1e-12);
    // Over all phases the mean is half a setpoint period.
    let n = 1400;
    let mean: f64 =
        (0..n).map(|k| multirate_mean_delay(0.020, 0.014, k as f64 * 1e-5)).sum::<f64>() / n as f64;
    assert!((mean - 0.007).abs() < 1e-4, "{mean}");
    // Absurd periods give a number or NaN, never a panic or an overflow.
    for (tv, tr) in [(1e15, 0.014), (0.02, 1e15), (f64::INFINITY, 0.014), (1e9, 1e9 + 1e-6)] {
        let d = multirate_mean_delay(tv, tr, 0.003);
        assert!(d.is_nan() || d >= 0.0, "{tv} {tr}: {d}");
    }
}

#[test]
fn pole_placement_on_the_single_rate_plant_gives_the_denominator_of_eq_7_23() {
    use symdyn_runtime::{Complex, place};
    // Type 2 (one added integrator), poles at 0.6 ± 0.4j, 0.4, 0 (the §7.4 set), the rest at
    // the origin: the book prints D(z) = (7.01 z² − 5.65 z)/(z³ − 0.6 z² + 0.4 z − 0.8)
    // (eq. 7.23, signs restored from eq. 7.24's factors (z − 1)(z + 0.2 ∓ 0.872j)).
    let poles = [
        Complex { re: 0.6, im: 0.4 },
        Complex { re: 0.6, im: -0.4 },
        Complex { re: 0.4, im: 0.0 },
        Complex { re: 0.0, im: 0.0 },
    ];
    let d = place(&[1.0, -1.0, 0.0, 0.0], &[708.0], 1, &poles).expect("a design");
    let (s, r, n) = d.polynomials();
    assert_eq!(n, 3);
    for (got, want) in r[..=3].iter().zip([1.0, -0.6, 0.4, -0.8]) {
        assert!((got - want).abs() < 1e-9, "{:?}", &r[..=3]);
    }
    // Numerator z²(s0 z + s1): the printed 7.01 : 5.65 ratio (rad/s per pixel once divided
    // by the 20 ms field: 7.01e-2 and 5.65e-2).
    assert!(s[2].abs() < 1e-12 && s[3].abs() < 1e-12, "{:?}", &s[..=3]);
    assert!((s[0] / 0.02 - 7.01e-2).abs() < 5e-4, "{}", s[0] / 0.02);
    assert!((s[1] / 0.02 + 5.65e-2).abs() < 5e-4, "{}", s[1] / 0.02);
    // The closed loop A R + B S has exactly the asked poles (evaluated independently).
    let mut lp = SingleRate::new(Camera::BOOK, 0.0);
    lp.compensator = d;
    let (p, m) = lp.poles();
    assert_eq!(m, 6);
    let acl = |z: Z| {
        let mut v = (1.0, 0.0);
        for q in [(0.6, 0.4), (0.6, -0.4), (0.4, 0.0)] {
            v = zmul(v, zadd(z, zscale(q, -1.0)));
        }
        zmul(v, zpow(z, 3))
    };
    for z in &p[..m] {
        let z = (z.re, z.im);
        let ch = zadd(
            zmul(poly_eval(&r[..=3], z), poly_eval(&[1.0, -1.0, 0.0, 0.0], z)),
            zscale(poly_eval(&s[..=3], z), 708.0),
        );
        assert!(ch.0.hypot(ch.1) < 1e-9, "a root of the characteristic polynomial");
    }
    for z in [(0.3, 0.2), (-0.7, 0.1), (1.2, -0.5)] {
        let ch = zadd(
            zmul(poly_eval(&r[..=3], z), poly_eval(&[1.0, -1.0, 0.0, 0.0], z)),
            zscale(poly_eval(&s[..=3], z), 708.0),
        );
        let want = acl(z);
        assert!((ch.0 - want.0).abs() < 1e-9 && (ch.1 - want.1).abs() < 1e-9, "{ch:?} {want:?}");
    }
}

#[test]
fn pole_placement_solves_the_diophantine_equation_for_other_plants() {
    use symdyn_runtime::{Complex, place};
    // A R + B S = Acl checked at sample points, for plants with zeros, with and without an
    // integrator.
    type Case<'a> = (&'a [f64], &'a [f64], usize, &'a [Complex]);
    let cases: [Case; 3] = [
        (
            &[1.0, -1.5, 0.7],
            &[0.5, 0.2],
            0,
            &[
                Complex { re: 0.2, im: 0.1 },
                Complex { re: 0.2, im: -0.1 },
                Complex { re: 0.5, im: 0.0 },
            ],
        ),
        (
            &[1.0, -1.0, 0.0],
            &[2.0],
            1,
            &[
                Complex { re: 0.6, im: 0.4 },
                Complex { re: 0.6, im: -0.4 },
                Complex { re: 0.4, im: 0.0 },
            ],
        ),
        (&[2.0, -3.0, 1.2, -0.2], &[1.0, 0.3], 1, &[Complex { re: 0.5, im: 0.0 }]),
    ];
    for (a, b, t, poles) in cases {
        let d = place(a, b, t, poles).expect("a design");
        let (s, r, n) = d.polynomials();
        // R has (z − 1)^t.
        if t == 1 {
            assert!(poly_eval(&r[..=n], (1.0, 0.0)).0.abs() < 1e-12);
        }
        for z in [(0.3, 0.2), (-0.7, 0.1), (1.2, -0.5)] {
            let lhs = zadd(
                zmul(poly_eval(a, z), poly_eval(&r[..=n], z)),
                zmul(poly_eval(b, z), poly_eval(&s[..=n], z)),
            );
            let lhs = zscale(lhs, 1.0 / a[0]);
            let mut want = zpow(z, (2 * (a.len() - 1 + t) - 1 - t - poles.len()) as u32);
            for q in poles {
                want = zmul(want, zadd(z, (-q.re, -q.im)));
            }
            assert!(
                (lhs.0 - want.0).abs() < 1e-9 && (lhs.1 - want.1).abs() < 1e-9,
                "{a:?} {b:?}: {lhs:?} vs {want:?}"
            );
        }
    }
    assert!(place(&[1.0, -1.0], &[1.0, 0.0], 0, &[]).is_none(), "improper plant");
    assert!(
        place(&[1.0, -1.0, 0.0], &[2.0], 1, &[Complex::default(); 9]).is_none(),
        "too many poles"
    );
    assert!(place(&[1.0, -1.0, 0.0], &[f64::NAN], 1, &[]).is_none(), "NaN");
}

#[test]
fn the_nodal_point_raises_the_lens_gain_as_eq_6_21_says() {
    use symdyn_runtime::Nodal;
    // Independent geometry: the camera turned by θc about O, the nodal point r along its
    // axis, the target at bearing 0 from O at distance r + l. The image is αx f times the
    // tangent of the target's angle off the optical axis, seen from the nodal point.
    let n = Nodal::BOOK;
    for &theta in &[-0.2, -0.05, 0.001, 0.03, 0.15] {
        let (s, c) = f64::sin_cos(theta);
        let nodal = (n.radius * s, n.radius * c);
        let target = (0.0, n.radius + n.distance);
        let (dx, dy) = (target.0 - nodal.0, target.1 - nodal.1);
        // Rotate into the camera frame (optical axis along the rotated y axis).
        let (cx, cy) = (dx * c - dy * s, dx * s + dy * c);
        let want = n.alpha_f * cx / cy;
        // The target's bearing error is −θc.
        let got = n.image(-theta);
        assert!((got - want).abs() < 1e-9 * want.abs().max(1.0), "{theta}: {got} vs {want}");
    }
    // Without the offset it is the plain lens; the small-angle gain is eq. 6.21's.
    let plain = Nodal { radius: 0.0, ..n };
    assert!((plain.image(0.1) - 634.0 * 0.1f64.tan()).abs() < 1e-9);
    let slope = (n.image(1e-6) - n.image(-1e-6)) / 2e-6;
    assert!((slope - 634.0 * (0.610 + 0.086) / 0.610).abs() < 1e-3, "{slope}");
}
