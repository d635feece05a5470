//! A counting global allocator: the generated functions and the runtime trait calls
//! allocate nothing. Counts are per thread, so the test harness's own allocations on other
//! threads do not enter.
#![allow(unsafe_code)] // a global allocator is an unsafe trait

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

mod common;

use symdyn_macros::Dynamics;
use symdyn_runtime::{
    Derivatives as _, Dynamics as _, Kinematics as _, Parameterised as _, WithParameters,
};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: defers to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

#[derive(Dynamics)]
#[dynamics(model = "robots/arm7.urdf", tip = "tool0")]
struct Arm7;

struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

#[test]
fn generated_code_and_runtime_calls_never_allocate() {
    // The counter works: a Vec allocates.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > before);
    drop(v);

    let q = std::hint::black_box([0.1, -0.4, 0.9, 0.3, -1.2, 2.0]);
    let qd = std::hint::black_box([0.5; 6]);
    let before = allocations();
    let mut sink = 0.0;
    for _ in 0..100 {
        sink += puma560::torque(&q, &qd, &qd)[0];
        sink += puma560::gravity(&q)[1];
        sink += puma560::inertia(&q)[2][2];
        sink += puma560::coriolis(&q, &qd)[3];
        sink += puma560::jacobian0(&q)[4][4];
        sink += puma560::fkine(&q)[0][3];
        sink += Puma.torque(&q, &qd, &qd)[0] + Puma.inverse_dynamics(&q, &qd, &qd)[1];
        sink += Puma.kinetic_energy(&q, &qd) + Puma.inertia_times(&q, &qd)[0];
        let q7 = [0.2; 7];
        sink += Arm7::torque(&q7, &q7, &q7)[6] + Arm7::fkine(&q7)[2][3];
        sink += Arm7.gravity(&q7)[1] + Arm7.jacobian0(&q7)[0][0];
        sink += <Arm7 as symdyn_runtime::Dynamics<7>>::gravity(&Arm7, &q7)[1];
        // The parameterised side: the regressor, torque_with, and WithParameters.
        sink += puma560::regressor(&q, &qd, &qd)[1][2];
        sink += puma560::torque_with(&puma560::BASE_VALUES, &q, &qd, &qd)[0];
        sink += Puma.regressor(&q, &qd, &qd)[0][0] + Arm7.regressor(&q7, &q7, &q7)[6][0];
        let identified = WithParameters::new(Puma, puma560::BASE_VALUES);
        sink += identified.torque(&q, &qd, &qd)[0] + identified.gravity(&q)[1];
        sink += identified.inertia(&q)[2][2] + identified.coriolis(&q, &qd)[3];
        sink += identified.friction_torque(&q, &qd)[0] + identified.kinetic_energy(&q, &qd);
        // The derivative family: generated, WithParameters' exact one, finite differences.
        sink += Puma.forward_derivatives(&q, &qd, &qd).dq[0][0] + Puma.bias(&q, &qd)[0];
        sink += identified.torque_derivatives(&q, &qd, &qd).dqd[1][1];
        sink += identified.coriolis_matrix(&q, &qd)[0][1];
        sink += identified.forward_derivatives(&q, &qd, &qd).inverse_inertia[2][2];
        let approx = symdyn_runtime::FiniteDifferences::new(Puma);
        sink += approx.torque_derivatives(&q, &qd, &qd).dq[0][0];
        sink += approx.forward_derivatives(&q, &qd, &qd).dqd[3][3];
    }
    std::hint::black_box(sink);
    assert_eq!(allocations(), before, "a generated function or runtime call allocated");
}

#[test]
fn the_runtime_models_never_allocate() {
    use symdyn_runtime::{Arm, Axis, DigitalVelocityLoop, Friction, Quintic, VelocityLoop};
    let drive = common::j1_drive();
    let before = allocations();
    let mut axis = Axis::new(5e-4, drive);
    let mut dvl = DigitalVelocityLoop::new(0.02, 0.02, 0.85);
    let q = Quintic { start: 0.0, end: 0.5, duration: 0.5 };
    let mut arm: Arm<6, Puma> = Arm::new(Puma, [0.1; 6], [(1.0, Friction::NONE); 6]);
    let identified = WithParameters::new(Puma, puma560::BASE_VALUES);
    let mut arm_identified = Arm::new(identified, [0.1; 6], [(1.0, Friction::NONE); 6]);
    let mut sink = 0.0;
    for k in 0..1000 {
        let i = VelocityLoop::PUMA.current_demand(&axis, 1.0) + dvl.update(axis.theta, 1.0);
        axis.step(1e-4, drive.current(i, axis.omega), 0.0);
        sink += q.at(k as f64 * 1e-3).0;
        arm.step(1e-4, &[0.0; 6]);
        arm_identified.step(1e-4, &[0.0; 6]);
        sink += arm_identified.state.qd[1];
        sink += symdyn_runtime::dvl_poles(0.4)[0].re;
        let mut mode = symdyn_runtime::TwoInertia::JOINT1;
        mode.step(1e-5, 0.1);
        sink += mode.state[1];
        let mut pl = symdyn_runtime::PositionLoop::new(16, true);
        sink += pl.step(1e-5, &axis, &mut |n| n as f64);
    }
    std::hint::black_box(sink);
    assert_eq!(allocations(), before, "a runtime model allocated");
}

