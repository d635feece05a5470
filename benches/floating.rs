//! HyQ on a floating base (`robots/external/hyq.urdf`, `floating = true`): the emitted
//! functions through the derive (the emitter `symdyn build --floating` uses) against the
//! numeric reference engine, at one fixed state. The derive's `fma` is `a * b + c` and never
//! fuses, so a crate written by `symdyn build` and built with `-C target-cpu=native` runs
//! these 1.5–1.9× faster (2026-12-21, native: the derive's `torque` 391 ns, `inertia` 345,
//! `forward_dynamics` 1080; the crate's 210, 183 and 657).
//!
//! The peers (Pinocchio's C++, adam's CasADi C) are timed by hand: `checks/external/README.md`.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_compiler::{ChainSelection, NumericEngine, load};
use symdyn_macros::Dynamics;

#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/external/hyq.urdf", floating = true, allow_nonphysical = true)]
struct Hyq;

fn bench(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robots/external/hyq.urdf");
    let selection =
        ChainSelection { floating: true, allow_nonphysical: true, ..Default::default() };
    let robot = load(&path, &selection).expect("HyQ loads");
    let engine = NumericEngine::new(&robot);
    let v: [f64; 18] = std::array::from_fn(|i| 0.3 * (i as f64).sin());
    let q = Hyq::integrate(&Hyq::neutral(), &v, 1.0);
    let qd: [f64; 18] = std::array::from_fn(|i| 0.5 * (i as f64).cos());
    let qdd: [f64; 18] = std::array::from_fn(|i| 0.7 * ((3 * i) as f64).sin());

    let mut g = c.benchmark_group("hyq_floating");
    let lwa = symdyn_runtime::ReferenceFrame::LocalWorldAligned;
    g.bench_function("jacobian_rh_foot/generated", |b| {
        b.iter(|| Hyq::jacobian_rh_foot(black_box(&q), lwa))
    });
    g.bench_function("jdot_qd_rh_foot/generated", |b| {
        b.iter(|| Hyq::jdot_qd_rh_foot(black_box(&q), black_box(&qd), lwa))
    });
    g.bench_function("centroidal_map/generated", |b| b.iter(|| Hyq::centroidal_map(black_box(&q))));
    g.bench_function("centroidal_bias/generated", |b| {
        b.iter(|| Hyq::centroidal_bias(black_box(&q), black_box(&qd)))
    });
    g.bench_function("torque/generated", |b| {
        b.iter(|| Hyq::torque(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("torque/numeric", |b| {
        b.iter(|| engine.torque(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("gravity/generated", |b| b.iter(|| Hyq::gravity(black_box(&q))));
    g.bench_function("inertia/generated", |b| b.iter(|| Hyq::inertia(black_box(&q))));
    g.bench_function("inertia/numeric", |b| b.iter(|| engine.inertia(black_box(&q))));
    g.bench_function("bias/generated", |b| b.iter(|| Hyq::bias(black_box(&q), black_box(&qd))));
    g.bench_function("forward_dynamics/generated", |b| {
        b.iter(|| Hyq::forward_dynamics(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("inverse_inertia/generated", |b| {
        b.iter(|| Hyq::inverse_inertia(black_box(&q)))
    });
    g.bench_function("torque_derivatives/generated", |b| {
        b.iter(|| Hyq::torque_derivatives(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("forward_derivatives/generated", |b| {
        b.iter(|| Hyq::forward_derivatives(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.bench_function("coriolis_matrix/generated", |b| {
        b.iter(|| Hyq::coriolis_matrix(black_box(&q), black_box(&qd)))
    });
    g.bench_function("floating_torque/generated", |b| {
        b.iter(|| Hyq::floating_torque(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
