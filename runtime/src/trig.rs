// The sines and cosines of an array of angles: branch-free blocks of four that LLVM vectorises.
//
// This file is compiled and tested in `symdyn-runtime` (the derive macro calls it through
// `__private`) and written verbatim, byte for byte, as `src/trig.rs` of every crate that
// `symdyn build` writes, so the two compute bit-identical results. It only uses `core`,
// plain `*` and `+` (never fused: Rust does not contract them), integer bit operations and
// no branch, so it gives the same bits with or without `std` and on every target.
//
// Method, for each angle x:
// - k = round(x · 2/π) by the 1.5 · 2⁵² shifter (core has no `round`); the quadrant is the
//   low two bits of the shifted value;
// - r = x − k · π/2 as h + l: π/2 = P1 + P2 + P3 + P4, P1..P3 with 33 significant bits so
//   that k · Pi is exact for |k| < 2²⁰, P4 the next 53 bits (≈ 152 bits in all); x − k·P1 is
//   exact (Sterbenz), then two error-free sums give the head h and their errors with k·P4
//   the low part l (not renormalised: |l| is far below |h| and only enters at first order;
//   where h + l rounds to h, nearly everywhere, the bits are those of the renormalised form
//   this kernel had until 2026-12-22: all of 10⁷ angles in |x| ≤ 3.2, all but 7 in |x| ≤ 100);
// - sin r = h + h³ S(h²) + l (1 − h²/2) and cos r = 1 − h²/2 + h⁴ C(h²) − h l, S and C of
//   degree 5 (fdlibm's kernels with a tail): weighted least-squares fits of the relative error
//   on |r| ≤ 0.7854 (iteratively reweighted towards minimax, 60-digit arithmetic, then
//   rounded to f64; relative error of the polynomials with the rounded coefficients 1.2e-17
//   for sin, 1.1e-18 for cos). S and C are evaluated by Estrin's scheme (z, z², z⁴ and three
//   pairs) on the head as soon as it is known: the kernel is latency-bound, and Horner's
//   chain of ten dependent steps, or waiting for the low part, would be its longest part;
// - swap and negate by the quadrant with integer masks (one shared `sin ^ cos` for the swap);
// - beyond the range, 0 or NaN is added to l (an exact no-op or a NaN), off the longest path.
//
// The angles go through in blocks of four (the last one padded with zeros), written out one
// after the other for the first 64 angles: LLVM vectorises each block, two lanes at a time on
// the default x86-64 target, four with AVX, and the blocks overlap. Four angles take 20 ns
// here on the default target (24 ns from input to result when one call waits for the last),
// 14 ns native (20 ns); before the head-first polynomials and the shared masks (2026-12-22)
// they took 28 (30) and 16 (26) ns.
//
// Accuracy (runtime/tests/trig.rs, against a double-double reference): at most 1 ulp from
// the exact value for |x| ≤ 2²⁰ · π/2 ≈ 1.6e6 (tested over 10⁷ angles in |x| ≤ 10⁴ and
// a sample up to 1.6e6). Beyond, k · P1 is rounded and the absolute error grows like
// |x| · 2⁻⁵² (still finite, |result| ≤ 1 + 1e-15) up to |x| ≤ 2⁵⁰ ≈ 1.1e15. Larger |x|,
// infinities and NaN give NaN for both.

/// 2/π.
const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5 · 2⁵²: adding and subtracting it rounds to an integer while |y| < 2⁵¹.
const SHIFTER: f64 = 6755399441055744.0;
/// π/2 in four parts (33, 33, 33 and 53 significant bits).
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487111665e-21;
const P4: f64 = 8.4784276603689e-32;
/// The sign bit.
const SIGN: u64 = 1 << 63;
/// The largest |x| computed; beyond (and for NaN) the results are NaN.
const LIMIT: f64 = 1125899906842624.0; // 2⁵⁰
/// sin r = r + r³ (S0 + S1 z + … + S5 z⁵), z = r².
const S0: f64 = -0.1666666666666663;
const S1: f64 = 0.008333333333322118;
const S2: f64 = -0.0001984126982958895;
const S3: f64 = 2.755731362119736e-06;
const S4: f64 = -2.5050747735041076e-08;
const S5: f64 = 1.589622861317472e-10;
/// cos r = 1 − z/2 + z² (C0 + C1 z + … + C5 z⁵).
const C0: f64 = 0.041666666666666595;
const C1: f64 = -0.0013888888888873056;
const C2: f64 = 2.4801587288850752e-05;
const C3: f64 = -2.75573141790413e-07;
const C4: f64 = 2.0875700809333563e-09;
const C5: f64 = -1.1358534915237177e-11;

