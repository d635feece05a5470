//! The drives: gravity at qn, joint 6's analog velocity loop, the voltage-saturated
//! speeds, the digital axis-velocity loop, encoders and current loops.

use symdyn_runtime::{Axis, Drive, Friction, VelocityLoop, dvl_gain_for_real_pole, dvl_poles};

use super::{Context, Table};
use crate::plant::drive;
use crate::servo::DigitalFrequencySetup;
use crate::{Error, num};

pub(super) fn rows(c: &Context, t: &mut Table) -> Result<(), Error> {
    let robot = c.robot;
    let gravity = |q: &[f64; 6]| c.gravity(q);
    let d6 = c.d6;
    // Gravity at the nominal pose, from the generated code.
    let qn = crate::QN;
    let g = gravity(&qn);
    for (j, book) in [(1, 31.6399), (2, 6.0351), (4, 0.028253)] {
        t.row(
            &format!("gravity-qn-j{}", j + 1),
            book,
            g[j],
            "N·m",
            "puma560.md reference; §2.2.2",
            if !c.given {
                "generated torque code (generated/puma560), consensus parameters".into()
            } else {
                "the numeric engine on the given model".into()
            },
        );
    }

    // Joint 6's analog velocity loop (eq. 2.77, 2.79), simulated on the linearised motor.
    let (jeff, beff) = (33e-6, 1.04e-3);
    let linear6 = Drive { friction: Friction::viscous(beff), imax: 1e9, vmax: 1e9, ..d6 };
    let mut axis = Axis::new(jeff, linear6);
    let (gain, pole) = VelocityLoop::PUMA.linear(d6.ki, d6.km, jeff, beff);
    let (speed, t63) = crate::servo::step_response(
        (&mut axis, VelocityLoop::PUMA),
        1.0,
        (1e-6, 0.1),
        &mut |_, _, _| {},
    );
    t.row(
        "j6-velocity-loop-dc-gain",
        12.8,
        speed,
        "radm/s per V",
        "eq. 2.79",
        format!(
            "simulated step of the eq. 2.77 loop (Kgain 2.26, Kvel 1.75, Ktach 34e-3, |Ki| {}, Km {}, Jeff 33e-6, Beff 1.04e-3); analytic {}",
            num(d6.ki.abs()),
            num(d6.km),
            num(gain)
        ),
    );
    t.row(
        "j6-velocity-loop-pole",
        137.0,
        1.0 / t63,
        "rad/s",
        "eq. 2.79",
        format!(
            "1 / (63 % rise time) of the simulated step; analytic {}. With Km = 0.0534 (LMOTOR, Fig. 2.18) the pole lands near 130; the book's 137 fits Km ≈ 0.057 (between its 0.0548 and 0.060)",
            num(pole)
        ),
    );
    t.row(
        "j6-mechanical-pole",
        5.0,
        beff / jeff / std::f64::consts::TAU,
        "Hz",
        "eq. 2.64",
        "Beff / Jeff / 2π with the effective values of eqs. 2.66-2.67".into(),
    );
    t.row(
        "dac-usable-range",
        0.88,
        10.0 / 11.3,
        "V",
        "eq. 2.83",
        "10 V of velocity demand over the ≈11.3 gain the book gives lead network (DC gain 13·37.3/373 = 1.3) and integral/gain stage together: arithmetic on the book's own numbers, the stage the position-loop rows model (`Ks = 11.3/1.3` with the lead network)".into(),
    );

    // Voltage-saturated no-load motor speeds (Table 2.21): full current demand, motor alone.
    for (j, book) in [120.0, 163.0, 129.0, 406.0, 366.0, 440.0].into_iter().enumerate() {
        let d = drive(robot, j)?;
        let mut axis = Axis::new(d.jm, d);
        let dt = 1e-4;
        for _ in 0..100_000 {
            let i = d.current(d.imax, axis.omega);
            axis.step(dt, i, 0.0);
        }
        t.row(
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
        t.row(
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
        t.row(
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
        let simulated = {
            let setup = DigitalFrequencySetup { joint: 6, speed: 5.0 };
            crate::servo::frequency_at(robot, &setup, &qn)
                .map_or((f64::NAN, f64::NAN), |s| (s.summary[0].value, s.summary[1].value))
        };
        // The real pole sets the bandwidth the book quotes ("a real pole at 7.6 Hz ... a
        // closed-loop bandwidth of nearly 8 Hz").
        let real = poles
            .iter()
            .filter(|p| p.im.abs() < 1e-9)
            .fold(0.0f64, |a, p| if (p.re - 0.384).abs() < (a - 0.384).abs() { p.re } else { a });
        let low = (1..400)
            .map(|i| i as f64 * 0.05)
            .find(|&f| symdyn_runtime::dvl_response(k, f).abs() < std::f64::consts::FRAC_1_SQRT_2)
            .unwrap_or(f64::NAN);
        t.row(
            "fix-dvl-bandwidth-hz",
            8.0,
            -real.ln() / (std::f64::consts::TAU * 0.02),
            "Hz",
            "§7.5.1, eq. 7.41, Figs. 7.26–7.27",
            format!(
                "frequency of the dominant real closed-loop pole z = {} of the joint-6 digital axis-velocity loop (50 Hz, 3-point estimator, PI (z − 0.85)/(z − 1)) as eq. 7.41 models it, which is how the book states its 'nearly 8 Hz'. Note: that model's fourth pole, {} near the PI zero 0.85, makes |Ω̂/Ωd| sag to about 0.62 between 1 and 9 Hz, so a strict −3 dB reading would say {} Hz. The same design simulated on the joint-6 motor model (servo --loop digital-velocity --response frequency) has no such slow mode: −3 dB at {} Hz, {} ° lag at 0.67 Hz",
                num(real),
                num(poles.iter().map(|p| p.re).fold(0.0, f64::max)),
                num(low),
                num(simulated.0),
                num(simulated.1)
            ),
        );
        let lag = -arg(symdyn_runtime::dvl_response(k, 4.2 / std::f64::consts::TAU));
        t.row(
            "fix-dvl-phase-lag-deg",
            18.0,
            lag.to_degrees(),
            "deg",
            "§7.5.1, Fig. 7.27",
            "phase lag of Ω̂/Ωd at the standard target motion's 4.2 rad/s (0.67 Hz)".into(),
        );
    }

    Ok(())
}

/// Encoders and current loops.
pub(super) fn encoders(c: &Context, t: &mut Table) {
    let (d1, d6) = (c.d1, c.d6);
    t.row(
        "j6-link-radians-per-count",
        1.64e-4,
        d6.count() / d6.gear.abs(),
        "rad",
        "eq. 6.50",
        "2π / (500 counts · G6 = 76.686)".into(),
    );
    t.row(
        "j1-six-counts",
        37e-3,
        6.0 * d1.count(),
        "radm",
        "§8.1",
        "6 encoder counts on the joint-1 motor (1000 counts/rev)".into(),
    );
    t.row(
        "j1-current-loop-ki",
        0.883,
        1.0 / (6.06 * 0.2),
        "A/V",
        "eq. 2.63, Table 2.16",
        "closed-loop transconductance ≈ 1/(6.06·Rs), base shunt Rs = 0.2 Ω; Table 2.16 measures 0.883".into(),
    );
    t.row(
        "j6-current-loop-ki",
        0.449,
        1.0 / (6.06 * 0.39),
        "A/V",
        "eq. 2.63, Table 2.16",
        "1/(6.06·Rs), wrist shunt Rs = 0.39 Ω; Table 2.16 measures 0.449".into(),
    );
}

/// The argument of `z`.
fn arg(z: symdyn_runtime::Complex) -> f64 {
    z.im.atan2(z.re)
}
