//! The runtime's drive and servo models against their analytic behaviour.

mod common;

use common::j1_drive as j1;
use symdyn_runtime::{
    Arm, Axis, DigitalVelocityLoop, Directional, Drive, Dynamics, Friction, VelocityLoop,
};

#[derive(Debug, Clone, Copy)]
struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

#[test]
fn stiction_holds_a_loaded_joint_and_lets_go_above_breakaway() {
    let mut axis = Axis::new(200e-6 + 3.0 / (62.6111f64 * 62.6111), j1());
    // A load of 0.3 N·m and a motor torque of 0.8 N·m: 0.5 N·m net, below the 0.569 stiction.
    for _ in 0..100_000 {
        axis.step(1e-5, 0.8 / 0.22, 0.3);
    }
    assert_eq!(axis.omega, 0.0);
    assert_eq!(axis.theta, 0.0);
    assert!(axis.stuck);
    // The other way: −0.55 N·m net is inside −0.588 too.
    for _ in 0..10_000 {
        axis.step(1e-5, -0.25 / 0.22, 0.3);
    }
    assert_eq!(axis.omega, 0.0);
    // 0.6 N·m net breaks away and accelerates against Coulomb + viscous friction.
    for _ in 0..10_000 {
        axis.step(1e-5, 0.9 / 0.22, 0.3);
    }
    assert!(axis.omega > 0.0 && !axis.stuck);
    let w_inf = (0.6 - 0.435) / 1.46e-3;
    assert!(axis.omega < w_inf);
}

#[test]
fn a_coasting_joint_stops_and_stays_stopped() {
    let mut axis = Axis::new(5e-4, j1());
    axis.omega = 20.0;
    axis.stuck = false;
    let mut stops = 0;
    let mut was_moving = true;
    for _ in 0..200_000 {
        axis.step(1e-5, 0.0, 0.0);
        if was_moving && axis.omega == 0.0 {
            stops += 1;
        }
        was_moving = axis.omega != 0.0;
        assert!(axis.omega >= 0.0, "no reversal: friction cannot push");
    }
    assert_eq!(stops, 1, "it stops once, without chatter");
    assert!(axis.stuck);
    // The distance matches the analytic coast: J ω̇ = −(B ω + Tc).
    let (j, b, tc, w0): (f64, f64, f64, f64) = (5e-4, 1.46e-3, 0.435, 20.0);
    let t_stop = (j / b) * ((w0 + tc / b) / (tc / b)).ln();
    let dist = (j / b) * (w0 + tc / b) * (1.0 - (-b * t_stop / j).exp()) - tc / b * t_stop;
    assert!((axis.theta - dist).abs() < 1e-9 * dist, "{} vs {dist}", axis.theta);
}

#[test]
fn the_velocity_loop_dc_gain_and_pole_equal_their_analytic_values() {
    // Joint 6, the linearised motor of eqs. 2.64–2.67: J = 33e-6, B = 1.04e-3.
    let drive = Drive {
        jm: 33e-6,
        gear: 76.686,
        km: 0.0534,
        rm: 5.1,
        ki: -0.449,
        imax: 1e9,
        vmax: 1e9,
        encoder: 500.0,
        friction: Friction::viscous(1.04e-3),
    };
    let mut axis = Axis::new(33e-6, drive);
    let vl = VelocityLoop::PUMA;
    let (gain, pole) = vl.linear(drive.ki, drive.km, 33e-6, 1.04e-3);
    let dt = 1e-6;
    let mut t = 0.0;
    let mut t63 = None;
    while t < 0.2 {
        let i = vl.current_demand(&axis, 1.0);
        axis.step(dt, i, 0.0);
        t += dt;
        if t63.is_none() && axis.omega >= 0.632_120_558_8 * gain {
            t63 = Some(t);
        }
    }
    assert!((axis.omega - gain).abs() < 1e-4 * gain, "DC gain {} vs {gain}", axis.omega);
    let t63 = t63.unwrap();
    // The control is evaluated once per 1 µs step (a zero-order hold): the first-order
    // lag is within a few steps of 1/pole.
    assert!((t63 - 1.0 / pole).abs() < 5.0 * dt, "time constant {t63} vs {}", 1.0 / pole);
}

