//! Operational-space control on the whole arm: one frame's origin along a straight line to
//! a Cartesian target under the runtime's [`OperationalSpace`] controller, any model that
//! has the frame ([`Dynamics`] and [`Frames`]) as both the plant and the controller's
//! model.

use symdyn_compiler::{CompileOptions, FrameSelection, Robot};
use symdyn_runtime::{Arm, Dynamics, Frames, OperationalSpace, Quintic};

use super::check_duration;
use crate::plant::ArmDrives;
use crate::series::{columns, merit};
use crate::{Error, Series, num};

/// The fastest the origin moves along the line by default, m/s (the quintic's peak speed
/// is 15/8 of the distance over its time).
const PEAK_SPEED: f64 = 0.5;

/// An operational-space run: the arm at rest at `start`, frame `frame`'s origin along a
/// quintic straight line to `to` (world, m) in `move_time`, the null space holding
/// `start`, the controller at `period` on encoder-quantised angles with the λ velocity
/// filter and friction feed-forward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperationalSpaceSetup<const N: usize> {
    /// Start angles (and the null space's posture), rad or m.
    pub start: [f64; N],
    /// The frame, its index in the model's [`Frames`].
    pub frame: usize,
    /// The target of the frame's origin, world, m.
    pub to: [f64; 3],
    /// The line's duration, s.
    pub move_time: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// The controller's period, s (2 ms).
    pub period: f64,
    /// Task stiffness, 1/s².
    pub kp: f64,
    /// Task damping, 1/s.
    pub kd: f64,
    /// Posture stiffness, 1/s².
    pub null_kp: f64,
    /// Posture damping, 1/s.
    pub null_kd: f64,
    /// The velocity filter's pole λ.
    pub lambda: f64,
    /// The fraction of the friction fed forward.
    pub friction_scale: f64,
    /// Gears, motor friction, torque limits and encoder resolution per joint.
    pub drives: ArmDrives<N>,
}

impl<const N: usize> OperationalSpaceSetup<N> {
    /// The runtime controller's defaults ([`OperationalSpace::new`]) on frictionless,
    /// unlimited, unquantised joints: frame `frame` from `start` to `to` in `move_time`,
    /// 0.3 s more simulated.
    pub fn new(start: [f64; N], frame: usize, to: [f64; 3], move_time: f64) -> Self {
        let c = OperationalSpace::<N>::new(
            frame,
            [Quintic { start: 0.0, end: 0.0, duration: 1.0 }; 3],
            start,
            [(1.0, symdyn_runtime::Friction::NONE); N],
            [0.0; N],
            [f64::INFINITY; N],
        );
        OperationalSpaceSetup {
            start,
            frame,
            to,
            move_time,
            duration: move_time + 0.3,
            period: c.period,
            kp: c.kp,
            kd: c.kd,
            null_kp: c.null_kp,
            null_kd: c.null_kd,
            lambda: c.lambda,
            friction_scale: c.friction_scale,
            drives: ArmDrives {
                friction: [(1.0, symdyn_runtime::Friction::NONE); N],
                limit: [f64::INFINITY; N],
                resolution: [0.0; N],
            },
        }
    }

    /// The controller this set-up runs, its path starting where the frame is at `start`.
    pub fn controller<D: Frames<N>>(&self, model: &D) -> OperationalSpace<N> {
        let pose = model.frame_pose(self.frame, &self.start);
        let path = core::array::from_fn(|k| Quintic {
            start: pose[k][3],
            end: self.to[k],
            duration: self.move_time,
        });
        let d = &self.drives;
        let mut c =
            OperationalSpace::new(self.frame, path, self.start, d.friction, d.resolution, d.limit);
        c.period = self.period;
        (c.kp, c.kd, c.null_kp, c.null_kd) = (self.kp, self.kd, self.null_kp, self.null_kd);
        c.lambda = self.lambda;
        c.friction_scale = self.friction_scale;
        c.min_speed = core::array::from_fn(|i| 2.0 * d.resolution[i] / self.period);
        c
    }
}

/// One logged sample: t, the demanded position, the origin's, the torques.
type Sample<const N: usize> = (f64, [f64; 3], [f64; 3], [f64; N]);

/// What an operational-space run did.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskTracking {
    /// The samples every millisecond: the demanded `x_demand_m`, `y_demand_m`,
    /// `z_demand_m`, the origin's `x_m`, `y_m`, `z_m`, the distance between them
    /// `error_m`, then `torque<j>_Nm` per joint. The summary: `distance` (start to
    /// target), `peak_error`, `final_error` (m) and `peak_torque<j>`.
    pub series: Series,
    /// The largest distance from the demand during the run, m.
    pub peak_error: f64,
    /// The distance from the target at the end, m.
    pub final_error: f64,
    /// Where the origin ended, world, m.
    pub final_position: [f64; 3],
}

