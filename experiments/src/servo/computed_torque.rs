//! Computed torque on the whole arm (§2.5, §8.1.5): one or every joint along a quintic
//! under the 2 ms controller, any `Dynamics<N>` model as both the plant and the
//! controller's model.

use symdyn_compiler::Robot;
use symdyn_runtime::{Arm, ComputedTorque, Dynamics, Quintic};

use super::check_duration;
use crate::plant::{ArmDrives, Puma, QN, joint_index};
use crate::series::{columns, merit};
use crate::{Error, Series, num};

/// Which joints move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joints {
    /// This one (1-based); the others hold their start angles.
    One(usize),
    /// Every joint, each from its start to its target.
    All,
}

/// A computed-torque tracking run: the arm at rest at `start`, each moving joint along a
/// quintic to `to` in `move_time`, the controller of Fig. 2.29 at `period` on
/// encoder-quantised angles with the λ velocity filter and friction feed-forward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComputedTorqueSetup<const N: usize> {
    /// Start angles, rad.
    pub start: [f64; N],
    /// Target angles, rad (of the moving joints; the others hold `start`).
    pub to: [f64; N],
    /// Which joints move.
    pub joints: Joints,
    /// The quintics' duration, s (0.5 s: the book's swing, §8.1.5).
    pub move_time: f64,
    /// Simulated time, s (default 0.8).
    pub duration: f64,
    /// The controller's period, s (2 ms, §8.1.5).
    pub period: f64,
    /// Position gain per joint, 1/s² (Fig. 8.10: 2e3).
    pub kp: [f64; N],
    /// Velocity gain per joint, 1/s (Fig. 8.10: 30).
    pub kv: [f64; N],
    /// The velocity filter's pole λ (eq. 8.37: 0.85).
    pub lambda: f64,
    /// The fraction of the friction fed forward (0.8, §8.1.5).
    pub friction_scale: f64,
    /// Gears, motor friction, torque limits and encoder resolution per joint.
    pub drives: ArmDrives<N>,
}

impl<const N: usize> Default for ComputedTorqueSetup<N> {
    /// The book's controller (2 ms, Kp 2e3, Kv 30, λ 0.85, 80 % friction) and swing timing
    /// (0.5 s quintic, 0.8 s run) on frictionless, unlimited, unquantised joints at zero,
    /// every joint moving (and none going anywhere until `to` is set).
    fn default() -> Self {
        ComputedTorqueSetup {
            start: [0.0; N],
            to: [0.0; N],
            joints: Joints::All,
            move_time: 0.5,
            duration: 0.8,
            period: 0.002,
            kp: [2e3; N],
            kv: [30.0; N],
            lambda: 0.85,
            friction_scale: 0.8,
            drives: ArmDrives {
                friction: [(1.0, symdyn_runtime::Friction::NONE); N],
                limit: [f64::INFINITY; N],
                resolution: [0.0; N],
            },
        }
    }
}

impl<const N: usize> ComputedTorqueSetup<N> {
    /// The book's controller on `robot`'s drives ([`ArmDrives::of`]: friction, torque
    /// limits and encoders where the model gives them), at rest at `start`, `joints` each
    /// going to `to`.
    pub fn for_robot(
        robot: &Robot,
        start: [f64; N],
        to: [f64; N],
        joints: Joints,
    ) -> Result<Self, Error> {
        Ok(ComputedTorqueSetup {
            start,
            to,
            joints,
            drives: ArmDrives::of(robot)?,
            ..Self::default()
        })
    }

    /// Whether joint `i` (0-based) moves.
    fn moves(&self, i: usize) -> bool {
        match self.joints {
            Joints::One(j) => j == i + 1,
            Joints::All => true,
        }
    }
}

/// What a tracking run did.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracking {
    /// The samples every millisecond. For [`Joints::One`]: the joint's `q_demand_rad`,
    /// `q_rad`, `qd_demand_rad_s`, `qd_rad_s`, `error_rad` and `torque_Nm`; for
    /// [`Joints::All`]: `error<j>_rad` for every joint `j` (1-based), then `torque<j>_Nm`.
    /// The summary: `peak_error`, `final_error` and `peak_speed` of the one joint; for
    /// every joint, the worst `peak_error` and `final_error` and each `peak_error<j>`,
    /// `final_error<j>`.
    pub series: Series,
    /// Per joint, the largest |error| during the run, rad.
    pub peak_error: Vec<f64>,
    /// Per joint, the error at the end, rad (signed).
    pub final_error: Vec<f64>,
    /// Per joint, the largest |speed|, rad/s.
    pub peak_speed: Vec<f64>,
}

