//! The arm under computed torque: joint 1's velocity loop (§8.1.5) and hybrid visual
//! control (§8.1.6), on the committed generated Puma.

use super::{Context, Table};
use crate::plant::{ArmDrives, Puma};
use crate::servo::HybridSetup;
use crate::{Error, num};

pub(super) fn rows(c: &Context, t: &mut Table) -> Result<(), Error> {
    let robot = c.robot;
    let qn = crate::QN;
    // The arm rows simulate the committed generated Puma; another model changes only their
    // drives and friction.
    let arm_note = if c.given {
        " (--model: the arm's rigid-body dynamics stay the committed generated Puma's; its drives and friction are the model's)"
    } else {
        ""
    };
    // The computed-torque velocity loop of joint 1 (§8.1.5, Fig. 8.11): the velocity filter
    // λ = 0.85 at 2 ms, and a 1 rad/s velocity step through the controller (eq. 8.39's form)
    // on the arm with friction.
    {
        use symdyn_runtime::{Arm, ComputedTorque, Quintic};
        let ArmDrives { friction, limit, resolution } = ArmDrives::<6>::of(robot)?;
        let hold: [Quintic; 6] =
            core::array::from_fn(|i| Quintic { start: qn[i], end: qn[i], duration: 1.0 });
        let mut ct = ComputedTorque::new(hold, friction, resolution, limit);
        let filter_hz = -ct.lambda.ln() / (std::f64::consts::TAU * ct.period);
        t.row(
            "j1-ct-velocity-filter-hz",
            13.0,
            filter_hz,
            "Hz",
            "§8.1.5, eq. 8.37",
            format!(
                "the single-pole velocity filter's bandwidth, −ln λ / (2π T) with λ = {} at T = {} s",
                num(ct.lambda),
                num(ct.period)
            ),
        );
        ct.velocity_demand[0] = Some(1.0);
        let mut arm: Arm<6, Puma> = Arm::new(Puma, qn, friction);
        let mut tau = [0.0; 6];
        let mut trace = Vec::new();
        symdyn_runtime::run(&mut arm, &mut [&mut ct], &mut tau, 2e-4, 0.5, &mut |t, p, _| {
            trace.push((t, p.state.qd[0]));
        });
        let at = |f: f64| trace.iter().find(|p| p.1 >= f).map_or(f64::NAN, |p| p.0);
        let rise = at(0.9) - at(0.1);
        t.row(
            "j1-ct-velocity-rise-time",
            0.1,
            rise,
            "s",
            "§8.1.5, Fig. 8.11",
            format!(
                "10–90 % rise of joint 1's velocity for a 1 rad/s step demand through the 2 ms computed-torque velocity loop (Kv 30, λ 0.85, 80 % friction feed-forward) on the arm with Table 2.12 friction; as a first-order bandwidth 0.35/t_r = {} Hz (the book: 'approximately 5 Hz'). Faster than the book's measurement: the model's loop is the ideal first-order Kv = 30/s (2.2/Kv = 73 ms) with the friction feed-forward at the demanded speed pushing the start, and without the book's structural resonance and estimate noise{arm_note}",
                num(0.35 / rise)
            ),
        );
    }

    // Hybrid visual control of joint 1 (§8.1.6).
    if let Ok(h) = crate::servo::hybrid(robot, &HybridSetup { target: None, duration: 1.0 }) {
        t.row(
            "j1-hybrid-settle-time",
            0.6,
            h.settled_at,
            "s",
            "§8.1.6, eqs. 8.38–8.39, Figs. 8.13–8.14",
            format!(
                "from the start of the 0.5 rad swing until the centroid stays within 1 pixel (0.766 mm) of the target; the target came into view (exposure) at {} s, control passed to vision at {} s (the book: 0.32 and 0.40 s), the arm came to rest at θ1 = {} rad (the book: −0.0884). Gains (lost; 'set empirically') for the least spectral radius of the linear loop, with a windowed integral as the book suggests for friction: iKp = {}, iKv = {}, iKi = {}; r = {} m from the generated fkine at qn{arm_note}",
                num(h.seen_at),
                num(h.switched_at),
                num(h.rows.last().map_or(f64::NAN, |r| r[2])),
                num(h.gains.0),
                num(h.gains.1),
                num(h.gains.2),
                num(h.radius)
            ),
        );
    }

    Ok(())
}
