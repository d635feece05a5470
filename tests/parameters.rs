//! `WithParameters` over the generated Puma 560 with the crate's own base parameters: the
//! same dynamics as the crate's functions, and the same computed-torque simulation as the
//! plain `impl_dynamics!` type.

mod common;

use common::close;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_runtime::{
    Arm, ComputedTorque, Derivatives, Dynamics, FiniteDifferences, Friction, Kinematics,
    Parameterised, Quintic, WithParameters, run,
};

#[derive(Debug, Clone, Copy)]
struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

fn identified() -> WithParameters<Puma, { puma560::BASE_COUNT }> {
    WithParameters::new(Puma, puma560::BASE_VALUES)
}

#[test]
fn the_macro_implements_parameterised_from_the_crate() {
    assert_eq!(
        <Puma as Parameterised<6, { puma560::BASE_COUNT }>>::BASE_VALUES,
        puma560::BASE_VALUES
    );
    assert_eq!(
        <Puma as Parameterised<6, { puma560::BASE_COUNT }>>::BASE_IS_FRICTION,
        puma560::BASE_IS_FRICTION
    );
    let mut rng = ChaCha8Rng::seed_from_u64(20);
    for _ in 0..100 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        let p = &puma560::BASE_VALUES;
        assert_eq!(Puma.torque_with(p, &q, &qd, &qdd), puma560::torque_with(p, &q, &qd, &qdd));
        assert_eq!(Puma.regressor(&q, &qd, &qdd), puma560::regressor(&q, &qd, &qdd));
    }
}

#[test]
fn with_the_crates_parameters_it_gives_the_crates_dynamics() {
    let with = identified();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    for _ in 0..2000 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.2..3.2));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let qdd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-10.0..10.0));
        close("torque", &with.torque(&q, &qd, &qdd), &puma560::torque(&q, &qd, &qdd), 1e-9);
        close("gravity", &with.gravity(&q), &puma560::gravity(&q), 1e-9);
        close("coriolis", &with.coriolis(&q, &qd), &puma560::coriolis(&q, &qd), 1e-9);
        close(
            "inertia",
            with.inertia(&q).as_flattened(),
            puma560::inertia(&q).as_flattened(),
            1e-9,
        );
        // Kinematics are the model's own.
        assert_eq!(with.fkine(&q), puma560::fkine(&q));
        assert_eq!(with.jacobian0(&q), puma560::jacobian0(&q));
        // This crate was built without friction columns.
        assert_eq!(with.friction_torque(&q, &qd), [0.0; 6]);
    }
}

#[test]
fn a_payload_enters_through_the_parameters() {
    // Doubling every rigid-body base parameter doubles every rigid-body function.
    let mut doubled = identified();
    for (p, friction) in doubled.params.iter_mut().zip(puma560::BASE_IS_FRICTION) {
        if !friction {
            *p *= 2.0;
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    for _ in 0..200 {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.2..3.2));
        let qd: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.0..3.0));
        let twice = puma560::inertia(&q).map(|row| row.map(|m| 2.0 * m));
        close("inertia", doubled.inertia(&q).as_flattened(), twice.as_flattened(), 1e-9);
        let twice = puma560::coriolis(&q, &qd).map(|c| 2.0 * c);
        close("coriolis", &doubled.coriolis(&q, &qd), &twice, 1e-9);
    }
}

fn swing<D: Dynamics<6>>(
    model: D,
    friction: [(f64, Friction); 6],
    resolution: [f64; 6],
) -> (Vec<[f64; 12]>, Arm<6, D>) {
    let q0 = symdyn_experiments::QN; // the nominal pose qn
    let trajectory: [Quintic; 6] = core::array::from_fn(|i| Quintic {
        start: q0[i],
        end: q0[i] + if i == 0 { 30f64.to_radians() } else { 0.05 },
        duration: 0.5,
    });
    let km_imax =
        [0.22 * 8.83, 0.22 * 8.77, 0.22 * 8.74, 0.0534 * 4.42, 0.0534 * 4.42, 0.0534 * 4.49];
    let limit: [f64; 6] = core::array::from_fn(|i| km_imax[i] * friction[i].0.abs());
    let mut ct = ComputedTorque::new(trajectory, friction, resolution, limit);
    let mut arm = Arm::new(model, q0, friction);
    let mut tau = [0.0; 6];
    let mut trace = Vec::new();
    let report = run(&mut arm, &mut [&mut ct], &mut tau, 2e-4, 0.8, &mut |_, plant, _| {
        let mut row = [0.0; 12];
        row[..6].copy_from_slice(&plant.state.q);
        row[6..].copy_from_slice(&plant.state.qd);
        trace.push(row);
    });
    assert!(!report.fault);
    assert_eq!(report.updates, 400);
    (trace, arm)
}

