//! The original multi-rate fixation loop (book §6.4, Figs. 6.15 and 6.22): vision every
//! 20 ms, robot setpoints on their own unsynchronised clock (14 ms), the robot controller
//! integrating the visual velocity demand with a one-step delay (eqs. 6.30–6.31), and an
//! axis under position control — either the pure delay of eq. 6.32 (the linear multi-rate
//! model) or the Unimate position loop on a stick–slip axis (the non-linear model, with its
//! DAC, voltage and friction non-linearities, so the actuator saturates as in Table 7.1).

use crate::plant::Axis;
use crate::servo::{PositionLoop, T_SERVO};
use crate::vision::Camera;
use crate::vision::Compensator;

/// An axis taking position setpoints from the robot controller on the axis's own clock.
pub trait HostAxis {
    /// The setpoint interval, s.
    fn period(&self) -> f64;
    /// Advances `dt`; when a setpoint falls due, `setpoint()` is asked for it (link rad).
    fn step(&mut self, dt: f64, setpoint: &mut dyn FnMut() -> f64);
    /// The link angle now, rad.
    fn angle(&self) -> f64;
    /// The link velocity now, rad/s.
    fn velocity(&self) -> f64;
}

/// A position-controlled axis as a pure delay (eq. 6.32): each setpoint is reached one
/// setpoint interval after it is given, exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DelayAxis {
    /// Setpoint interval, s (14 ms in §6.4).
    pub interval: f64,
    clock: f64,
    angle: f64,
    target: f64,
    velocity: f64,
}

impl DelayAxis {
    /// At rest at angle 0 with setpoints every `interval`, the first at time 0.
    pub fn new(interval: f64) -> DelayAxis {
        DelayAxis { interval, clock: interval, angle: 0.0, target: 0.0, velocity: 0.0 }
    }
}

impl HostAxis for DelayAxis {
    fn period(&self) -> f64 {
        self.interval
    }

    fn step(&mut self, dt: f64, setpoint: &mut dyn FnMut() -> f64) {
        if !(dt.is_finite() && dt > 0.0 && self.interval > 0.0) {
            return;
        }
        if self.clock + 1e-12 >= self.interval {
            self.clock -= self.interval;
            let before = self.angle;
            self.angle = self.target;
            let s = setpoint();
            if s.is_finite() {
                self.target = s;
            }
            self.velocity = (self.angle - before) / self.interval;
        }
        self.clock += dt;
    }

    fn angle(&self) -> f64 {
        self.angle
    }

    fn velocity(&self) -> f64 {
        self.velocity
    }
}

/// One joint under the Unimate position loop (host setpoints every `2^N` servo periods, the
/// loop at 924 µs) on a motor-referenced stick–slip [`Axis`].
#[derive(Debug, Clone, Copy)]
pub struct UnimateAxis {
    /// The motor-side axis.
    pub axis: Axis,
    /// Its position loop.
    pub position_loop: PositionLoop,
}

impl UnimateAxis {
    /// The axis at rest at link angle 0 under `position_loop`.
    pub fn new(axis: Axis, position_loop: PositionLoop) -> UnimateAxis {
        let mut pl = position_loop;
        pl.hold(0.0);
        UnimateAxis { axis: Axis { theta: 0.0, omega: 0.0, ..axis }, position_loop: pl }
    }
}

impl HostAxis for UnimateAxis {
    fn period(&self) -> f64 {
        f64::from(self.position_loop.setpoint_every) * T_SERVO
    }

    fn step(&mut self, dt: f64, setpoint: &mut dyn FnMut() -> f64) {
        let d = self.axis.drive;
        let counts_per_rad = if d.count() > 0.0 { d.gear / d.count() } else { 0.0 };
        let i = self.position_loop.step(dt, &self.axis, &mut |_| setpoint() * counts_per_rad);
        self.axis.step(dt, d.current(i, self.axis.omega), 0.0);
    }

    fn angle(&self) -> f64 {
        self.axis.theta / self.axis.drive.gear
    }

