//! Forward kinematics and the world-frame Jacobian.

use nalgebra::{DMatrix, Point3, Vector3};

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

/// The moving bodies (a floating base's own first, at `base`) with their world poses.
fn bodies<'r>(
    robot: &'r Robot,
    base: &Pose,
    poses: &[Pose],
) -> Vec<(&'r crate::model::Inertial, Pose)> {
    let mut out: Vec<_> = robot.floating.iter().map(|b| (b, *base)).collect();
    out.extend(robot.joints.iter().map(|j| &j.body).zip(poses.iter().copied()));
    out
}

/// The total mass of the moving bodies and their centre of mass in the world (zero if
/// nothing has mass), from the body poses `poses` (a floating base's at `base`).
pub(super) fn com(robot: &Robot, base: &Pose, poses: &[Pose]) -> (f64, Vector3<f64>) {
    let all = bodies(robot, base, poses);
    let total: f64 = all.iter().map(|(b, _)| b.mass).sum();
    if total == 0.0 {
        return (0.0, Vector3::zeros());
    }
    let sum: Vector3<f64> =
        all.iter().map(|(b, pose)| b.mass * (pose * Point3::from(b.com)).coords).sum();
    (total, sum / total)
}

/// 3 × n, the joints' columns of the centre of mass's Jacobian: per body the velocity of
/// its centre of mass for unit `qd_i` of each joint supporting it (about the joint's axis
/// through its body frame's origin, or along it), weighted by the body's share of the mass.
pub(super) fn com_jacobian(robot: &Robot, base: &Pose, poses: &[Pose]) -> DMatrix<f64> {
    let (total, _) = com(robot, base, poses);
    let mut jac = DMatrix::zeros(3, robot.joints.len());
    if total == 0.0 {
        return jac;
    }
    for (b, (body, pose)) in robot.joints.iter().zip(poses).enumerate() {
        if body.body.mass == 0.0 {
            continue;
        }
        let c = (pose * Point3::from(body.body.com)).coords;
        let w = body.body.mass / total;
        for (i, (joint, frame)) in robot.joints.iter().zip(poses).enumerate() {
            if !robot.supports(i, b) {
                continue;
            }
            let z: Vector3<f64> = frame.rotation * joint.axis.into_inner();
            let v = match joint.kind {
                JointKind::Revolute => z.cross(&(c - frame.translation.vector)),
                JointKind::Prismatic => z,
            };
            let mut column = jac.fixed_view_mut::<3, 1>(0, i);
            column += w * v;
        }
    }
    jac
}
