//! A counting global allocator: the generated functions and the runtime trait calls
//! allocate nothing. Counts are per thread, so the test harness's own allocations on other
//! threads do not enter.
#![allow(unsafe_code)] // a global allocator is an unsafe trait

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

mod common;

use symdyn_macros::Dynamics;
use symdyn_runtime::Dynamics as _;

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
#[dynamics(model = "robots/arm7.urdf")]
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
        sink += Puma::torque(&q, &qd, &qd)[0] + Puma::inverse_dynamics(&q, &qd, &qd)[1];
        sink += Puma::kinetic_energy(&q, &qd) + Puma::inertia_times(&q, &qd)[0];
        let q7 = [0.2; 7];
        sink += Arm7::torque(&q7, &q7, &q7)[6] + Arm7::fkine(&q7)[2][3];
        sink += <Arm7 as symdyn_runtime::Dynamics<7>>::gravity(&q7)[1];
        sink += <Arm7 as symdyn_runtime::Dynamics<7>>::jacobian0(&q7)[0][0];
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
    let mut arm: Arm<6, Puma> = Arm::new([0.1; 6], [(1.0, Friction::NONE); 6]);
    let mut sink = 0.0;
    for k in 0..1000 {
        let i = VelocityLoop::PUMA.current_demand(&axis, 1.0) + dvl.update(axis.theta, 1.0);
        axis.step(1e-4, drive.current(i, axis.omega), 0.0);
        sink += q.at(k as f64 * 1e-3).0;
        arm.step(1e-4, &[0.0; 6]);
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