/// The arm of `model` (plant and the controller's model alike) under operational-space
/// control as `setup` says, simulated at 0.2 ms. An error if the frame is not one of the
/// model's, its position task is singular at the start (fewer than three independent
/// directions of motion: a planar arm), a value is not finite, or the simulation faults.
pub fn operational_space<const N: usize, D: Dynamics<N> + Frames<N>>(
    model: &D,
    setup: &OperationalSpaceSetup<N>,
) -> Result<TaskTracking, Error> {
    check_duration(setup.duration)?;
    let frame = model.frame_name(setup.frame).ok_or_else(|| {
        Error::field(
            "frame",
            format!("expected a frame index below {}, found {}", model.frame_count(), setup.frame),
        )
    })?;
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let gains = [setup.kp, setup.kd, setup.null_kp, setup.null_kd];
    if !(finite(&setup.start) && finite(&setup.to) && finite(&gains)) {
        return Err(Error::setup("operational space: start, target and gains must be finite"));
    }
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if !(positive(setup.move_time) && positive(setup.period) && (0.0..1.0).contains(&setup.lambda))
    {
        return Err(Error::setup(
            "operational space: the move time and period must be positive, λ in [0, 1)",
        ));
    }
    let mut osc = setup.controller(model);
    if osc.task_inertia(model, &setup.start).is_none() {
        return Err(Error::setup(format!(
            "operational space: `{frame}`'s position task is singular at the start pose (J M⁻¹ Jᵀ is not positive definite: its origin cannot move in three independent directions)"
        )));
    }
    let path = osc.path;
    let d = &setup.drives;
    let mut arm = Arm::new(model, setup.start, d.friction);
    let mut tau = [0.0; N];
    let mut log: Vec<Sample<N>> = Vec::new();
    let mut k = 0;
    let report = symdyn_runtime::run(
        &mut arm,
        &mut [&mut osc],
        &mut tau,
        2e-4,
        setup.duration,
        &mut |t, plant, input| {
            k += 1;
            if k % 5 == 0 {
                let pose = plant.model.frame_pose(setup.frame, &plant.state.q);
                let demand = path.map(|p| p.at(t).0);
                log.push((t, demand, core::array::from_fn(|i| pose[i][3]), *input));
            }
        },
    );
    if report.fault {
        return Err(Error::Fault);
    }
    let distance = |a: &[f64; 3], b: &[f64; 3]| {
        a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
    };
    let peak_error = log.iter().map(|r| distance(&r.1, &r.2)).fold(0.0, f64::max);
    let final_position = log.last().map_or([f64::NAN; 3], |r| r.2);
    let final_error = distance(&final_position, &setup.to);
    let start = path.map(|p| p.start);
    let mut summary = vec![
        merit("distance", distance(&start, &setup.to), "m"),
        merit("peak_error", peak_error, "m"),
        merit("final_error", final_error, "m"),
    ];
    for i in 0..N {
        let peak = log.iter().map(|r| r.3[i].abs()).fold(0.0, f64::max);
        summary.push(merit(&format!("peak_torque{}", i + 1), peak, "N·m"));
    }
    let rows = log
        .iter()
        .map(|(t, demand, x, tau)| {
            let mut row = vec![*t];
            row.extend(demand);
            row.extend(x);
            row.push(distance(demand, x));
            row.extend(tau);
            row
        })
        .collect();
    let mut names = columns(&["x_demand_m", "y_demand_m", "z_demand_m", "x_m", "y_m", "z_m"]);
    names.push("error_m".into());
    names.extend((1..=N).map(|j| format!("torque{j}_Nm")));
    let title = format!(
        "`{frame}` along a {} mm straight line in {} s under operational-space control ({} ms, Kp {}, Kd {}, null space Kp {}, Kd {}, λ {}, {} % friction)",
        num(distance(&start, &setup.to) * 1e3),
        num(setup.move_time),
        num(setup.period * 1e3),
        num(setup.kp),
        num(setup.kd),
        num(setup.null_kp),
        num(setup.null_kd),
        num(setup.lambda),
        num(setup.friction_scale * 100.0)
    );
    Ok(TaskTracking {
        series: Series { title, x: "t_s", columns: names, rows, summary },
        peak_error,
        final_error,
        final_position,
    })
}

