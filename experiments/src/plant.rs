//! What the experiments share about the plant: the generated Puma as a runtime type, the
//! Puma model compiled in, and a model joint's drive, velocity loop and axis in the
//! runtime's terms.

use symdyn_compiler::{NumericEngine, Robot};
use symdyn_runtime::{Axis, Drive, Friction, VelocityLoop};

use crate::Error;

/// The committed generated Puma 560 crate (`generated/puma560`) as a `Dynamics<6>` type.
#[derive(Debug, Clone, Copy, Default)]
pub struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

/// The Puma's nominal pose qn (book §2.2.4): the arm out horizontally, the wrist bent.
pub const QN: [f64; 6] = [
    0.0,
    std::f64::consts::FRAC_PI_4,
    -std::f64::consts::PI,
    0.0,
    std::f64::consts::FRAC_PI_4,
    0.0,
];

/// `robots/puma560.yaml`, compiled in so the experiments run from anywhere.
pub const PUMA_MODEL: &str = include_str!("../../robots/puma560.yaml");

/// The compiled-in Puma 560 model.
pub fn puma() -> Result<Robot, Error> {
    Ok(symdyn_compiler::load_str(PUMA_MODEL, "robots/puma560.yaml")?)
}

/// Whether `robot` is a Puma 560 model (its name starts with `puma560`, as the YAML, MDH
/// and URDF files' do, and it has the six joints): its nominal pose is [`QN`].
pub fn is_puma(robot: &Robot) -> bool {
    robot.name.starts_with("puma560") && robot.dof() == 6
}

/// The pose a joint's servo experiments run at: each joint at zero, or mid-range where its
/// range excludes zero (the Puma's ranges all include zero: its servo runs are at q = 0).
pub fn rest_pose(robot: &Robot) -> Vec<f64> {
    robot
        .independent()
        .iter()
        .map(|jt| {
            jt.limits
                .q
                .map_or(0.0, |(lo, hi)| if lo <= 0.0 && hi >= 0.0 { 0.0 } else { 0.5 * (lo + hi) })
        })
        .collect()
}

/// The pose the fixation and arm experiments start from: a Puma's nominal pose [`QN`], for
/// another robot its [`rest_pose`].
pub fn nominal_pose(robot: &Robot) -> Vec<f64> {
    if is_puma(robot) { QN.to_vec() } else { rest_pose(robot) }
}

/// `joint` (1-based) checked against the robot's joints: its 0-based index.
pub(crate) fn joint_index(robot: &Robot, joint: usize) -> Result<usize, Error> {
    let n = robot.dof();
    if joint == 0 || joint > n {
        return Err(Error::field("joint", format!("expected 1 to {n}, found {joint}")));
    }
    Ok(joint - 1)
}

/// Joint `j` (0-based) of the model, or an error saying how many there are.
fn joint(robot: &Robot, j: usize) -> Result<&symdyn_compiler::Joint, Error> {
    robot.independent().get(j).copied().ok_or_else(|| {
        Error::setup(format!("joint {}: the model has {} joints", j + 1, robot.dof()))
    })
}

/// A joint's motor friction from the model (none when the model gives none): the model
/// file's `Friction` is the runtime's.
fn friction(joint: &symdyn_compiler::Joint) -> Friction {
    joint.friction.unwrap_or(Friction::NONE)
}

/// Joint `j`'s (0-based) motor, amplifier and friction from the model; an error naming
/// every field the motor lacks.
pub fn drive(robot: &Robot, j: usize) -> Result<Drive, Error> {
    let joint = joint(robot, j)?;
    let m = joint
        .motor
        .ok_or_else(|| Error::setup(format!("joint {} has no motor in the model", j + 1)))?;
    let fields = [("Km", m.km), ("Rm", m.rm), ("Ki", m.ki), ("imax", m.imax), ("vmax", m.vmax)];
    let missing: Vec<&str> = fields.iter().filter(|f| f.1.is_none()).map(|f| f.0).collect();
    if let Some((last, rest)) = missing.split_last() {
        let what = if rest.is_empty() {
            last.to_string()
        } else {
            format!("{} or {last}", rest.join(", "))
        };
        return Err(Error::setup(format!(
            "joint {}'s motor gives no {what}, which the servo models need",
            j + 1
        )));
    }
    let [km, rm, ki, imax, vmax] = fields.map(|f| f.1.unwrap_or(f64::NAN));
    Ok(Drive {
        jm: m.jm,
        gear: m.gear,
        km,
        rm,
        ki,
        imax,
        vmax,
        encoder: m.encoder.unwrap_or(0) as f64,
        friction: friction(joint),
    })
}

/// Table 2.20's θ̇max for joint 1: the link speed its velocity loop holds at the ±10 V
/// demand limit, rad/s (the one entry of that table the text keeps for joint 1, §8.1.3).
pub const J1_VELOCITY_LIMIT: f64 = 1.42;

