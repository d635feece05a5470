//! The joint-1 structural mode (book §8.1.4, Fig. 8.9): motor and load inertias joined by a
//! compliant transmission, motor-referenced:
//!
//! ```text
//! Jm θ̈m = τ − Bm θ̇m − K (θm − θl) − B (θ̇m − θ̇l)
//! Jl θ̈l =          K (θm − θl) + B (θ̇m − θ̇l)
//! ```
//!
//! The book gives Jm = 200e-6, Jl = 13e-3, ω0 = √(K/Jl) = 120 rad/s (19 Hz), ζ0 = 0.029,
//! B = 9.05e-3 and Bm = 0.032. With the printed B the load mode's damping is
//! B/(2√(K Jl)) = 0.0029, a tenth of the stated ζ0; [`TwoInertia::JOINT1`] therefore takes
//! B = 2 ζ0 ω0 Jl = 0.0905 (the printed value has most likely lost a digit of its exponent).

/// Motor and load angles and rates, with the transmission's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoInertia {
    /// Motor inertia, kg·m².
    pub jm: f64,
    /// Load inertia (motor-referenced), kg·m².
    pub jl: f64,
    /// Transmission stiffness, N·m/rad.
    pub k: f64,
    /// Transmission damping, N·m·s/rad.
    pub b: f64,
    /// Motor viscous friction, N·m·s/rad.
    pub bm: f64,
    /// `[θm, θ̇m, θl, θ̇l]`.
    pub state: [f64; 4],
}

impl TwoInertia {
    /// Joint 1 of the Puma (§8.1.4), at rest.
    pub const JOINT1: TwoInertia = TwoInertia {
        jm: 200e-6,
        jl: 13e-3,
        k: 13e-3 * 120.0 * 120.0,
        b: 2.0 * 0.029 * 120.0 * 13e-3,
        bm: 0.032,
        state: [0.0; 4],
    };

    fn derivative(&self, x: &[f64; 4], tau: f64) -> [f64; 4] {
        let twist = self.k * (x[0] - x[2]) + self.b * (x[1] - x[3]);
        [x[1], (tau - self.bm * x[1] - twist) / self.jm, x[3], twist / self.jl]
    }

    /// One RK4 step of `dt` with motor torque `tau` (non-finite inputs are ignored).
    pub fn step(&mut self, dt: f64, tau: f64) {
        if !(dt.is_finite() && dt > 0.0 && tau.is_finite()) {
            return;
        }
        let x = self.state;
        let add = |a: &[f64; 4], k: &[f64; 4], h: f64| core::array::from_fn(|i| a[i] + h * k[i]);
        let k1 = self.derivative(&x, tau);
        let k2 = self.derivative(&add(&x, &k1, dt / 2.0), tau);
        let k3 = self.derivative(&add(&x, &k2, dt / 2.0), tau);
        let k4 = self.derivative(&add(&x, &k3, dt), tau);
        let next: [f64; 4] =
            core::array::from_fn(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if next.iter().all(|v| v.is_finite()) {
            self.state = next;
        }
    }

    /// The locked-motor natural frequency `√(K/Jl)`, rad/s, and damping `B/(2√(K Jl))`.
    pub fn load_mode(&self) -> (f64, f64) {
        (libm::sqrt(self.k / self.jl), self.b / (2.0 * libm::sqrt(self.k * self.jl)))
    }
}
