//! `symdyn fixate`: the fixation visual loop (book chapters 6–7) on a moving target. Parses
//! the flags, runs `symdyn_experiments::fixation` and prints or plots the run.

use std::io::Write;
use std::path::PathBuf;

use symdyn_compiler::Robot;
use symdyn_experiments::fixation::{
    self as exp, AxisMode, Controller, DESIGN_KLENS, Filter, FixationSetup, KP, LoopModel,
    PAN_JOINT, Report, Target, TwoAxisReport, TwoAxisSetup, WINDOW_START,
};

use crate::Error;
use crate::format::name;

/// Arguments of `symdyn fixate`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The visual-feedback compensator (§7.3, §7.5).
    #[arg(long, value_enum, default_value_t = Controller::Proportional)]
    controller: Controller,
    /// The loop model (§6.4). Default: single-rate for the feedback compensators; the
    /// feed-forward controller runs only on the non-linear axis (its 50 Hz digital
    /// axis-velocity loop on the stick–slip joint).
    #[arg(long, value_enum)]
    model: Option<LoopModel>,
    /// The axis control mode under the visual loop (§7.4).
    #[arg(long, value_enum)]
    axis: Option<AxisMode>,
    /// The target-velocity estimator of the feed-forward controller (§7.5.2).
    #[arg(long, value_enum)]
    filter: Option<Filter>,
    /// The target motion: `sine` is the standard `M sin(4.2 t)` (eq. 7.10).
    #[arg(long, value_enum, default_value_t = Target::Sine)]
    target: Target,
    /// Peak target velocity, rad/s (the sine's `M = V / 4.2`; the step's size is `V · 0.1 s`).
    #[arg(long, default_value_t = 0.5)]
    peak_velocity: f64,
    /// The camera's lens gain, pixel/rad. The controllers stay designed for the book's
    /// 708 (§6.3.2), as a lens change or a target at another distance leaves them: the loop
    /// gain moves with the ratio, along the root loci of §6.4 and §7.3.
    #[arg(long, default_value_t = DESIGN_KLENS)]
    klens: f64,
    /// Proportional gain Kp (rad/s per pixel at the robot's 14 ms setpoint rate; §6.4 uses
    /// 1.3e-4) of the proportional controller; the other controllers' gains come from their
    /// designs, so they refuse it.
    #[arg(long)]
    kp: Option<f64>,
    /// Simulated time, s.
    #[arg(long, default_value_t = 5.0)]
    duration: f64,
    /// Exposure interval, ms, ending at each field, of the feedback controllers on the
    /// multi-rate and non-linear models (default 2 ms, the book's near-ideal sampler; 20 ms
    /// blurs the target while the camera turns and lags the centroid, §6.4.5). The other
    /// runs sample the field ideally, so they refuse it.
    #[arg(long)]
    exposure: Option<f64>,
    /// Seed: the robot clock's phase against the camera's in the multi-rate and non-linear
    /// feedback models. The other runs are deterministic (no noise source) and ignore it.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write target, camera angle and pixel error over time as SVG.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the time series as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Fixate on pan and tilt (joints 6 and 5, §7.5.3) with the feed-forward controller,
    /// the wrist coupling corrected: the sine is a turntable seen from 30° above (tilt
    /// amplitude half the pan's), the parabola a ball thrown across (constant velocity in
    /// pan, constant acceleration in tilt).
    #[arg(long)]
    two_axis: bool,
    /// The robot whose joint drive the camera turns on (default: the Puma 560 of
    /// robots/puma560.yaml, compiled in), at its nominal pose (a Puma's qn; another robot's
    /// joints at zero or mid-range). The pan joint's motor must give Km, Rm, Ki, imax and
    /// vmax; the controllers stay designed for the book's loop.
    #[arg(long)]
    robot: Option<PathBuf>,
    /// The pan joint, 1-based (default 6, the Puma's wrist); --two-axis tilts on the joint
    /// before it.
    #[arg(long, default_value_t = PAN_JOINT)]
    pan_joint: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The book's exposure interval, ms (§6.4.5).
const EXPOSURE_MS: f64 = 2.0;

