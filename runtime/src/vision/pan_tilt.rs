//! Two-axis fixation on the wrist (book §6.3.1, eqs. 6.1–6.7; §7.5.3, Figs. 7.35–7.39):
//! joint 6 pans and joint 5 tilts a camera translated along Z6, so the camera's rates are
//! `ω_tilt = S6 θ̇5`, `ω_pan = θ̇6` (eq. 6.5) and the joint rates for a demanded pan/tilt are
//! `θ̇5 = ω_tilt / S6`, `θ̇6 = ω_pan` (eq. 6.6; the working pose has θ6 = π/2). Each
//! direction runs its own velocity feed-forward controller (eq. 7.62) and 50 Hz digital
//! axis-velocity loop on the motor. The wrist's gear coupling (eq. 2.38) turns link-5
//! motion into motor-6 motion, `θm6 = G6 θ6 + G65 θ5`; the motor-6 demand is corrected for
//! it explicitly, `ω_m6 = G6 θ̇6 + G65 θ̇5`, as the book does.

use crate::plant::Axis;
use crate::servo::DigitalVelocityLoop;
use crate::vision::Camera;
use crate::vision::Feedforward;

/// The pan/tilt fixation loop.
#[derive(Debug, Clone, Copy)]
pub struct PanTilt {
    /// The camera (pixel/rad).
    pub camera: Camera,
    /// The controller of the pan direction (image x).
    pub pan: Feedforward,
    /// The controller of the tilt direction (image y).
    pub tilt: Feedforward,
    /// Digital velocity loops of motors 5 and 6.
    pub dvl: [DigitalVelocityLoop; 2],
    /// Motors 5 and 6 as motor-referenced axes.
    pub motors: [Axis; 2],
    /// The coupling term `G65` of the gear matrix (motor-6 radians per link-5 radian).
    pub g65: f64,
    /// Whether the motor-6 demand is corrected for the coupling.
    pub correct_coupling: bool,
    /// Fine integration step, s.
    pub dt: f64,
    exposed: Option<(f64, f64)>,
    exposed_angles: (f64, f64),
}

/// What one field of [`PanTilt`] reported: the centroid `(x, y)` (pixels), if seen.
pub type Centroid = Option<(f64, f64)>;

impl PanTilt {
    /// The loop at rest at the working pose (θ6 = π/2, θ5 = 0) with motors 5 and 6, their
    /// velocity loops and controllers, and the coupling `g65`; the coupling is corrected.
    pub fn new(
        camera: Camera,
        (tilt, pan): (Feedforward, Feedforward),
        dvl: [DigitalVelocityLoop; 2],
        motors: [Axis; 2],
        g65: f64,
    ) -> PanTilt {
        let rest = |a: Axis| Axis { theta: 0.0, omega: 0.0, ..a };
        PanTilt {
            camera,
            pan,
            tilt,
            dvl,
            motors: [rest(motors[0]), rest(motors[1])],
            g65,
            correct_coupling: true,
            dt: 1e-4,
            exposed: None,
            exposed_angles: (0.0, 0.0),
        }
    }

    /// Link angles `(θ5, θ6 − π/2)` from the motor angles (`θ = G⁻¹ θm`), rad.
    pub fn joints(&self) -> (f64, f64) {
        let (g5, g6) = (self.motors[0].drive.gear, self.motors[1].drive.gear);
        let t5 = self.motors[0].theta / g5;
        (t5, (self.motors[1].theta - self.g65 * t5) / g6)
    }

    /// The camera's `(pan, tilt)` bearing, rad: `(θ6 − π/2, S6 θ5)` for small angles.
    pub fn bearing(&self) -> (f64, f64) {
        let (t5, t6) = self.joints();
        (t6, libm::cos(t6) * t5)
    }

    fn encoder(&self, i: usize) -> f64 {
        let a = &self.motors[i];
        let c = a.drive.count();
        if c > 0.0 { libm::floor(a.theta / c) * c } else { a.theta }
    }

    /// One field with the target at bearing `(pan, tilt)`: the vision system reports the
    /// previous exposure, both controllers and both velocity loops update, the camera
    /// exposes and the motors run a field. Returns the reported centroid.
    pub fn field(&mut self, target: (f64, f64)) -> Centroid {
        let reported = self.exposed;
        let (pan_angle, tilt_angle) = self.exposed_angles;
        let w_pan = self.pan.update(reported.map(|c| c.0), pan_angle);
        let w_tilt = self.tilt.update(reported.map(|c| c.1), tilt_angle);
        let (_, t6) = self.joints();
        let s6 = libm::cos(t6); // sin(π/2 + θ6 − π/2)
        let rate5 = if libm::fabs(s6) > 1e-3 { w_tilt / s6 } else { 0.0 };
        let rate6 = w_pan;
        let (g5, g6) = (self.motors[0].drive.gear, self.motors[1].drive.gear);
        let motor_rates =
            [g5 * rate5, g6 * rate6 + if self.correct_coupling { self.g65 * rate5 } else { 0.0 }];
        let mut current = [0.0; 2];
        for (i, c) in current.iter_mut().enumerate() {
            *c = self.dvl[i].update(self.encoder(i), motor_rates[i]);
        }
        let (bp, bt) = self.bearing();
        self.exposed = self.camera.measure(target.0 - bp, target.1 - bt);
        // The joint angles read at the exposure, from the encoders.
        let t5 = self.encoder(0) / g5;
        let t6 = (self.encoder(1) - self.g65 * t5) / g6;
        self.exposed_angles = (t6, libm::cos(t6) * t5);
        let steps =
            if self.dt > 0.0 { libm::round(self.dvl[0].period / self.dt) as u64 } else { 0 };
        for _ in 0..steps {
            for (m, &i) in self.motors.iter_mut().zip(&current) {
                let amps = m.drive.current(i, m.omega);
                m.step(self.dt, amps, 0.0);
            }
        }
        reported
    }
}
