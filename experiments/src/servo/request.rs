//! One servo run named by its loop and its excitation, as `symdyn servo --loop L
//! --response R` names it: the set-up each pair stands for, with the book's defaults for
//! whatever the request leaves out.

use symdyn_compiler::{JointKind, Robot};

use super::{
    CurrentStepSetup, DigitalFrequencySetup, DigitalStepSetup, HybridSetup, Joints,
    PositionFrequencySetup, UnimateMoveSetup, VelocityFrequencySetup, VelocityStepSetup,
};
use crate::{Error, Series};

/// A servo loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Loop {
    /// The analog velocity loop (§2.3.5, eq. 2.77).
    Velocity,
    /// The Unimate digital position loop (§2.3.6) over the analog velocity loop.
    Position,
    /// Current mode (Fig. 2.27): the host sets the motor current directly.
    Current,
    /// The 50 Hz digital axis-velocity loop (§7.5.1).
    DigitalVelocity,
    /// The 2 ms computed-torque controller (§8.1.5) on the whole arm.
    ComputedTorque,
    /// Hybrid visual control of joint 1 (§8.1.6): the computed-torque swing until the
    /// target is in view, then a 20 ms visual PD law over the computed-torque velocity loop.
    Hybrid,
    /// Operational-space control (beyond the book): a frame's origin along a straight line
    /// to a Cartesian target, the null space holding the start pose.
    OperationalSpace,
}

/// What excites the loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Response {
    /// A step of the demand.
    Step,
    /// Sinusoidal demands over a frequency sweep (gain and phase by correlation).
    Frequency,
    /// A swing along a quintic (Fig. 8.3's for the position loop; computed torque's and the
    /// hybrid run's, where a step means the same).
    Swing,
}

impl Loop {
    /// The excitations this loop takes.
    pub fn responses(self) -> &'static [Response] {
        use Response::*;
        match self {
            Loop::Velocity | Loop::DigitalVelocity => &[Step, Frequency],
            Loop::Position => &[Step, Frequency, Swing],
            Loop::Current => &[Step],
            Loop::ComputedTorque | Loop::Hybrid | Loop::OperationalSpace => &[Step, Swing],
        }
    }
}

/// One run. Every `None` (and an empty `to`) takes the book's default for the loop and the
/// excitation; `amplitude` is in the loop's own unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The loop.
    pub servo: Loop,
    /// The excitation (one of [`Loop::responses`]).
    pub response: Response,
    /// The joint; [`Joints::All`] for computed torque only.
    pub joint: Joints,
    /// The demand's size: volts for the velocity loop, amperes in current mode, motor rad/s
    /// for the digital velocity loop, degrees for a position step, the start of the
    /// position swing, the position loop's setpoint sine and computed torque's swing from
    /// qn (the committed Puma), and for the hybrid loop the target's offset from the
    /// swing's end in mm.
    pub amplitude: Option<f64>,
    /// Computed torque's targets, absolute, in degrees (metres for a prismatic joint): one
    /// per joint, or one for a single joint; the others hold their start
    /// ([`nominal_pose`](crate::nominal_pose)). Operational-space control's target of the
    /// frame's origin: `x, y, z` in metres, world axes.
    pub to: Vec<f64>,
    /// Operational-space control's frame, by the model file's name (default: its first tip
    /// frame, the DH `tool`).
    pub frame: Option<String>,
    /// Simulated time, s (not for a frequency response, whose every frequency runs whole
    /// periods).
    pub duration: Option<f64>,
    /// Computed torque and operational-space control on the robot's interpreted model
    /// ([`track`](super::track), [`reach`](super::reach): any model) rather than the
    /// committed generated Puma 560 ([`puma_swing`](super::puma_swing),
    /// [`puma_reach`](super::puma_reach)).
    pub interpreted: bool,
}

impl Default for Request {
    /// The analog velocity loop's step on the Puma's joint 6 (Fig. 2.16's).
    fn default() -> Self {
        Request {
            servo: Loop::Velocity,
            response: Response::Step,
            joint: Joints::One(6),
            amplitude: None,
            to: Vec::new(),
            frame: None,
            duration: None,
            interpreted: false,
        }
    }
}