/// `--robot`, or the compiled-in Puma.
fn robot(args: &Args) -> Result<Robot, Error> {
    Ok(match &args.robot {
        Some(p) => symdyn_compiler::load(p, &Default::default())?,
        None => symdyn_experiments::puma()?,
    })
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let feedforward = args.controller == Controller::Feedforward;
    if args.two_axis {
        return two_axis(args);
    }
    let model = args.model.unwrap_or(if feedforward {
        LoopModel::Nonlinear
    } else {
        LoopModel::SingleRate
    });
    if feedforward && model != LoopModel::Nonlinear {
        return Err(Error::msg(
            "--controller feedforward runs over the digital axis-velocity loop of the non-linear axis: use --model nonlinear (the default for it)",
        ));
    }
    if args.filter.is_some() && !feedforward {
        return Err(Error::msg(
            "--filter chooses the feed-forward controller's target-velocity estimator: use it with --controller feedforward",
        ));
    }
    if args.axis.is_some() {
        if !matches!(args.controller, Controller::Proportional | Controller::Poleplace) {
            return Err(Error::msg(
                "--axis runs the §7.4 designs: --controller proportional (gain for ζ = 0.7) or poleplace (Type 2, poles at 0.6 ± 0.4j, 0.4, 0)",
            ));
        }
        if model == LoopModel::MultiRate {
            return Err(Error::msg(
                "--axis models the loop with the multi-rate effects eliminated (§7.4): use --model single-rate (the linear model) or nonlinear",
            ));
        }
    }
    check(args)?;
    let robot = robot(args)?;
    let pan = exp::pan_axis(&robot, args.pan_joint)?;
    let setup = FixationSetup {
        controller: args.controller,
        model,
        filter: args.filter.unwrap_or(Filter::Kalman),
        axis: args.axis,
        alpha: exp::FEEDFORWARD_ALPHA,
        target: args.target,
        peak_velocity: args.peak_velocity,
        klens: args.klens,
        design_klens: DESIGN_KLENS,
        kp: args.kp.unwrap_or(KP),
        duration: args.duration,
        exposure: args.exposure.unwrap_or(EXPOSURE_MS) * 1e-3,
        seed: args.seed,
    };
    let result = exp::fixate(&pan, &setup)?;
    let report = Report::new(&setup, &result);
    if let Some(file) = &args.csv {
        let head = "t_s,target_rad,camera_rad,error_px,velocity_demand_rad_s,target_velocity_estimate_rad_s";
        crate::write_file(file, &crate::format::csv(head, &result.rows))?;
    }
    if let Some(file) = &args.plot {
        let caption = format!(
            "{} controller, {} model: RMS error {:.1} pixel over [{WINDOW_START}, {}] s",
            name(args.controller),
            name(model),
            report.rms_px,
            args.duration
        );
        symdyn_experiments::figure::fixation(file, &result.rows, &caption)?;
    }
    print(args.json, &report)
}

/// `report` as JSON or text on standard output.
fn print(json: bool, report: &(impl serde::Serialize + std::fmt::Display)) -> Result<(), Error> {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if json {
        serde_json::to_writer(&mut out, report).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        write!(out, "{report}")?;
    }
    out.flush()?;
    Ok(())
}

/// Flags the run would ignore (the library checks the values' ranges).
fn check(args: &Args) -> Result<(), Error> {
    if args.kp.is_some() && (args.controller != Controller::Proportional || args.axis.is_some()) {
        return Err(Error::msg(
            "--kp sets the proportional controller's gain (without --axis, whose gain is set for ζ = 0.7); the other controllers' gains come from their designs",
        ));
    }
    let sampled = args.controller != Controller::Feedforward
        && args.axis.is_none()
        && matches!(args.model, Some(LoopModel::MultiRate | LoopModel::Nonlinear));
    if args.exposure.is_some() && !sampled {
        return Err(Error::msg(
            "--exposure applies to the feedback controllers on --model multi-rate or nonlinear (without --axis); this run samples each field ideally",
        ));
    }
    if args.exposure.is_some_and(|e| !(e.is_finite() && (0.0..=20.0).contains(&e))) {
        return Err(Error::msg("--exposure: expected 0 to 20 ms (a field)"));
    }
    Ok(())
}

/// `--two-axis`: pan and tilt under the feed-forward controller (§7.5.3, Figs. 7.35–7.39).
fn two_axis(args: &Args) -> Result<(), Error> {
    if args.controller != Controller::Feedforward || args.axis.is_some() {
        return Err(Error::msg(
            "--two-axis runs the feed-forward controller on the wrist's pan and tilt: add --controller feedforward (and no --axis)",
        ));
    }
    if args.model.is_some_and(|m| m != LoopModel::Nonlinear) {
        return Err(Error::msg("--two-axis runs on the non-linear wrist axes: leave out --model"));
    }
    check(args)?;
    let robot = robot(args)?;
    let filter = args.filter.unwrap_or(Filter::Kalman);
    let setup = TwoAxisSetup {
        pan_joint: args.pan_joint,
        filter,
        target: args.target,
        peak_velocity: args.peak_velocity,
        klens: args.klens,
        duration: args.duration,
    };
    let run = exp::two_axis(&robot, &setup)?;
    if let Some(file) = &args.csv {
        let head = "t_s,target_pan_rad,target_tilt_rad,camera_pan_rad,camera_tilt_rad,error_x_px,error_y_px";
        crate::write_file(file, &crate::format::csv(head, &run.rows))?;
    }
    if let Some(file) = &args.plot {
        let caption = format!(
            "two-axis fixation, feed-forward controller, wrist coupling corrected: RMS error {:.1} pixel over [{WINDOW_START}, {}] s",
            run.rms_px, args.duration
        );
        symdyn_experiments::figure::two_axis(file, &run.rows, &caption)?;
    }
    print(args.json, &TwoAxisReport::new(&setup, &run, args.seed))
}