const GEARS: [f64; 6] = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686];

#[test]
fn computed_torque_on_the_identified_arm_matches_the_plain_puma() {
    // Smooth friction (viscous, Table 2.12's positive-direction coefficients) and exact
    // angles: the two simulations agree step for step.
    let viscous = [1.46e-3, 0.928e-3, 1.78e-3, 64.4e-6, 93.4e-6, 40.3e-6];
    let friction: [(f64, Friction); 6] =
        core::array::from_fn(|i| (GEARS[i], Friction::viscous(viscous[i])));
    let (plain, plain_arm) = swing(Puma, friction, [0.0; 6]);
    let (with, with_arm) = swing(identified(), friction, [0.0; 6]);
    assert_eq!(plain.len(), with.len());
    for (k, (a, b)) in with.iter().zip(&plain).enumerate() {
        close(&format!("state at step {k}"), a, b, 1e-9);
    }
    assert!((plain_arm.state.q[0] - 30f64.to_radians()).abs() < 5e-3, "it swung");
    close("kinetic energy", &[with_arm.kinetic_energy()], &[plain_arm.kinetic_energy()], 1e-9);
}

/// `WithParameters`' derivative family (from the generated `torque_with_derivatives`, and
/// Cholesky for `M⁻¹`) against the generated exact functions `impl_dynamics!` forwards.
#[test]
fn with_parameters_derivatives_are_the_generated_exact_ones() {
    let identified = WithParameters::new(Puma, puma560::BASE_VALUES);
    let mut rng = ChaCha8Rng::seed_from_u64(808);
    let close = |what: &str, a: &[f64], b: &[f64], tol: f64| {
        let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= tol * scale, "{what}: {x} vs {y}");
        }
    };
    for _ in 0..200 {
        let q: [f64; 6] = core::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let qd: [f64; 6] = core::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let qdd: [f64; 6] = core::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let tau = Puma.torque(&q, &qd, &qdd);
        // The forwarded functions are the crate's.
        assert_eq!(Puma.forward_dynamics(&q, &qd, &tau), puma560::forward_dynamics(&q, &qd, &tau));
        close("forward_dynamics", &identified.forward_dynamics(&q, &qd, &tau), &qdd, 1e-9);
        close(
            "inverse_inertia",
            identified.inverse_inertia(&q).as_flattened(),
            Puma.inverse_inertia(&q).as_flattened(),
            1e-9,
        );
        // Exact: `torque_with_derivatives` (its own DAG) against the generated family.
        let a = identified.torque_derivatives(&q, &qd, &qdd);
        let x = Puma.torque_derivatives(&q, &qd, &qdd);
        close("torque_dq", a.dq.as_flattened(), x.dq.as_flattened(), 1e-11);
        close("torque_dqd", a.dqd.as_flattened(), x.dqd.as_flattened(), 1e-11);
        close(
            "coriolis_matrix",
            identified.coriolis_matrix(&q, &qd).as_flattened(),
            Puma.coriolis_matrix(&q, &qd).as_flattened(),
            1e-11,
        );
        let f = identified.forward_derivatives(&q, &qd, &tau);
        let g = Puma.forward_derivatives(&q, &qd, &tau);
        close("forward_dq", f.dq.as_flattened(), g.dq.as_flattened(), 1e-9);
        close("forward_dqd", f.dqd.as_flattened(), g.dqd.as_flattened(), 1e-9);
        close(
            "forward_dtau",
            f.inverse_inertia.as_flattened(),
            g.inverse_inertia.as_flattened(),
            1e-9,
        );
        // The explicit approximation: central differences of the same model, about 1e-8.
        let d = FiniteDifferences::new(identified).torque_derivatives(&q, &qd, &qdd);
        close("finite dq", d.dq.as_flattened(), x.dq.as_flattened(), 1e-6);
        close("finite dqd", d.dqd.as_flattened(), x.dqd.as_flattened(), 1e-6);
    }
}