/// Runs `request` on `robot`: the series of the set-up it names. An error naming the field
/// ([`Error::Field`]) when a value is out of range or does not apply to the run, and
/// [`Error::Setup`] when the robot cannot do it (a drive without the fields the loop needs,
/// hybrid control off the committed Puma).
pub fn run(robot: &Robot, request: &Request) -> Result<Series, Error> {
    use super as exp;
    let Request { servo, response, joint: joints, amplitude, duration, .. } = *request;
    check(request)?;
    if servo == Loop::OperationalSpace {
        let to = match request.to[..] {
            [] => None,
            [x, y, z] => Some([x, y, z]),
            _ => {
                return Err(Error::field(
                    "to",
                    format!(
                        "expected the target's x, y, z in metres (world axes), found {} values",
                        request.to.len()
                    ),
                ));
            }
        };
        let frame = request.frame.as_deref();
        let run = if request.interpreted {
            exp::reach(robot, frame, to, duration)?
        } else {
            exp::puma_reach(robot, frame, to, duration)?
        };
        return Ok(run.series);
    }
    let joint = match joints {
        Joints::One(j) => crate::plant::joint_index(robot, j)? + 1,
        Joints::All if servo == Loop::ComputedTorque => 1,
        Joints::All => {
            return Err(Error::field("joint", "all: every joint moves under computed torque only"));
        }
    };
    let to = targets(robot, joints, &request.to)?;
    Ok(match (servo, response) {
        (Loop::Velocity, Response::Step) => {
            let d = VelocityStepSetup::default();
            let volts = amplitude.unwrap_or(d.volts);
            exp::velocity_step(
                robot,
                &VelocityStepSetup { joint, volts, duration: duration.unwrap_or(d.duration) },
            )?
        }
        (Loop::Velocity, Response::Frequency) => {
            let volts = amplitude.unwrap_or(VelocityFrequencySetup::default().volts);
            exp::velocity_frequency(robot, &VelocityFrequencySetup { joint, volts })?
        }
        (Loop::Current, Response::Step) => {
            let d = CurrentStepSetup::default();
            let amps = amplitude.unwrap_or(d.amps);
            exp::current_step(
                robot,
                &CurrentStepSetup { joint, amps, duration: duration.unwrap_or(d.duration) },
            )?
        }
        (Loop::Position, Response::Step) => {
            let s = UnimateMoveSetup::step(joint, amplitude.unwrap_or(1.0).to_radians());
            exp::position_move(
                robot,
                &UnimateMoveSetup { duration: duration.unwrap_or(s.duration), ..s },
            )?
        }
        (Loop::Position, Response::Swing) => {
            let d = UnimateMoveSetup::default(); // Fig. 8.3 swings from 0.5 rad to 0
            let from = amplitude.map_or(d.from, f64::to_radians);
            exp::position_move(
                robot,
                &UnimateMoveSetup { joint, from, duration: duration.unwrap_or(d.duration), ..d },
            )?
        }
        (Loop::Position, Response::Frequency) => {
            let a = amplitude.map_or(PositionFrequencySetup::default().amplitude, f64::to_radians);
            exp::position_frequency(robot, &PositionFrequencySetup { joint, amplitude: a })?
        }
        (Loop::DigitalVelocity, Response::Step) => {
            let d = DigitalStepSetup::default();
            let speed = amplitude.unwrap_or(d.speed);
            exp::digital_velocity_step(
                robot,
                &DigitalStepSetup { joint, speed, duration: duration.unwrap_or(d.duration) },
            )?
        }
        (Loop::DigitalVelocity, Response::Frequency) => {
            let speed = amplitude.unwrap_or(DigitalFrequencySetup::default().speed);
            exp::digital_velocity_frequency(robot, &DigitalFrequencySetup { joint, speed })?
        }
        (Loop::ComputedTorque, _) if request.interpreted => {
            exp::track(robot, joints, to.as_deref(), duration)?.series
        }
        (Loop::ComputedTorque, _) => {
            let to = to
                .map(|t| {
                    <[f64; 6]>::try_from(t).map_err(|_| {
                        Error::setup(
                            "the committed Puma has 6 joints: run another model interpreted",
                        )
                    })
                })
                .transpose()?;
            exp::puma_swing(
                robot,
                joints,
                (amplitude.unwrap_or(30.0), to),
                duration.unwrap_or(0.8),
            )?
            .series
        }
        (Loop::Hybrid, _) => {
            if request.interpreted {
                return Err(Error::setup(
                    "hybrid control runs on the committed generated Puma 560 (§8.1.6), not on an interpreted model",
                ));
            }
            if joint != 1 {
                return Err(Error::field(
                    "joint",
                    "hybrid control is joint 1 of the committed generated Puma 560 (§8.1.6)",
                ));
            }
            let d = HybridSetup::default();
            let s = HybridSetup {
                target: amplitude.map(|mm| mm * 1e-3),
                duration: duration.unwrap_or(d.duration),
            };
            exp::hybrid(robot, &s)?.series()
        }
        (l, r) => {
            return Err(Error::field(
                "response",
                format!(
                    "{} is not one of the {} loop's responses",
                    crate::kebab(r),
                    crate::kebab(l)
                ),
            ));
        }
    })
}