/// The arm of `model` (plant and the controller's model alike) under computed torque as
/// `setup` says, simulated at 0.2 ms. An error if a moving joint is out of range, a value
/// is not finite, or the simulation faults (a non-positive-definite M).
pub fn computed_torque<const N: usize, D: Dynamics<N>>(
    model: &D,
    setup: &ComputedTorqueSetup<N>,
) -> Result<Tracking, Error> {
    check_duration(setup.duration)?;
    if let Joints::One(j) = setup.joints
        && (j == 0 || j > N)
    {
        return Err(Error::field("joint", format!("expected 1 to {N}, found {j}")));
    }
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !(finite(&setup.start) && finite(&setup.to) && finite(&setup.kp) && finite(&setup.kv)) {
        return Err(Error::setup("computed torque: start, target and gains must be finite"));
    }
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if !(positive(setup.move_time) && positive(setup.period) && (0.0..1.0).contains(&setup.lambda))
    {
        return Err(Error::setup(
            "computed torque: the move time and period must be positive, λ in [0, 1)",
        ));
    }
    let trajectory: [Quintic; N] = core::array::from_fn(|i| Quintic {
        start: setup.start[i],
        end: if setup.moves(i) { setup.to[i] } else { setup.start[i] },
        duration: setup.move_time,
    });
    let d = &setup.drives;
    let mut ct = ComputedTorque::new(trajectory, d.friction, d.resolution, d.limit);
    ct.period = setup.period;
    ct.kp = setup.kp;
    ct.kv = setup.kv;
    ct.lambda = setup.lambda;
    ct.friction_scale = setup.friction_scale;
    ct.min_speed = core::array::from_fn(|i| 2.0 * d.resolution[i] / setup.period);
    let mut arm = Arm::new(model, setup.start, d.friction);
    let mut tau = [0.0; N];
    // Per row: t, then per joint demand, angle, demanded and actual speed, torque.
    let mut log: Vec<(f64, [[f64; 5]; N])> = Vec::new();
    let mut k = 0;
    let report = symdyn_runtime::run(
        &mut arm,
        &mut [&mut ct],
        &mut tau,
        2e-4,
        setup.duration,
        &mut |t, plant, input| {
            k += 1;
            if k % 5 == 0 {
                let joint = |i: usize| {
                    let (qd, vd, _) = trajectory[i].at(t);
                    [qd, plant.state.q[i], vd, plant.state.qd[i], input[i]]
                };
                log.push((t, core::array::from_fn(joint)));
            }
        },
    );
    if report.fault {
        return Err(Error::Fault);
    }
    let error = |r: &[f64; 5]| r[1] - r[0];
    let peak_error: Vec<f64> =
        (0..N).map(|i| log.iter().map(|r| error(&r.1[i]).abs()).fold(0.0, f64::max)).collect();
    let final_error: Vec<f64> =
        (0..N).map(|i| log.last().map_or(f64::NAN, |r| error(&r.1[i]))).collect();
    let peak_speed: Vec<f64> =
        (0..N).map(|i| log.iter().map(|r| r.1[i][3].abs()).fold(0.0, f64::max)).collect();
    let mut summary = Vec::new();
    let gains = format!(
        "{} ms, Kp {:e}, Kv {}, λ {}, {} % friction",
        num(setup.period * 1e3),
        setup.kp[0],
        num(setup.kv[0]),
        num(setup.lambda),
        num(setup.friction_scale * 100.0)
    );
    let (title, names, rows) = match setup.joints {
        Joints::One(j) => {
            let i = j - 1;
            summary.push(merit("peak_error", peak_error[i], "rad"));
            summary.push(merit("final_error", final_error[i], "rad"));
            summary.push(merit("peak_speed", peak_speed[i], "rad/s"));
            let rows = log
                .iter()
                .map(|(t, r)| {
                    let r = r[i];
                    vec![*t, r[0], r[1], r[2], r[3], r[1] - r[0], r[4]]
                })
                .collect();
            let title = format!(
                "joint {j} {}° quintic swing in {} s under computed torque ({gains})",
                num((setup.to[i] - setup.start[i]).to_degrees()),
                num(setup.move_time)
            );
            let names = columns(&[
                "q_demand_rad",
                "q_rad",
                "qd_demand_rad_s",
                "qd_rad_s",
                "error_rad",
                "torque_Nm",
            ]);
            (title, names, rows)
        }
        Joints::All => {
            summary.push(merit(
                "peak_error",
                peak_error.iter().copied().fold(0.0, f64::max),
                "rad",
            ));
            let worst = final_error
                .iter()
                .copied()
                .fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
            summary.push(merit("final_error", worst, "rad"));
            for i in 0..N {
                summary.push(merit(&format!("peak_error{}", i + 1), peak_error[i], "rad"));
                summary.push(merit(&format!("final_error{}", i + 1), final_error[i], "rad"));
            }
            let rows = log
                .iter()
                .map(|(t, r)| {
                    std::iter::once(*t)
                        .chain(r.iter().map(error))
                        .chain(r.iter().map(|x| x[4]))
                        .collect()
                })
                .collect();
            let title = format!(
                "all {N} joints along quintics in {} s under computed torque ({gains})",
                num(setup.move_time)
            );
            let names = (1..=N)
                .map(|j| format!("error{j}_rad"))
                .chain((1..=N).map(|j| format!("torque{j}_Nm")))
                .collect();
            (title, names, rows)
        }
    };
    Ok(Tracking {
        series: Series { title, x: "t_s", columns: names, rows, summary },
        peak_error,
        final_error,
        peak_speed,
    })
}

