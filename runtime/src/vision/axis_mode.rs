//! Axis control modes under the visual loop (book §7.4, eqs. 7.28–7.34, Figs. 7.13–7.18):
//! the joint seen from a synchronous 20 ms visual loop as a torque, velocity or position
//! source (or a position source behind an integrator), with the vision system a one-field
//! delay `V(z) = Klens/z`. Each mode has a linear discrete-time model `R(z)` from the demand
//! `u` to the joint angle (zero-order hold at the field rate) for design and linear
//! simulation, and a non-linear actuator built from the drive models (current loop and
//! voltage saturation, the analog velocity loop, the Unimate position loop, stick–slip
//! friction) for simulation.

use crate::plant::Axis;
use crate::servo::{PositionLoop, VelocityLoop};
use crate::vision::{Camera, Compensator};

/// What the visual loop commands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxisMode {
    /// Joint torque, N·m (the current loop only).
    Torque,
    /// Joint velocity, rad/s (the analog velocity loop).
    Velocity,
    /// Joint angle, rad (the position loop).
    Position,
    /// Joint velocity, rad/s, integrated by the robot controller into position setpoints.
    PositionIntegral,
}

/// A joint's linear parameters, link-referenced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisLinear {
    /// Inertia, kg·m² (armature included).
    pub inertia: f64,
    /// Viscous friction, N·m·s/rad.
    pub damping: f64,
    /// The closed velocity loop's pole, rad/s (eq. 2.77).
    pub velocity_pole: f64,
    /// The visual sample period, s.
    pub period: f64,
}

impl AxisMode {
    /// `R(z) = num/den` (positive powers, highest first, each padded to three
    /// coefficients) from the demand to the joint angle:
    /// torque `ZOH{1/(s(Js + B))}`; velocity `ZOH{p/(s(s + p))}` (unity-gain velocity
    /// loop with pole `p`); position `1/z` (the setpoint reached a sample later, eq. 7.34);
    /// position with integrator `T/(z(z − 1))`. Its type (poles at 1): 1, 1, 0, 1.
    pub fn model(self, p: &AxisLinear) -> ([f64; 3], [f64; 3]) {
        let t = p.period;
        let zoh = |c: f64, gain: f64| {
            // ZOH of gain/(s(s + c)):
            // gain ((T − (1 − a)/c) z + ((1 − a)/c − aT)) / (c (z − 1)(z − a)), a = e^{−cT};
            // near c = 0 by its series, whose limit is the double integrator's T²/2 (z + 1).
            let a = libm::exp(-c * t);
            let (b1, b0) = if libm::fabs(c * t) < 1e-3 {
                let (t2, ct) = (t * t, c * t);
                (t2 * (0.5 - ct / 6.0 + ct * ct / 24.0), t2 * (0.5 - ct / 3.0 + ct * ct / 8.0))
            } else {
                ((t - (1.0 - a) / c) / c, ((1.0 - a) / c - a * t) / c)
            };
            ([0.0, gain * b1, gain * b0], [1.0, -(1.0 + a), a])
        };
        match self {
            AxisMode::Torque => zoh(p.damping / p.inertia, 1.0 / p.inertia),
            AxisMode::Velocity => zoh(p.velocity_pole, p.velocity_pole),
            AxisMode::Position => ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            AxisMode::PositionIntegral => ([0.0, 0.0, t], [1.0, -1.0, 0.0]),
        }
    }

    /// The integrators a Type-2 design must add (2 minus the model's type).
    pub fn integrators_for_type2(self) -> usize {
        match self {
            AxisMode::Position => 2,
            _ => 1,
        }
    }

    /// The visual loop's plant `Klens·R(z)/z` as `(A, B)` for [`place`](crate::place):
    /// `A` of degree 3 (or less, leading zeros kept), `B` its numerator.
    pub fn visual_plant(self, p: &AxisLinear, klens: f64) -> ([f64; 4], [f64; 4]) {
        visual_plant(self.model(p), klens)
    }
}