/// The request's values on their own: ranges, and fields the run would ignore.
fn check(request: &Request) -> Result<(), Error> {
    let Request { servo, response, amplitude, duration, .. } = *request;
    let (given, osc) = (!request.to.is_empty(), servo == Loop::OperationalSpace);
    if given && !(servo == Loop::ComputedTorque || osc) {
        return Err(Error::field(
            "to",
            "sets computed torque's and operational-space control's targets only",
        ));
    }
    if request.frame.is_some() && !osc {
        return Err(Error::field("frame", "chooses operational-space control's frame only"));
    }
    if osc && amplitude.is_some() {
        return Err(Error::field(
            "amplitude",
            "does not apply to operational-space control: give the target (`to`, x, y, z in metres)",
        ));
    }
    if osc && request.to.iter().any(|x| !(x.is_finite() && x.abs() <= 1e3)) {
        return Err(Error::field("to", "expected finite coordinates of at most 1000 m in size"));
    }
    if !request.to.is_empty() && amplitude.is_some() && !request.interpreted {
        return Err(Error::field(
            "to",
            "sets the targets and amplitude a swing from qn: give one of them",
        ));
    }
    if amplitude.is_some() && request.interpreted && servo == Loop::ComputedTorque {
        return Err(Error::field(
            "amplitude",
            "swings the committed Puma from qn; on an interpreted model give the targets (`to`)",
        ));
    }
    if let Some(d) = duration {
        if response == Response::Frequency {
            return Err(Error::field(
                "duration",
                "does not apply to a frequency response: each frequency runs for whole periods of its own",
            ));
        }
        super::check_duration(d)?;
    }
    if let Some(a) = amplitude {
        // The hybrid loop's amplitude is the target's offset, where 0 is a real choice; a
        // frequency response's is a sine's, which must be positive.
        let (zero_ok, positive) = (servo == Loop::Hybrid, response == Response::Frequency);
        let ok = a.abs() <= 1e3 && (zero_ok || a != 0.0) && (!positive || a > 0.0);
        let kind = match (positive, zero_ok) {
            (true, _) => "positive ",
            (false, true) => "",
            (false, false) => "non-zero ",
        };
        let expected = format_args!("a finite, {kind}value of at most 1000 in size");
        crate::require(ok, "amplitude", expected, a)?;
    }
    Ok(())
}

/// `to` (degrees, or metres for a prismatic joint) as every joint's target in rad or m:
/// the joints it does not name keep their start ([`nominal_pose`](crate::nominal_pose):
/// qn on the Puma). `None` when `to` is empty.
pub fn targets(robot: &Robot, joints: Joints, to: &[f64]) -> Result<Option<Vec<f64>>, Error> {
    if to.is_empty() {
        return Ok(None);
    }
    if to.iter().any(|d| !(d.is_finite() && d.abs() <= 720.0)) {
        return Err(Error::field(
            "to",
            "expected finite angles of at most 720° (or metres) in size",
        ));
    }
    let kinds: Vec<JointKind> = robot.independent().iter().map(|j| j.kind).collect();
    let si = |i: usize, v: f64| match kinds[i] {
        JointKind::Revolute => v.to_radians(),
        JointKind::Prismatic => v,
    };
    let n = kinds.len();
    let mut out = crate::nominal_pose(robot);
    match (joints, to.len()) {
        (Joints::One(j), 1) => {
            let i = crate::plant::joint_index(robot, j)?;
            out[i] = si(i, to[0]);
        }
        (_, k) if k == n => out = (0..n).map(|i| si(i, to[i])).collect(),
        (_, k) => {
            return Err(Error::field(
                "to",
                format!(
                    "expected {n} comma-separated targets (or one for a single joint), found {k}"
                ),
            ));
        }
    }
    Ok(Some(out))
}
