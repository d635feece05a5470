//! Discrete compensators of the visual loop (book §7.3): a transfer function `D(z)` run as a
//! difference equation, and its designs — a gain, the PID of eqs. 7.12–7.13, and pole
//! placement by the Diophantine equation (Åström & Wittenmark), which is how eq. 7.23 was
//! designed.

use crate::linalg::Complex;

/// The highest compensator order held.
pub const MAX_ORDER: usize = 8;

/// A discrete compensator `D(z) = (b0 + b1 z⁻¹ + … + b8 z⁻⁸)/(1 + a1 z⁻¹ + … + a8 z⁻⁸)`
/// from pixel error to the robot's per-field move (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compensator {
    /// Numerator, `b0 … b8`.
    pub b: [f64; MAX_ORDER + 1],
    /// Denominator, `1, a1 … a8` (`a[0]` is taken as 1).
    pub a: [f64; MAX_ORDER + 1],
    e: [f64; MAX_ORDER],
    u: [f64; MAX_ORDER],
}

impl Compensator {
    /// A pure gain (rad per pixel per field).
    pub fn proportional(k: f64) -> Compensator {
        let mut b = [0.0; MAX_ORDER + 1];
        b[0] = k;
        Compensator::raw(b, unit())
    }

    /// The PID of eqs. 7.12–7.13 written by its zeros: `g (z − z1)(z − z2) / (z (z − 1))`
    /// (the integrator's pole at 1, the derivative's at 0).
    pub fn pid(g: f64, z1: f64, z2: f64) -> Compensator {
        let mut b = [0.0; MAX_ORDER + 1];
        b[..3].copy_from_slice(&[g, -g * (z1 + z2), g * z1 * z2]);
        let mut a = unit();
        a[1] = -1.0;
        Compensator::raw(b, a)
    }

    /// `S(z)/R(z)` from polynomial coefficients in positive powers, highest first. `None`
    /// unless it is proper (`deg S ≤ deg R ≤ 8`), `R`'s leading coefficient is non-zero
    /// and every coefficient is finite.
    pub fn from_polynomials(s: &[f64], r: &[f64]) -> Option<Compensator> {
        let s = trim(s);
        let r = trim(r);
        if r.is_empty() || r.len() > MAX_ORDER + 1 || s.len() > r.len() {
            return None;
        }
        if !s.iter().chain(r).all(|x| x.is_finite()) {
            return None;
        }
        let n = r.len() - 1;
        let lead = r[0];
        let (mut b, mut a) = ([0.0; MAX_ORDER + 1], [0.0; MAX_ORDER + 1]);
        for (i, &ri) in r.iter().enumerate() {
            a[i] = ri / lead;
        }
        // s0 z^m + … over z^n: in z⁻¹ the first n − m numerator taps are zero.
        let shift = n + 1 - s.len();
        for (i, &si) in s.iter().enumerate() {
            b[shift + i] = si / lead;
        }
        Some(Compensator::raw(b, a))
    }

    fn raw(b: [f64; MAX_ORDER + 1], a: [f64; MAX_ORDER + 1]) -> Compensator {
        Compensator { b, a, e: [0.0; MAX_ORDER], u: [0.0; MAX_ORDER] }
    }

    /// The order `n`: the last non-zero tap of numerator or denominator.
    pub fn order(&self) -> usize {
        (1..=MAX_ORDER).rev().find(|&i| self.b[i] != 0.0 || self.a[i] != 0.0).unwrap_or(0)
    }

    /// `(S, R, n)`: numerator and denominator in positive powers (`z^n` first, so each is
    /// `[..=n]`), and the order `n`.
    pub fn polynomials(&self) -> ([f64; MAX_ORDER + 1], [f64; MAX_ORDER + 1], usize) {
        let n = self.order();
        let (mut s, mut r) = ([0.0; MAX_ORDER + 1], [0.0; MAX_ORDER + 1]);
        s[..=n].copy_from_slice(&self.b[..=n]);
        r[..=n].copy_from_slice(&self.a[..=n]);
        r[0] = 1.0;
        (s, r, n)
    }

    /// The same compensator with its history cleared.
    pub fn reset(&self) -> Compensator {
        Compensator::raw(self.b, self.a)
    }

    /// One sample: the output for input `e`. A non-finite result is replaced by 0.
    pub fn update(&mut self, e: f64) -> f64 {
        let mut u = self.b[0] * e;
        for i in 0..MAX_ORDER {
            u += self.b[i + 1] * self.e[i] - self.a[i + 1] * self.u[i];
        }
        let u = if u.is_finite() { u } else { 0.0 };
        self.e.copy_within(0..MAX_ORDER - 1, 1);
        self.u.copy_within(0..MAX_ORDER - 1, 1);
        self.e[0] = e;
        self.u[0] = u;
        u
    }
}