/// The visual loop's plant `Klens·R(z)/z` for a model `R = num/den` (as
/// [`AxisMode::model`] gives it): `(A, B)` for [`place`](crate::place).
pub fn visual_plant((num, den): ([f64; 3], [f64; 3]), klens: f64) -> ([f64; 4], [f64; 4]) {
    let a = [den[0], den[1], den[2], 0.0];
    let b = [0.0, klens * num[0], klens * num[1], klens * num[2]];
    (a, b)
}

/// `R(z) = (n1 z + n2)/(z² + d1 z + d2)` identified from an actuator by least squares
/// (an ARX fit, `θ[k+1] = −d1 θ[k] − d2 θ[k−1] + n1 u[k] + n2 u[k−1]`) over `fields` fields
/// of a pseudo-random binary demand of ±`amplitude` held for a few fields at a time; for
/// the drives that a pure delay or a ZOH model does not describe at the field rate (the
/// Unimate position loop reaches 80 % of a step in one field and overshoots). Returns
/// `(num, den)` as [`AxisMode::model`] does, or `None` if the fit is singular.
pub fn identify<X: Actuator>(
    actuator: &mut X,
    amplitude: f64,
    period: f64,
    fields: usize,
) -> Option<([f64; 3], [f64; 3])> {
    let mut lfsr: u16 = 0xACE1;
    let (mut u, mut y) = ([0.0f64; 2], [0.0f64; 2]);
    let mut m = [[0.0f64; 5]; 4];
    let mut demand = amplitude;
    for k in 0..fields {
        if k % 3 == 0 {
            let bit = (lfsr ^ (lfsr >> 2) ^ (lfsr >> 3) ^ (lfsr >> 5)) & 1;
            lfsr = (lfsr >> 1) | (bit << 15);
            demand = if bit == 1 { amplitude } else { -amplitude };
        }
        actuator.run(demand, period);
        let next = actuator.angle();
        if k >= 2 {
            let phi = [-y[0], -y[1], demand, u[0]];
            for i in 0..4 {
                for j in 0..4 {
                    m[i][j] += phi[i] * phi[j];
                }
                m[i][4] += phi[i] * next;
            }
        }
        y = [next, y[0]];
        u = [demand, u[0]];
    }
    let x = crate::linalg::solve_augmented(&mut m, 4)?;
    x.iter().all(|v| v.is_finite()).then_some(([0.0, x[2], x[3]], [1.0, x[0], x[1]]))
}

/// An actuator the visual loop drives: the demand is held for a field.
pub trait Actuator {
    /// Runs for `duration` s with demand `u` held.
    fn run(&mut self, u: f64, duration: f64);
    /// The joint angle, rad.
    fn angle(&self) -> f64;
}

/// The linear model `R(z)` of a mode, simulated exactly (one field per call).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearAxis {
    num: [f64; 3],
    den: [f64; 3],
    u: [f64; 2],
    y: [f64; 2],
    angle: f64,
}

impl LinearAxis {
    /// The model of `mode` at rest.
    pub fn new(mode: AxisMode, p: &AxisLinear) -> LinearAxis {
        LinearAxis::from_model(mode.model(p))
    }

    /// A model `R = num/den` (as [`AxisMode::model`] gives it) at rest.
    pub fn from_model((num, den): ([f64; 3], [f64; 3])) -> LinearAxis {
        // A first-order model (position mode) times z/z: a second-order denominator.
        let (num, den) =
            if den[0] == 0.0 { ([num[1], num[2], 0.0], [den[1], den[2], 0.0]) } else { (num, den) };
        LinearAxis { num, den, u: [0.0; 2], y: [0.0; 2], angle: 0.0 }
    }
}

impl Actuator for LinearAxis {
    fn run(&mut self, u: f64, _duration: f64) {
        // y[k+1]: den = z² + d1 z + d2, num = n1 z + n2 (num[0] = 0: strictly proper):
        // y[k+1] = −d1 y[k] − d2 y[k−1] + n1 u[k] + n2 u[k−1].
        let u = if u.is_finite() { u } else { 0.0 };
        let next = -self.den[1] * self.y[0] - self.den[2] * self.y[1]
            + self.num[1] * u
            + self.num[2] * self.u[0];
        self.y = [if next.is_finite() { next } else { self.y[0] }, self.y[0]];
        self.u = [u, self.u[0]];
        self.angle = self.y[0];
    }

