//! The sine–cosine kernel (`runtime/src/trig.rs`) against an independent double-double
//! reference: at most 1 ulp from the exact value over 10⁷ angles in |x| ≤ 10⁴ (the issue asks
//! ≤ 2), and what it does beyond.

use symdyn_runtime::__private::{sin_cos, sin_cos_array};

/// A double-double `hi + lo`, |lo| ≤ ulp(hi) / 2.
#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let a1 = s - b;
    let b1 = s - a1;
    (s, (a - a1) + (b - b1))
}

fn fast_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd(s, b - (s - a))
}

/// Veltkamp's split into two 26-bit halves.
fn split(a: f64) -> (f64, f64) {
    let t = 134_217_729.0 * a;
    let hi = t - (t - a);
    (hi, a - hi)
}

/// Dekker's exact product (no FMA).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

fn add(x: Dd, y: Dd) -> Dd {
    let (s, e) = two_sum(x.0, y.0);
    let (t, f) = two_sum(x.1, y.1);
    let Dd(s, e) = fast_two_sum(s, e + t);
    fast_two_sum(s, e + f)
}

fn mul(x: Dd, y: Dd) -> Dd {
    let (p, e) = two_prod(x.0, y.0);
    fast_two_sum(p, e + (x.0 * y.1 + x.1 * y.0))
}

/// `x / d` for a small integer `d`.
fn div(x: Dd, d: f64) -> Dd {
    let q = x.0 / d;
    let (p, e) = two_prod(q, d);
    fast_two_sum(q, (((x.0 - p) - e) + x.1) / d)
}

/// π/2 in four doubles (≈ 212 bits).
const PIO2: [f64; 4] = [
    core::f64::consts::FRAC_PI_2,
    6.123233995736766e-17,
    -1.4973849048591698e-33,
    5.562271104316826e-50,
];

/// sin and cos of `x` in double-double: reduction by the long π/2 with exact products, then
/// Taylor series to the 25th power (relative error ≈ 2⁻¹⁰⁰ on |r| ≤ π/4).
fn reference(x: f64) -> (Dd, Dd) {
    let k = (x * core::f64::consts::FRAC_2_PI).round();
    let mut r = Dd(x, 0.0);
    for p in PIO2 {
        let (h, l) = two_prod(k, p);
        r = add(r, Dd(-h, -l));
    }
    let z = mul(r, r);
    let (mut s, mut c) = (Dd(1.0, 0.0), Dd(1.0, 0.0));
    for n in (1..=12).rev() {
        let n = f64::from(n);
        s = add(Dd(1.0, 0.0), div(mul(s, z), -(2.0 * n) * (2.0 * n + 1.0)));
        c = add(Dd(1.0, 0.0), div(mul(c, z), -(2.0 * n - 1.0) * (2.0 * n)));
    }
    let s = mul(s, r);
    let neg = |d: Dd| Dd(-d.0, -d.1);
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, neg(s)),
        2 => (neg(s), neg(c)),
        _ => (neg(c), s),
    }
}

/// |y − exact| in ulps of the exact value's binade.
fn ulps(y: f64, exact: Dd) -> f64 {
    let binade = f64::from_bits(exact.0.abs().to_bits() & 0x7ff0_0000_0000_0000);
    let ulp = (binade * f64::EPSILON).max(f64::from_bits(1));
    (((y - exact.0) - exact.1) / ulp).abs()
}

/// SplitMix64, in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The angles of chunk `part` of `parts`: uniform in |x| ≤ `range`, uniform in log |x|
/// (down to 1e-12), and dense around the multiples of π/4.
fn angles(part: u64, n: usize, range: f64) -> Vec<f64> {
    let mut rng = Rng(0x5eed ^ part.wrapping_mul(0x1234_5678_9abc_def1));
    let mut v = Vec::with_capacity(n);
    while v.len() < n {
        let sign = if rng.next() < 0.5 { -1.0 } else { 1.0 };
        let x = match v.len() % 4 {
            0 | 1 => range * rng.next(),
            2 => range * (-(range.ln() + 12.0 * 10f64.ln()) * rng.next()).exp(),
            _ => {
                let m = (rng.next() * range / core::f64::consts::FRAC_PI_4).floor();
                let at = m * core::f64::consts::FRAC_PI_4;
                let step = (rng.next() * 64.0) as i64 - 32;
                f64::from_bits((at.to_bits() as i64 + step) as u64)
            }
        };
        v.push(sign * x);
    }
    v
}

/// The largest errors (ulps) of sin and cos over `xs`, five at a time through the kernel.
fn worst(xs: &[f64]) -> (f64, f64, f64) {
    let (mut es, mut ec, mut arg) = (0.0f64, 0.0f64, 0.0);
    for chunk in xs.chunks_exact(5) {
        let x: [f64; 5] = chunk.try_into().unwrap();
        let (s, c) = sin_cos_array(x);
        for i in 0..5 {
            let (rs, rc) = reference(x[i]);
            let (a, b) = (ulps(s[i], rs), ulps(c[i], rc));
            if a.max(b) > es.max(ec) {
                arg = x[i];
            }
            (es, ec) = (es.max(a), ec.max(b));
        }
    }
    (es, ec, arg)
}

fn parallel(count: usize, range: f64) -> (f64, f64, f64) {
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get()).clamp(1, 8);
    let per = count.div_ceil(threads * 5) * 5;
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| scope.spawn(move || worst(&angles(t as u64 + range as u64, per, range))))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).fold((0.0f64, 0.0f64, 0.0), |a, b| {
            if b.0.max(b.1) > a.0.max(a.1) {
                (b.0.max(a.0), b.1.max(a.1), b.2)
            } else {
                (a.0.max(b.0), a.1.max(b.1), a.2)
            }
        })
    })
}

