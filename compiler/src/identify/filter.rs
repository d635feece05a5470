//! Zero-phase low-pass filtering and numerical differentiation of sampled joint angles.
//!
//! [`Butterworth`] is the digital Butterworth low-pass of the bilinear transform with the
//! cut-off prewarped (so the digital filter's −3 dB point is exactly the cut-off), run as
//! second-order sections in transposed direct form II. [`Butterworth::filtfilt`] runs it
//! forward and then backward, so the phase cancels and the magnitude is squared: the
//! combined response is `1 / (1 + (f/fc)^(2·order))` (−6 dB at the cut-off). The signal is
//! extended at both ends by its odd reflection (`2 x₀ − x_k`), which continues its value
//! and slope, and each pass starts from the sections' steady state for its first input, so
//! the ends do not start from a jump.
//!
//! [`derivative`] and [`second_derivative`] are central differences (second order in the
//! step) inside and second-order one-sided differences at the two ends.

use std::f64::consts::PI;

/// One second-order section `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Section {
    b: [f64; 3],
    a: [f64; 2],
}

impl Section {
    /// The state (transposed direct form II) the section settles to for a constant input `u`.
    fn steady(&self, u: f64) -> [f64; 2] {
        let gain = (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1]);
        let y = gain * u;
        let z2 = self.b[2] * u - self.a[1] * y;
        let z1 = y - self.b[0] * u;
        [z1, z2]
    }

    fn run(&self, x: &mut [f64]) {
        let Some(&first) = x.first() else { return };
        let [mut z1, mut z2] = self.steady(first);
        for v in x.iter_mut() {
            let u = *v;
            let y = self.b[0] * u + z1;
            z1 = self.b[1] * u - self.a[0] * y + z2;
            z2 = self.b[2] * u - self.a[1] * y;
            *v = y;
        }
    }
}

/// A digital Butterworth low-pass filter (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Butterworth {
    sections: Vec<Section>,
    /// Its order.
    pub order: usize,
    /// Its −3 dB frequency (Hz).
    pub cutoff: f64,
    /// The sample rate it is designed for (Hz).
    pub rate: f64,
}

impl Butterworth {
    /// The order-`order` low-pass with −3 dB at `cutoff` Hz for samples at `rate` Hz. The
    /// cut-off must lie strictly between zero and the Nyquist frequency `rate / 2`.
    pub fn lowpass(order: usize, cutoff: f64, rate: f64) -> Result<Butterworth, String> {
        if order == 0 {
            return Err("the filter order must be at least 1".into());
        }
        if !(rate.is_finite() && rate > 0.0) {
            return Err(format!("the sample rate must be a positive number of Hz, found {rate}"));
        }
        if !(cutoff.is_finite() && cutoff > 0.0 && cutoff < 0.5 * rate) {
            return Err(format!(
                "the cut-off must lie between 0 and the Nyquist frequency {} Hz (half the sample rate {rate} Hz), found {cutoff} Hz",
                0.5 * rate
            ));
        }
        // Prewarped analog cut-off in units of 2·rate: s = (z − 1)/(z + 1).
        let k = (PI * cutoff / rate).tan();
        let k2 = k * k;
        let mut sections = Vec::new();
        for i in 0..order / 2 {
            // The pair of analog poles at angle π(2i + 1)/(2·order) from the imaginary axis.
            let q = 1.0 / (2.0 * (PI * (2 * i + 1) as f64 / (2 * order) as f64).sin());
            let norm = 1.0 / (1.0 + k / q + k2);
            let b0 = k2 * norm;
            sections.push(Section {
                b: [b0, 2.0 * b0, b0],
                a: [2.0 * (k2 - 1.0) * norm, (1.0 - k / q + k2) * norm],
            });
        }
        if order % 2 == 1 {
            let b0 = k / (1.0 + k);
            sections.push(Section { b: [b0, b0, 0.0], a: [(k - 1.0) / (k + 1.0), 0.0] });
        }
        Ok(Butterworth { sections, order, cutoff, rate })
    }

    /// The magnitude of one (forward) pass at `f` Hz: `|H(e^{iωT})|`.
    pub fn gain(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f / self.rate;
        let z1 = nalgebra::Complex::new(w.cos(), -w.sin());
        let z2 = z1 * z1;
        self.sections
            .iter()
            .map(|s| {
                let num = z1 * s.b[1] + z2 * s.b[2] + s.b[0];
                let den = z1 * s.a[0] + z2 * s.a[1] + 1.0;
                (num / den).norm()
            })
            .product()
    }

    /// How many samples the ends are extended by in [`filtfilt`](Self::filtfilt): six
    /// periods of the cut-off frequency, capped by the signal's length.
    pub fn padding(&self, len: usize) -> usize {
        let pad = (6.0 * self.rate / self.cutoff).ceil() as usize + 3 * self.order;
        pad.min(len.saturating_sub(1))
    }

    /// The signal filtered forward and backward (zero phase, magnitude squared).
    pub fn filtfilt(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        if n < 2 {
            return x.to_vec();
        }
        let pad = self.padding(n);
        let mut ext = Vec::with_capacity(n + 2 * pad);
        ext.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
        ext.extend_from_slice(x);
        ext.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
        for pass in 0..2 {
            for s in &self.sections {
                s.run(&mut ext);
            }
            if pass == 0 {
                ext.reverse();
            }
        }
        ext.reverse();
        ext[pad..pad + n].to_vec()
    }
}

