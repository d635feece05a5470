//! A joint's drive: current-loop amplifier, motor and its electrical limits (§2.3.2–2.3.4).

use crate::plant::Friction;

/// The motor, amplifier and friction of one joint, all motor-referenced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Armature inertia, kg·m².
    pub jm: f64,
    /// Gear ratio (motor angle = `gear` · link angle).
    pub gear: f64,
    /// Torque constant, N·m/A.
    pub km: f64,
    /// Armature circuit resistance, Ω.
    pub rm: f64,
    /// Current-loop transconductance, A/V (its sign is the amplifier's polarity).
    pub ki: f64,
    /// Current limit, A.
    pub imax: f64,
    /// Amplifier output voltage limit, V.
    pub vmax: f64,
    /// Encoder counts per motor revolution.
    pub encoder: f64,
    /// Friction on the motor shaft.
    pub friction: Friction,
}

impl Drive {
    /// The motor current for a current demand `i_demand` (A) at motor speed `w` (rad/s):
    /// clamped to the current limit, and, once the amplifier's voltage saturates, falling
    /// with speed as the back EMF eats the margin: `(±vmax − Km w) / Rm` (Fig. 2.16–2.18).
    pub fn current(&self, i_demand: f64, w: f64) -> f64 {
        let i = crate::linalg::clamp(i_demand, -self.imax, self.imax);
        if self.rm <= 0.0 {
            return i;
        }
        let up = (self.vmax - self.km * w) / self.rm;
        let down = (-self.vmax - self.km * w) / self.rm;
        crate::linalg::clamp(i, down, up)
    }

    /// The current the current loop asks for from a demand voltage (`Ki · v`).
    pub fn current_demand(&self, volts: f64) -> f64 {
        self.ki * volts
    }

    /// Motor torque for a motor current.
    pub fn torque(&self, current: f64) -> f64 {
        self.km * current
    }

    /// Motor radians per encoder count.
    pub fn count(&self) -> f64 {
        if self.encoder > 0.0 { core::f64::consts::TAU / self.encoder } else { 0.0 }
    }
}