#[test]
fn the_reference_agrees_with_std_and_with_high_precision_values() {
    // std's sin and cos (glibc: < 1 ulp): the reference, rounded, within 1 ulp of them.
    let mut rng = Rng(7);
    for i in 0..200_000 {
        let x = if i % 2 == 0 { 2e4 * rng.next() - 1e4 } else { 8.0 * rng.next() - 4.0 };
        let (s, c) = reference(x);
        assert!(ulps(x.sin(), s) <= 1.0 && ulps(x.cos(), c) <= 1.0, "{x}: {s:?} {c:?}");
    }
    // The doubles nearest k π/2 with the smallest remainders below 10⁴ (60-digit mpmath).
    let hard = [
        (45.553093477052, 1.0, -6.189806365883577e-19),
        (91.106186954104, -1.2379612731767154e-18, -1.0),
        (182.212373908208, 2.475922546353431e-18, 1.0),
        (364.424747816416, 4.951845092706862e-18, 1.0),
    ];
    for (x, s, c) in hard {
        let (rs, rc) = reference(x);
        assert!(ulps(s, rs) <= 0.5 && ulps(c, rc) <= 0.5, "{x}: {rs:?} {rc:?}");
        let ([ks], [kc]) = sin_cos_array([x]);
        assert!(ulps(ks, rs) <= 1.0 && ulps(kc, rc) <= 1.0, "kernel at {x}: {ks} {kc}");
    }
}

#[test]
fn within_one_ulp_over_ten_million_angles_up_to_1e4() {
    let count = 10_000_000;
    let (es, ec, at) = parallel(count, 1e4);
    // The nearest doubles to every k π/4 below 10⁴, and their neighbours.
    let mut near = Vec::new();
    for k in 0..12_733 {
        let at = f64::from(k) * core::f64::consts::FRAC_PI_4;
        for step in -2i64..=2 {
            let x = f64::from_bits((at.to_bits() as i64 + step).max(0) as u64);
            near.extend([x, -x]);
        }
    }
    near.truncate(near.len() / 5 * 5);
    let (ns, nc, nat) = worst(&near);
    println!(
        "sin_cos_array, {} angles in |x| ≤ 1e4: max error sin {:.3} ulp, cos {:.3} ulp (at {at}); \
         near k π/4: sin {ns:.3}, cos {nc:.3} (at {nat})",
        count + near.len(),
        es,
        ec
    );
    assert!(es.max(ns) <= 1.0 && ec.max(nc) <= 1.0);
}

#[test]
fn within_one_ulp_up_to_1_6e6_and_bounded_beyond() {
    let (es, ec, at) = parallel(400_000, 1.647e6);
    println!("|x| ≤ 1.647e6: max error sin {es:.3} ulp, cos {ec:.3} ulp (at {at})");
    assert!(es <= 1.0 && ec <= 1.0);
    // Beyond: absolute error within |x| · 2⁻⁵⁰, values within [-1, 1] up to 2⁵⁰.
    let mut rng = Rng(11);
    for _ in 0..100_000 {
        let x = (1.6e6f64.ln() + (2f64.powi(50).ln() - 1.6e6f64.ln()) * rng.next()).exp();
        let (s, c) = sin_cos(x);
        let (rs, rc) = reference(x);
        let bound = x * 2f64.powi(-50);
        assert!((s - rs.0).abs() <= bound && (c - rc.0).abs() <= bound, "{x}: {s} {c}");
        assert!(s.abs() <= 1.0 && c.abs() <= 1.0, "{x}: {s} {c}");
    }
}

#[test]
fn special_values() {
    let (s, c) = sin_cos_array([0.0, -0.0, 5e-324, -1e-300, 1e-8, f64::MIN_POSITIVE]);
    assert_eq!(c, [1.0; 6]);
    assert_eq!(s, [0.0, 0.0, 5e-324, -1e-300, 1e-8, f64::MIN_POSITIVE]);
    let big = 2f64.powi(50);
    let (s, c) = sin_cos_array([f64::NAN, f64::INFINITY, -f64::INFINITY, big * 2.0, -1e300]);
    assert!(s.iter().chain(&c).all(|v| v.is_nan()));
    let (s, c) = sin_cos(big);
    assert!(s.is_finite() && c.is_finite());
    assert_eq!(sin_cos_array::<0>([]), ([], []));
}

/// Every element of a call of length `N` has the bits of the one-angle call (the blocks
/// written out up to 64 angles and the loop beyond them place each angle, and only it):
/// every length from 1 to 72, then 100 and 129.
fn same_bits_as_one_at_a_time<const N: usize>(rng: &mut Rng) {
    let x: [f64; N] = core::array::from_fn(|_| 20.0 * (rng.next() - 0.5));
    let (s, c) = sin_cos_array(x);
    for i in 0..N {
        let ([s1], [c1]) = sin_cos_array([x[i]]);
        assert_eq!(
            (s[i].to_bits(), c[i].to_bits()),
            (s1.to_bits(), c1.to_bits()),
            "N = {N}, angle {i}"
        );
    }
}

#[test]
fn every_length_gives_each_angle_its_own_bits() {
    let mut rng = Rng(17);
    macro_rules! lengths { ($($n:literal)*) => { $(same_bits_as_one_at_a_time::<$n>(&mut rng);)* } }
    lengths!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 100 129);
}
