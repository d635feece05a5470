//! The quintic point-to-point trajectory (book eqs. 8.1–8.8): zero velocity and
//! acceleration at both ends.

/// A quintic from `start` to `end` over `duration` seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quintic {
    /// Initial position.
    pub start: f64,
    /// Final position.
    pub end: f64,
    /// Duration, s (> 0).
    pub duration: f64,
}

impl Quintic {
    /// Position, velocity and acceleration at time `t` (held at the ends outside
    /// `[0, duration]`).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        if self.duration.is_nan() || self.duration <= 0.0 {
            return (self.end, 0.0, 0.0);
        }
        let tau = crate::linalg::clamp(t / self.duration, 0.0, 1.0);
        let d = self.end - self.start;
        let (t2, t3) = (tau * tau, tau * tau * tau);
        let s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
        let sd = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / self.duration;
        let sdd = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (self.duration * self.duration);
        let inside = t > 0.0 && t < self.duration;
        (self.start + d * s, if inside { d * sd } else { 0.0 }, if inside { d * sdd } else { 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_at_rest_and_its_derivatives_are_consistent() {
        let q = Quintic { start: 0.0, end: core::f64::consts::FRAC_PI_6, duration: 0.5 };
        assert_eq!(q.at(0.0), (0.0, 0.0, 0.0));
        let (p, v, a) = q.at(0.5);
        assert!((p - core::f64::consts::FRAC_PI_6).abs() < 1e-15 && v == 0.0 && a == 0.0);
        // Peak velocity 15/8 · d / T at the middle.
        let (_, vm, am) = q.at(0.25);
        assert!(
            (vm - 1.875 * core::f64::consts::FRAC_PI_6 / 0.5).abs() < 1e-12 && am.abs() < 1e-12
        );
        // Velocity and acceleration are the derivatives (central differences).
        let h = 1e-6;
        for t in [0.05, 0.13, 0.31, 0.44] {
            let (p1, v1, _) = q.at(t + h);
            let (p0, v0, _) = q.at(t - h);
            let (_, v, a) = q.at(t);
            assert!(((p1 - p0) / (2.0 * h) - v).abs() < 1e-6);
            assert!(((v1 - v0) / (2.0 * h) - a).abs() < 1e-5);
        }
    }
}
