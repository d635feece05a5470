//! The largest magnitude a model file may give each quantity.
//!
//! Every number a front end reads is checked against its quantity's bound where it enters,
//! with the file's position. Each bound is well beyond the largest machine there is (about a
//! hundred times, for most), so no model of a real robot is refused, and small enough that
//! no product the pipeline forms can overflow: with 32 links at most, the largest products
//! (an armature `Jm·r²` through a coupled gear row, a Coriolis torque `M·q̇²`, the
//! sum-of-products coefficients, the squares in a column's norm) stay many orders of
//! magnitude below the 1.8e308 at which a double becomes infinite (a model with every value
//! at its bound is tested to stay finite). A value of `1e308` that is
//! itself finite would otherwise turn into `inf` or NaN three multiplications later.
//! README.md ("Model files") gives the table and where each bound comes from.

/// A quantity's bound: `|v| ≤ max`, and for a quantity the pipeline divides by, `|v| ≥ min`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Bound {
    /// What the value is, for the message: "a length".
    what: &'static str,
    /// Its unit, for the message (empty for a pure number).
    unit: &'static str,
    max: f64,
    /// The least magnitude of a non-zero value; 0 for none.
    min: f64,
}

const fn bound(what: &'static str, unit: &'static str, max: f64) -> Bound {
    Bound { what, unit, max, min: 0.0 }
}

/// Lengths (DH `a`, `d`, Khalil's `b`), offsets, centres of mass, origins and prismatic
/// limits: 10 km, a hundred times the largest crane (about 100 m).
pub(crate) const LENGTH: Bound = bound("a length", "m", 1e4);
/// Angles (`alpha`, `theta`, Khalil's `gamma`, `rpy`, revolute limits and offsets): about
/// 1600 turns, more than any joint's range, where a double still resolves 2e-12 rad.
pub(crate) const ANGLE: Bound = bound("an angle", "rad", 1e4);
/// Masses: 1000 t, a hundred times the heaviest industrial robot (about 10 t).
pub(crate) const MASS: Bound = bound("a mass", "kg", 1e6);
/// Inertias (each entry) and armature inertias: a 1000 t rod 100 m long has 8e8 kg·m².
pub(crate) const INERTIA: Bound = bound("an inertia", "kg·m²", 1e9);
/// Each component of gravity: about 100 g (Jupiter's is 25 m/s²).
pub(crate) const GRAVITY: Bound = bound("a gravity component", "m/s²", 1e3);
/// Gear ratios: a fine lead screw behind a reduction gear is about 1e6 rad/m; the gear rows
/// of a coupled wrist divide by the ratio, so it may not be tiny either.
pub(crate) const GEAR: Bound = Bound { what: "a gear ratio", unit: "", max: 1e7, min: 1e-7 };
/// Pure numbers: the wrist coupling, a mimic multiplier, an axis component (normalised
/// when read), as large as a gear ratio.
pub(crate) const RATIO: Bound = bound("a ratio", "", 1e7);
/// Joint speed limits: 1e4 rad/s is 95 000 rpm at the joint, 1e4 m/s thirty times the speed
/// of sound.
pub(crate) const SPEED: Bound = bound("a joint speed", "rad/s or m/s", 1e4);
/// Joint acceleration limits: 1e5 g.
pub(crate) const ACCELERATION: Bound = bound("a joint acceleration", "rad/s² or m/s²", 1e6);
/// Torques and forces (limits, Coulomb friction and stiction, URDF efforts): ten times the
/// load moment of the largest cranes (about 1e9 N·m).
pub(crate) const TORQUE: Bound = bound("a torque or force", "N·m or N", 1e10);
/// Viscous friction coefficients, as large as the torques they give at 1 rad/s.
pub(crate) const VISCOUS: Bound = bound("a viscous friction coefficient", "N·m·s/rad", 1e10);
/// The motor's electrical constants (`Km`, `Rm`, `Lm`, `Ki`, `imax`, `vmax`): a million in
/// SI units (a megavolt, a megaampere, a megohm) is beyond any servo drive.
pub(crate) const ELECTRICAL: Bound = bound("a motor constant", "SI units", 1e6);

impl Bound {
    /// `v` when it is within the bound, else what was expected and what was found.
    pub(crate) fn check(&self, v: f64) -> Result<f64, (String, String)> {
        let m = v.abs();
        if m <= self.max && (m == 0.0 || m >= self.min) {
            return Ok(v);
        }
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        let range = if self.min > 0.0 {
            format!("of magnitude from {:e} to {:e}{unit}", self.min, self.max)
        } else {
            format!("of magnitude at most {:e}{unit}", self.max)
        };
        Err((
            format!(
                "{} {range} (beyond any machine's; README.md, \"Model files\", lists the bounds)",
                self.what
            ),
            format!("{v:e}{unit}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_include_their_limits_and_refuse_beyond() {
        assert_eq!(LENGTH.check(1e4), Ok(1e4));
        assert_eq!(LENGTH.check(-1e4), Ok(-1e4));
        assert_eq!(LENGTH.check(0.0), Ok(0.0));
        let (expected, found) = LENGTH.check(-1e308).unwrap_err();
        assert!(expected.starts_with("a length of magnitude at most 1e4 m"), "{expected}");
        assert_eq!(found, "-1e308 m");
        assert_eq!(GEAR.check(1e-7), Ok(1e-7));
        let (expected, found) = GEAR.check(1e-300).unwrap_err();
        assert!(expected.contains("from 1e-7 to 1e7"), "{expected}");
        assert_eq!(found, "1e-300");
    }
}
