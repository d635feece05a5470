//! Rigid-body inertial data: mass, centre of mass and rotational inertia about it.

use nalgebra::{Matrix3, Vector3};

use super::Pose;

/// Mass properties of a body, in some frame `F`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in `F`, m.
    pub com: Vector3<f64>,
    /// Inertia about the centre of mass, along the axes of `F`, kg·m².
    pub inertia: Matrix3<f64>,
}

impl Inertial {
    /// No mass at all.
    pub fn zero() -> Inertial {
        Inertial { mass: 0.0, com: Vector3::zeros(), inertia: Matrix3::zeros() }
    }

    /// The same body described in frame `P`, given `pose` = the placement of `F` in `P`.
    pub fn transformed(&self, pose: &Pose) -> Inertial {
        let r = pose.rotation.matrix();
        Inertial {
            mass: self.mass,
            com: pose.transform_point(&self.com.into()).coords,
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// Two bodies in the same frame, rigidly joined (parallel-axis theorem).
    pub fn combined(&self, other: &Inertial) -> Inertial {
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            return Inertial {
                mass: 0.0,
                com: Vector3::zeros(),
                inertia: self.inertia + other.inertia,
            };
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shift = |b: &Inertial| {
            let d = b.com - com;
            (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * b.mass
        };
        Inertial { mass, com, inertia: self.inertia + shift(self) + other.inertia + shift(other) }
    }

    /// The smallest eigenvalue of the inertia (negative means not positive semi-definite).
    pub fn min_eigenvalue(inertia: &Matrix3<f64>) -> f64 {
        inertia.symmetric_eigenvalues().min()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combining_two_point_masses_gives_the_rod_formula() {
        // Two 1 kg points at x = ±1: COM at 0, Iyy = Izz = 2, Ixx = 0.
        let a = Inertial { mass: 1.0, com: Vector3::new(1.0, 0.0, 0.0), inertia: Matrix3::zeros() };
        let b = Inertial { com: Vector3::new(-1.0, 0.0, 0.0), ..a };
        let c = a.combined(&b);
        assert_eq!(c.mass, 2.0);
        assert!(c.com.norm() < 1e-15);
        assert!((c.inertia - Matrix3::from_diagonal(&Vector3::new(0.0, 2.0, 2.0))).norm() < 1e-15);
    }
}
