//! The fixation visual loop's single-rate model (book §6.4, eqs. 6.39–6.45): vision at
//! `Tv` = 20 ms, the centroid one field late (`V(z) = Klens/z`), the robot integrating the
//! velocity demand with one more sample of delay, so that `xr/xt = K/(z³ − z² + K)` with
//! `K = Kp·Klens·Tv/Tr`.

use crate::vision::Camera;

/// The loop's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleRate {
    /// The camera (lens gain and the rasterising measurement).
    pub camera: Camera,
    /// The proportional gain per field, rad per pixel (`Kp·Tv/Tr`; the book: 1.3e-4 · 20/14).
    pub kp: f64,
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
            period: 0.02,
            xr: 0.0,
            measured: 0.0,
            demand: 0.0,
            moving: 0.0,
            seen: false,
        }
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
        self.demand = reported.map_or(0.0, |px| self.kp * px);
        match self.camera.measure(xt - self.xr, 0.0) {
            Some((px, _)) => {
                self.measured = px;
                self.seen = true;
            }
            None => self.seen = false,
        }
        reported
    }

    /// The closed-loop poles: roots of `z³ − z² + K`.
    pub fn poles(&self) -> [crate::Complex; 3] {
        let mut out = [crate::Complex::default(); 15];
        crate::roots(&[1.0, -1.0, 0.0, self.gain()], &mut out);
        [out[0], out[1], out[2]]
    }

    /// The dominant (largest-modulus) pole as a frequency, Hz: `|ln z| / (2π T)`.
    pub fn dominant_pole_hz(&self) -> f64 {
        let p = self
            .poles()
            .iter()
            .copied()
            .fold(crate::Complex::default(), |a, b| if b.abs() > a.abs() { b } else { a });
        let (m, arg) = (p.abs(), libm::atan2(p.im, p.re));
        libm::sqrt(libm::log(m) * libm::log(m) + arg * arg) / (core::f64::consts::TAU * self.period)
    }
}
