//! Complex numbers and polynomial roots (Durand–Kerner), for the closed-loop poles of the
//! linear loop models.

/// A complex number.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    pub(crate) fn mul(self, o: Complex) -> Complex {
        Complex { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
    pub(crate) fn sub(self, o: Complex) -> Complex {
        Complex { re: self.re - o.re, im: self.im - o.im }
    }
    pub(crate) fn add(self, o: Complex) -> Complex {
        Complex { re: self.re + o.re, im: self.im + o.im }
    }
    pub(crate) fn div(self, o: Complex) -> Complex {
        let d = o.re * o.re + o.im * o.im;
        if d == 0.0 {
            return Complex::default();
        }
        Complex {
            re: (self.re * o.re + self.im * o.im) / d,
            im: (self.im * o.re - self.re * o.im) / d,
        }
    }
    /// The modulus.
    pub fn abs(self) -> f64 {
        libm::hypot(self.re, self.im)
    }
}

/// The roots of `c[0] zⁿ + c[1] zⁿ⁻¹ + … + c[n]` (`n ≤ 15`), written into `out[..n]`;
/// returns `n`. Leading zero coefficients are skipped.
pub fn roots(c: &[f64], out: &mut [Complex; 15]) -> usize {
    let mut start = 0;
    while start < c.len() && c[start] == 0.0 {
        start += 1;
    }
    let c = &c[start..];
    if c.len() < 2 {
        return 0;
    }
    let n = (c.len() - 1).min(15);
    let lead = c[0];
    let eval = |z: Complex| {
        let mut acc = Complex { re: c[0] / lead, im: 0.0 };
        for &k in &c[1..=n] {
            acc = acc.mul(z).add(Complex { re: k / lead, im: 0.0 });
        }
        acc
    };
    let seed = Complex { re: 0.4, im: 0.9 };
    let mut z = Complex { re: 1.0, im: 0.0 };
    for o in out.iter_mut().take(n) {
        *o = z;
        z = z.mul(seed);
    }
    for _ in 0..500 {
        let mut change: f64 = 0.0;
        for i in 0..n {
            let mut den = Complex { re: 1.0, im: 0.0 };
            for j in 0..n {
                if i != j {
                    den = den.mul(out[i].sub(out[j]));
                }
            }
            let step = eval(out[i]).div(den);
            out[i] = out[i].sub(step);
            change = change.max(step.abs());
        }
        if change < 1e-15 {
            break;
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_a_known_polynomial() {
        // (z − 0.5)(z + 2)(z² + 1) = z⁴ + 1.5 z³ + 0 z² + 1.5 z − 1
        let mut out = [Complex::default(); 15];
        let n = roots(&[1.0, 1.5, 0.0, 1.5, -1.0], &mut out);
        assert_eq!(n, 4);
        let want = [(0.5, 0.0), (-2.0, 0.0), (0.0, 1.0), (0.0, -1.0)];
        for (re, im) in want {
            assert!(
                out[..n].iter().any(|r| (r.re - re).abs() < 1e-12 && (r.im - im).abs() < 1e-12),
                "{re} {im}"
            );
        }
    }
}
