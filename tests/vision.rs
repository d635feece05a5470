//! The camera, the centroid measurement and the single-rate fixation loop.

use symdyn_runtime::{Camera, SingleRate, disc};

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
        let z = num_complex(p.re, p.im);
        let val = add(
            mul(pow(z, 3), pow(add(z, (-1.0, 0.0)), 2)),
            scale(mul(add(z, (-0.3, 0.0)), add(z, (-0.9, 0.0))), k),
        );
        assert!(val.0.abs() < 1e-12 && val.1.abs() < 1e-12, "{val:?}");
    }
    assert!(lp.dominant_pole().abs() < 1.0, "stable");
}

type C = (f64, f64);
fn num_complex(re: f64, im: f64) -> C {
    (re, im)
}
fn add(a: C, b: C) -> C {
    (a.0 + b.0, a.1 + b.1)
}
fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn scale(a: C, k: f64) -> C {
    (a.0 * k, a.1 * k)
}
fn pow(a: C, n: u32) -> C {
    (0..n).fold((1.0, 0.0), |acc, _| mul(acc, a))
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
}
