//! Motor-referenced friction (book eqs. 2.43–2.44, Table 2.12): viscous and Coulomb terms
//! that depend on the direction of motion, and stiction at rest. One type for a model
//! file's `friction:` (the compiler's `model::Friction` is this one) and the simulation.

/// A pair of values for positive and negative motor velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Directional {
    /// For positive velocity.
    pub pos: f64,
    /// For negative velocity.
    pub neg: f64,
}

impl Directional {
    /// Zero both ways.
    pub const ZERO: Directional = Directional { pos: 0.0, neg: 0.0 };

    /// `pos` for positive velocity, `neg` for negative.
    pub const fn new(pos: f64, neg: f64) -> Directional {
        Directional { pos, neg }
    }

    /// Both values scaled by `k`.
    pub fn scaled(self, k: f64) -> Directional {
        Directional { pos: k * self.pos, neg: k * self.neg }
    }
}

/// Friction on a motor shaft, as the torque the motor must supply to keep moving.
///
/// While moving at motor velocity `w`, the motor must supply `B_dir·w + Tc_dir`; at rest,
/// up to the stiction torque is held.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Viscous coefficients, both ≥ 0, N·m·s/rad.
    pub viscous: Directional,
    /// Coulomb torques as measured: `pos` ≥ 0, `neg` ≤ 0, N·m.
    pub coulomb: Directional,
    /// Breakaway torques as measured (`pos` ≥ 0, `neg` ≤ 0; a model file that gives none
    /// has them equal to `coulomb`), N·m.
    pub stiction: Directional,
}

impl Friction {
    /// No friction at all.
    pub const NONE: Friction = Friction {
        viscous: Directional::ZERO,
        coulomb: Directional::ZERO,
        stiction: Directional::ZERO,
    };

    /// Linear viscous friction only (the book's effective `B` of a linearised model).
    pub const fn viscous(b: f64) -> Friction {
        Friction { viscous: Directional::new(b, b), ..Friction::NONE }
    }

    /// The friction torque while moving at motor velocity `w` (zero at `w == 0`):
    /// `B_dir·w + Tc_dir`, `dir` the sign of `w`.
    pub fn moving(&self, w: f64) -> f64 {
        if w > 0.0 {
            self.viscous.pos * w + self.coulomb.pos
        } else if w < 0.0 {
            self.viscous.neg * w + self.coulomb.neg
        } else {
            0.0
        }
    }

    /// At rest under an applied torque: `true` while the applied torque stays within the
    /// breakaway band `[stiction.neg, stiction.pos]`, so the joint stays stuck.
    pub fn holds(&self, applied: f64) -> bool {
        applied <= self.stiction.pos && applied >= self.stiction.neg
    }

    /// Whether there is a breakaway band at all (a joint can stick).
    pub fn sticks(&self) -> bool {
        self.stiction.pos != 0.0 || self.stiction.neg != 0.0
    }

    /// The Coulomb torque that opposes breaking away in the direction of `applied`.
    pub fn breakaway_coulomb(&self, applied: f64) -> f64 {
        if applied > 0.0 {
            self.coulomb.pos
        } else if applied < 0.0 {
            self.coulomb.neg
        } else {
            0.0
        }
    }

    /// The friction with every term scaled by `k` (e.g. 0.8 for the feed-forward of §8.1.5).
    pub fn scaled(&self, k: f64) -> Friction {
        Friction {
            viscous: self.viscous.scaled(k),
            coulomb: self.coulomb.scaled(k),
            stiction: self.stiction.scaled(k),
        }
    }
}
