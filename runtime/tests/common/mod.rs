//! Helpers shared by the runtime's integration tests: value comparisons, and complex and
//! polynomial arithmetic written here independently of the crate's own.
#![allow(dead_code)]

use symdyn_runtime::{DigitalVelocityLoop, Directional, Drive, Friction};

/// Joint 6's drive (Table 2.13's motor constants) with the given motor friction.
pub fn j6_drive(friction: Friction) -> Drive {
    Drive {
        jm: 33e-6,
        gear: 76.686,
        km: 0.0534,
        rm: 3.9,
        ki: 0.2,
        imax: 1.5,
        vmax: 40.0,
        encoder: 500.0,
        friction,
    }
}

/// Joint 6's motor friction (Table 2.12).
pub const J6_FRICTION: Friction = Friction {
    viscous: Directional::new(3.67e-5, 3.67e-5),
    coulomb: Directional::new(3.96e-3, -1.05e-2),
    stiction: Directional::new(5e-3, -1.2e-2),
};

/// The 50 Hz digital velocity loop whose PI gain puts the closed-loop real pole at 0.384
/// (eq. 7.41) for drive `d` on motor-side inertia `j`: the ZOH of `Km/(s(Js + B))` times
/// the estimator's `3/(2T)`.
pub fn dvl(d: &Drive, j: f64) -> DigitalVelocityLoop {
    let t = 0.02;
    let p = d.friction.viscous.pos / j;
    let lead = d.km / d.friction.viscous.pos * (t - (1.0 - (-p * t).exp()) / p);
    let k = symdyn_runtime::dvl_gain_for_real_pole(0.384, 0.1, 1.0).unwrap();
    DigitalVelocityLoop::new(t, k / (lead * 3.0 / (2.0 * t)), 0.85)
}

/// Joint 6's viscous friction alone.
pub const J6_VISCOUS: Friction = Friction::viscous(3.67e-5);

/// Every entry of `got` is `want`'s to `tol` relative to the larger of 1 and `want`'s
/// largest entry.
pub fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    let scale = want.iter().fold(1.0_f64, |m, w| m.max(w.abs()));
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol * scale, "{what}: {g} vs {w} (scale {scale})");
    }
}

/// `|got − want| ≤ tol`, an absolute tolerance.
pub fn within(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: {got} vs {want} (difference {:e}, tolerance {tol:e})",
        got - want
    );
}

/// A complex number as `(re, im)`.
pub type Z = (f64, f64);

pub fn zadd(a: Z, b: Z) -> Z {
    (a.0 + b.0, a.1 + b.1)
}

pub fn zmul(a: Z, b: Z) -> Z {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

pub fn zdiv(a: Z, b: Z) -> Z {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

pub fn zscale(a: Z, k: f64) -> Z {
    (a.0 * k, a.1 * k)
}

pub fn zpow(a: Z, n: u32) -> Z {
    (0..n).fold((1.0, 0.0), |acc, _| zmul(acc, a))
}

pub fn zabs(a: Z) -> f64 {
    a.0.hypot(a.1)
}

/// `p(z)` for real coefficients, highest power first.
pub fn poly_eval(p: &[f64], z: Z) -> Z {
    p.iter().fold((0.0, 0.0), |acc, &k| zadd(zmul(acc, z), (k, 0.0)))
}

/// The product of two polynomials, highest power first.
pub fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// The sum of two polynomials, highest power first.
pub fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut out = vec![0.0; n];
    for (i, x) in a.iter().enumerate() {
        out[n - a.len() + i] += x;
    }
    for (i, x) in b.iter().enumerate() {
        out[n - b.len() + i] += x;
    }
    out
}

/// Π (z − p), real coefficients (the imaginary parts cancel for conjugate sets).
pub fn poly_from_roots(roots: &[symdyn_runtime::Complex]) -> Vec<f64> {
    let mut p: Vec<Z> = vec![(1.0, 0.0)];
    for r in roots.iter().map(|r| (r.re, r.im)) {
        let mut next = vec![(0.0, 0.0); p.len() + 1];
        for (i, &x) in p.iter().enumerate() {
            next[i] = zadd(next[i], x);
            next[i + 1] = zadd(next[i + 1], zscale(zmul(x, r), -1.0));
        }
        p = next;
    }
    p.iter().map(|x| x.0).collect()
}