/// Joint `j`'s (0-based) analog velocity loop (eq. 2.77), its motor `d`. The gains are
/// measured on the Puma's joint 6 only (Kgain 2.26, Kvel 1.75, §2.3.5) and each axis's loop
/// gain is trimmed separately (R29): for joint 1 of a Puma 560 model (its name starts with
/// `puma560`, as the YAML, MDH and URDF files' do), `Kvel` is set so that the saturated
/// demand holds the link at Table 2.20's 1.42 rad/s against its friction. Every other joint
/// keeps joint 6's gains (the Puma's other rows of Table 2.20 are lost; joint 6's measured
/// transfer function is eq. 2.79's). An error if a Puma's joint-1 drive cannot hold that
/// speed (other friction or amplifier limits).
pub fn velocity_loop(robot: &Robot, j: usize, d: &Drive) -> Result<VelocityLoop, Error> {
    let vl = VelocityLoop::PUMA;
    match j {
        0 if robot.name.starts_with("puma560") => vl.with_saturated_speed(d, J1_VELOCITY_LIMIT * d.gear.abs()).ok_or_else(|| {
            Error::setup(format!(
                "joint 1's velocity loop cannot be trimmed to hold Table 2.20's {J1_VELOCITY_LIMIT} rad/s: the model's friction, current limit or amplifier voltage do not allow that speed"
            ))
        }),
        _ => Ok(vl),
    }
}

/// The inertia joint `j`'s (0-based) motor sees at `q`: the link's `M_jj` (which includes
/// the armature `G² Jm`) reflected through the gear.
pub fn motor_inertia(robot: &Robot, j: usize, q: &[f64]) -> Result<f64, Error> {
    let m = NumericEngine::new(robot).inertia(q).map_err(|e| Error::setup(e.to_string()))?;
    let g = joint(robot, j)?.motor.map_or(1.0, |m| m.gear);
    Ok(m[(j, j)] / (g * g))
}

/// Joint `j` (0-based) of `robot` as a motor-referenced axis at `q`: its drive and the
/// inertia its motor sees there.
pub fn joint_axis(robot: &Robot, j: usize, q: &[f64]) -> Result<Axis, Error> {
    let d = drive(robot, j)?;
    Ok(Axis::new(motor_inertia(robot, j, q)?, d))
}

/// What a whole arm's computed-torque controller needs of the drives, per joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmDrives<const N: usize> {
    /// Gear ratio and motor friction (ratio 1, no friction where the model has no motor).
    pub friction: [(f64, Friction); N],
    /// Torque limit, N·m: `Km · imax · |G|` (the current limit) where the drive is
    /// complete, else the model's `limits.torque`, else unlimited.
    pub limit: [f64; N],
    /// Encoder resolution, link rad per count (0 where the motor has no encoder).
    pub resolution: [f64; N],
}

impl<const N: usize> ArmDrives<N> {
    /// The drives of `robot`'s joints; an error if it does not have `N` of them.
    pub fn of(robot: &Robot) -> Result<ArmDrives<N>, Error> {
        if robot.dof() != N {
            return Err(Error::setup(format!("the model has {} joints, the arm {N}", robot.dof())));
        }
        let joints = robot.independent();
        let mut out = ArmDrives {
            friction: [(1.0, Friction::NONE); N],
            limit: [f64::INFINITY; N],
            resolution: [0.0; N],
        };
        for (j, joint) in joints.iter().enumerate() {
            let gear = joint.motor.map_or(1.0, |m| m.gear);
            out.friction[j] = (gear, friction(joint));
            out.limit[j] = joint.limits.torque.unwrap_or(f64::INFINITY);
            if let Some(e) = joint.motor.and_then(|m| m.encoder).filter(|&e| e > 0) {
                out.resolution[j] = std::f64::consts::TAU / e as f64 / gear.abs();
            }
            if let Ok(d) = drive(robot, j) {
                out.limit[j] = d.km * d.imax * d.gear.abs();
            }
        }
        Ok(out)
    }
}

/// Joint `joint` (1-based) of `robot` for a single-axis experiment: its 0-based index, its
/// drive, and the inertia its motor sees at the [`rest_pose`].
pub(crate) fn joint_motor(robot: &Robot, joint: usize) -> Result<(usize, Drive, f64), Error> {
    joint_motor_at(robot, joint, &rest_pose(robot))
}

/// [`joint_motor`] at the pose `q`.
pub(crate) fn joint_motor_at(
    robot: &Robot,
    joint: usize,
    q: &[f64],
) -> Result<(usize, Drive, f64), Error> {
    let j = joint_index(robot, joint)?;
    let d = drive(robot, j)?;
    Ok((j, d, motor_inertia(robot, j, q)?))
}
