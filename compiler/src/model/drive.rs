//! The drive train and the limits: motors, friction, gear coupling, joint limits, culling.

use std::collections::BTreeMap;

/// A joint's motor and amplifier. All values are motor-referenced (book §2.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motor {
    /// Armature (+ transmission) inertia `Jm`, kg·m².
    pub jm: f64,
    /// Gear ratio `G`: motor angle = `G` · link angle (the sign gives the direction).
    pub gear: f64,
    /// Torque constant `Km`, N·m/A.
    pub km: Option<f64>,
    /// Armature circuit resistance `Rm`, Ω.
    pub rm: Option<f64>,
    /// Armature inductance `Lm`, H.
    pub lm: Option<f64>,
    /// Current-loop transconductance `Ki`, A/V.
    pub ki: Option<f64>,
    /// Current limit, A.
    pub imax: Option<f64>,
    /// Amplifier output voltage limit, V.
    pub vmax: Option<f64>,
    /// Encoder counts per motor revolution (after any divide-by-two).
    pub encoder: Option<u64>,
}

/// Motor-referenced friction (book eqs. 2.43–2.44, Table 2.12) and its directional pairs:
/// the runtime's types, so a model file's friction is what the simulation runs.
pub use symdyn_runtime::{Directional, Friction};

/// Joint limits, link-referenced.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Limits {
    /// Joint range `[min, max]` (rad or m).
    pub q: Option<(f64, f64)>,
    /// Peak speed (rad/s or m/s).
    pub qd: Option<f64>,
    /// Peak acceleration (rad/s² or m/s²).
    pub qdd: Option<f64>,
    /// Peak torque or force.
    pub torque: Option<f64>,
}

/// The wrist gear cross-coupling of book eq. 2.39 (joints 4–6, 1-based).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coupling {
    /// Coupling of link 4 into motor 5.
    pub g45: f64,
    /// Coupling of link 4 into motor 6.
    pub g46: f64,
    /// Coupling of link 5 into motor 6.
    pub g56: f64,
}

/// Significance thresholds for term culling (book §2.6.3).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cull {
    /// Fraction of a joint's largest term below which terms are dropped.
    pub default: f64,
    /// Per-joint overrides, keyed by 1-based joint number.
    pub joints: BTreeMap<usize, f64>,
}

impl Cull {
    /// The threshold for joint `j` (1-based).
    pub fn threshold(&self, j: usize) -> f64 {
        self.joints.get(&j).copied().unwrap_or(self.default)
    }
}