    fn velocity(&self) -> f64 {
        self.axis.omega / self.axis.drive.gear
    }
}

/// The multi-rate loop: the camera, the compensator (pixel error to per-field move, rad, as
/// in [`SingleRate`](crate::SingleRate)), and the robot controller integrating the velocity
/// demand into the axis's setpoints.
#[derive(Debug, Clone, Copy)]
pub struct MultiRate<A: HostAxis> {
    /// The camera.
    pub camera: Camera,
    /// The visual compensator.
    pub compensator: Compensator,
    /// The axis.
    pub axis: A,
    /// Field period, s.
    pub field: f64,
    /// Simulation step, s.
    pub dt: f64,
    /// Exposure interval, s, ending at each field instant (2 ms: a near-ideal sampler;
    /// 20 ms smears the target over its motion, §6.4.5).
    pub exposure: f64,
    steps: u64,
    per_field: u64,
    offset: u64,
    measured: Option<f64>,
    exposure_start: Option<f64>,
    velocity_latest: f64,
    velocity_held: f64,
    setpoint: f64,
}

impl<A: HostAxis> MultiRate<A> {
    /// The loop at rest: fields every `field` s, the first at `phase` s (the camera's clock
    /// against the robot's, which ticks first at 0), simulated in steps of `dt` (a whole
    /// number of steps per field).
    pub fn new(
        camera: Camera,
        compensator: Compensator,
        axis: A,
        (field, phase): (f64, f64),
        dt: f64,
    ) -> Self {
        let per_field = if dt > 0.0 && field > dt { libm::round(field / dt) as u64 } else { 1 };
        MultiRate {
            camera,
            compensator,
            axis,
            field,
            dt,
            exposure: 0.002,
            steps: 0,
            per_field,
            offset: if phase.is_finite() && dt > 0.0 {
                (libm::round(phase.max(0.0) / dt) as u64) % per_field
            } else {
                0
            },
            measured: None,
            exposure_start: None,
            velocity_latest: 0.0,
            velocity_held: 0.0,
            setpoint: 0.0,
        }
    }

    /// The time simulated, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The robot controller's setpoint, rad.
    pub fn setpoint(&self) -> f64 {
        self.setpoint
    }

    /// True when the next [`step`](Self::step) is a field instant.
    pub fn field_due(&self) -> bool {
        self.steps % self.per_field == self.offset
    }

    /// Advances one step with the target at bearing `xt` (rad). At a field instant the
    /// vision system reports last field's centroid (returned, pixels, `None` while there
    /// is none), the compensator turns it into a velocity demand, and the camera exposes.
    pub fn step(&mut self, xt: f64) -> Option<f64> {
        let tr = self.axis.period();
        let (latest, held, sp) =
            (&mut self.velocity_latest, &mut self.velocity_held, &mut self.setpoint);
        self.axis.step(self.dt, &mut || {
            // One-step integration delay (eq. 6.31): the demand read now is used next tick.
            *sp += *held * tr;
            *held = *latest;
            *sp
        });
        let mut reported = None;
        let to_field =
            (self.offset + self.per_field - self.steps % self.per_field) % self.per_field;
        let open = if self.dt > 0.0 { libm::round(self.exposure / self.dt) as u64 } else { 0 };
        if open > 0 && to_field == open.min(self.per_field - 1) {
            self.exposure_start = Some(xt - self.axis.angle());
        }
        if to_field == 0 {
            reported = self.measured;
            let u = self.compensator.update(reported.unwrap_or(0.0));
            self.velocity_latest = if self.field > 0.0 { u / self.field } else { 0.0 };
            let now = xt - self.axis.angle();
            self.measured = match self.exposure_start.take() {
                Some(start) => self.camera.measure_moving((start, 0.0), (now, 0.0)).map(|m| m.0.0),
                None => self.camera.measure(now, 0.0).map(|m| m.0),
            };
        }
        self.steps += 1;
        reported
    }
}
