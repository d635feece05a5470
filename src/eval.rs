//! `symdyn eval`: every dynamic quantity at given states, as a table or JSON.

use std::io::{BufWriter, Write};
use std::path::PathBuf;

use symdyn_compiler::{
    Evaluation, EvaluationRecord, FrameKinematics, FrameRecord, FrameSelection,
    JointState as State, NumericEngine, Reference, Robot, SymbolicEngine, parse_csv, read_states,
};

use crate::Error;
use crate::format::{num, row};

/// Arguments of `symdyn eval`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    #[command(flatten)]
    file: crate::model_file::ModelFile,
    /// Joint coordinates, comma-separated (rad or m; "90 deg" and "pi/2" forms allowed).
    #[arg(
        long,
        allow_hyphen_values = true,
        conflicts_with = "states",
        required_unless_present = "states"
    )]
    q: Option<String>,
    /// Joint rates, comma-separated (default zeros).
    #[arg(long, allow_hyphen_values = true, requires = "q")]
    qd: Option<String>,
    /// Joint accelerations, comma-separated (default zeros).
    #[arg(long, allow_hyphen_values = true, requires = "q")]
    qdd: Option<String>,
    /// Joint torques, comma-separated: adds forward dynamics (`forward`, `forward_dq`,
    /// `forward_dqd`) at them.
    #[arg(long, allow_hyphen_values = true, requires = "q")]
    tau: Option<String>,
    /// A JSON file: an array of {"q": [...], "qd": [...], "qdd": [...]} ("tau": [...] adds
    /// forward dynamics).
    #[arg(long)]
    states: Option<PathBuf>,
    /// Which engine computes the values.
    #[arg(long, value_enum, default_value_t = Engine::Numeric)]
    engine: Engine,
    /// Print a JSON array, one object per state.
    #[arg(long)]
    json: bool,
    /// A named frame (a link of the model file, a DH model's `base`, link names and `tool`):
    /// adds its pose, Jacobian, velocity, accelerations and J̇q̇ (`qdd` is its acceleration).
    #[arg(long)]
    frame: Option<String>,
    /// What the frame's Jacobian, velocity and accelerations are expressed in (Pinocchio's
    /// ReferenceFrame).
    #[arg(long, value_enum, default_value_t = ReferenceArg::LocalWorldAligned, requires = "frame")]
    reference: ReferenceArg,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ReferenceArg {
    /// The frame's own axes, at its origin.
    Local,
    /// The world's axes, at the world's origin (the spatial twist).
    World,
    /// The world's axes, at the frame's origin (what jacobian0 is of the tool).
    LocalWorldAligned,
}

