//! Forward kinematics and the world-frame Jacobian in symbols.

use super::chain::SymJoint;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Robot};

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

/// World → tool as a 4×4 homogeneous matrix (row-major), and the 6×n Jacobian of the tool
/// origin in world axes (rows vx vy vz wx wy wz): the tool on the tip's body
/// ([`Robot::tip`]), the columns of joints that do not support it zero.
pub(crate) fn kinematics(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
) -> (Vec<Vec<ExprId>>, Vec<Vec<ExprId>>) {
    let floating = robot.floating.is_some();
    let (r_base, p_base) = base_frame(ar, robot);
    let frames = body_frames(ar, robot, joints, (r_base, p_base));
    // The joints from the base to the tip.
    let mut path: Vec<usize> =
        std::iter::successors(robot.tip(), |&i| robot.joints[i].parent).collect();
    path.reverse();
    let axes: Vec<_> =
        path.iter().map(|&i| (i, frames[i].2, frames[i].1, joints[i].kind)).collect();
    let (r, p) = robot.tip().map_or((r_base, p_base), |t| (frames[t].0, frames[t].1));
    let rt = vector::cmat(ar, robot.tool.rotation.matrix());
    let r_tool = vector::mat_mat(ar, &r, &rt);
    let pt = vector::constant(ar, &robot.tool.translation.vector);
    let off = vector::mat_vec(ar, &r, pt);
    let p_tool = vector::add(ar, p, off);

    let mut fkine = vec![vec![ar.zero(); 4]; 4];
    for i in 0..3 {
        fkine[i][..3].copy_from_slice(&r_tool[i]);
        fkine[i][3] = p_tool[i];
    }
    fkine[3][3] = ar.one();

    let n = joints.len();
    let k = if floating { 6 } else { 0 };
    let mut jac = vec![vec![ar.zero(); n + k]; 6];
    if floating {
        // The base's velocity in its axes: v_tool = R v + (R ω) × (p_tool − p_base).
        let no = [ar.neg(p_base[0]), ar.neg(p_base[1]), ar.neg(p_base[2])];
        let d = vector::add(ar, p_tool, no);
        for c in 0..3 {
            let axis = [r_base[0][c], r_base[1][c], r_base[2][c]];
            let v = vector::cross(ar, axis, d);
            for row in 0..3 {
                jac[row][c] = axis[row];
                jac[row][3 + c] = v[row];
                jac[3 + row][3 + c] = axis[row];
            }
        }
    }
    for (col, z, o, kind) in axes {
        let col = col + k;
        let (v, w) = match kind {
            JointKind::Revolute => {
                let no = [ar.neg(o[0]), ar.neg(o[1]), ar.neg(o[2])];
                let d = vector::add(ar, p_tool, no);
                (vector::cross(ar, z, d), z)
            }
            JointKind::Prismatic => (z, vector::zero(ar)),
        };
        for row in 0..3 {
            jac[row][col] = v[row];
            jac[row + 3][col] = w[row];
        }
    }
    (fkine, jac)
}
