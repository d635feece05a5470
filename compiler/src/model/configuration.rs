//! The configuration space, Pinocchio's operations on it: `neutral`, `integrate` and
//! `difference`. On a fixed base a configuration is a vector and these are `0`, `q + v` and
//! `q1 − q0`; a floating base's first seven coordinates are a pose in SE(3), moved along the
//! body-frame twist `(v, ω)` by the exponential map and compared by its logarithm.

use nalgebra::{Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};

use super::{Pose, Robot};
use crate::numeric::StateError;

impl Robot {
    /// The reference configuration: every joint at zero, a floating base at the world's
    /// origin, unturned (`[0, 0, 0, 0, 0, 0, 1, 0, …]`).
    pub fn neutral(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq()];
        if self.floating.is_some() {
            q[6] = 1.0;
        }
        q
    }

    /// `q` moved along the velocity `v` for unit time (Pinocchio's `integrate(q, v)`): the
    /// joints by `v`, a floating base by the exponential of its body-frame twist, `T ·
    /// exp([v, ω])`; the result's quaternion is normalised. An error unless `q` has `nq`
    /// entries and `v` `nv`.
    pub fn integrate(&self, q: &[f64], v: &[f64]) -> Result<Vec<f64>, StateError> {
        self.check_lengths(("q", q), ("v", v))?;
        let mut out = q.to_vec();
        let (k, first) = (self.velocity_offset(), self.configuration_offset());
        for (x, dx) in out[first..].iter_mut().zip(&v[k..]) {
            *x += dx;
        }
        if self.floating.is_some() {
            let twist = (Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]));
            let moved = pose(q) * exp6(&twist.0, &twist.1);
            out[..3].copy_from_slice(moved.translation.vector.as_slice());
            // The quaternion by composition, `q ⊗ exp(ω)` (Pinocchio's sign, continuous
            // along the motion), not read back from the rotation matrix.
            let r = rotation(q) * UnitQuaternion::from_scaled_axis(twist.1);
            out[3..7].copy_from_slice(&[r.i, r.j, r.k, r.w]);
        }
        Ok(out)
    }

    /// The velocity that takes `q0` to `q1` in unit time (Pinocchio's `difference`): the
    /// inverse of [`Robot::integrate`], `integrate(q0, difference(q0, q1)) = q1`. An error
    /// unless both have `nq` entries.
    pub fn difference(&self, q0: &[f64], q1: &[f64]) -> Result<Vec<f64>, StateError> {
        self.check_lengths(("q0", q0), ("q1", q1))?;
        let (k, first) = (self.velocity_offset(), self.configuration_offset());
        let mut v = vec![0.0; self.nv()];
        for (i, x) in v[k..].iter_mut().enumerate() {
            *x = q1[first + i] - q0[first + i];
        }
        if self.floating.is_some() {
            let (lin, ang) = log6(&(pose(q0).inverse() * pose(q1)));
            v[..3].copy_from_slice(lin.as_slice());
            v[3..6].copy_from_slice(ang.as_slice());
        }
        Ok(v)
    }

    /// `a` a configuration (`nq` entries), `b` a configuration too when named `q…`, else a
    /// velocity (`nv`).
    fn check_lengths(
        &self,
        a: (&'static str, &[f64]),
        b: (&'static str, &[f64]),
    ) -> Result<(), StateError> {
        for (what, x) in [a, b] {
            let expected = if what.starts_with('q') { self.nq() } else { self.nv() };
            if x.len() != expected {
                return Err(StateError { what, found: x.len(), expected });
            }
        }
        Ok(())
    }
}

/// The floating base's orientation in `q`, normalised.
fn rotation(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]))
}

/// The floating base's pose in `q` (its quaternion normalised).
pub(crate) fn pose(q: &[f64]) -> Pose {
    Pose::from_parts(Translation3::new(q[0], q[1], q[2]), rotation(q).to_rotation_matrix())
}

/// `[ω]×`.
fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// `V(ω)` of SE(3)'s exponential, `exp([v, ω]) = (exp([ω]×), V(ω) v)`, and its series near 0.
fn v_matrix(w: &Vector3<f64>) -> Matrix3<f64> {
    let t2 = w.norm_squared();
    let t = t2.sqrt();
    // (1 − cos t)/t² as 2 sin²(t/2)/t², which keeps its digits at small t.
    let (a, b) = if t < 1e-4 {
        (0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0)
    } else {
        let h = (0.5 * t).sin();
        (2.0 * h * h / t2, (t - t.sin()) / (t2 * t))
    };
    let k = skew(w);
    Matrix3::identity() + k * a + k * k * b
}

/// SE(3)'s exponential of the body twist `(v, ω)`.
fn exp6(v: &Vector3<f64>, w: &Vector3<f64>) -> Pose {
    let r = UnitQuaternion::from_scaled_axis(*w).to_rotation_matrix();
    Pose::from_parts(Translation3::from(v_matrix(w) * v), r)
}

/// SE(3)'s logarithm: the body twist `(v, ω)` with `exp6(v, ω) = t`.
fn log6(t: &Pose) -> (Vector3<f64>, Vector3<f64>) {
    let w = UnitQuaternion::from_rotation_matrix(&t.rotation).scaled_axis();
    let v = v_matrix(&w).try_inverse().unwrap_or_else(Matrix3::identity) * t.translation.vector;
    (v, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn floating() -> Robot {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/hand3.urdf");
        let selection = crate::ChainSelection { floating: true, ..Default::default() };
        crate::frontend::load(&path, &selection).expect("the hand loads floating")
    }

    #[test]
    fn integrate_and_difference_invert_each_other_and_integrate_is_the_exponential() {
        let robot = floating();
        let q0 = robot
            .integrate(
                &robot.neutral(),
                &[0.3, -0.2, 0.5, 0.4, -1.1, 0.7, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
            )
            .unwrap();
        for scale in [1e-6, 1e-2, 0.5, 1.5] {
            let v: Vec<f64> = (0..robot.nv()).map(|i| scale * ((i as f64) * 0.7).sin()).collect();
            let q1 = robot.integrate(&q0, &v).unwrap();
            let back = robot.difference(&q0, &q1).unwrap();
            for (a, b) in back.iter().zip(&v) {
                assert!((a - b).abs() < 1e-12, "{back:?} vs {v:?}");
            }
            // A twist held for unit time is the limit of many small steps along it (the
            // body-frame velocity is constant in the body frame).
            let mut q = q0.clone();
            let steps = 2000;
            let small: Vec<f64> = v.iter().map(|x| x / steps as f64).collect();
            for _ in 0..steps {
                q = robot.integrate(&q, &small).unwrap();
            }
            // (Compared as poses: a quaternion and its negation are one rotation.)
            let gap = robot.difference(&q, &q1).unwrap();
            assert!(gap.iter().all(|x| x.abs() < 1e-9), "{gap:?}");
        }
        // On a fixed base they are + and −.
        let mut fixed = robot.clone();
        fixed.floating = None;
        assert_eq!(fixed.neutral(), vec![0.0; fixed.dof()]);
        assert_eq!(fixed.integrate(&[1.0; 6], &[0.5; 6]).unwrap(), vec![1.5; 6]);
        assert_eq!(fixed.difference(&[1.0; 6], &[0.25; 6]).unwrap(), vec![-0.75; 6]);
        // Wrong lengths are errors, not panics.
        assert_eq!(robot.integrate(&[0.0; 6], &[0.0; 6]).unwrap_err().expected, robot.nq());
        assert_eq!(robot.difference(&robot.neutral(), &[0.0; 3]).unwrap_err().what, "q1");
    }
}
