//! Forward kinematics and the world-frame Jacobian in symbols.

use super::chain::SymJoint;
use super::vector::{self, M3, V3};
use crate::expr::{Arena, ExprId};
use crate::model::{JointKind, Robot};

/// World → tool as a 4×4 homogeneous matrix (row-major), and the 6×n Jacobian of the tool
/// origin in world axes (rows vx vy vz wx wy wz): the tool on the tip's body
/// ([`Robot::tip`]), the columns of joints that do not support it zero.
pub(crate) fn kinematics(
    ar: &mut Arena,
    robot: &Robot,
    joints: &[SymJoint],
) -> (Vec<Vec<ExprId>>, Vec<Vec<ExprId>>) {
    let floating = super::base::floating(ar, robot, false, false);
    let (mut r, mut p): (M3, V3) = match &floating {
        None => (
            vector::cmat(ar, robot.base.rotation.matrix()),
            vector::constant(ar, &robot.base.translation.vector),
        ),
        Some(b) => (b.rotation, b.position),
    };
    let (r_base, p_base) = (r, p);
    // The joints from the base to the tip.
    let mut path: Vec<usize> =
        std::iter::successors(robot.tip(), |&i| robot.joints[i].parent).collect();
    path.reverse();
    let mut axes = Vec::with_capacity(path.len());
    for &i in &path {
        let j = &joints[i];
        let rf = vector::cmat(ar, &j.rf);
        let a = vector::mat_mat(ar, &r, &rf); // world ← joint frame
        let offset = vector::mat_vec(ar, &a, j.p);
        p = vector::add(ar, p, offset);
        // The axis is the same in the joint and body frames.
        let z = vector::mat_vec(ar, &a, j.k);
        axes.push((i, z, p, j.kind));
        r = vector::mat_mat(ar, &a, &j.rm);
    }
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
    let k = if floating.is_some() { 6 } else { 0 };
    let mut jac = vec![vec![ar.zero(); n + k]; 6];
    if floating.is_some() {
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
