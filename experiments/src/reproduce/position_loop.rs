//! The Unimate position loop of joint 6 linearised (§2.3.6), joint 1's swing under it
//! (§8.1.3) and the joint-1 structural mode (§8.1.4).

use symdyn_runtime::VelocityLoop;

use super::{Context, Table};
use crate::{Error, num};

pub(super) fn rows(c: &Context, t: &mut Table) -> Result<(), Error> {
    let robot = c.robot;
    let qn = crate::QN;
    let (d1, d6) = (c.d1, c.d6);
    let (jeff, beff) = (33e-6, 1.04e-3);
    // The Unimate position loop of joint 6 (§2.3.6, Figs. 2.24–2.25), linearised: encoder
    // gain, 10/2048, stage, lead, the eq. 2.77 velocity loop, an integrator, and one servo
    // period of delay (second-order Padé).
    let (vgain, vpole) = VelocityLoop::PUMA.linear(d6.ki, d6.km, jeff, beff);
    let kenc = d6.encoder / std::f64::consts::TAU;
    let k0 = kenc * 10.0 / 2048.0 * 13.0 * vgain * vpole;
    let ks = 11.3 / 1.3;
    for integral in [false, true] {
        let poles = position_loop_poles(k0, vpole, ks, if integral { 303.0 } else { 0.0 });
        let mut pairs: Vec<(f64, f64)> = poles
            .iter()
            .filter(|p| p.1 > 1e-6)
            .map(|p| ((p.0 * p.0 + p.1 * p.1).sqrt(), -p.0 / (p.0 * p.0 + p.1 * p.1).sqrt()))
            .filter(|(w, _)| *w < 2000.0)
            .collect();
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let structure = "stage Ks = 11.3/1.3 before the lead network (so lead and stage give eq. 2.83's 11.3), \
            j6 velocity loop of eq. 2.77 (Jeff, Beff), 500 counts/rev, one 924 µs period of delay (Padé)";
        if !integral {
            if let Some(&(w, z)) = pairs.last() {
                t.row(
                    "j6-position-loop-pair-noint-wn",
                    57.0,
                    w / std::f64::consts::TAU,
                    "Hz",
                    "§2.3.6, Fig. 2.24",
                    format!("complex pair of the linearised loop: {structure}"),
                );
                t.row(
                    "j6-position-loop-pair-noint-zeta",
                    0.62,
                    z,
                    "",
                    "§2.3.6, Fig. 2.24",
                    "damping of that pair".into(),
                );
            }
            t.row(
                "j6-position-loop-bandwidth-noint",
                32.0,
                position_loop_bandwidth(k0, vpole, ks),
                "Hz",
                "§2.3.6, Fig. 2.24",
                "−3 dB of the closed loop. NOT reproduced, and the printed numbers cannot all hold in this structure: the real pole the book calls dominant sits next to the lead zero (37.3 rad/s) that nearly cancels it; searching velocity-loop poles 100–200 rad/s and loop gains ×0.3–×5, every setting that puts the pair at 57 Hz, ζ 0.62 has its −3 dB point below 10 Hz, not at 32 Hz".into(),
            );
        } else {
            let first = pairs.first().copied().unwrap_or((f64::NAN, f64::NAN));
            t.row(
                "j6-position-loop-int-wn",
                1.2,
                first.0 / std::f64::consts::TAU,
                "Hz",
                "§2.3.6, Fig. 2.25",
                format!(
                    "lowest complex pair with the on-station integral 303/(s+1) of v_DAC added to the stage ({structure}). NOT reproduced: the stage's form is garbled in the text (Fig. 2.26 prints −303/(s+1), eq. 2.82 313(s/31.3+1)/(s+1)); none of the readings tried gives the book's lightly damped 1.2 Hz pair: with the integral in parallel with or in series with the stage, over integral gains 1–1e5, the lowest pair keeps ζ > 0.79"
                ),
            );
            t.row(
                "j6-position-loop-int-zeta",
                0.25,
                first.1,
                "",
                "§2.3.6, Fig. 2.25",
                "damping of that pair; see the row above".into(),
            );
        }
    }
    // The position error that saturates the velocity demand (§8.1.3: 0.018 rad at the link).
    let counts = (10.0 / 11.3) / (10.0 / 2048.0);
    t.row(
        "j1-position-error-saturation",
        0.018,
        counts * d1.count() / d1.gear.abs(),
        "rad",
        "§8.1.3, eq. 2.83",
        format!(
            "{} counts of error give the 0.885 V that saturates the ±10 V velocity demand; at 1000 counts/rev and G1",
            num(counts)
        ),
    );
    // The 0.5 s joint-1 swing under Unimate position control (§8.1.3, Fig. 8.3), simulated.
    // Joint 1's velocity loop trimmed to Table 2.20 (or, where this model's drive cannot
    // hold that speed or the model is not a Puma, joint 6's gains, and the rows say so).
    let vl1 = crate::velocity_loop(robot, 0, &d1).unwrap_or(VelocityLoop::PUMA);
    let trimmed = vl1 != VelocityLoop::PUMA;
    let swing = |integral| {
        let inertia = c.m11(&qn) / (d1.gear * d1.gear);
        crate::servo::unimate_move(
            (&d1, vl1),
            inertia,
            (0.5, 0.0, 0.5),
            (1.0, integral),
            &mut |_, _, _, _| {},
        )
    };
    let (with, without) = (swing(true), swing(false));
    t.row(
        "j1-unimate-swing-overshoot",
        8.3e-3,
        with.overshoot,
        "rad",
        "§8.1.3, Fig. 8.4",
        format!(
            "largest excursion past the destination of the same simulated swing, on-station integral enabled: the axis, held back by its saturated velocity loop, arrives late and fast, overshoots, and the integral (Fig. 2.26: switched in within 50 counts, its lag relaxing off station) pulls it back to {} counts from the target. About half the book's: the book's loop has a lightly damped integral-mode pair (1.2 Hz, ζ 0.25; its overshoot rings at about 7 Hz) that this position-loop model does not reproduce (see j6-position-loop-int-*), and Fig. 8.4's structural ringing (§8.1.4) is not in this rigid-link run",
            num(with.final_error)
        ),
    );
    t.row(
        "j1-unimate-overshoot-noint-ratio",
        0.6,
        without.overshoot / with.overshoot,
        "",
        "§8.1.3",
        format!(
            "overshoot with the integral disabled over overshoot with it (the book: 'only 60 %'); without it the axis stops {} counts from the target (the book: 6 short, friction holding it). Not reproduced: without the integral this model's well-damped loop brings the arm in from behind with no overshoot at all, and stiction stops it short; the book's 60 % reflects the lightly damped loop the overshoot row describes",
            num(without.final_error)
        ),
    );
    t.row(
        "j1-unimate-swing-vsat",
        -1.6,
        swing(true).peak_speed,
        "rad/s",
        "§8.1.3, Fig. 8.3",
        if trimmed {
            format!(
                "peak link velocity of the simulated swing from 0.5 rad to 0 in 0.5 s (setpoints every 16 servo periods, motor inertia with the link's M11 at the §8.1 pose, Table 2.12 friction, voltage saturation). As the book explains, the velocity loop saturates: joint 1's loop gain (Kvel, trimmed per axis; Kvel = {} here against joint 6's 1.75) is set so that the ±10 V demand holds Table 2.20's θ̇max of 1.42 rad/s, below the 1.92 rad/s the amplifier voltage allows (Table 2.21). The book measured −1.6 and calls Table 2.20's 1.42 'of a similar order', blaming gain variation in the analog electronics or friction (its footnote)",
                num(vl1.kvel)
            )
        } else {
            "peak link velocity of the simulated swing from 0.5 rad to 0 in 0.5 s with joint 6's velocity-loop gains: this model's joint 1 is not trimmed to Table 2.20's 1.42 rad/s (its drive cannot hold that speed, or the model is not a Puma 560)".into()
        },
    );
    t.row(
        "j1-unimate-decel-time",
        0.45,
        with.desaturated_at,
        "s",
        "§8.1.3, Fig. 8.3",
        "when the swing's velocity demand last comes off its ±10 V limit and the axis decelerates (the book: 'by t = 0.45 s position error is sufficiently small that the velocity demand rises above the saturation level'); here the lead network's transient brings it off a little before the error itself falls below row j1-position-error-saturation's 0.018 rad".into(),
    );

    // The joint-1 structural mode (§8.1.4), simulated: the motor held still (a stiff
    // position loop), the load released from a twist, the ringing's period measured.
    let mut mode = symdyn_runtime::TwoInertia::JOINT1;
    mode.jm = 1e6; // the motor held
    mode.state = [0.0, 0.0, 1e-3, 0.0];
    let dt = 1e-5;
    let (mut crossings, mut first, mut last, mut prev) = (0, 0.0, 0.0, mode.state[2]);
    for k in 0..100_000 {
        mode.step(dt, 0.0);
        let x = mode.state[2];
        if prev > 0.0 && x <= 0.0 {
            let t = k as f64 * dt;
            if crossings == 0 {
                first = t;
            }
            last = t;
            crossings += 1;
        }
        prev = x;
    }
    let period = if crossings > 1 { (last - first) / (crossings - 1) as f64 } else { f64::NAN };
    t.row(
        "j1-structural-mode",
        19.0,
        1.0 / period,
        "Hz",
        "§8.1.4, Fig. 8.9",
        format!(
            "ringing of the load with the motor held, simulated (damped frequency; ω0 = √(K/Jl) = 120 rad/s). Transmission damping B = 2ζ0ω0Jl = {} so that ζ0 = 0.029 as stated: the printed B = 9.05e-3 gives ζ0 = 0.0029",
            num(symdyn_runtime::TwoInertia::JOINT1.b)
        ),
    );

    Ok(())
}

