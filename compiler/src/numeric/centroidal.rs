//! The centroidal momentum body by body: each body's world twist from the spatial recursion
//! in body axes (`frames.rs`), its momentum about the centre of mass summed — `h_G = Σ (mᵢ
//! vᵢ, Iᵢ ωᵢ + mᵢ (cᵢ − c) × vᵢ)` —, the map one unit rate at a time, the bias from the
//! bodies' accelerations at `q̈ = 0` (`Σ (mᵢ aᵢ, Iᵢ ω̇ᵢ + ωᵢ × Iᵢ ωᵢ + mᵢ (cᵢ − c) × aᵢ)`,
//! `aᵢ` the centre's classical acceleration), and the composite inertia at the centre by
//! the parallel-axis theorem. Nothing is shared with `symbolic/centroidal.rs`, which goes
//! through the subtrees' composite inertias about the world's origin.

use nalgebra::{DMatrix, Matrix3, Matrix6, Point3, Vector6};

use super::frames::{Twist, body_motions};
use super::{NumericEngine, StateError, kinematics};
use crate::model::{Inertial, Pose};

/// The centroidal quantities at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct CentroidalMomentum {
    /// `A_G`, 6 × nv: linear then angular momentum about the centre of mass, world axes.
    pub map: DMatrix<f64>,
    /// `A_G v`.
    pub momentum: Vector6<f64>,
    /// `Ȧ_G v`.
    pub bias: Vector6<f64>,
    /// The composite rigid-body inertia at the centre of mass, world axes.
    pub inertia: Matrix6<f64>,
}

/// Per body with mass or inertia: `(inertial, world pose, local twist, local acceleration)`.
type Body<'a> = (&'a Inertial, Pose, Twist, Twist);

impl NumericEngine<'_> {
    /// The centroidal momentum map, the momentum, its bias and the composite inertia at
    /// `(q, qd)`.
    pub fn centroidal(&self, q: &[f64], qd: &[f64]) -> Result<CentroidalMomentum, StateError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        let r = self.robot;
        let (base, joints) = self.base_pose(q);
        let coordinates = r.chain_coordinates(joints);
        let poses = kinematics::body_poses(r, &base, &coordinates);
        let (_, c) = kinematics::com(r, &base, &poses);
        let zero = vec![0.0; r.nv()];
        let bodies = |qd: &[f64]| -> Vec<Body<'_>> {
            let (start, motions) = body_motions(r, &coordinates, qd, &zero);
            let mut out: Vec<Body<'_>> =
                r.floating.iter().map(|b| (b, base, start.0, start.1)).collect();
            out.extend(
                r.joints
                    .iter()
                    .zip(&poses)
                    .zip(motions)
                    .map(|((j, p), (v, a))| (&j.body, *p, v, a)),
            );
            out
        };
        // Each body's centre's world velocity and acceleration, its angular ones, and `R I Rᵀ`.
        let about = |b: &Body<'_>| {
            let (inertial, pose, (v, w), (a, wd)) = *b;
            let rot: Matrix3<f64> = *pose.rotation.matrix();
            let local = inertial.com;
            let vc = v + w.cross(&local);
            // The centre's classical acceleration: the spatial one's at the origin plus
            // ω × v there, then about the centre.
            let ac = a + w.cross(&v) + wd.cross(&local) + w.cross(&w.cross(&local));
            let x = (pose * Point3::from(local)).coords;
            (x, rot * vc, rot * w, rot * ac, rot * wd, rot * inertial.inertia * rot.transpose())
        };
        let momentum = |qd: &[f64]| -> Vector6<f64> {
            let mut h = Vector6::zeros();
            for b in bodies(qd) {
                let m = b.0.mass;
                let (x, v, w, _, _, i) = about(&b);
                let lin = m * v;
                let ang = i * w + (x - c).cross(&lin);
                h += Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z);
            }
            h
        };
        let n = r.nv();
        let mut map = DMatrix::zeros(6, n);
        let mut e = vec![0.0; n];
        for k in 0..n {
            e[k] = 1.0;
            map.set_column(k, &momentum(&e));
            e[k] = 0.0;
        }
        let mut bias = Vector6::zeros();
        let mut inertia = Matrix6::zeros();
        for b in bodies(qd) {
            let m = b.0.mass;
            let (x, _, w, a, wd, i) = about(&b);
            let f = m * a;
            let t = i * wd + w.cross(&(i * w)) + (x - c).cross(&f);
            bias += Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z);
            let d = x - c;
            let shift = m * (d.dot(&d) * Matrix3::identity() - d * d.transpose());
            let mut block = inertia.fixed_view_mut::<3, 3>(3, 3);
            block += i + shift;
            let mut linear = inertia.fixed_view_mut::<3, 3>(0, 0);
            linear += m * Matrix3::identity();
        }
        Ok(CentroidalMomentum { momentum: momentum(qd), map, bias, inertia })
    }
}