/// Operational-space control on any model file, interpreted
/// ([`Interpreted<N>`](symdyn_compiler::Interpreted) with the frame's functions, `N` from the
/// model by [`dispatch_with`](symdyn_compiler::dispatch_with)): its drives
/// ([`ArmDrives::of`]), at rest at [`nominal_pose`](crate::nominal_pose), frame `frame`
/// (default: the model's first tip frame, the DH `tool`) to `to` (world, m; default: where
/// the frame is once every joint is at computed torque's default target, the middle of its
/// range — a point the arm reaches). The line takes 0.5 s, or longer so that the origin
/// moves at most 0.5 m/s; `duration` defaults to that time plus 0.3 s.
pub fn reach(
    robot: &Robot,
    frame: Option<&str>,
    to: Option<[f64; 3]>,
    duration: Option<f64>,
) -> Result<TaskTracking, Error> {
    let name = match frame {
        Some(name) => {
            let f = robot.frame(name).ok_or_else(|| {
                let known: Vec<&str> = robot.frames.iter().map(|f| f.name.as_str()).collect();
                Error::field(
                    "frame",
                    format!("`{}` has no frame `{name}` (it has {})", robot.name, known.join(", ")),
                )
            })?;
            robot.frames[f].name.clone()
        }
        None => {
            let f = robot
                .tip_frames()
                .first()
                .copied()
                .ok_or_else(|| Error::setup(format!("`{}` has no frames", robot.name)))?;
            robot.frames[f].name.clone()
        }
    };
    if robot.floating.is_some() {
        return Err(Error::setup(
            "operational-space control runs on fixed bases (a floating base's is whole-body control)",
        ));
    }
    if !robot.massless_joints().is_empty() {
        return Err(Error::setup(format!(
            "`{}` is kinematics-only (joints that move no mass: M has no inverse), so it cannot be simulated",
            robot.name
        )));
    }
    let start = crate::nominal_pose(robot);
    let run = Reach { robot, start, to, duration };
    let options =
        CompileOptions { frames: FrameSelection::Named(vec![name]), ..Default::default() };
    symdyn_compiler::dispatch_with(robot, &options, run).map_err(|e| Error::setup(e.to_string()))?
}

/// [`reach`] once `N` is known.
struct Reach<'a> {
    robot: &'a Robot,
    start: Vec<f64>,
    to: Option<[f64; 3]>,
    duration: Option<f64>,
}

impl symdyn_compiler::WithDof for Reach<'_> {
    type Output = Result<TaskTracking, Error>;

    fn run<const N: usize>(self, model: symdyn_compiler::Interpreted<N>) -> Self::Output {
        let start: [f64; N] = core::array::from_fn(|i| self.start.get(i).copied().unwrap_or(0.0));
        reach_on(&model, self.robot, 0, start, self.to, self.duration)
    }
}

/// The committed generated Puma 560 (plant and controller model, its own frame functions)
/// under operational-space control of its frame `frame` (default `tool`, the only one it
/// was built with) from qn, as [`reach`] does on an interpreted model.
pub fn puma_reach(
    robot: &Robot,
    frame: Option<&str>,
    to: Option<[f64; 3]>,
    duration: Option<f64>,
) -> Result<TaskTracking, Error> {
    use symdyn_runtime::Frames;
    let puma = crate::plant::Puma;
    let name = frame.unwrap_or("tool");
    let index = puma.frame_index(name).ok_or_else(|| {
        let known: Vec<&str> = (0..puma.frame_count()).filter_map(|f| puma.frame_name(f)).collect();
        Error::field(
            "frame",
            format!(
                "the committed Puma 560 was built with the frames {} only, not `{name}`: run the model file interpreted (`--model`) for another",
                known.join(", ")
            ),
        )
    })?;
    reach_on(&puma, robot, index, crate::plant::QN, to, duration)
}

/// [`reach`] on `model`: frame `frame` from `start` to `to` (default: where it is at
/// computed torque's default targets) with `robot`'s drives.
fn reach_on<const N: usize, D: Dynamics<N> + Frames<N>>(
    model: &D,
    robot: &Robot,
    frame: usize,
    start: [f64; N],
    to: Option<[f64; 3]>,
    duration: Option<f64>,
) -> Result<TaskTracking, Error> {
    let to = match to {
        Some(to) => to,
        None => {
            let targets = super::computed_torque::default_targets(robot, &start);
            let q: [f64; N] = core::array::from_fn(|i| targets.get(i).copied().unwrap_or(0.0));
            let pose = model.frame_pose(frame, &q);
            core::array::from_fn(|k| pose[k][3])
        }
    };
    let from = model.frame_pose(frame, &start);
    let distance = (0..3).map(|k| (to[k] - from[k][3]).powi(2)).sum::<f64>().sqrt();
    let move_time = (15.0 / 8.0 * distance / PEAK_SPEED).max(0.5);
    let mut setup = OperationalSpaceSetup::new(start, frame, to, move_time);
    setup.drives = ArmDrives::of(robot)?;
    setup.duration = duration.unwrap_or(setup.duration);
    operational_space(model, &setup)
}
