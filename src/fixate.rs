//! `symdyn fixate`: the fixation visual loop (book chapters 6–7) on a moving target.
//!
//! Implemented so far: the proportional and PID controllers on the single-rate model, with
//! the measurement really computed (the target rasterised on the sensor, its centroid from
//! moments). The other controllers, models, axes and filters of the contract are refused
//! with a clear message until they land (issue 7).

use std::io::Write;
use std::path::PathBuf;

use serde_json::json;
use symdyn_runtime::{Camera, SingleRate};

use crate::Error;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Controller {
    Proportional,
    Pid,
    Poleplace,
    Smith,
    Statefeedback,
    Lqg,
    Feedforward,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Model {
    SingleRate,
    MultiRate,
    Nonlinear,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum AxisMode {
    Torque,
    Velocity,
    Position,
    PositionIntegral,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Filter {
    AbCd,
    AbBb,
    Abg,
    Kalman,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Target {
    Sine,
    Step,
    Parabola,
}

/// Arguments of `symdyn fixate`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The visual-feedback compensator (§7.3, §7.5).
    #[arg(long, value_enum, default_value_t = Controller::Proportional)]
    controller: Controller,
    /// The loop model (§6.4).
    #[arg(long, value_enum, default_value_t = Model::SingleRate)]
    model: Model,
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
    /// Lens gain, pixel/rad.
    #[arg(long, default_value_t = 708.0)]
    klens: f64,
    /// Proportional gain Kp (rad/s per pixel at the robot's 14 ms setpoint rate; §6.4 uses 1.3e-4).
    #[arg(long, default_value_t = 1.3e-4)]
    kp: f64,
    /// Simulated time, s.
    #[arg(long, default_value_t = 5.0)]
    duration: f64,
    /// Seed (the single-rate loop has no noise; kept for the contract's other models).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write target, camera angle and pixel error over time as SVG.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Write the time series as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The field period and the robot's setpoint period of the original loop (§6.4).
const TV: f64 = 0.02;
const TR: f64 = 0.014;
/// The start of the RMS window: the initial transient is excluded (eq. 7.9).
const WINDOW_START: f64 = 1.0;

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let supported = matches!(args.controller, Controller::Proportional | Controller::Pid);
    if !supported || args.model != Model::SingleRate || args.axis.is_some() || args.filter.is_some()
    {
        return Err(Error::msg(
            "not implemented yet: symdyn fixate runs the proportional and PID controllers on the single-rate model so far (issue 7 is open)",
        ));
    }
    if !(args.klens.is_finite()
        && args.klens > 0.0
        && args.kp.is_finite()
        && args.peak_velocity.is_finite())
    {
        return Err(Error::msg(
            "--klens, --kp and --peak-velocity must be finite (and --klens > 0)",
        ));
    }
    if !(args.duration.is_finite() && args.duration > WINDOW_START && args.duration <= 600.0) {
        return Err(Error::msg(format!(
            "--duration: expected more than {WINDOW_START} s (the RMS window starts there) and at most 600 s"
        )));
    }
    let camera = Camera { klens: args.klens, ..Camera::BOOK };
    let mut lp = SingleRate::new(camera, args.kp * TV / TR);
    if args.controller == Controller::Pid {
        lp.compensator = pid(camera)?;
    }
    let m = args.peak_velocity / 4.2;
    let target = |t: f64| match args.target {
        Target::Sine => m * (4.2 * t).sin(),
        Target::Step => args.peak_velocity * 0.1,
        Target::Parabola => 0.5 * args.peak_velocity * t * t / args.duration,
    };
    let fields = (args.duration / TV).round() as usize;
    let mut rows = Vec::with_capacity(fields);
    for k in 0..fields {
        let t = k as f64 * TV;
        let xt = target(t);
        let reported = lp.field(xt);
        rows.push([t, xt, lp.xr, reported.unwrap_or(f64::NAN)]);
    }
    let window: Vec<f64> =
        rows.iter().filter(|r| r[0] >= WINDOW_START && r[3].is_finite()).map(|r| r[3]).collect();
    let rms = (window.iter().map(|e| e * e).sum::<f64>() / window.len().max(1) as f64).sqrt();
    let (lo, hi) =
        window.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &e| (a.min(e), b.max(e)));
    // Latency: fields from a target step to the first camera motion.
    let latency = lp.latency_fields().map_or(f64::NAN, |k| k as f64 * TV * 1e3);
    if let Some(file) = &args.csv {
        let mut text = String::from("t_s,target_rad,camera_rad,error_px\n");
        for r in &rows {
            text += &format!("{},{},{},{}\n", r[0], r[1], r[2], r[3]);
        }
        std::fs::write(file, text)
            .map_err(|e| Error::msg(format!("{}: cannot write: {e}", file.display())))?;
    }
    if let Some(file) = &args.plot {
        plot(file, &rows, args)?;
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let summary = json!({
        "controller": if args.controller == Controller::Pid { "pid" } else { "proportional" },
        "model": "single-rate",
        "rms_px": rms,
        "pkpk_px": hi - lo,
        "latency_ms": latency,
        "dominant_pole_hz": lp.dominant_pole_hz(),
        "loop_gain_K": (args.controller == Controller::Proportional).then(|| lp.gain()),
        "window_s": [WINDOW_START, args.duration],
        "seed": args.seed,
    });
    if args.json {
        writeln!(out, "{summary}")?;
    } else {
        if args.controller == Controller::Pid {
            writeln!(
                out,
                "fixation: PID controller (zeros at 0.3 and 0.9, dominant pair at real part 0.85), single-rate model"
            )?;
        } else {
            writeln!(
                out,
                "fixation: proportional controller, single-rate model (K = Kp·Klens·Tv/Tr = {:.4})",
                lp.gain()
            )?;
        }
        writeln!(
            out,
            "  rms error        {:>10.2} px  (eq. 7.9, t in [{WINDOW_START}, {}] s)",
            rms, args.duration
        )?;
        writeln!(out, "  peak-to-peak     {:>10.2} px", hi - lo)?;
        writeln!(out, "  latency          {:>10.1} ms", latency)?;
        writeln!(out, "  dominant pole    {:>10.2} Hz", lp.dominant_pole_hz())?;
    }
    out.flush()?;
    Ok(())
}

fn plot(file: &PathBuf, rows: &[[f64; 4]], args: &Args) -> Result<(), Error> {
    use plotters::prelude::*;
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = SVGBackend::new(file, (900, 600)).into_drawing_area();
        root.fill(&WHITE)?;
        let parts = root
            .titled("fixation: target, camera angle and image-plane error", ("sans-serif", 16))?;
        let (top, bottom) = parts.split_vertically(300);
        let t1 = args.duration;
        let ang: Vec<f64> = rows.iter().flat_map(|r| [r[1], r[2]]).collect();
        let (a0, a1) =
            ang.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        let pad = 0.05 * (a1 - a0).max(1e-6);
        let mut c = ChartBuilder::on(&top)
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, (a0 - pad)..(a1 + pad))?;
        c.configure_mesh().y_desc("angle (rad)").draw()?;
        c.draw_series(LineSeries::new(rows.iter().map(|r| (r[0], r[1])), BLUE))?
            .label("target")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        c.draw_series(LineSeries::new(rows.iter().map(|r| (r[0], r[2])), RED))?
            .label("camera")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        c.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
        let errs: Vec<f64> = rows.iter().map(|r| r[3]).filter(|v| v.is_finite()).collect();
        let (e0, e1) =
            errs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        let (e0, e1) = if e0 < e1 { (e0, e1) } else { (-1.0, 1.0) };
        let mut c = ChartBuilder::on(&bottom)
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, e0..e1)?;
        c.configure_mesh().x_desc("time (s)").y_desc("error (pixel)").draw()?;
        c.draw_series(LineSeries::new(
            rows.iter().filter(|r| r[3].is_finite()).map(|r| (r[0], r[3])),
            BLACK,
        ))?;
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| Error::msg(format!("{}: cannot write the plot: {e}", file.display())))
}

