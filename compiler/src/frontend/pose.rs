//! Elementary transforms shared by the front ends, with exact trigonometry at right angles.
//!
//! `cos(pi/2)` in floating point is 6e-17, not 0. Model files write `"90 deg"` and mean a
//! right angle, so rotations by a multiple of 90° (to 1e-10 rad) are built from exact 0/±1:
//! structural zeros stay zeros all the way into the symbolic engine.

use nalgebra::{Matrix3, Rotation3, Translation3, Vector3};

use crate::model::Pose;

/// `(sin x, cos x)`, exact when `x` is a multiple of 90° to within 1e-10 rad.
pub(crate) use crate::expr::exact_sin_cos as sin_cos;

fn rot(m: Matrix3<f64>) -> Pose {
    Pose::from_parts(Translation3::identity(), Rotation3::from_matrix_unchecked(m))
}

/// Translation along x.
pub(crate) fn tx(a: f64) -> Pose {
    Pose::translation(a, 0.0, 0.0)
}

/// Translation along z.
pub(crate) fn tz(d: f64) -> Pose {
    Pose::translation(0.0, 0.0, d)
}

/// Rotation about x.
pub(crate) fn rx(alpha: f64) -> Pose {
    let (s, c) = sin_cos(alpha);
    rot(Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c))
}

/// Rotation about y.
pub(crate) fn ry(beta: f64) -> Pose {
    let (s, c) = sin_cos(beta);
    rot(Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c))
}

/// Rotation about z.
pub(crate) fn rz(theta: f64) -> Pose {
    let (s, c) = sin_cos(theta);
    rot(Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0))
}

/// `xyz` then roll-pitch-yaw about fixed x, y, z (the URDF convention: R = Rz·Ry·Rx).
pub(crate) fn xyz_rpy(xyz: Vector3<f64>, rpy: Vector3<f64>) -> Pose {
    Pose::from_parts(Translation3::from(xyz), Rotation3::identity())
        * rz(rpy.z)
        * ry(rpy.y)
        * rx(rpy.x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_angles_are_exact() {
        assert_eq!(sin_cos(std::f64::consts::FRAC_PI_2), (1.0, 0.0));
        assert_eq!(sin_cos(-std::f64::consts::FRAC_PI_2), (-1.0, 0.0));
        assert_eq!(sin_cos(std::f64::consts::PI), (0.0, -1.0));
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(0.3);
        assert_eq!((s, c), 0.3f64.sin_cos());
    }

    #[test]
    fn rpy_matches_nalgebra_euler_angles() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let ours = xyz_rpy(Vector3::zeros(), Vector3::new(r, p, y)).rotation.into_inner();
        let theirs = Rotation3::from_euler_angles(r, p, y).into_inner();
        assert!((ours - theirs).norm() < 1e-15);
    }
}