fn unit() -> [f64; MAX_ORDER + 1] {
    let mut a = [0.0; MAX_ORDER + 1];
    a[0] = 1.0;
    a
}

fn trim(p: &[f64]) -> &[f64] {
    let k = p.iter().position(|&x| x != 0.0).unwrap_or(p.len());
    &p[k..]
}

/// Largest linear system [`place`] solves.
const MAX_UNKNOWNS: usize = 2 * MAX_ORDER;

/// Pole placement (Åström & Wittenmark's polynomial design) for the plant `B(z)/A(z)`
/// (coefficients in positive powers, highest first; `deg B < deg A`): the controller
/// `S/R` with `R = (z − 1)^integrators · R1` that solves the Diophantine equation
/// `A R + B S = Acl`, with the closed loop's poles at `poles` (complex ones given with their
/// conjugates) and, to fill the order the design needs, the rest at the origin (deadbeat).
///
/// The minimal-degree solution: with `N = deg A + integrators`, `R1` is monic of degree
/// `N − 1 − integrators`, `S` has degree `N − 1`, and the closed loop has
/// `2N − 1 − integrators` poles. `None` if more poles are asked than that, the controller
/// would exceed [`MAX_ORDER`], `A` and `B` share a root (the system is singular) or the
/// numbers are not finite.
///
/// For the single-rate fixation plant `Klens/(z²(z − 1))` with one added integrator and
/// poles at `0.6 ± 0.4j, 0.4, 0` this gives `R = z³ − 0.6z² + 0.4z − 0.8`, the printed
/// denominator of eq. 7.23.
pub fn place(a: &[f64], b: &[f64], integrators: usize, poles: &[Complex]) -> Option<Compensator> {
    let (a, b) = (trim(a), trim(b));
    if a.len() < 2 || b.is_empty() || b.len() >= a.len() || a[0] == 0.0 {
        return None;
    }
    // A' = A (z − 1)^t, highest power first.
    let mut ap = [0.0; MAX_UNKNOWNS + 2];
    let mut deg = a.len() - 1;
    if integrators > MAX_ORDER || deg + integrators > MAX_ORDER {
        return None;
    }
    for (i, &ai) in a.iter().enumerate() {
        ap[i] = ai / a[0];
    }
    for _ in 0..integrators {
        for i in (1..=deg + 1).rev() {
            ap[i] -= ap[i - 1];
        }
        deg += 1;
    }
    let big_n = deg;
    let (r_deg, s_deg) = (big_n - 1 - integrators, big_n - 1);
    let cl_deg = big_n + r_deg;
    if poles.len() > cl_deg || r_deg + integrators > MAX_ORDER {
        return None;
    }
    // Acl from the poles (real coefficients; imaginary residue dropped).
    let mut acl = [Complex::default(); MAX_UNKNOWNS + 2];
    acl[0] = Complex { re: 1.0, im: 0.0 };
    for (k, p) in poles.iter().enumerate() {
        for i in (1..=k + 1).rev() {
            let prev = acl[i - 1];
            acl[i] = Complex {
                re: acl[i].re - (prev.re * p.re - prev.im * p.im),
                im: acl[i].im - (prev.re * p.im + prev.im * p.re),
            };
        }
    }
    // Unknowns x = [r1 … r_{r_deg}, s0 … s_{s_deg}]; equations: coefficients of z^(cl_deg−1) … z^0.
    let unknowns = r_deg + s_deg + 1;
    let mut m = [[0.0; MAX_UNKNOWNS + 1]; MAX_UNKNOWNS];
    let b_deg = b.len() - 1;
    for (row, eq) in m.iter_mut().enumerate().take(cl_deg) {
        let power_index = row + 1; // index into the cl_deg+1 coefficient vector
        // R1's leading 1 times A': A'[power_index].
        eq[unknowns] = acl[power_index].re - ap[power_index];
        for (i, cell) in eq.iter_mut().enumerate().take(r_deg) {
            // r_{i+1} z^(r_deg−1−i) · A' contributes A'[power_index − (i+1)].
            let j = power_index as isize - (i as isize + 1);
            if (0..=big_n as isize).contains(&j) {
                *cell = ap[j as usize];
            }
        }
        for i in 0..=s_deg {
            // s_i z^(s_deg−i) · B: B[k] has power b_deg − k; the product's index in the
            // cl_deg vector is cl_deg − (s_deg − i + b_deg − k).
            let offset = cl_deg - (s_deg - i + b_deg);
            if power_index >= offset && power_index - offset < b.len() {
                eq[r_deg + i] = b[power_index - offset] / a[0];
            }
        }
    }
    let x = crate::linalg::solve_augmented(&mut m, unknowns)?;
    let mut r = [0.0; MAX_ORDER + 1];
    r[0] = 1.0;
    r[1..=r_deg].copy_from_slice(&x[..r_deg]);
    let mut rdeg = r_deg;
    for _ in 0..integrators {
        for i in (1..=rdeg + 1).rev() {
            r[i] -= r[i - 1];
        }
        rdeg += 1;
    }
    Compensator::from_polynomials(&x[r_deg..unknowns], &r[..=rdeg])
}

