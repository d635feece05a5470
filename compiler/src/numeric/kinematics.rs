//! Forward kinematics and the world-frame Jacobian.

use nalgebra::{DMatrix, Vector3};

use crate::model::{JointKind, Pose, Robot};

/// The pose of every body frame in the world frame, in joint order.
pub(super) fn body_poses(robot: &Robot, base: &Pose, q: &[f64]) -> Vec<Pose> {
    let mut poses: Vec<Pose> = Vec::with_capacity(robot.joints.len());
    for (j, &qi) in robot.joints.iter().zip(q) {
        let parent = j.parent.map_or(*base, |p| poses[p]);
        poses.push(parent * j.transform(qi));
    }
    poses
}

/// World → tool (the tool on the tip's body), frame 0 at `base`.
pub(super) fn fkine(robot: &Robot, base: &Pose, q: &[f64]) -> Pose {
    let tip = robot.tip().map_or(*base, |t| body_poses(robot, base, q)[t]);
    tip * robot.tool
}

/// 6×n: column i is the tool-origin velocity (vx vy vz) and angular velocity (wx wy wz)
/// for unit `qd_i`, in world axes; zero for a joint that does not support the tip. Frame 0
/// at `base`.
pub(super) fn jacobian0(robot: &Robot, base: &Pose, q: &[f64]) -> DMatrix<f64> {
    let poses = body_poses(robot, base, q);
    let tool = robot.tip().map_or(*base, |t| poses[t]) * robot.tool;
    let p_tool = tool.translation.vector;
    let mut jac = DMatrix::zeros(6, robot.joints.len());
    for (i, (joint, pose)) in robot.joints.iter().zip(&poses).enumerate() {
        if !robot.tip().is_some_and(|t| robot.supports(i, t)) {
            continue;
        }
        // The joint axis passes through the body frame's origin (the motion is about it).
        let z: Vector3<f64> = pose.rotation * joint.axis.into_inner();
        let o = pose.translation.vector;
        let (v, w) = match joint.kind {
            JointKind::Revolute => (z.cross(&(p_tool - o)), z),
            JointKind::Prismatic => (z, Vector3::zeros()),
        };
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&w);
    }
    jac
}
