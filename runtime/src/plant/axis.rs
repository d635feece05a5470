//! One motor-referenced axis with stick–slip friction: `J ω̇ = Km i − τ_f(ω) − τ_load`
//! (book eq. 2.62 and Hill's method: zero velocity while stuck; the motion equation driven
//! by the torque less the Coulomb friction once it breaks away).

use crate::plant::Drive;

/// The state and parameters of a single axis, motor side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// Total inertia seen at the motor (armature + reflected link), kg·m².
    pub inertia: f64,
    /// The drive.
    pub drive: Drive,
    /// Motor angle, rad.
    pub theta: f64,
    /// Motor velocity, rad/s.
    pub omega: f64,
    /// True while held by stiction.
    pub stuck: bool,
}

impl Axis {
    /// An axis at rest at angle 0.
    pub fn new(inertia: f64, drive: Drive) -> Axis {
        Axis { inertia, drive, theta: 0.0, omega: 0.0, stuck: true }
    }

    /// Advances by `dt` with motor current `i` (A) and an external load torque (N·m, motor
    /// side) held constant over the step. Semi-analytic for the linear part, exact stops at
    /// zero velocity: a joint whose velocity would cross zero stops there and sticks unless
    /// the applied torque exceeds the breakaway torque.
    pub fn step(&mut self, dt: f64, current: f64, load: f64) {
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if !positive(dt) || !current.is_finite() || !load.is_finite() || !positive(self.inertia) {
            return;
        }
        let applied = self.drive.torque(current) - load;
        let f = self.drive.friction;
        if self.stuck || self.omega == 0.0 {
            if f.holds(applied) {
                self.omega = 0.0;
                self.stuck = true;
                return;
            }
            self.stuck = false;
            // Break away in the direction of the applied torque.
            let dir = if applied > 0.0 { 1.0 } else { -1.0 };
            self.advance(dt, applied, dir);
            return;
        }
        let dir = if self.omega > 0.0 { 1.0 } else { -1.0 };
        self.advance(dt, applied, dir);
    }

    /// Integrates `J ω̇ = applied − (B_dir ω + Tc_dir)` for direction `dir` over `dt`
    /// exactly (first-order linear ODE), stopping at ω = 0 if it is reached.
    fn advance(&mut self, dt: f64, applied: f64, dir: f64) {
        let f = self.drive.friction;
        let (b, tc) =
            if dir > 0.0 { (f.viscous.pos, f.coulomb.pos) } else { (f.viscous.neg, f.coulomb.neg) };
        let j = self.inertia;
        let drive = applied - tc;
        let w0 = self.omega;
        if w0 == 0.0 && drive * dir <= 0.0 {
            // Broke away, but the Coulomb torque exceeds what is applied: no motion.
            self.omega = 0.0;
            self.stuck = true;
            return;
        }
        let (w1, dtheta, t_zero) = if b > 0.0 {
            let a = b / j;
            let w_inf = drive / b;
            let e = libm::exp(-a * dt);
            let w1 = w_inf + (w0 - w_inf) * e;
            // Time to reach zero, if the motion decays through it.
            let t0 = if (w0 - w_inf) != 0.0 && w_inf * dir <= 0.0 {
                let r = -w_inf / (w0 - w_inf);
                if r > 0.0 && r < 1.0 { Some(-libm::log(r) / a) } else { None }
            } else {
                None
            };
            (w1, w_inf * dt + (w0 - w_inf) * (1.0 - e) / a, t0)
        } else {
            let acc = drive / j;
            let w1 = w0 + acc * dt;
            let t0 = if acc * dir < 0.0 && acc != 0.0 {
                Some(-w0 / acc).filter(|t| *t > 0.0 && *t < dt)
            } else {
                None
            };
            (w1, w0 * dt + 0.5 * acc * dt * dt, t0)
        };
        match t_zero {
            Some(t) if t < dt && w1 * dir < 0.0 => {
                // Stop at zero; the rest of the step starts at rest.
                let moved = self.partial(t, drive, b, w0);
                self.theta += moved;
                self.omega = 0.0;
                self.stuck = true;
                let rest = dt - t;
                if rest > 0.0 {
                    let current_torque = applied;
                    if !f.holds(current_torque) {
                        self.stuck = false;
                        let d = if current_torque > 0.0 { 1.0 } else { -1.0 };
                        self.advance(rest, current_torque, d);
                    }
                }
            }
            _ => {
                self.theta += dtheta;
                self.omega = w1;
            }
        }
    }

    fn partial(&self, t: f64, drive: f64, b: f64, w0: f64) -> f64 {
        let j = self.inertia;
        if b > 0.0 {
            let a = b / j;
            let w_inf = drive / b;
            w_inf * t + (w0 - w_inf) * (1.0 - libm::exp(-a * t)) / a
        } else {
            w0 * t + 0.5 * (drive / j) * t * t
        }
    }
}