/// The PID of §7.3 (eqs. 7.12–7.14): zeros at z = 0.3 and 0.9, its gain chosen so that the
/// dominant closed-loop pair sits at real part 0.85 (the book's 0.85 ± 0.20j; the printed
/// P, I, D gains are lost).
pub(crate) fn pid(camera: Camera) -> Result<symdyn_runtime::Compensator, Error> {
    let real_of = |k: f64| {
        let mut lp = SingleRate::new(camera, 0.0);
        lp.compensator = symdyn_runtime::Compensator::pid(k / camera.klens, 0.3, 0.9);
        let (p, n) = lp.poles();
        p[..n]
            .iter()
            .filter(|z| z.im > 1e-9)
            .map(|z| (z.abs(), z.re))
            .fold((0.0, f64::NAN), |a, b| if b.0 > a.0 { b } else { a })
            .1
    };
    // The pair's real part falls from 1 as the gain rises (K ≈ 0.3 to 0.35 for 0.85).
    let (mut lo, mut hi) = (0.05, 0.38);
    if !(real_of(lo) > 0.85 && real_of(hi) < 0.85) {
        return Err(Error::msg(
            "the PID design found no gain for the dominant pair at 0.85 (a bug)",
        ));
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if real_of(mid) > 0.85 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(symdyn_runtime::Compensator::pid(0.5 * (lo + hi) / camera.klens, 0.3, 0.9))
}
