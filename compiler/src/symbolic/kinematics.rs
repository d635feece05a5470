//! Body frames in the world, and the Jacobian of a point fixed to a body, in symbols: what
//! `fkine`/`jacobian0`, the named frames and the mass family share.

use super::chain::SymJoint;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Pose, Robot};

/// World ← frame 0: the fixed base's pose, or a floating base's from `q`.
pub(crate) fn base_frame(ar: &mut Arena, robot: &Robot) -> (M3, V3) {
    match super::base::floating(ar, robot, false, false) {
        None => (
            vector::cmat(ar, robot.base.rotation.matrix()),
            vector::constant(ar, &robot.base.translation.vector),
        ),
        Some(b) => (b.rotation, b.position),
    }
}

/// World ← body `(R, p)` for every body (joint order) from `base` over the parents, and
/// each joint's axis `z` in the world (the same in the joint and body frames; it passes
/// through the body frame's origin `p`).
pub(crate) fn body_frames(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    base: (M3, V3),
) -> Vec<(M3, V3, V3)> {
    let mut frames: Vec<(M3, V3, V3)> = Vec::with_capacity(joints.len());
    for (i, j) in joints.iter().enumerate() {
        let (r, p) = robot.joints[i].parent.map_or(base, |k| (frames[k].0, frames[k].1));
        let rf = vector::cmat(ar, &j.rf);
        let a = vector::mat_mat(ar, &r, &rf); // world ← joint frame
        let offset = vector::mat_vec(ar, &a, j.p);
        let p = vector::add(ar, p, offset);
        let z = vector::mat_vec(ar, &a, j.k);
        let r = vector::mat_mat(ar, &a, &j.rm);
        frames.push((r, p, z));
    }
    frames
}

/// The bodies' frames in the world and frame 0's, built once for every point asked of them.
pub(crate) struct World {
    pub base: (M3, V3),
    pub bodies: Vec<(M3, V3, V3)>,
}

impl World {
    pub(crate) fn new(ar: &mut Arena, robot: &Robot, joints: &[SymJoint]) -> World {
        let base = base_frame(ar, robot);
        let bodies = body_frames(ar, robot, joints, base);
        World { base, bodies }
    }

    /// The bodies' frames relative to a floating base's (frame 0 at the identity): where
    /// what is built does not depend on the base's pose, or turns with it, nothing of the
    /// base's coordinates enters.
    pub(crate) fn in_base_frame(ar: &mut Arena, robot: &Robot, joints: &[SymJoint]) -> World {
        let base = (vector::cmat(ar, &nalgebra::Matrix3::identity()), vector::zero(ar));
        World { base, bodies: body_frames(ar, robot, joints, base) }
    }

    /// World ← the body `body` (`None`: frame 0).
    pub(crate) fn body(&self, body: Option<usize>) -> (M3, V3) {
        body.map_or(self.base, |b| (self.bodies[b].0, self.bodies[b].1))
    }

    /// World ← the frame at `placement` on `body`.
    pub(crate) fn frame(&self, ar: &mut Arena, body: Option<usize>, placement: &Pose) -> (M3, V3) {
        let (r, p) = self.body(body);
        let rp = vector::cmat(ar, placement.rotation.matrix());
        let r_frame = vector::mat_mat(ar, &r, &rp);
        let t = vector::constant(ar, &placement.translation.vector);
        let off = vector::mat_vec(ar, &r, t);
        (r_frame, vector::add(ar, p, off))
    }

    /// 6 × nv, rows vx vy vz wx wy wz: the velocity of the point `x` (world) fixed to `body`
    /// and the body's angular velocity, in world axes, per unit velocity coordinate — a
    /// floating base's six (`R e_k`, `R e_k × (x − p_base)`, in its axes) first, then the
    /// independent joints (a follower's column onto its leader's, `J S`); zero for a joint
    /// that does not support the body.
    pub(crate) fn point_jacobian(
        &self,
        ar: &mut Arena,
        robot: &Robot,
        joints: &[SymJoint],
        body: Option<usize>,
        x: V3,
    ) -> Vec<Vec<ExprId>> {
        let n = joints.len();
        let mut chain = vec![vec![ar.zero(); n]; 6];
        let path = std::iter::successors(body, |&i| robot.joints[i].parent);
        for i in path {
            let (_, o, z) = self.bodies[i];
            let (v, w) = match joints[i].kind {
                JointKind::Revolute => {
                    let no = o.map(|c| ar.neg(c));
                    let d = vector::add(ar, x, no);
                    (vector::cross(ar, z, d), z)
                }
                JointKind::Prismatic => (z, vector::zero(ar)),
            };
            for row in 0..3 {
                chain[row][i] = v[row];
                chain[row + 3][i] = w[row];
            }
        }
        let chain = super::mimic::Selection::new(robot).jacobian(ar, chain);
        if robot.floating.is_none() {
            return chain;
        }
        let mut out = self.base_columns(ar, x);
        for (o, c) in out.iter_mut().zip(chain) {
            o.extend(c);
        }
        out
    }

    /// 6 × 6: a floating base's columns of [`World::point_jacobian`] at the point `x` — its
    /// velocity in its own axes moves `x` by `v = R v_b + (R ω_b) × (x − p_base)` and turns
    /// the body at `R ω_b`.
    pub(crate) fn base_columns(&self, ar: &mut Arena, x: V3) -> Vec<Vec<ExprId>> {
        base_columns(ar, self.base, x)
    }
}

/// 6 × 6: the motion of the point `x` and the turn of a body fixed to a floating base at
/// `(R, p)` per unit of the base's velocity in its own axes — `(R e_k, 0)` and
/// `(R e_k × (x − p), R e_k)` — in the axes `R`, `p` and `x` are given in (the world's, or
/// any frame's).
pub(crate) fn base_columns(ar: &mut Arena, (r, p): (M3, V3), x: V3) -> Vec<Vec<ExprId>> {
    let np = p.map(|c| ar.neg(c));
    let d = vector::add(ar, x, np);
    let mut out = vec![vec![ar.zero(); 6]; 6];
    for c in 0..3 {
        let axis = [r[0][c], r[1][c], r[2][c]];
        let turn = vector::cross(ar, axis, d);
        for row in 0..3 {
            out[row][c] = axis[row];
            out[row][3 + c] = turn[row];
            out[3 + row][3 + c] = axis[row];
        }
    }
    out
}

/// A pose `(R, p)` as a 4×4 homogeneous matrix (row-major).
pub(crate) fn homogeneous(ar: &Arena, (r, p): (M3, V3)) -> Vec<Vec<ExprId>> {
    let mut m = vec![vec![ar.zero(); 4]; 4];
    for i in 0..3 {
        m[i][..3].copy_from_slice(&r[i]);
        m[i][3] = p[i];
    }
    m[3][3] = ar.one();
    m
}

/// World → tool as a 4×4 homogeneous matrix (row-major), and the 6 × nv Jacobian of the tool
/// origin in world axes (rows vx vy vz wx wy wz): the tool on the tip's body
/// ([`Robot::tip`]).
pub(crate) fn kinematics(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
    world: &World,
) -> (Vec<Vec<ExprId>>, Vec<Vec<ExprId>>) {
    let tool = world.frame(ar, robot.tip(), &robot.tool);
    let jacobian = world.point_jacobian(ar, robot, joints, robot.tip(), tool.1);
    (homogeneous(ar, tool), jacobian)
}
