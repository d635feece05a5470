//! The generated Puma 560 (`generated/puma560`) against the numeric reference engine:
//! torque (RNE + armature), gravity and the inertia matrix at a fixed state; and the
//! speed/accuracy trade of culling: the full torque, the culled torque (model thresholds:
//! 5 %, joint 2 at 1 %), the split form with precomputed coefficients, and the numeric RNE;
//! the identification family: the base regressor and `torque_with` (run-time parameters)
//! beside `torque`; and the derivative family (torque derivatives, forward dynamics and its
//! derivatives, the inverse inertia, the Coriolis matrix); and the lane-parallel torque and
//! gravity, per call of `L` states (divide by `L` for the time per state); and one sample of
//! the operational-space controller.
//!
//! The figures in the README are with `RUSTFLAGS="-C target-cpu=native"` (the peers' C is
//! built with `-march=native`), which gives the emitted `fma` and the trig kernel AVX2/FMA.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_compiler::{ChainSelection, NumericEngine, load};

fn bench(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robots/puma560.yaml");
    let robot = load(&path, &ChainSelection::default()).expect("the Puma loads");
    let engine = NumericEngine::new(&robot);
    let q = [0.1, 0.7, -2.2, 0.4, 0.9, -1.3];
    let qd = [0.8, -0.5, 1.1, 2.0, -1.7, 3.0];
    let qdd = [1.5, -2.0, 3.0, -4.0, 5.0, -6.0];

    let mut g = c.benchmark_group("puma560");
    g.bench_function("torque/generated", |b| {
        b.iter(|| puma560::torque(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("torque/numeric", |b| {
        b.iter(|| engine.torque(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("gravity/generated", |b| b.iter(|| puma560::gravity(black_box(&q))));
    g.bench_function("gravity/numeric", |b| b.iter(|| engine.gravity(black_box(&q))));
    g.bench_function("inertia/generated", |b| b.iter(|| puma560::inertia(black_box(&q))));
    g.bench_function("inertia/numeric", |b| b.iter(|| engine.inertia(black_box(&q))));
    g.bench_function("coriolis/generated", |b| {
        b.iter(|| puma560::coriolis(black_box(&q), black_box(&qd)))
    });
    g.bench_function("torque_culled/generated", |b| {
        b.iter(|| puma560::torque_culled(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    let c = puma560::coefficients(&q);
    g.bench_function("torque_from/precomputed", |b| {
        b.iter(|| puma560::torque_from(black_box(&c), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("coefficients/generated", |b| b.iter(|| puma560::coefficients(black_box(&q))));
    g.bench_function("regressor/generated", |b| {
        b.iter(|| puma560::regressor(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    let p = puma560::BASE_VALUES;
    g.bench_function("torque_with/generated", |b| {
        b.iter(|| {
            puma560::torque_with(black_box(&p), black_box(&q), black_box(&qd), black_box(&qdd))
        })
    });
    g.bench_function("torque_derivatives/generated", |b| {
        b.iter(|| puma560::torque_derivatives(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    let tau = puma560::torque(&q, &qd, &qdd);
    g.bench_function("forward_dynamics/generated", |b| {
        b.iter(|| puma560::forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau)))
    });
    g.bench_function("forward_derivatives/generated", |b| {
        b.iter(|| puma560::forward_derivatives(black_box(&q), black_box(&qd), black_box(&tau)))
    });
    g.bench_function("inverse_inertia/generated", |b| {
        b.iter(|| puma560::inverse_inertia(black_box(&q)))
    });
    g.bench_function("coriolis_matrix/generated", |b| {
        b.iter(|| puma560::coriolis_matrix(black_box(&q), black_box(&qd)))
    });
    // The tool frame (issue 24) in the world-aligned reference, and the centroidal family.
    let lwa = puma560::ReferenceFrame::LocalWorldAligned;
    g.bench_function("pose_tool/generated", |b| b.iter(|| puma560::pose_tool(black_box(&q))));
    g.bench_function("jacobian_tool/generated", |b| {
        b.iter(|| puma560::jacobian_tool(black_box(&q), lwa))
    });
    g.bench_function("jdot_qd_tool/generated", |b| {
        b.iter(|| puma560::jdot_qd_tool(black_box(&q), black_box(&qd), lwa))
    });
    g.bench_function("classical_acceleration_tool/generated", |b| {
        b.iter(|| puma560::classical_acceleration_tool(black_box(&q), black_box(&qd), &qdd, lwa))
    });
    g.bench_function("operational_inertia_tool/generated", |b| {
        b.iter(|| puma560::operational_inertia_tool(black_box(&q), lwa))
    });
    g.bench_function("centroidal_map/generated", |b| {
        b.iter(|| puma560::centroidal_map(black_box(&q)))
    });
    g.bench_function("centroidal_bias/generated", |b| {
        b.iter(|| puma560::centroidal_bias(black_box(&q), black_box(&qd)))
    });
    // One sample of the operational-space controller on the generated Puma (its tool along
    // a line): the frame functions, M, M⁻¹, the bias and the 3 × 3 task inertia.
    let path =
        [0.4, 0.1, 0.5].map(|x| symdyn_runtime::Quintic { start: x, end: x + 0.1, duration: 0.5 });
    let none = (1.0, symdyn_runtime::Friction::NONE);
    let mut osc =
        symdyn_runtime::OperationalSpace::new(0, path, q, [none; 6], [0.0; 6], [f64::INFINITY; 6]);
    g.bench_function("operational_space_control/generated", |b| {
        b.iter(|| osc.control(&symdyn_experiments::Puma, 0.2, black_box(&q)))
    });
    // L states: the Puma's state shifted per lane (structure of arrays).
    fn lanes<const L: usize>(x: &[f64; 6]) -> [[f64; L]; 6] {
        core::array::from_fn(|j| core::array::from_fn(|k| x[j] + 0.01 * k as f64))
    }
    let (q4, qd4, qdd4) = (lanes::<4>(&q), lanes::<4>(&qd), lanes::<4>(&qdd));
    g.bench_function("torque_lanes4/generated", |b| {
        b.iter(|| puma560::torque_lanes(black_box(&q4), black_box(&qd4), black_box(&qdd4)))
    });
    g.bench_function("gravity_lanes4/generated", |b| {
        b.iter(|| puma560::gravity_lanes(black_box(&q4)))
    });
    let (q8, qd8, qdd8) = (lanes::<8>(&q), lanes::<8>(&qd), lanes::<8>(&qdd));
    g.bench_function("torque_lanes8/generated", |b| {
        b.iter(|| puma560::torque_lanes(black_box(&q8), black_box(&qd8), black_box(&qdd8)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
