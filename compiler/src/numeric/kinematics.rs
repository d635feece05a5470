//! Forward kinematics and the world-frame Jacobian.

use nalgebra::{DMatrix, Vector3};

use crate::model::{JointKind, Pose, Robot};

/// The pose of every body frame in the world frame, base to tip.
pub(super) fn body_poses(robot: &Robot, q: &[f64]) -> Vec<Pose> {
    let mut t = robot.base;
    robot
        .joints
        .iter()
        .zip(q)
        .map(|(j, &qi)| {
            t *= j.transform(qi);
            t
        })
        .collect()
}

/// World → tool.
pub(super) fn fkine(robot: &Robot, q: &[f64]) -> Pose {
    let last = body_poses(robot, q).last().copied().unwrap_or(robot.base);
    last * robot.tool
}

/// 6×n: column i is the tool-origin velocity (vx vy vz) and angular velocity (wx wy wz)
/// for unit `qd_i`, in world axes.
pub(super) fn jacobian0(robot: &Robot, q: &[f64]) -> DMatrix<f64> {
    let poses = body_poses(robot, q);
    let tool = poses.last().copied().unwrap_or(robot.base) * robot.tool;
    let p_tool = tool.translation.vector;
    let mut jac = DMatrix::zeros(6, robot.joints.len());
    for (i, (joint, pose)) in robot.joints.iter().zip(&poses).enumerate() {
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
