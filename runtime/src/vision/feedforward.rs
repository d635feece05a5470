//! The velocity feed-forward fixation controller (book §7.5, eq. 7.62, Figs. 7.21, 7.32–7.34)
//! and its loop over a 50 Hz digital axis-velocity loop (§7.5.1).
//!
//! Each field the target's bearing is estimated from the robot's own angle and the
//! centroid, `x̂t = xr + iX/Klens` (eq. 7.43), both a field old (the centroid is reported a
//! field after its exposure; the joint angle is the one read at that exposure). A tracking
//! filter turns `x̂t` into a velocity estimate `x̂̇t`, which is fed forward, plus feedback of
//! the centroid error:
//!
//! `ẋd = x̂̇t + iKp·iX + iKi Σ iX`, the sum only while `|iX| < iΔ` and reset outside it;
//!
//! nothing moves until the filter has seen the target in consecutive fields (two; three for
//! the constant-acceleration filters) — "it is unproductive to start moving upon first
//! sighting the target since its velocity is unknown".

use crate::plant::Axis;
use crate::servo::DigitalVelocityLoop;
use crate::vision::Camera;
use crate::vision::Tracker;

/// The control law of eq. 7.62.
#[derive(Debug, Clone, Copy)]
pub struct Feedforward {
    /// The target-velocity estimator.
    pub tracker: Tracker,
    /// Lens gain used in eq. 7.43, pixel/rad.
    pub klens: f64,
    /// Proportional gain iKp, rad/s per pixel (the book: 0.03).
    pub kp: f64,
    /// Integral gain iKi, rad/s per pixel·field (the book: 0.0042).
    pub ki: f64,
    /// Integral window iΔ, pixels.
    pub window: f64,
    integral: f64,
    estimate: f64,
}

impl Feedforward {
    /// The book's gains (iKp = 0.03, iKi = 0.0042, Fig. 7.34) with `tracker`, lens gain
    /// `klens` and a window of 10 pixels (the book's iΔ is not given; a sixth of the
    /// 60-pixel error band of Fig. 7.34).
    pub fn book(tracker: Tracker, klens: f64) -> Feedforward {
        Feedforward {
            tracker,
            klens,
            kp: 0.03,
            ki: 0.0042,
            window: 10.0,
            integral: 0.0,
            estimate: 0.0,
        }
    }

    /// The target-velocity estimate last used, rad/s.
    pub fn target_velocity(&self) -> f64 {
        self.estimate
    }

    /// One field: the centroid reported now (pixels; `None` if the target was not seen)
    /// and the joint angle read at its exposure (rad). Returns the axis velocity demand,
    /// rad/s (0 until the tracker is initiated; a non-finite result is 0).
    pub fn update(&mut self, centroid: Option<f64>, angle: f64) -> f64 {
        let Some(x) = centroid.filter(|x| x.is_finite()) else {
            // Lost: forget the target, stop.
            self.tracker.reset();
            self.integral = 0.0;
            self.estimate = 0.0;
            return 0.0;
        };
        let bearing = angle + x / self.klens;
        let est = self.tracker.update(bearing);
        if !self.tracker.initiated() {
            return 0.0;
        }
        self.estimate = est.velocity;
        if libm::fabs(x) < self.window {
            self.integral += x;
        } else {
            self.integral = 0.0;
        }
        let v = est.velocity + self.kp * x + self.ki * self.integral;
        if v.is_finite() { v } else { 0.0 }
    }
}

/// One axis under the feed-forward controller: camera and controller at the field rate, a
/// digital axis-velocity loop on the same clock, and the motor-referenced stick–slip axis.
#[derive(Debug, Clone, Copy)]
pub struct FeedforwardLoop {
    /// The camera (pixel/rad).
    pub camera: Camera,
    /// The control law.
    pub controller: Feedforward,
    /// The digital axis-velocity loop (motor velocities).
    pub dvl: DigitalVelocityLoop,
    /// The axis.
    pub axis: Axis,
    /// Fine integration step, s.
    pub dt: f64,
    exposed: Option<f64>,
    exposed_angle: f64,
    demand: f64,
}

/// What one field of a [`FeedforwardLoop`] did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldReport {
    /// The centroid reported this field (pixels), if any.
    pub centroid: Option<f64>,
    /// The axis velocity demand, rad/s (link).
    pub demand: f64,
    /// The target-velocity estimate, rad/s.
    pub target_velocity: f64,
}

impl FeedforwardLoop {
    /// The loop at rest (axis at angle 0).
    pub fn new(
        camera: Camera,
        controller: Feedforward,
        dvl: DigitalVelocityLoop,
        axis: Axis,
    ) -> FeedforwardLoop {
        FeedforwardLoop {
            camera,
            controller,
            dvl,
            axis: Axis { theta: 0.0, omega: 0.0, ..axis },
            dt: 1e-4,
            exposed: None,
            exposed_angle: 0.0,
            demand: 0.0,
        }
    }

    /// The link angle, rad.
    pub fn angle(&self) -> f64 {
        self.axis.theta / self.axis.drive.gear
    }

    /// The link angle as the encoder reads it, rad.
    fn encoder_angle(&self) -> f64 {
        let c = self.axis.drive.count();
        let theta = if c > 0.0 { libm::floor(self.axis.theta / c) * c } else { self.axis.theta };
        theta / self.axis.drive.gear
    }

    /// One field with the target at bearing `xt` at this field's exposure: the vision
    /// system reports the previous exposure, the controller and the velocity loop update,
    /// the camera exposes, and the axis runs for a field.
    pub fn field(&mut self, xt: f64) -> FieldReport {
        let reported = self.exposed;
        self.demand = self.controller.update(reported, self.exposed_angle);
        let g = self.axis.drive.gear;
        let i = self.dvl.update(self.encoder_angle() * g, self.demand * g);
        self.exposed = self.camera.measure(xt - self.angle(), 0.0).map(|m| m.0);
        self.exposed_angle = self.encoder_angle();
        let steps = if self.dt > 0.0 { libm::round(self.dvl.period / self.dt) as u64 } else { 0 };
        for _ in 0..steps {
            let current = self.axis.drive.current(i, self.axis.omega);
            self.axis.step(self.dt, current, 0.0);
        }
        FieldReport {
            centroid: reported,
            demand: self.demand,
            target_velocity: self.controller.target_velocity(),
        }
    }
}