    fn angle(&self) -> f64 {
        self.angle
    }
}

/// The non-linear actuator of a mode on a motor-referenced stick–slip axis.
#[derive(Debug, Clone, Copy)]
pub struct DriveAxis {
    /// The mode.
    pub mode: AxisMode,
    /// The axis.
    pub axis: Axis,
    /// The analog velocity loop (velocity mode) and the position loop's (position modes).
    pub position_loop: PositionLoop,
    /// Fine integration step, s.
    pub dt: f64,
    setpoint: f64,
}

impl DriveAxis {
    /// The axis at rest at angle 0 in `mode`.
    pub fn new(mode: AxisMode, axis: Axis) -> DriveAxis {
        let mut position_loop = PositionLoop::new(16, false);
        position_loop.hold(0.0);
        DriveAxis {
            mode,
            axis: Axis { theta: 0.0, omega: 0.0, ..axis },
            position_loop,
            dt: 1e-5,
            setpoint: 0.0,
        }
    }

    fn velocity_loop(&self) -> VelocityLoop {
        self.position_loop.velocity_loop
    }
}

impl Actuator for DriveAxis {
    fn run(&mut self, u: f64, duration: f64) {
        let u = if u.is_finite() { u } else { 0.0 };
        let d = self.axis.drive;
        let g = d.gear;
        let steps = if self.dt > 0.0 && duration > 0.0 {
            libm::round(duration / self.dt) as u64
        } else {
            0
        };
        match self.mode {
            AxisMode::Position => self.setpoint = u,
            AxisMode::PositionIntegral => self.setpoint += u * duration,
            _ => {}
        }
        let vl = self.velocity_loop();
        let j = self.axis.inertia;
        let (volts_per_speed, _) = vl.linear(d.ki, d.km, j, d.friction.viscous.pos);
        for _ in 0..steps {
            let i = match self.mode {
                // Link torque to motor current.
                AxisMode::Torque => {
                    if d.km != 0.0 && g != 0.0 {
                        u / (g * d.km)
                    } else {
                        0.0
                    }
                }
                AxisMode::Velocity => {
                    let volts = if volts_per_speed != 0.0 { u * g / volts_per_speed } else { 0.0 };
                    vl.current_demand(&self.axis, volts)
                }
                AxisMode::Position | AxisMode::PositionIntegral => {
                    let counts = if d.count() > 0.0 { self.setpoint * g / d.count() } else { 0.0 };
                    self.position_loop.step(self.dt, &self.axis, &mut |_| counts)
                }
            };
            let current = d.current(i, self.axis.omega);
            self.axis.step(self.dt, current, 0.0);
        }
    }

    fn angle(&self) -> f64 {
        self.axis.theta / self.axis.drive.gear
    }
}

/// The synchronous visual loop over an actuator (§7.4): each field the vision system
/// reports the previous exposure, the compensator sets the demand, the camera exposes, and
/// the actuator runs a field with the demand held.
#[derive(Debug, Clone, Copy)]
pub struct ModeLoop<X: Actuator> {
    /// The camera.
    pub camera: Camera,
    /// The compensator, pixel error to the mode's demand.
    pub compensator: Compensator,
    /// The actuator.
    pub actuator: X,
    /// Field period, s.
    pub period: f64,
    exposed: Option<f64>,
}

impl<X: Actuator> ModeLoop<X> {
    /// The loop at rest.
    pub fn new(camera: Camera, compensator: Compensator, actuator: X, period: f64) -> Self {
        ModeLoop { camera, compensator, actuator, period, exposed: None }
    }

    /// One field with the target at `xt`: returns the centroid reported (pixels), if any.
    pub fn field(&mut self, xt: f64) -> Option<f64> {
        let reported = self.exposed;
        let u = self.compensator.update(reported.unwrap_or(0.0));
        self.exposed = self.camera.measure(xt - self.actuator.angle(), 0.0).map(|m| m.0);
        self.actuator.run(u, self.period);
        reported
    }
}