/// The damping factor of a discrete pole `z` (its `s = ln z / T`): `−ln|z| / |ln z|`; 1 for
/// a pole on the positive real axis inside the unit circle, 0 on the unit circle.
pub fn damping(z: Complex) -> f64 {
    if z.abs() < 1e-12 {
        return 1.0;
    }
    let (m, arg) = (libm::log(z.abs()), libm::atan2(z.im, z.re));
    let n = libm::sqrt(m * m + arg * arg);
    if n > 0.0 { -m / n } else { 1.0 }
}

/// The proportional gain `K` that gives the closed loop `A + K B` of the plant `B/A`
/// (positive powers, highest first, `deg B < deg A ≤ 8`) a dominant (largest-modulus) pole
/// pair of damping `zeta` (0 < ζ < 1), by bisection on the gain from zero: the root-locus
/// design of Fig. 7.18. A real dominant pole counts as ζ = 1, an unstable loop as ζ < 0.
/// `None` if no gain does it.
pub fn gain_for_damping(a: &[f64], b: &[f64], zeta: f64) -> Option<f64> {
    let (a, b) = (trim(a), trim(b));
    if a.len() < 2 || b.is_empty() || b.len() >= a.len() || a.len() > MAX_ORDER + 1 {
        return None;
    }
    if !(zeta > 0.0 && zeta < 1.0 && a.iter().chain(b).all(|x| x.is_finite())) {
        return None;
    }
    let least = |k: f64| {
        let mut ch = [0.0; MAX_ORDER + 1];
        ch[..a.len()].copy_from_slice(a);
        let off = a.len() - b.len();
        for (i, bi) in b.iter().enumerate() {
            ch[off + i] += k * bi;
        }
        let mut out = [Complex::default(); 15];
        let n = crate::linalg::roots(&ch[..a.len()], &mut out);
        let dominant = out[..n]
            .iter()
            .copied()
            .fold(Complex::default(), |x, y| if y.abs() > x.abs() { y } else { x });
        if dominant.abs() > 1.0 + 1e-9 {
            -1.0
        } else if libm::fabs(dominant.im) > 1e-9 {
            damping(dominant)
        } else {
            1.0
        }
    };
    // The gain's sign is the one that moves the poles into the unit circle's interior.
    // Scan the gain upwards for the first bracket [stable with ζ above, ζ at or below].
    let sign = if b[0] / a[0] >= 0.0 { 1.0 } else { -1.0 };
    let (mut lo, mut hi) = (f64::NAN, f64::NAN);
    let mut k = 1e-12;
    while k < 1e12 {
        let z = least(sign * k);
        if z > zeta {
            lo = k;
        } else if lo.is_finite() {
            hi = k;
            break;
        }
        k *= 1.5;
    }
    if !hi.is_finite() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if least(sign * mid) > zeta {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(sign * 0.5 * (lo + hi))
}

/// The closed-loop poles of the plant `B/A` (positive powers, highest first,
/// `deg B < deg A`, `deg A + order ≤ 15`) under the compensator `d`: the roots of
/// `A·R + B·S`. Written into `out`; returns their count (0 if the sizes do not fit).
pub fn closed_loop_poles(a: &[f64], b: &[f64], d: &Compensator, out: &mut [Complex; 15]) -> usize {
    let (a, b) = (trim(a), trim(b));
    let (s, r, n) = d.polynomials();
    if a.is_empty() || b.len() >= a.len() || a.len() + n > 16 {
        return 0;
    }
    let deg = a.len() - 1 + n;
    let mut ch = [0.0; 16];
    for (i, ai) in a.iter().enumerate() {
        for (j, rj) in r[..=n].iter().enumerate() {
            ch[i + j] += ai * rj;
        }
    }
    let off = a.len() - b.len();
    for (i, bi) in b.iter().enumerate() {
        for (j, sj) in s[..=n].iter().enumerate() {
            ch[off + i + j] += bi * sj;
        }
    }
    crate::linalg::roots(&ch[..=deg], out)
}