#[test]
fn the_digital_velocity_loop_tracks_a_constant_demand() {
    // PI with an integrator: no steady-state error on a velocity step.
    let drive = Drive {
        jm: 33e-6,
        gear: 76.686,
        km: 0.0534,
        rm: 5.1,
        ki: -0.449,
        imax: 4.49,
        vmax: 1e9,
        encoder: 500.0,
        friction: Friction::viscous(1.04e-3),
    };
    let mut axis = Axis::new(33e-6, drive);
    let mut dvl = DigitalVelocityLoop::new(0.02, 0.02, 0.85);
    let mut current = 0.0;
    let dt = 1e-4;
    let count = drive.count();
    let mut theta3 = 0.0;
    for k in 0..40_000 {
        if k == 30_000 {
            theta3 = axis.theta;
        }
        if k % 200 == 0 {
            let measured = (axis.theta / count).floor() * count; // encoder quantisation
            current = dvl.update(measured, 10.0);
        }
        axis.step(dt, current, 0.0);
    }
    // The mean velocity over the last second (the estimate is quantised: the instantaneous
    // velocity ripples by a count per field).
    let mean = (axis.theta - theta3) / 1.0;
    assert!((mean - 10.0).abs() < 0.01, "steady velocity {mean}");
}

#[test]
fn without_friction_or_control_the_arm_conserves_energy() {
    let mut arm: Arm<6, Puma> =
        Arm::new(Puma, [0.1, 0.7, -2.2, 0.4, 0.9, -1.3], [(1.0, Friction::NONE); 6]);
    arm.state.qd = [0.5, -0.4, 0.8, 1.0, -1.2, 2.0];
    let potential = |q: &[f64; 6]| {
        // V(q) with ∇V = G, by integrating G·q along the straight line from 0 (Simpson).
        let steps = 2000;
        let f = |s: f64| {
            let qs: [f64; 6] = core::array::from_fn(|i| q[i] * s);
            let g = Puma.gravity(&qs);
            (0..6).map(|i| g[i] * q[i]).sum::<f64>()
        };
        let h = 1.0 / steps as f64;
        let mut v = f(0.0) + f(1.0);
        for k in 1..steps {
            v += f(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        v * h / 3.0
    };
    let e0 = arm.kinetic_energy() + potential(&arm.state.q);
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        arm.step(2.5e-4, &[0.0; 6]);
        if k % 100 == 99 {
            let e = arm.kinetic_energy() + potential(&arm.state.q);
            worst = worst.max((e - e0).abs());
        }
    }
    assert!(!arm.fault);
    assert!(worst < 1e-6 * e0.abs().max(1.0), "energy drift {worst} of {e0}");
}

#[test]
fn the_generated_forward_dynamics_leaves_the_simulation_unchanged_to_rounding() {
    // Arm integrates through the model's generated `forward_dynamics` (LDLᵀ) when no joint
    // is held; the reference here is the same RK4 with `M qdd = tau − h − tau_f` solved by
    // Cholesky (`solve_spd`) on `inertia` and `torque(q, qd, 0)`, as Arm did before.
    let friction: [(f64, Friction); 6] =
        core::array::from_fn(|i| (1.0, Friction::viscous([2.0, 3.0, 1.5, 0.1, 0.2, 0.05][i])));
    let q0 = [0.1, 0.7, -2.2, 0.4, 0.9, -1.3];
    let mut arm: Arm<6, Puma> = Arm::new(Puma, q0, friction);
    arm.state.qd = [0.5, -0.4, 0.8, 1.0, -1.2, 2.0];
    let (mut q, mut qd) = (arm.state.q, arm.state.qd);
    let control = |t: f64, q: &[f64; 6], qd: &[f64; 6]| -> [f64; 6] {
        // Gravity compensation and a PD loop about a slow sinusoid: a bounded, moving arm.
        let g = Puma.gravity(q);
        core::array::from_fn(|i| {
            let demand = q0[i] + 0.3 * (1.3 * t + i as f64).sin();
            g[i] + [80.0, 120.0, 60.0, 5.0, 5.0, 2.0][i] * (demand - q[i])
                - [8.0, 12.0, 6.0, 0.3, 0.3, 0.1][i] * qd[i]
        })
    };
    let accel = |arm: &Arm<6, Puma>, q: &[f64; 6], qd: &[f64; 6], tau: &[f64; 6]| {
        let m = Puma.inertia(q);
        let h = Puma.torque(q, qd, &[0.0; 6]);
        let tf = arm.friction_torque(qd);
        let b: [f64; 6] = core::array::from_fn(|i| tau[i] - h[i] - tf[i]);
        symdyn_runtime::solve_spd(&m, &b).expect("M is positive definite")
    };
    let dt = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..3000 {
        arm.step(dt, &control(k as f64 * dt, &arm.state.q, &arm.state.qd));
        let tau = control(k as f64 * dt, &q, &qd);
        // The reference step.
        let shift = |x: &[f64; 6], v: &[f64; 6], h: f64| -> [f64; 6] {
            core::array::from_fn(|i| x[i] + h * v[i])
        };
        let (a1, v1) = (accel(&arm, &q, &qd, &tau), qd);
        let (q2, qd2) = (shift(&q, &v1, dt / 2.0), shift(&qd, &a1, dt / 2.0));
        let (a2, v2) = (accel(&arm, &q2, &qd2, &tau), qd2);
        let (q3, qd3) = (shift(&q, &v2, dt / 2.0), shift(&qd, &a2, dt / 2.0));
        let (a3, v3) = (accel(&arm, &q3, &qd3, &tau), qd3);
        let (q4, qd4) = (shift(&q, &v3, dt), shift(&qd, &a3, dt));
        let (a4, v4) = (accel(&arm, &q4, &qd4, &tau), qd4);
        for i in 0..6 {
            q[i] += dt / 6.0 * (v1[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
            qd[i] += dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
        }
        for i in 0..6 {
            worst = worst.max((arm.state.q[i] - q[i]).abs()).max((arm.state.qd[i] - qd[i]).abs());
        }
    }
    assert!(!arm.fault);
    assert!(arm.stuck.iter().all(|s| !s), "no joint may stick in this test");
    eprintln!("worst difference over 3 s: {worst:e}");
    assert!(worst < 1e-12, "the simulation changed by {worst}");
}

#[test]
fn bad_inputs_never_panic() {
    let mut axis = Axis::new(33e-6, j1());
    axis.step(1e-4, f64::NAN, 0.0);
    axis.step(f64::INFINITY, 1.0, 0.0);
    axis.step(-1.0, 1.0, f64::NAN);
    assert!(axis.omega.is_finite() && axis.theta.is_finite());
    let mut arm: Arm<6, Puma> = Arm::new(Puma, [0.0; 6], [(1.0, Friction::NONE); 6]);
    arm.step(1e-3, &[f64::NAN; 6]);
    assert!(arm.fault);
    assert!(arm.state.q.iter().all(|v| v.is_finite()));
    assert_eq!(j1().current(f64::NAN, 0.0), 0.0);
}

fn puma_friction() -> [(f64, Friction); 6] {
    // Table 2.12, motor-referenced, with each joint's gear ratio.
    [
        (
            -62.6111,
            Friction {
                viscous: Directional::new(1.46e-3, 1.49e-3),
                coulomb: Directional::new(0.435, -0.395),
                stiction: Directional::new(0.569, -0.588),
            },
        ),
        (
            107.815,
            Friction {
                viscous: Directional::new(0.928e-3, 0.705e-3),
                coulomb: Directional::new(0.126, -70.9e-3),
                stiction: Directional::new(0.141, -95.1e-3),
            },
        ),
        (
            -53.7063,
            Friction {
                viscous: Directional::new(1.78e-3, 0.972e-3),
                coulomb: Directional::new(0.105, -0.132),
                stiction: Directional::new(0.164, -0.158),
            },
        ),
        (
            76.0364,
            Friction {
                viscous: Directional::new(64.4e-6, 77.9e-6),
                coulomb: Directional::new(11.2e-3, -16.9e-3),
                stiction: Directional::new(14.7e-3, -21.8e-3),
            },
        ),
        (
            71.923,
            Friction {
                viscous: Directional::new(93.4e-6, 71.8e-6),
                coulomb: Directional::new(9.26e-3, -14.5e-3),
                stiction: Directional::new(5.72e-3, -13.1e-3),
            },
        ),
        (
            76.686,
            Friction {
                viscous: Directional::new(40.3e-6, 33.1e-6),
                coulomb: Directional::new(3.96e-3, -10.5e-3),
                stiction: Directional::new(5.44e-3, -9.21e-3),
            },
        ),
    ]
}

#[test]
fn the_computed_torque_loop_tracks_the_quintic_swing() {
    for model_at_demand in [false, true] {
        computed_torque_swing(model_at_demand);
    }
}

fn computed_torque_swing(model_at_demand: bool) {
    use symdyn_runtime::{ComputedTorque, Quintic, run};
    // §8.1.5: joint 1 swings 30° in 0.5 s; the others hold. Control every 2 ms on encoder
    // angles (1000 counts per motor revolution), plant integrated at 0.2 ms with friction.
    let q0 = symdyn_experiments::QN; // the nominal pose qn
    let friction = puma_friction();
    let mut arm: Arm<6, Puma> = Arm::new(Puma, q0, friction);
    let trajectory: [Quintic; 6] = core::array::from_fn(|i| Quintic {
        start: q0[i],
        end: q0[i] + if i == 0 { 30f64.to_radians() } else { 0.0 },
        duration: 0.5,
    });
    let resolution: [f64; 6] =
        core::array::from_fn(|i| std::f64::consts::TAU / 1000.0 / friction[i].0.abs());
    // Torque limits from the current limits: Km · imax · |G| (Table 2.16, puma560.yaml).
    let km_imax =
        [0.22 * 8.83, 0.22 * 8.77, 0.22 * 8.74, 0.0534 * 4.42, 0.0534 * 4.42, 0.0534 * 4.49];
    let limit: [f64; 6] = core::array::from_fn(|i| km_imax[i] * friction[i].0.abs());
    let mut ct = ComputedTorque::new(trajectory, friction, resolution, limit);
    ct.model_at_demand = model_at_demand;
    let mut tau = [0.0; 6];
    let mut worst: f64 = 0.0;
    let report = run(&mut arm, &mut [&mut ct], &mut tau, 2e-4, 0.8, &mut |t, plant, _| {
        let e = (plant.state.q[0] - trajectory[0].at(t).0).abs();
        worst = worst.max(e);
    });
    assert!(!report.fault);
    assert_eq!(report.updates, 400);
    let final_error = (arm.state.q[0] - trajectory[0].end).abs();
    // Measured here: a 2.9 mrad peak; at rest stiction holds joint 1 about 1.6 mrad off (the
    // PD term, 2e3 · 1.6e-3 · M11 ≈ 12 N·m, is below the 36 N·m link breakaway torque and
    // there is no integral action), the steady-state error the book attributes to friction.
    assert!(worst < 5e-3, "joint 1 tracking error peaks at {worst} rad");
    assert!(final_error < 3e-3, "joint 1 ends {final_error} rad off");
    for (i, (q, start)) in arm.state.q.iter().zip(&q0).enumerate().skip(1) {
        assert!((q - start).abs() < 5e-3, "joint {} drifted", i + 1);
    }
}

/// Joint 1 under the Unimate position loop: the motor sees its armature plus the link's
/// inertia at the §8.1 pose (M11 = 3.66 kg·m² link-side with armature, so 2.88 / G² more).
fn unimate_swing(
    integral: bool,
    from: f64,
    to: f64,
    duration: f64,
) -> (Axis, f64, Vec<(f64, f64)>) {
    use symdyn_runtime::{PositionLoop, Quintic};
    let d = j1();
    let g = d.gear;
    let mut axis = Axis::new(d.jm + 2.88 / (g * g), d);
    let counts = |q_link: f64| q_link * g / d.count();
    axis.theta = counts(from) * d.count();
    let mut pl = PositionLoop::new(16, integral);
    pl.hold(counts(from).floor());
    let swing = Quintic { start: from, end: to, duration: 0.5 };
    let dt = 1e-5;
    let mut peak: f64 = 0.0;
    let mut trace = Vec::new();
    let steps = (duration / dt) as usize;
    for k in 0..steps {
        let period = 16.0 * symdyn_runtime::T_SERVO;
        let i = pl.step(dt, &axis, &mut |n| counts(swing.at(n as f64 * period).0));
        let current = d.current(i, axis.omega);
        axis.step(dt, current, 0.0);
        let link_speed = axis.omega / g;
        if link_speed.abs() > peak.abs() {
            peak = link_speed;
        }
        if k % 1000 == 0 {
            trace.push((k as f64 * dt, axis.theta / g));
        }
    }
    (axis, peak, trace)
}

#[test]
fn the_position_loop_settles_within_one_encoder_count() {
    let (axis, _, _) = unimate_swing(true, 0.5, 0.0, 3.0);
    let d = j1();
    let error_counts = (axis.theta / d.count()).floor();
    assert!(error_counts.abs() <= 1.0, "ends {error_counts} counts from the setpoint");
}

#[test]
fn the_unimate_swing_saturates_the_velocity() {
    // §8.1.3, Fig. 8.3: the 0.5 s swing from 0.5 rad to 0 "bottoms out" in velocity.
    let (_, peak, trace) = unimate_swing(true, 0.5, 0.0, 1.0);
    assert!(peak < -1.0, "peak link speed {peak}");
    // Saturated: the demanded 0.5 s quintic peaks at 1.875 · 0.5 / 0.5 = 1.875 rad/s, the
    // axis cannot follow, and the angle lags the demand at 0.3 s.
    let at =
        |t: f64| trace.iter().min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs())).unwrap().1;
    let demand = symdyn_runtime::Quintic { start: 0.5, end: 0.0, duration: 0.5 }.at(0.3).0;
    assert!(at(0.3) > demand + 0.01, "at 0.3 s: {} vs demand {demand}", at(0.3));
}

#[test]
fn stiction_holds_the_arm_joints_below_breakaway_and_releases_one_above() {
    let q0 = symdyn_experiments::QN; // the nominal pose qn
    let friction = puma_friction();
    let g = Puma.gravity(&q0);
    // Gravity compensated, plus 90 % of the breakaway torque in the direction a positive
    // link torque turns each motor (motor torque = link torque / G: negative when G < 0).
    let breakaway = |i: usize| {
        let (gear, f) = friction[i];
        (if gear > 0.0 { f.stiction.pos } else { -f.stiction.neg }) * gear.abs()
    };
    let mut tau: [f64; 6] = core::array::from_fn(|i| g[i] + 0.9 * breakaway(i));
    let mut arm: Arm<6, Puma> = Arm::new(Puma, q0, friction);
    for _ in 0..2000 {
        arm.step(1e-4, &tau);
    }
    assert!(!arm.fault);
    assert_eq!(arm.state.q, q0, "every joint held by stiction");
    assert!(arm.stuck.iter().all(|s| *s));
    // Now joint 3 gets twice its breakaway torque: it moves, the others stay held.
    tau[2] = g[2] + 2.0 * breakaway(2);
    for _ in 0..2000 {
        arm.step(1e-4, &tau);
    }
    assert!(!arm.stuck[2] && arm.state.q[2] != q0[2], "joint 3 broke away");
    for i in [0, 1, 3, 4, 5] {
        assert_eq!(arm.state.q[i], q0[i], "joint {} still held", i + 1);
    }
}

#[test]
fn coupled_wrist_friction_balances_power() {
    // With the Puma's gear matrix (wrist coupling, eq. 2.39) the links feel Gᵀ tau_f(G qd):
    // the power the motors lose to friction is the power the links lose.
    let robot =
        symdyn_compiler::load(&common::root().join("robots/puma560.yaml"), &Default::default())
            .unwrap();
    let gm = robot.gear_matrix();
    let mut arm: Arm<6, Puma> = Arm::new(Puma, [0.0; 6], puma_friction());
    arm.gear = core::array::from_fn(|i| core::array::from_fn(|j| gm[(i, j)]));
    assert!(arm.gear[5][4] != 0.0, "coupled");
    let qd = [0.3, -0.2, 0.5, 1.1, -0.7, 2.0];
    let link = arm.friction_torque(&qd);
    let link_power: f64 = link.iter().zip(&qd).map(|(t, v)| t * v).sum();
    let motor_power: f64 = (0..6)
        .map(|m| {
            let w: f64 = (0..6).map(|j| arm.gear[m][j] * qd[j]).sum();
            arm.motors[m].moving(w) * w
        })
        .sum();
    assert!((link_power - motor_power).abs() < 1e-12 * motor_power.abs());
    assert!(motor_power > 0.0, "friction dissipates");
}

#[test]
fn the_structural_mode_rings_at_its_natural_frequency() {
    use symdyn_runtime::TwoInertia;
    let (w0, zeta) = TwoInertia::JOINT1.load_mode();
    assert!((w0 - 120.0).abs() < 1e-9 && (zeta - 0.029).abs() < 1e-12);
    // A free (unforced) two-inertia system conserves momentum: Jm θ̇m + Jl θ̇l is constant
    // when no motor friction acts.
    let mut free = TwoInertia { bm: 0.0, state: [0.0, 10.0, 0.0, 0.0], ..TwoInertia::JOINT1 };
    let p0 = free.jm * free.state[1] + free.jl * free.state[3];
    for _ in 0..10_000 {
        free.step(1e-5, 0.0);
    }
    let p1 = free.jm * free.state[1] + free.jl * free.state[3];
    assert!((p1 - p0).abs() < 1e-12 * p0.abs());
}

#[test]
fn a_velocity_loop_trimmed_for_a_saturated_speed_holds_it() {
    use symdyn_runtime::VelocityLoop;
    // Table 2.20: joint 1's loop holds 1.42 rad/s (link) at the 10 V demand limit.
    let d = j1();
    let target = 1.42 * d.gear.abs();
    let vl = VelocityLoop::PUMA.with_saturated_speed(&d, target).unwrap();
    assert!(vl.kvel > 0.0 && vl.kvel != VelocityLoop::PUMA.kvel);
    // Simulated on the stick–slip axis with the motor and link inertia, both directions:
    // the steady speed is the requested one (the two directions' friction differ a little,
    // the trim uses their mean).
    for volts in [20.0, -20.0] {
        let mut axis = Axis::new(d.jm + 2.88 / (d.gear * d.gear), d);
        for _ in 0..200_000 {
            let i = d.current(vl.current_demand(&axis, volts), axis.omega);
            axis.step(1e-5, i, 0.0);
        }
        let got = axis.omega.abs();
        assert!((got / target - 1.0).abs() < 0.01, "{volts} V: {got} vs {target} radm/s");
    }
    // Speeds the loop cannot reach, or the amplifier cannot deliver, are refused: 2 rad/s
    // needs Rm·i + Km·ω ≈ 39.7 V against vmax = 38.9 V.
    assert!(VelocityLoop::PUMA.with_saturated_speed(&d, 1e9).is_none());
    assert!(VelocityLoop::PUMA.with_saturated_speed(&d, 2.0 * d.gear.abs()).is_none());
    assert!(VelocityLoop::PUMA.with_saturated_speed(&d, 1.9 * d.gear.abs()).is_some());
}

#[test]
fn off_station_the_integral_relaxes_with_its_lag() {
    // Fig. 2.26: the on-station switch sets the integral block's input to 0; the lag
    // k/(s + 1) then decays as e^(−t). Held axis (never stepped), setpoint 0 counts.
    use symdyn_runtime::PositionLoop;
    let d = j1();
    let mut axis = Axis::new(1e-3, d);
    let mut pl = PositionLoop::new(16, true);
    pl.integral_gain = 3.0; // small enough that nothing clamps
    pl.hold(0.0);
    let dt = 1e-4;
    let run = |pl: &mut PositionLoop, axis: &Axis, seconds: f64| {
        for _ in 0..(seconds / dt).round() as usize {
            pl.step(dt, axis, &mut |_| 0.0);
        }
    };
    // On station (20 counts off): the integral builds up.
    axis.theta = 20.5 * d.count();
    run(&mut pl, &axis, 2.0);
    assert!(pl.on_station());
    // Off station (100 counts off): the velocity demand settles (after the lead network)
    // to 1.3 (Ks v_DAC + I), with the integral I decaying.
    axis.theta = 100.5 * d.count();
    run(&mut pl, &axis, 0.1);
    assert!(!pl.on_station());
    let proportional = 1.3 * pl.stage_gain * pl.dac();
    let i0 = pl.velocity_demand() - proportional;
    run(&mut pl, &axis, 1.0);
    let i1 = pl.velocity_demand() - proportional;
    assert!(i0.abs() > 0.05, "the integral built up: {i0}");
    assert!((i1 / i0 - (-1.0f64).exp()).abs() < 0.01, "{i0} -> {i1}");
}