#[test]
fn the_visual_loop_models_never_allocate() {
    use symdyn_runtime::{
        Axis, AxisLinear, AxisMode, Camera, Complex, ComputedTorque, DelayAxis,
        DigitalVelocityLoop, DriveAxis, Feedforward, FeedforwardLoop, FilterKind, Friction, Hybrid,
        LinearAxis, ModeLoop, MultiRate, PanTilt, PositionLoop, Quintic, SingleRate, Tracker,
        UnimateAxis,
    };
    let drive = common::j1_drive();
    let axis = Axis::new(5e-4, drive);
    let camera = Camera::BOOK;
    let before = allocations();
    let mut sink = 0.0;
    // Designs.
    let poles = [Complex { re: 0.6, im: 0.4 }, Complex { re: 0.6, im: -0.4 }];
    let d = symdyn_runtime::place(&[1.0, -1.0, 0.0, 0.0], &[708.0], 1, &poles).unwrap();
    sink += symdyn_runtime::gain_for_damping(&[1.0, -1.0, 0.0], &[708.0], 0.7).unwrap();
    sink +=
        symdyn_runtime::smith_place(708.0, 1, &symdyn_runtime::SMITH_PRIMARY_POLES).unwrap().b[0];
    sink += symdyn_runtime::lqg(
        708.0,
        symdyn_runtime::LoopType::Type2,
        &symdyn_runtime::LqgWeights::TYPE2_STABLE,
    )
    .unwrap()
    .b[1];
    // Loops.
    let mut single = SingleRate::new(camera, 1e-4);
    single.compensator = d;
    sink += single.dominant_pole_hz();
    let mut multi = MultiRate::new(camera, d, DelayAxis::new(0.014), (0.02, 0.003), 1e-4);
    let mut unimate = MultiRate::new(
        camera,
        d,
        UnimateAxis::new(axis, PositionLoop::new(16, true)),
        (0.02, 0.0),
        1e-5,
    );
    let ff = Feedforward::book(Tracker::book(FilterKind::Kalman, 0.02), 708.0);
    let dvl = DigitalVelocityLoop::new(0.02, 0.02, 0.85);
    let mut ffl = FeedforwardLoop::new(camera, ff, dvl, axis);
    let mut wrist = PanTilt::new(camera, (ff, ff), [dvl, dvl], [axis, axis], -13.8);
    let p = AxisLinear { inertia: 0.2, damping: 0.2, velocity_pole: 137.0, period: 0.02 };
    let mut lin = ModeLoop::new(camera, d, LinearAxis::new(AxisMode::Velocity, &p), 0.02);
    let mut nl = ModeLoop::new(camera, d, DriveAxis::new(AxisMode::Torque, axis), 0.02);
    let mut tracker = Tracker::book(FilterKind::KalmanAcceleration, 0.02);
    for k in 0..50 {
        let xt = 0.01 * (k as f64 * 0.1).sin();
        sink += single.field(xt).unwrap_or(0.0);
        for _ in 0..200 {
            sink += multi.step(xt).unwrap_or(0.0);
        }
        for _ in 0..100 {
            sink += unimate.step(xt).unwrap_or(0.0);
        }
        sink += ffl.field(xt).demand;
        sink += wrist.field((xt, xt)).map_or(0.0, |c| c.0);
        sink += lin.field(xt).unwrap_or(0.0) + nl.field(xt).unwrap_or(0.0);
        sink += tracker.update(xt).velocity;
    }
    // The hybrid block on the arm.
    let traj = [Quintic { start: 0.0, end: 0.0, duration: 0.5 }; 6];
    let ct = ComputedTorque::new(traj, [(1.0, Friction::NONE); 6], [0.0; 6], [100.0; 6]);
    let mut hybrid = Hybrid::new(ct, 0, (camera, 0.6, 0.01), (0.01, 1e-4));
    let arm: symdyn_runtime::Arm<6, Puma> =
        symdyn_runtime::Arm::new(Puma, [0.0; 6], [(1.0, Friction::NONE); 6]);
    let mut tau = [0.0; 6];
    for k in 0..50 {
        symdyn_runtime::Block::update(&mut hybrid, k as f64 * 0.002, &arm, &mut tau);
        sink += tau[0];
    }
    // A joint out of range (the field is public) must not panic either.
    hybrid.joint = 17;
    for k in 0..50 {
        symdyn_runtime::Block::update(&mut hybrid, k as f64 * 0.002, &arm, &mut tau);
        sink += tau[0];
    }
    std::hint::black_box(sink);
    assert_eq!(allocations(), before, "a visual-loop model allocated");
}