/// The Puma swing of `symdyn servo --loop computed-torque`: the committed generated Puma
/// (plant and controller model) at its nominal pose qn with `robot`'s drives, `joints`
/// swung by `degrees` from qn, or each to `to` (rad) when given; `duration` simulated.
pub fn puma_swing(
    robot: &Robot,
    joints: Joints,
    (degrees, to): (f64, Option<[f64; 6]>),
    duration: f64,
) -> Result<Tracking, Error> {
    if let Joints::One(j) = joints {
        joint_index(robot, j)?;
    }
    let to = to.unwrap_or_else(|| QN.map(|q| q + degrees.to_radians()));
    let setup =
        ComputedTorqueSetup { duration, ..ComputedTorqueSetup::for_robot(robot, QN, to, joints)? };
    computed_torque(&Puma, &setup)
}

/// Computed torque on any model file: its interpreted dynamics
/// ([`Interpreted<N>`](symdyn_compiler::Interpreted), `N` picked from the model by
/// [`dispatch`](symdyn_compiler::dispatch)) as plant and controller model, its drives
/// ([`ArmDrives::of`]), from [`nominal_pose`](crate::nominal_pose): the `joints` each to
/// `to` (rad or m, one per joint), by default to the middle of its `limits.q`; a joint
/// that starts there goes halfway to its upper limit instead, and one without limits
/// moves 0.5 rad (revolute) or 0.1 m (prismatic). The quintics take the book's 0.5 s, or
/// longer where a moving joint's `limits.qd` or `limits.qdd` needs it (a quintic's peak
/// speed is 15/8 and its peak acceleration 10/√3 of the move over its time, squared for
/// the latter); `duration` defaults to that time plus 0.3 s.
pub fn track(
    robot: &Robot,
    joints: Joints,
    to: Option<&[f64]>,
    duration: Option<f64>,
) -> Result<Tracking, Error> {
    let n = robot.dof();
    if let Joints::One(j) = joints {
        joint_index(robot, j)?;
    }
    let start = crate::nominal_pose(robot);
    let to: Vec<f64> = match to {
        Some(t) if t.len() == n => t.to_vec(),
        Some(t) => {
            return Err(Error::field("to", format!("expected {n} targets, found {}", t.len())));
        }
        None => default_targets(robot, &start),
    };
    let mut move_time: f64 = 0.5;
    for (i, j) in robot.independent().iter().enumerate() {
        let moves = matches!(joints, Joints::All) || joints == Joints::One(i + 1);
        let delta = (to[i] - start[i]).abs();
        if !moves || !delta.is_finite() {
            continue;
        }
        if let Some(v) = j.limits.qd.filter(|v| *v > 0.0) {
            move_time = move_time.max(15.0 / 8.0 * delta / v);
        }
        if let Some(a) = j.limits.qdd.filter(|a| *a > 0.0) {
            move_time = move_time.max((10.0 / 3f64.sqrt() * delta / a).sqrt());
        }
    }
    let duration = duration.unwrap_or(move_time + 0.3);
    let run = Track { robot, joints, start, to, move_time, duration };
    symdyn_compiler::dispatch(robot, run).map_err(|e| Error::setup(e.to_string()))?
}

/// [`track`]'s default targets from `start`: each joint to the middle of its `limits.q`, or
/// halfway to its upper limit if it starts there; without limits 0.5 rad (revolute) or
/// 0.1 m (prismatic) on.
pub(crate) fn default_targets(robot: &Robot, start: &[f64]) -> Vec<f64> {
    robot
        .independent()
        .iter()
        .zip(start)
        .map(|(j, &s)| match (j.limits.q, j.kind) {
            (Some((lo, hi)), _) if (0.5 * (lo + hi) - s).abs() > 0.01 * (hi - lo) => {
                0.5 * (lo + hi)
            }
            (Some((_, hi)), _) => 0.5 * (s + hi),
            (None, symdyn_compiler::JointKind::Revolute) => s + 0.5,
            (None, symdyn_compiler::JointKind::Prismatic) => s + 0.1,
        })
        .collect()
}

/// [`track`] once `N` is known.
struct Track<'a> {
    robot: &'a Robot,
    joints: Joints,
    start: Vec<f64>,
    to: Vec<f64>,
    move_time: f64,
    duration: f64,
}

impl symdyn_compiler::WithDof for Track<'_> {
    type Output = Result<Tracking, Error>;

    fn run<const N: usize>(self, model: symdyn_compiler::Interpreted<N>) -> Self::Output {
        let at =
            |v: &[f64]| -> [f64; N] { core::array::from_fn(|i| v.get(i).copied().unwrap_or(0.0)) };
        let (start, to) = (at(&self.start), at(&self.to));
        let setup = ComputedTorqueSetup {
            move_time: self.move_time,
            duration: self.duration,
            ..ComputedTorqueSetup::for_robot(self.robot, start, to, self.joints)?
        };
        computed_torque(&model, &setup)
    }
}
