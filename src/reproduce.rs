//! `symdyn reproduce`: the book's numbers next to what the models here compute, at run time.

use std::io::Write;

use serde::Serialize;
use symdyn_compiler::load_str;
use symdyn_runtime::{
    Axis, Drive, Dynamics, Friction, VelocityLoop, dvl_gain_for_real_pole, dvl_poles,
};

use crate::Error;
use crate::format::num;
use crate::plant::{PUMA_MODEL, Puma, drive};

/// Arguments of `symdyn reproduce`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Print the rows as a JSON array.
    #[arg(long)]
    json: bool,
    /// Only the rows whose id starts with this.
    #[arg(long)]
    only: Option<String>,
}

/// One reproduced number.
#[derive(Debug, Serialize)]
struct Row {
    id: String,
    book: f64,
    ours: f64,
    unit: &'static str,
    source: &'static str,
    note: String,
}

fn rows() -> Result<Vec<Row>, Error> {
    let robot = load_str(PUMA_MODEL, "robots/puma560.yaml")?;
    let mut rows = Vec::new();
    let mut row =
        |id: &str, book: f64, ours: f64, unit: &'static str, source: &'static str, note: String| {
            rows.push(Row { id: id.into(), book, ours, unit, source, note });
        };

    // Gravity at the nominal pose, from the generated code.
    let qn = [
        0.0,
        std::f64::consts::FRAC_PI_4,
        -std::f64::consts::PI,
        0.0,
        std::f64::consts::FRAC_PI_4,
        0.0,
    ];
    let g = Puma::gravity(&qn);
    for (j, book) in [(1, 31.6399), (2, 6.0351), (4, 0.028253)] {
        row(
            &format!("gravity-qn-j{}", j + 1),
            book,
            g[j],
            "N·m",
            "puma560.md reference; §2.2.2",
            "generated torque code (generated/puma560), consensus parameters".into(),
        );
    }

    // Joint 6's analog velocity loop (eq. 2.77, 2.79), simulated on the linearised motor.
    let d6 = drive(&robot, 5)?;
    let (jeff, beff) = (33e-6, 1.04e-3);
    let linear6 = Drive { friction: Friction::viscous(beff), imax: 1e9, vmax: 1e9, ..d6 };
    let mut axis = Axis::new(jeff, linear6);
    let vl = VelocityLoop::PUMA;
    let dt = 1e-6;
    let (mut t, mut t63) = (0.0, None);
    let (gain, pole) = vl.linear(d6.ki, d6.km, jeff, beff);
    while t < 0.1 {
        let i = vl.current_demand(&axis, 1.0);
        axis.step(dt, i, 0.0);
        t += dt;
        if t63.is_none() && axis.omega >= (1.0 - (-1.0f64).exp()) * gain {
            t63 = Some(t);
        }
    }
    row(
        "j6-velocity-loop-dc-gain",
        12.8,
        axis.omega,
        "radm/s per V",
        "eq. 2.79",
        format!(
            "simulated step of the eq. 2.77 loop (Kgain 2.26, Kvel 1.75, Ktach 34e-3, |Ki| {}, Km {}, Jeff 33e-6, Beff 1.04e-3); analytic {}",
            num(d6.ki.abs()),
            num(d6.km),
            num(gain)
        ),
    );
    row(
        "j6-velocity-loop-pole",
        137.0,
        1.0 / t63.unwrap_or(f64::NAN),
        "rad/s",
        "eq. 2.79",
        format!(
            "1 / (63 % rise time) of the simulated step; analytic {}. With Km = 0.0534 (LMOTOR, Fig. 2.18) the pole lands near 130; the book's 137 fits Km ≈ 0.057 (between its 0.0548 and 0.060)",
            num(pole)
        ),
    );
    row(
        "j6-mechanical-pole",
        5.0,
        beff / jeff / std::f64::consts::TAU,
        "Hz",
        "eq. 2.64",
        "Beff / Jeff / 2π with the effective values of eqs. 2.66-2.67".into(),
    );
    row(
        "dac-usable-range",
        0.88,
        10.0 / 11.3,
        "V",
        "eq. 2.83",
        "10 V of velocity demand over the ≈11.3 gain the book gives lead network (DC gain 13·37.3/373 = 1.3) and integral/gain stage together: arithmetic on the book's own numbers until the position-loop model lands".into(),
    );

    // Voltage-saturated no-load motor speeds (Table 2.21): full current demand, motor alone.
    for (j, book) in [120.0, 163.0, 129.0, 406.0, 366.0, 440.0].into_iter().enumerate() {
        let d = drive(&robot, j)?;
        let mut axis = Axis::new(d.jm, d);
        let dt = 1e-4;
        for _ in 0..100_000 {
            let i = d.current(d.imax, axis.omega);
            axis.step(dt, i, 0.0);
        }
        row(
            &format!("j{}-vsat-speed", j + 1),
            book,
            axis.omega,
            "radm/s",
            "Table 2.21",
            format!(
                "simulated: current demand at the limit, amplifier saturating at vmax = {} V so the current falls as (vmax − Km ω)/Rm, Table 2.12 friction. The book lost vmax; puma560.yaml sets it per joint from these speeds (spec instruction), so this row checks the motor model, not an independent prediction",
                num(d.vmax)
            ),
        );
    }

    // The digital axis-velocity loop of joint 6 (§7.5.1, eq. 7.41).
    if let Some(k) = dvl_gain_for_real_pole(0.384, 0.1, 1.0) {
        let poles = dvl_poles(k);
        let real = poles
            .iter()
            .filter(|p| p.im.abs() < 1e-9 && p.re > 0.2 && p.re < 0.6)
            .map(|p| p.re)
            .next();
        let pair = poles.iter().find(|p| p.im > 1e-9).copied();
        let slow = poles.iter().filter(|p| p.im.abs() < 1e-9 && p.re > 0.6).map(|p| p.re).next();
        row(
            "j6-dvl-pole-real",
            0.384,
            real.unwrap_or(f64::NAN),
            "z",
            "§7.5.1, eq. 7.41",
            format!(
                "K = 6.02e-4·Kv recovered so that a real closed-loop pole sits here: K = {}, Kv = {}",
                num(k),
                num(k / 6.02e-4)
            ),
        );
        row(
            "j6-dvl-pole-complex-abs",
            0.564,
            pair.map_or(f64::NAN, |p| p.abs()),
            "|z|",
            "§7.5.1, eq. 7.41",
            format!(
                "the pair at that gain is {} ± {}j: the book prints 0.121 ± 0.551j, the sign of the real part is lost in the text (a pair at +0.121 is not reachable on this root locus with the real pole at 0.384). A fourth pole at {} nearly cancels the compensator zero at 0.85",
                num(pair.map_or(f64::NAN, |p| p.re)),
                num(pair.map_or(f64::NAN, |p| p.im)),
                num(slow.unwrap_or(f64::NAN))
            ),
        );
    }

    // Encoders and current loops.
    let d1 = drive(&robot, 0)?;
    row(
        "j6-link-radians-per-count",
        1.64e-4,
        d6.count() / d6.gear.abs(),
        "rad",
        "eq. 6.50",
        "2π / (500 counts · G6 = 76.686)".into(),
    );
    row(
        "j1-six-counts",
        37e-3,
        6.0 * d1.count(),
        "radm",
        "§8.1",
        "6 encoder counts on the joint-1 motor (1000 counts/rev)".into(),
    );
    row(
        "j1-current-loop-ki",
        0.883,
        1.0 / (6.06 * 0.2),
        "A/V",
        "eq. 2.63, Table 2.16",
        "closed-loop transconductance ≈ 1/(6.06·Rs), base shunt Rs = 0.2 Ω; Table 2.16 measures 0.883".into(),
    );
    row(
        "j6-current-loop-ki",
        0.449,
        1.0 / (6.06 * 0.39),
        "A/V",
        "eq. 2.63, Table 2.16",
        "1/(6.06·Rs), wrist shunt Rs = 0.39 Ω; Table 2.16 measures 0.449".into(),
    );
    Ok(rows)
}

pub(crate) fn run(args: &Args) -> Result<(), Error> {
    let mut rows = rows()?;
    if let Some(p) = &args.only {
        rows.retain(|r| r.id.starts_with(p.as_str()));
    }
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.json {
        serde_json::to_writer_pretty(&mut out, &rows).map_err(std::io::Error::from)?;
        writeln!(out)?;
    } else {
        writeln!(
            out,
            "{:<28} {:>12} {:>12} {:<14} {:<22} note",
            "id", "book", "ours", "unit", "source"
        )?;
        for r in &rows {
            writeln!(
                out,
                "{:<28} {:>12} {:>12} {:<14} {:<22} {}",
                r.id,
                num(r.book),
                num(r.ours),
                r.unit,
                r.source,
                r.note
            )?;
        }
    }
    out.flush()?;
    Ok(())
}
