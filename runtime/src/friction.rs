//! Motor-referenced friction (book eqs. 2.43–2.44, Table 2.12): viscous and Coulomb terms
//! that depend on the direction of motion, and stiction at rest.

/// Friction on a motor shaft, as the torque the motor must supply to keep moving.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Viscous coefficient for positive velocity, N·m·s/rad (≥ 0).
    pub b_pos: f64,
    /// Viscous coefficient for negative velocity, N·m·s/rad (≥ 0).
    pub b_neg: f64,
    /// Coulomb torque for positive velocity, N·m (≥ 0).
    pub tc_pos: f64,
    /// Coulomb torque for negative velocity, N·m (≤ 0, signed as measured).
    pub tc_neg: f64,
    /// Breakaway torque in the positive direction, N·m (≥ 0).
    pub ts_pos: f64,
    /// Breakaway torque in the negative direction, N·m (≤ 0).
    pub ts_neg: f64,
}

impl Friction {
    /// No friction at all.
    pub const NONE: Friction =
        Friction { b_pos: 0.0, b_neg: 0.0, tc_pos: 0.0, tc_neg: 0.0, ts_pos: 0.0, ts_neg: 0.0 };

    /// Linear viscous friction only (the book's effective `B` of a linearised model).
    pub const fn viscous(b: f64) -> Friction {
        Friction { b_pos: b, b_neg: b, tc_pos: 0.0, tc_neg: 0.0, ts_pos: 0.0, ts_neg: 0.0 }
    }

    /// The friction torque while moving at motor velocity `w` (zero at `w == 0`):
    /// `B_dir·w + Tc_dir`, `dir` the sign of `w`.
    pub fn moving(&self, w: f64) -> f64 {
        if w > 0.0 {
            self.b_pos * w + self.tc_pos
        } else if w < 0.0 {
            self.b_neg * w + self.tc_neg
        } else {
            0.0
        }
    }

    /// At rest under an applied torque: `true` while the applied torque stays within the
    /// breakaway band `[ts_neg, ts_pos]`, so the joint stays stuck.
    pub fn holds(&self, applied: f64) -> bool {
        applied <= self.ts_pos && applied >= self.ts_neg
    }

    /// The Coulomb torque that opposes breaking away in the direction of `applied`.
    pub fn breakaway_coulomb(&self, applied: f64) -> f64 {
        if applied > 0.0 {
            self.tc_pos
        } else if applied < 0.0 {
            self.tc_neg
        } else {
            0.0
        }
    }

    /// The friction with every term scaled by `k` (e.g. 0.8 for the feed-forward of §8.1.5).
    pub fn scaled(&self, k: f64) -> Friction {
        Friction {
            b_pos: k * self.b_pos,
            b_neg: k * self.b_neg,
            tc_pos: k * self.tc_pos,
            tc_neg: k * self.tc_neg,
            ts_pos: k * self.ts_pos,
            ts_neg: k * self.ts_neg,
        }
    }
}
