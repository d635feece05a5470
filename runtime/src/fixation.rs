//! The fixation visual loop's single-rate model (book §6.4, eqs. 6.39–6.45): vision at
//! `Tv` = 20 ms, the centroid one field late (`V(z) = Klens/z`), the robot integrating the
//! velocity demand with one more sample of delay, so that `xr/xt = K/(z³ − z² + K)` with
//! `K = Kp·Klens·Tv/Tr`.

use crate::vision::Camera;

/// A discrete compensator `D(z) = (b0 + b1 z⁻¹ + b2 z⁻² + b3 z⁻³)/(1 + a1 z⁻¹ + a2 z⁻² + a3 z⁻³)`
/// from pixel error to the robot's per-field move (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compensator {
    /// Numerator, `b0 … b3`.
    pub b: [f64; 4],
    /// Denominator, `1, a1 … a3` (`a[0]` is taken as 1).
    pub a: [f64; 4],
    e: [f64; 3],
    u: [f64; 3],
}

impl Compensator {
    /// A pure gain (rad per pixel per field).
    pub fn proportional(k: f64) -> Compensator {
        Compensator { b: [k, 0.0, 0.0, 0.0], a: [1.0, 0.0, 0.0, 0.0], e: [0.0; 3], u: [0.0; 3] }
    }

    /// The PID of eqs. 7.12–7.13 written by its zeros: `g (z − z1)(z − z2) / (z (z − 1))`
    /// (the integrator's pole at 1, the derivative's at 0).
    pub fn pid(g: f64, z1: f64, z2: f64) -> Compensator {
        Compensator {
            b: [g, -g * (z1 + z2), g * z1 * z2, 0.0],
            a: [1.0, -1.0, 0.0, 0.0],
            e: [0.0; 3],
            u: [0.0; 3],
        }
    }

    /// The same compensator with its history cleared.
    pub fn reset(&self) -> Compensator {
        Compensator { e: [0.0; 3], u: [0.0; 3], ..*self }
    }

    /// One sample.
    pub fn update(&mut self, e: f64) -> f64 {
        let u =
            self.b[0] * e + self.b[1] * self.e[0] + self.b[2] * self.e[1] + self.b[3] * self.e[2]
                - self.a[1] * self.u[0]
                - self.a[2] * self.u[1]
                - self.a[3] * self.u[2];
        let u = if u.is_finite() { u } else { 0.0 };
        self.e = [e, self.e[0], self.e[1]];
        self.u = [u, self.u[0], self.u[1]];
        u
    }
}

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

    /// The closed-loop poles: roots of `A(z)·z²(z − 1) + Klens·B(z)` for the compensator
    /// `B/A` (in positive powers); for a gain, those of `z³ − z² + K`. Returns them and
    /// their count.
    pub fn poles(&self) -> ([crate::Complex; 15], usize) {
        let (b, a) = (self.compensator.b, self.compensator.a);
        // A(z) z²(z − 1) = (z³ + a1 z² + a2 z + a3)(z³ − z²): degree 6, highest power first.
        let plant = [1.0, -1.0, 0.0, 0.0];
        let mut ch = [0.0; 7];
        for (i, ai) in [1.0, a[1], a[2], a[3]].iter().enumerate() {
            for (j, pj) in plant.iter().enumerate() {
                ch[i + j] += ai * pj;
            }
        }
        for (i, bi) in b.iter().enumerate() {
            ch[3 + i] += self.camera.klens * bi;
        }
        let mut out = [crate::Complex::default(); 15];
        let n = crate::roots(&ch, &mut out);
        // Drop the roots at zero that the common z³ factor of a pure gain adds.
        let mut kept = [crate::Complex::default(); 15];
        let mut m = 0;
        for r in &out[..n] {
            if r.abs() > 1e-6 {
                kept[m] = *r;
                m += 1;
            }
        }
        (kept, m)
    }

    /// The dominant (largest-modulus) pole.
    pub fn dominant_pole(&self) -> crate::Complex {
        let (p, n) = self.poles();
        p[..n]
            .iter()
            .copied()
            .fold(crate::Complex::default(), |a, b| if b.abs() > a.abs() { b } else { a })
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
    let (mut sum, mut count) = (0u64, 0u64);
    let mut t = 0;
    while t < period {
        // The next setpoint at or after t: times p + k r.
        let since = (t + r - p % r) % r; // how far past the last setpoint t is
        let wait = if since == 0 { 0 } else { r - since };
        sum += wait;
        count += 1;
        t += v;
    }
    sum as f64 / count as f64 * 1e-6
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

fn lcm(a: u64, b: u64) -> u64 {
    a / gcd(a, b) * b
}