impl From<ReferenceArg> for Reference {
    fn from(r: ReferenceArg) -> Reference {
        match r {
            ReferenceArg::Local => Reference::Local,
            ReferenceArg::World => Reference::World,
            ReferenceArg::LocalWorldAligned => Reference::LocalWorldAligned,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Engine {
    /// The plain numeric recursive Newton–Euler reference.
    Numeric,
    /// The compiler's symbolic expressions, run by an interpreter.
    Symbolic,
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let robot = args.file.load_any()?;

    let n = robot.nv();
    let states = match (&args.q, &args.states) {
        (Some(q), _) => vec![State {
            q: parse_csv("--q", q)?,
            qd: args.qd.as_deref().map(|s| parse_csv("--qd", s)).transpose()?,
            qdd: args.qdd.as_deref().map(|s| parse_csv("--qdd", s)).transpose()?,
            tau: args.tau.as_deref().map(|s| parse_csv("--tau", s)).transpose()?,
        }],
        (None, Some(file)) => read_states(file)?,
        (None, None) => return Err(Error::msg("give the state with --q or --states FILE")),
    };
    let frame = match &args.frame {
        None => None,
        Some(name) => Some(robot.frame(name).ok_or_else(|| {
            let known: Vec<&str> = robot.frames.iter().map(|f| f.name.as_str()).collect();
            Error::msg(format!(
                "--frame {name:?}: `{}` has no such frame; its frames are: {}",
                robot.name,
                known.join(", ")
            ))
        })?),
    };
    let reference = Reference::from(args.reference);
    let numeric = NumericEngine::new(&robot);
    let symbolic = match args.engine {
        Engine::Numeric => None,
        Engine::Symbolic => {
            let names = frame.map(|f| robot.frames[f].name.clone()).into_iter().collect();
            Some(
                SymbolicEngine::with_frames(&robot, &FrameSelection::Named(names))
                    .map_err(|e| Error::msg(format!("{}: {e}", args.file.model.display())))?,
            )
        }
    };
    let frame_at = |q: &[f64],
                    qd: &[f64],
                    qdd: &[f64]|
     -> Result<Option<FrameKinematics>, symdyn_compiler::StateError> {
        let Some(f) = frame else { return Ok(None) };
        match &symbolic {
            Some(s) => s.frame(f, reference, q, qd, qdd, true),
            None => numeric.frame(f, reference, q, qd, qdd, true).map(Some),
        }
    };
    // The derivative family is in the JSON only: the table does not compute it.
    if !args.json && states.iter().any(|s| s.tau.is_some()) {
        return Err(Error::msg(
            "a \"tau\" (or --tau) asks for forward dynamics, which only --json prints: add --json",
        ));
    }
    // The family and the mass distribution are in the JSON only.
    let evaluate = |q: &[f64], qd: &[f64], qdd: &[f64], tau: Option<&[f64]>| match &symbolic {
        Some(s) => Ok((
            s.evaluate(q, qd, qdd)?,
            if args.json { Some((s.family(q, qd, qdd, tau)?, s.mass(q, qd)?)) } else { None },
            s.floating_torque(q, qd, qdd)?,
        )),
        None => Ok((
            numeric.evaluate(q, qd, qdd)?,
            if args.json {
                Some((numeric.family(q, qd, qdd, tau)?, numeric.mass(q, qd)?))
            } else {
                None
            },
            numeric.floating_torque(q, qd, qdd)?,
        )),
    };
    let single = args.q.is_some();
    let mut results = Vec::with_capacity(states.len());
    let mut frames = Vec::with_capacity(states.len());
    for (i, s) in states.iter().enumerate() {
        let which =
            || if single { "the state".to_string() } else { format!("state {i} (0-based)") };
        crate::model_file::unit_quaternion(&robot, &s.q, which)?;
        let zeros = vec![0.0; n];
        let qd = s.qd.as_deref().unwrap_or(&zeros);
        let qdd = s.qdd.as_deref().unwrap_or(&zeros);
        let fail = |e: symdyn_compiler::StateError| {
            let which =
                if single { "the state".to_string() } else { format!("state {i} (0-based)") };
            Error::msg(format!("{which}: {e} for `{}`", robot.name))
        };
        let e = evaluate(&s.q, qd, qdd, s.tau.as_deref()).map_err(fail)?;
        results.push(e);
        frames.push(frame_at(&s.q, qd, qdd).map_err(fail)?);
    }
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    if args.json {
        let json: Vec<EvaluationRecord> = results
            .iter()
            .zip(&frames)
            .filter_map(|((e, f, id), k)| {
                f.as_ref().map(|(f, m)| {
                    let mut record = EvaluationRecord::new(&robot, e, f, id.as_ref(), m);
                    record.frame = frame
                        .zip(k.as_ref())
                        .map(|(f, k)| FrameRecord::new(&robot, f, reference, k));
                    record
                })
            })
            .collect();
        serde_json::to_writer(&mut out, &json).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        for ((s, (e, _, _)), k) in states.iter().zip(&results).zip(&frames) {
            table(&mut out, &robot, s, e, args.engine)?;
            if let (Some(f), Some(k)) = (frame, k) {
                frame_table(&mut out, &robot, f, reference, k)?;
            }
        }
    }
    out.flush()?;
    Ok(())
}

/// A frame's kinematics after the state's table.
fn frame_table(
    out: &mut impl Write,
    robot: &Robot,
    f: usize,
    reference: Reference,
    k: &FrameKinematics,
) -> std::io::Result<()> {
    const W: usize = 12;
    let name = &robot.frames[f].name;
    writeln!(out, "frame `{name}` (vectors linear then angular, {}):", reference.name())?;
    writeln!(out, "pose (world -> frame):")?;
    for r in k.pose.row_iter() {
        writeln!(out, "  {}", row(r.iter().map(|&v| num(v)), W))?;
    }
    writeln!(out, "jacobian:")?;
    for r in k.jacobian.row_iter() {
        writeln!(out, "  {}", row(r.iter().map(|&v| num(v)), W))?;
    }
    for (label, v) in [
        ("velocity", &k.velocity),
        ("acceleration (spatial)", &k.acceleration),
        ("acceleration (classical)", &k.classical_acceleration),
        ("jdot_qd (classical, qdd = 0)", &k.jdot_qd),
    ] {
        writeln!(out, "{label}:\n  {}", row(v.iter().map(|&x| num(x)), W))?;
    }
    writeln!(out)?;
    Ok(())
}

fn table(
    out: &mut impl Write,
    robot: &Robot,
    s: &State,
    e: &Evaluation,
    engine: Engine,
) -> std::io::Result<()> {
    const W: usize = 12;
    // A floating base's six velocity coordinates come first (its pose is printed above the
    // table: its seven configuration coordinates do not fit one per row).
    let (n, k, first) = (robot.nv(), robot.velocity_offset(), robot.configuration_offset());
    const BASE: [&str; 6] = ["base vx", "base vy", "base vz", "base wx", "base wy", "base wz"];
    let joints = robot.independent();
    let unit = |j: usize| {
        if j < k {
            return if j < 3 { "N" } else { "N·m" };
        }
        match joints[j - k].kind {
            symdyn_compiler::JointKind::Revolute => "N·m",
            symdyn_compiler::JointKind::Prismatic => "N",
        }
    };
    let zeros = vec![0.0; n];
    let how = match engine {
        Engine::Numeric => "numeric RNE",
        Engine::Symbolic => "symbolic",
    };
    if robot.floating.is_some() {
        writeln!(out, "{} ({} joints on a floating base, {how})", robot.name, robot.dof())?;
        writeln!(
            out,
            "base pose (x y z qx qy qz qw): {}",
            s.q[..first].iter().map(|&v| num(v).trim().to_string()).collect::<Vec<_>>().join(" ")
        )?;
    } else {
        writeln!(out, "{} ({} joints, {how})", robot.name, n)?;
    }
    writeln!(
        out,
        "{:>4} {:<14} {}",
        "j",
        "joint",
        row(["q", "qd", "qdd", "torque", "gravity", "coriolis", ""].map(String::from), W)
    )?;
    for j in 0..n {
        let q = if j < k { String::new() } else { num(s.q[first + j - k]) };
        let cells = [
            s.qd.as_deref().unwrap_or(&zeros)[j],
            s.qdd.as_deref().unwrap_or(&zeros)[j],
            e.torque[j],
            e.gravity[j],
            e.coriolis[j],
        ];
        let mut cells: Vec<String> =
            std::iter::once(q).chain(cells.iter().map(|&v| num(v))).collect();
        cells.push(unit(j).to_string());
        let name = if j < k { BASE[j] } else { joints[j - k].name.as_str() };
        writeln!(out, "{:>4} {:<14} {}", j + 1, name, row(cells, W))?;
    }
    writeln!(out, "\ninertia M(q):")?;
    for r in e.inertia.row_iter() {
        writeln!(out, "  {}", row(r.iter().map(|&v| num(v)), W))?;
    }
    let others = robot.other_tips();
    if let (Some(tip), false) = (robot.tip(), others.is_empty()) {
        let names: Vec<&str> = others.iter().map(|&i| robot.joints[i].name.as_str()).collect();
        writeln!(
            out,
            "\njacobian0 and fkine are the tip's, `{}`'s; the other tips' ({}) come with frames",
            robot.joints[tip].name,
            names.join(", ")
        )?;
    }
    writeln!(out, "\njacobian0 (rows vx vy vz wx wy wz):")?;
    for r in e.jacobian0.row_iter() {
        writeln!(out, "  {}", row(r.iter().map(|&v| num(v)), W))?;
    }
    writeln!(out, "\nfkine (world -> tool):")?;
    for r in e.fkine.row_iter() {
        writeln!(out, "  {}", row(r.iter().map(|&v| num(v)), W))?;
    }
    writeln!(out)?;
    Ok(())
}
