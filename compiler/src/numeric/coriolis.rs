//! A floating base's Coriolis matrix by Pinocchio's definition, in the world frame and by
//! the plainest means: every body's spatial inertia `Yᵢ` and Jacobian `Jᵢ` at the world
//! origin (motion `(linear, angular)`), `J̇ᵢ` by central differences along `integrate`, and
//! `C = Σᵢ Jᵢᵀ (Yᵢ J̇ᵢ + Bᵢ Jᵢ)` with `Bᵢ = ½ (Vᵢ×* Yᵢ − Yᵢ Vᵢ× + (Yᵢ Vᵢ)×̄*)`, `Vᵢ = Jᵢ v`.
//! Nothing here shares code with `derivatives/`, which builds the same matrix in closed
//! form from `∂τ/∂v` and `M`.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};

use super::family::STEP;
use super::{NumericEngine, StateError, kinematics};
use crate::model::{Inertial, JointKind, Pose};

/// `[a]×`.
fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    a.cross_matrix()
}

/// `M` with the 3 × 3 blocks `[[a, b], [c, d]]`.
fn blocks(a: Matrix3<f64>, b: Matrix3<f64>, c: Matrix3<f64>, d: Matrix3<f64>) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&b);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&c);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&d);
    m
}

/// The spatial inertia at the world origin of a body at `pose`.
fn inertia(body: &Inertial, pose: &Pose) -> Matrix6<f64> {
    let r = *pose.rotation.matrix();
    let c = pose.translation.vector + r * body.com;
    let m = body.mass;
    let cx = skew(&c);
    let rotational = r * body.inertia * r.transpose() + cx * cx.transpose() * m;
    blocks(Matrix3::identity() * m, -cx * m, cx * m, rotational)
}

/// `V×` of a motion `(v, ω)`: `[[ω×, v×], [0, ω×]]`.
fn motion_cross(v: &Vector6<f64>) -> Matrix6<f64> {
    let (lin, ang) = (skew(&v.fixed_rows::<3>(0).into()), skew(&v.fixed_rows::<3>(3).into()));
    blocks(ang, lin, Matrix3::zeros(), ang)
}

/// `h×̄*`, the map `u ↦ u ×* h` of a force `h = (f, n)`: `[[0, −f×], [−f×, −n×]]`.
fn force_cross_bar(h: &Vector6<f64>) -> Matrix6<f64> {
    let (f, n) = (skew(&h.fixed_rows::<3>(0).into()), skew(&h.fixed_rows::<3>(3).into()));
    blocks(Matrix3::zeros(), -f, -f, -n)
}

impl NumericEngine<'_> {
    /// Every body's spatial inertia at the world origin and Jacobian (6 × nv, the columns
    /// of the coordinates that move it): a floating base's body first.
    fn bodies(&self, q: &[f64]) -> Vec<(Matrix6<f64>, DMatrix<f64>)> {
        let r = self.robot;
        let (base, joints) = self.base_pose(q);
        let poses = kinematics::body_poses(r, &base, &r.chain_coordinates(joints));
        let (n, k) = (r.nv(), r.velocity_offset());
        // The base's columns: its body twist, R v at the base origin, seen at the world's.
        let mut base_columns = DMatrix::zeros(6, n);
        if r.floating.is_some() {
            let rot = *base.rotation.matrix();
            let p = base.translation.vector;
            for i in 0..3 {
                let axis = rot.column(i).into_owned();
                base_columns.fixed_view_mut::<3, 1>(0, i).copy_from(&axis);
                base_columns.fixed_view_mut::<3, 1>(0, 3 + i).copy_from(&p.cross(&axis));
                base_columns.fixed_view_mut::<3, 1>(3, 3 + i).copy_from(&axis);
            }
        }
        // Each chain joint's column, then onto the independent coordinates.
        let chain: Vec<Vector6<f64>> = r
            .joints
            .iter()
            .zip(&poses)
            .map(|(j, pose)| {
                let z = pose.rotation * j.axis.into_inner();
                let o = pose.translation.vector;
                // A revolute axis through o moves the world origin at o × z.
                let oz = o.cross(&z);
                match j.kind {
                    JointKind::Revolute => Vector6::new(oz.x, oz.y, oz.z, z.x, z.y, z.z),
                    JointKind::Prismatic => Vector6::new(z.x, z.y, z.z, 0.0, 0.0, 0.0),
                }
            })
            .collect();
        let selection = r.selection();
        let mut out = Vec::with_capacity(r.joints.len() + 1);
        if let Some(body) = &r.floating {
            out.push((inertia(body, &base), base_columns.clone()));
        }
        for (i, (joint, pose)) in r.joints.iter().zip(&poses).enumerate() {
            let mut columns = DMatrix::zeros(6, r.joints.len());
            for (j, column) in chain.iter().enumerate() {
                if r.supports(j, i) {
                    columns.set_column(j, column);
                }
            }
            let mut jacobian = base_columns.clone();
            let joints = columns * &selection;
            jacobian.view_mut((0, k), (6, n - k)).copy_from(&joints);
            out.push((inertia(&joint.body, pose), jacobian));
        }
        out
    }

    /// Pinocchio's `computeCoriolisMatrix` at `(q, v)` (see the module documentation).
    pub(super) fn spatial_coriolis(
        &self,
        q: &[f64],
        v: &[f64],
    ) -> Result<DMatrix<f64>, StateError> {
        let n = self.robot.nv();
        let step = |t: f64| {
            let dv: Vec<f64> = v.iter().map(|x| x * t).collect();
            self.robot.integrate(q, &dv)
        };
        let (ahead, behind) = (self.bodies(&step(STEP)?), self.bodies(&step(-STEP)?));
        let mut c = DMatrix::zeros(n, n);
        for ((y, j), ((_, ja), (_, jb))) in self.bodies(q).iter().zip(ahead.iter().zip(&behind)) {
            let jdot = (ja - jb) / (2.0 * STEP);
            let velocity =
                Vector6::from_column_slice((j * DVector::from_column_slice(v)).as_slice());
            let momentum = y * velocity;
            let cross = motion_cross(&velocity);
            let b = (-cross.transpose() * y - y * cross + force_cross_bar(&momentum)) * 0.5;
            let y = DMatrix::from_column_slice(6, 6, y.as_slice());
            let b = DMatrix::from_column_slice(6, 6, b.as_slice());
            c += j.transpose() * (y * jdot + b * j);
        }
        Ok(c)
    }
}
