//! The fixation visual loop's single-rate model (book §6.4, eqs. 6.39–6.45): vision at
//! `Tv` = 20 ms, the centroid one field late (`V(z) = Klens/z`), the robot integrating the
//! velocity demand with one more sample of delay, so that `xr/xt = K/(z³ − z² + K)` with
//! `K = Kp·Klens·Tv/Tr`.

use crate::vision::Camera;
use crate::vision::{Compensator, MAX_ORDER};

/// The loop's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleRate {
    /// The camera (lens gain and the rasterising measurement).
    pub camera: Camera,
    /// The proportional gain per field, rad per pixel (`Kp·Tv/Tr`; the book: 1.3e-4 · 20/14).
    pub kp: f64,
    /// The compensator (a gain of `kp` unless replaced).
    pub compensator: Compensator,
    /// Field period, s.
    pub period: f64,
    /// Camera (robot) bearing, rad.
    pub xr: f64,
    measured: f64,
    demand: f64,
    moving: f64,
    seen: bool,
}

impl SingleRate {
    /// The loop at rest with camera `camera` and per-field gain `kp`.
    pub fn new(camera: Camera, kp: f64) -> SingleRate {
        SingleRate {
            camera,
            kp,
            compensator: Compensator::proportional(kp),
            period: 0.02,
            xr: 0.0,
            measured: 0.0,
            demand: 0.0,
            moving: 0.0,
            seen: false,
        }
    }

    /// Fields from a target step to the first camera motion, for this loop started at rest
    /// (its own state is not touched); `None` if it never moves within 100 fields.
    pub fn latency_fields(&self) -> Option<usize> {
        let mut probe = SingleRate::new(self.camera, self.kp);
        probe.compensator = self.compensator.reset();
        probe.period = self.period;
        (0..100).find(|_| {
            probe.field(1e-3);
            probe.xr != 0.0
        })
    }

    /// `K = kp·Klens`, the loop gain of `K/(z³ − z² + K)`.
    pub fn gain(&self) -> f64 {
        self.kp * self.camera.klens
    }

    /// One field with the target at bearing `xt`: returns the pixel error the vision system
    /// reports this field (the previous field's centroid), or `None` while it has none.
    pub fn field(&mut self, xt: f64) -> Option<f64> {
        // The robot moves by last field's demand; then this field's demand from the
        // centroid measured one field ago; then the camera exposes the scene.
        // The robot completes the move it was given a field ago (its one-step integration
        // delay, eq. 6.31) and takes this field's demand, computed from the centroid the
        // vision system reports now (measured a field ago); then the camera exposes.
        let reported = self.seen.then_some(self.measured);
        self.xr += self.moving;
        self.moving = self.demand;
        self.demand = self.compensator.update(reported.unwrap_or(0.0));
        match self.camera.measure(xt - self.xr, 0.0) {
            Some((px, _)) => {
                self.measured = px;
                self.seen = true;
            }
            None => self.seen = false,
        }
        reported
    }

    /// The closed-loop poles: roots of `R(z)·z²(z − 1) + Klens·S(z)` for the compensator
    /// `S/R` of order `n` (in positive powers); for a gain, those of `z³ − z² + K`.
    /// Returns them and their count (`n + 3`).
    pub fn poles(&self) -> ([crate::linalg::Complex; 15], usize) {
        let (s, r, n) = self.compensator.polynomials();
        // R(z)·(z³ − z²): degree n + 3, highest power first.
        let mut ch = [0.0; MAX_ORDER + 4];
        for (i, ri) in r[..=n].iter().enumerate() {
            ch[i] += ri;
            ch[i + 1] -= ri;
        }
        for (i, si) in s[..=n].iter().enumerate() {
            ch[3 + i] += self.camera.klens * si;
        }
        let mut out = [crate::linalg::Complex::default(); 15];
        let m = crate::linalg::roots(&ch[..n + 4], &mut out);
        (out, m)
    }

    /// The dominant (largest-modulus) pole.
    pub fn dominant_pole(&self) -> crate::linalg::Complex {
        let (p, n) = self.poles();
        p[..n]
            .iter()
            .copied()
            .fold(crate::linalg::Complex::default(), |a, b| if b.abs() > a.abs() { b } else { a })
    }

    /// The dominant (largest-modulus) pole as a frequency, Hz: `|ln z| / (2π T)`.
    pub fn dominant_pole_hz(&self) -> f64 {
        let p = self.dominant_pole();
        let (m, arg) = (p.abs(), libm::atan2(p.im, p.re));
        libm::sqrt(libm::log(m) * libm::log(m) + arg * arg) / (core::f64::consts::TAU * self.period)
    }
}

/// The sampler delay of the original multi-rate loop (§6.4, eqs. 6.35–6.38): vision results
/// every `tv`, robot setpoints every `tr`, the two clocks unsynchronised with the robot's
/// offset `phase` (s). Returns the mean time from a vision result to the next robot
/// setpoint (Δ21) over the pattern's repeat period, found by stepping the two clocks in
/// 1 µs ticks (both periods must be whole microseconds; at most 10 s of pattern).
pub fn multirate_mean_delay(tv: f64, tr: f64, phase: f64) -> f64 {
    let (v, r) = (libm::round(tv * 1e6) as u64, libm::round(tr * 1e6) as u64);
    if v == 0 || r == 0 || !phase.is_finite() {
        return f64::NAN;
    }
    let p = (libm::round(phase * 1e6) as i64).rem_euclid(r as i64) as u64;
    let period = lcm(v, r).min(10_000_000);
    let (mut sum, mut count) = (0u128, 0u64);
    let mut t = 0;
    while t < period {
        // The next setpoint at or after t: times p + k r.
        let tr = t % r; // p < r
        let since = if tr >= p { tr - p } else { tr + (r - p) }; // how far past the last setpoint t is
        let wait = if since == 0 { 0 } else { r - since };
        sum += u128::from(wait);
        count += 1;
        t = t.saturating_add(v);
    }
    sum as f64 / count as f64 * 1e-6
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// The least common multiple, saturating.
fn lcm(a: u64, b: u64) -> u64 {
    (a / gcd(a, b)).saturating_mul(b)
}