/// `(sin, cos)` of every angle of `x`: within 1 ulp for |x| ≤ 1.6e6, absolute error about
/// |x| · 2⁻⁵² up to 2⁵⁰, NaN beyond and for non-finite angles. Never panics; the same bits
/// with and without `std`.
#[inline(always)]
pub fn sin_cos_array<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    // Straight-line blocks for the first 64 angles (`N` is a constant: each `if` folds away).
    // LLVM keeps a loop of three or more blocks rolled, and its blocks then wait for one
    // another; unrolled, they overlap (HyQ's 12 angles: its torque 161 -> 151 ns, native).
    macro_rules! blocks {
        ($($start:literal)*) => { $(if N > $start { one_block(&x, &mut sin, &mut cos, $start); })* };
    }
    blocks!(0 4 8 12 16 20 24 28 32 36 40 44 48 52 56 60);
    let mut start = 64;
    while start < N {
        one_block(&x, &mut sin, &mut cos, start);
        start += LANES;
    }
    (sin, cos)
}

/// The block of `x` from `start` (padded with zeros past the end) into `sin` and `cos`.
#[inline(always)]
fn one_block<const N: usize>(x: &[f64; N], sin: &mut [f64; N], cos: &mut [f64; N], start: usize) {
    let mut b = [0.0; LANES];
    for (l, b) in b.iter_mut().enumerate() {
        if let Some(&x) = x.get(start + l) {
            *b = x;
        }
    }
    let (bs, bc) = block(b);
    for l in 0..LANES {
        if let (Some(s), Some(c)) = (sin.get_mut(start + l), cos.get_mut(start + l)) {
            (*s, *c) = (bs[l], bc[l]);
        }
    }
}

/// The block length.
const LANES: usize = 4;

/// One block: the same steps on every lane.
#[inline(always)]
fn block(x: [f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    let mut sin = [0.0; LANES];
    let mut cos = [0.0; LANES];
    for l in 0..LANES {
        (sin[l], cos[l]) = sin_cos_one(x[l]);
    }
    (sin, cos)
}

/// `a + b` and its rounding error, for any `a`, `b` (Knuth's two-sum).
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let a1 = s - b;
    let b1 = s - a1;
    (s, (a - a1) + (b - b1))
}

/// One angle; inlined into the loop of [`sin_cos_array`].
#[inline(always)]
fn sin_cos_one(x: f64) -> (f64, f64) {
    // Quadrant.
    let t = x * FRAC_2_PI + SHIFTER;
    let k = t - SHIFTER;
    let quadrant = t.to_bits();

    // h + l = x − k π/2.
    let a = x - k * P1;
    let (h, e1) = two_sum(a, -(k * P2));
    let (h, e2) = two_sum(h, -(k * P3));
    // NaN beyond the range and for non-finite x (the comparison is false for NaN): 0 or NaN
    // added to the low part, which both results take in (x + 0 is x; off the longest path).
    let out = ((f64::from_bits(x.to_bits() & !SIGN) <= LIMIT) as u64).wrapping_sub(1);
    let l = ((e1 + e2) - k * P4) + f64::from_bits(out & f64::NAN.to_bits());

    // The polynomials on |h| ≤ π/4, and l to first order.
    let z = h * h;
    let z2 = z * z;
    let z4 = z2 * z2;
    let ps = (S0 + z * S1) + z2 * (S2 + z * S3) + z4 * (S4 + z * S5);
    let pc = (C0 + z * C1) + z2 * (C2 + z * C3) + z4 * (C4 + z * C5);
    let sin = h + ((h * z) * ps + l * (1.0 - 0.5 * z));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + (z2 * pc - h * l));

    // Quadrant 0: (s, c); 1: (c, −s); 2: (−s, −c); 3: (−c, s). Bit 0 of the quadrant swaps,
    // bit 1 of the quadrant (of the quadrant + 1) negates the sine (the cosine).
    let (sb, cb) = (sin.to_bits(), cos.to_bits());
    let swapped = (sb ^ cb) & (quadrant & 1).wrapping_neg();
    let so = (sb ^ swapped) ^ ((quadrant << 62) & SIGN);
    let co = (cb ^ swapped) ^ ((quadrant.wrapping_add(1) << 62) & SIGN);
    (f64::from_bits(so), f64::from_bits(co))
}