/// `(a₀ + a₁ s + …)` polynomials, lowest power first.
fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    (0..a.len().max(b.len())).map(|i| a.get(i).unwrap_or(&0.0) + b.get(i).unwrap_or(&0.0)).collect()
}

/// The Padé (2, 2) delay of one servo period: numerator and denominator, lowest power first.
fn pade() -> (Vec<f64>, Vec<f64>) {
    let t = symdyn_runtime::T_SERVO;
    (vec![1.0, -t / 2.0, t * t / 12.0], vec![1.0, t / 2.0, t * t / 12.0])
}

/// Closed-loop poles `(re, im)` of `k0·stage(s)·(s + 37.3)·delay / (s (s + 373)(s + p))`,
/// `p` the joint-6 velocity-loop pole, `stage = ks + ki/(s + 1)`.
fn position_loop_poles(k0: f64, vp: f64, ks: f64, ki: f64) -> Vec<(f64, f64)> {
    let (pn, pd) = pade();
    // stage = (ks s + ks + ki) / (s + 1)
    let (sn, sd) =
        if ki != 0.0 { (vec![ks + ki, ks], vec![1.0, 1.0]) } else { (vec![ks], vec![1.0]) };
    let den =
        poly_mul(&poly_mul(&poly_mul(&poly_mul(&[0.0, 1.0], &[373.0, 1.0]), &[vp, 1.0]), &pd), &sd);
    let num: Vec<f64> =
        poly_mul(&poly_mul(&[37.3, 1.0], &pn), &sn).iter().map(|c| c * k0).collect();
    let mut ch = poly_add(&den, &num);
    ch.reverse(); // highest power first for `roots`
    let mut out = [symdyn_runtime::Complex::default(); 15];
    let n = symdyn_runtime::roots(&ch, &mut out);
    out[..n].iter().map(|c| (c.re, c.im)).collect()
}

/// The −3 dB frequency (Hz) of the closed position loop without integral action.
fn position_loop_bandwidth(k0: f64, vp: f64, ks: f64) -> f64 {
    let t = symdyn_runtime::T_SERVO;
    for k in 0..4000 {
        let f = 10f64.powf(-1.0 + 4.0 * k as f64 / 4000.0);
        let w = std::f64::consts::TAU * f;
        // L(jw) = k0 ks (jw + 37.3) e^{-jwT} / (jw (jw + 373)(jw + vp))
        let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
        let div = |a: (f64, f64), b: (f64, f64)| {
            let d = b.0 * b.0 + b.1 * b.1;
            ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
        };
        let num = mul((k0 * ks * 37.3, k0 * ks * w), ((w * t).cos(), -(w * t).sin()));
        let den = mul(mul((0.0, w), (373.0, w)), (vp, w));
        let l = div(num, den);
        let tf = div(l, (1.0 + l.0, l.1));
        if (tf.0 * tf.0 + tf.1 * tf.1).sqrt() < std::f64::consts::FRAC_1_SQRT_2 {
            return f;
        }
    }
    f64::NAN
}