/// The first derivative of `x` sampled every `dt`: `(x[k+1] − x[k−1]) / 2dt` inside,
/// `(∓3x₀ ± 4x₁ ∓ x₂) / 2dt` at the ends (all second order in `dt`). Needs three samples
/// (fewer give zeros or a plain difference).
pub fn derivative(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    match n {
        0 => Vec::new(),
        1 => vec![0.0],
        2 => vec![(x[1] - x[0]) / dt; 2],
        _ => (0..n)
            .map(|k| {
                if k == 0 {
                    (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * dt)
                } else if k == n - 1 {
                    (3.0 * x[n - 1] - 4.0 * x[n - 2] + x[n - 3]) / (2.0 * dt)
                } else {
                    (x[k + 1] - x[k - 1]) / (2.0 * dt)
                }
            })
            .collect(),
    }
}

/// The second derivative of `x` sampled every `dt`: `(x[k+1] − 2x[k] + x[k−1]) / dt²`
/// inside, `(2x₀ − 5x₁ + 4x₂ − x₃) / dt²` (and its mirror) at the ends (second order).
/// Needs four samples (fewer give zeros or the three-point value everywhere).
pub fn second_derivative(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    let h2 = dt * dt;
    match n {
        0..=2 => vec![0.0; n],
        3 => vec![(x[2] - 2.0 * x[1] + x[0]) / h2; 3],
        _ => (0..n)
            .map(|k| {
                if k == 0 {
                    (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) / h2
                } else if k == n - 1 {
                    (2.0 * x[n - 1] - 5.0 * x[n - 2] + 4.0 * x[n - 3] - x[n - 4]) / h2
                } else {
                    (x[k + 1] - 2.0 * x[k] + x[k - 1]) / h2
                }
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_response_is_butterworths() {
        for order in [1, 2, 3, 4, 5] {
            let f = Butterworth::lowpass(order, 10.0, 200.0).unwrap();
            assert!((f.gain(0.0) - 1.0).abs() < 1e-12, "dc gain, order {order}");
            assert!((f.gain(10.0) - 0.5f64.sqrt()).abs() < 1e-12, "-3 dB at fc, order {order}");
            // The bilinear Butterworth: |H|² = 1 / (1 + (tan(πf/fs) / tan(πfc/fs))^2n).
            for freq in [0.5, 1.0, 5.0, 20.0, 40.0, 90.0] {
                let r = (PI * freq / 200.0).tan() / (PI * 10.0 / 200.0).tan();
                let want = 1.0 / (1.0 + r.powi(2 * order as i32)).sqrt();
                assert!(
                    (f.gain(freq) - want).abs() < 1e-12,
                    "order {order} at {freq} Hz: {} vs {want}",
                    f.gain(freq)
                );
            }
        }
        assert!(Butterworth::lowpass(4, 50.0, 100.0).is_err());
        assert!(Butterworth::lowpass(4, 0.0, 100.0).is_err());
        assert!(Butterworth::lowpass(0, 1.0, 100.0).is_err());
    }

    #[test]
    fn filtfilt_has_no_phase_and_squares_the_magnitude() {
        let rate = 100.0;
        let f = Butterworth::lowpass(4, 5.0, rate).unwrap();
        let n = 2000;
        for freq in [1.0, 5.0, 8.0] {
            let x: Vec<f64> = (0..n).map(|k| (2.0 * PI * freq * k as f64 / rate).sin()).collect();
            let y = f.filtfilt(&x);
            let g = f.gain(freq).powi(2);
            // Away from the ends the output is the input times |H|², in phase.
            for k in 300..n - 300 {
                assert!(
                    (y[k] - g * x[k]).abs() < 1e-6,
                    "{freq} Hz at {k}: {} vs {}",
                    y[k],
                    g * x[k]
                );
            }
        }
        // A constant passes unchanged, ends included; a ramp too away from the ends (at the
        // ends the sections start from a constant's steady state, and the transient of the
        // ramp's lag has not quite died in the padding).
        for (a, b) in f.filtfilt(&[2.5; 50]).iter().zip([2.5; 50]) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        let ramp: Vec<f64> = (0..1000).map(|k| 1.0 + 0.1 * k as f64).collect();
        for (k, (a, b)) in f.filtfilt(&ramp).iter().zip(&ramp).enumerate() {
            let tol = if (100..900).contains(&k) { 1e-9 } else { 1e-5 };
            assert!((a - b).abs() < tol, "{k}: {a} vs {b}");
        }
    }

    #[test]
    fn differences_are_exact_on_quadratics_and_cubics() {
        let dt = 0.1;
        let x: Vec<f64> = (0..10).map(|k| (k as f64 * dt).powi(2) * 3.0 - k as f64 * dt).collect();
        for (k, d) in derivative(&x, dt).iter().enumerate() {
            assert!((d - (6.0 * k as f64 * dt - 1.0)).abs() < 1e-9, "{k}: {d}");
        }
        let c: Vec<f64> = (0..10).map(|k| (k as f64 * dt).powi(3)).collect();
        for (k, d) in second_derivative(&c, dt).iter().enumerate() {
            assert!((d - 6.0 * k as f64 * dt).abs() < 1e-9, "{k}: {d}");
        }
    }
}
