//! Frequency responses by correlation: the sweep, whole periods, the first harmonic and
//! the −3 dB corner.

/// The first harmonic of a response to `sin(ωt)`: gain and phase by correlation over
/// whole periods.
pub(crate) struct Correlator {
    w: f64,
    sin: f64,
    cos: f64,
    n: f64,
}

impl Correlator {
    pub(crate) fn new(f: f64) -> Correlator {
        Correlator { w: std::f64::consts::TAU * f, sin: 0.0, cos: 0.0, n: 0.0 }
    }

    pub(crate) fn add(&mut self, t: f64, y: f64) {
        self.sin += y * (self.w * t).sin();
        self.cos += y * (self.w * t).cos();
        self.n += 1.0;
    }

    /// `(gain in dB, phase in degrees)` for an input of `amplitude`.
    pub(crate) fn result(&self, amplitude: f64) -> (f64, f64) {
        let (a, b) = (2.0 * self.sin / self.n, 2.0 * self.cos / self.n);
        (20.0 * ((a * a + b * b).sqrt() / amplitude).log10(), b.atan2(a).to_degrees())
    }
}

/// Where a swept gain (rows `[f, dB, …]`, rising `f`) first falls below `level` dB:
/// interpolated linearly in log f between the two sweep points that bracket it.
pub(crate) fn corner(rows: &[Vec<f64>], level: f64) -> f64 {
    rows.windows(2).find(|w| w[0][1] >= level && w[1][1] < level).map_or(f64::NAN, |w| {
        let (f0, g0, f1, g1) = (w[0][0].ln(), w[0][1], w[1][0].ln(), w[1][1]);
        (f0 + (f1 - f0) * (g0 - level) / (g0 - g1)).exp()
    })
}

/// A run of `duration` s, `duration ≥ min_s` and at least `min_periods` periods of `f`,
/// made a whole number of periods and a multiple of `parts` of them, so a correlation
/// from `duration / parts` to the end spans whole periods.
pub(crate) fn whole_periods(f: f64, min_s: f64, min_periods: f64, parts: f64) -> f64 {
    let n = (min_s * f).max(min_periods);
    (n / parts).ceil() * parts / f
}

/// Frequencies from `lo` to `hi` Hz, `n` of them, evenly on a log scale.
pub(crate) fn sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_corner_is_interpolated_between_sweep_points() {
        // A first-order lag with its −3.01 dB point at 7 Hz, swept coarsely (16 points
        // over 0.1–20 Hz, about 40 % apart).
        let fc = 7.0;
        let rows: Vec<Vec<f64>> = super::sweep(0.1, 20.0, 16)
            .map(|f| vec![f, -10.0 * (1.0 + (f / fc).powi(2)).log10()])
            .collect();
        let got = super::corner(&rows, -10.0 * 2f64.log10());
        assert!((got / fc - 1.0).abs() < 0.03, "{got} Hz");
        assert!(super::corner(&rows, -100.0).is_nan());
        // Whole periods: 12 of them at 0.5 Hz, and a multiple of 3 past 12 at 30 Hz.
        assert_eq!(super::whole_periods(0.5, 1.0, 12.0, 3.0), 24.0);
        let n = super::whole_periods(30.0, 1.0, 12.0, 3.0) * 30.0;
        assert!((n - 30.0).abs() < 1e-9, "{n}");
    }

    #[test]
    fn the_correlator_reads_gain_and_phase_of_a_sinusoid() {
        let (f, gain, phase) = (3.0, 0.25, -40f64);
        let mut c = super::Correlator::new(f);
        let w = std::f64::consts::TAU * f;
        for k in 0..10_000 {
            let t = k as f64 * (2.0 / f) / 10_000.0; // two whole periods
            c.add(t, 2.0 * gain * (w * t + phase.to_radians()).sin() + 0.7);
        }
        let (db, ph) = c.result(2.0);
        assert!((db - 20.0 * gain.log10()).abs() < 1e-3, "{db}");
        assert!((ph - phase).abs() < 0.05, "{ph}");
    }
}
