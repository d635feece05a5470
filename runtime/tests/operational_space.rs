//! The operational-space controller on a model small enough to solve by hand: four
//! prismatic joints carrying a point, `x = q₀ + q₃`, `y = q₁`, `z = q₂`, with constant
//! `M = diag(m)` and gravity on the third. Its task inertia is `Λ⁻¹ = J M⁻¹ Jᵀ =
//! diag(1/m₀ + 1/m₃, 1/m₁, 1/m₂)` and its null space the motion `(1/m₀, 0, 0, −1/m₃)`
//! ratio of `q₀` against `q₃`.

use symdyn_runtime::{
    Arm, Dynamics, Frames, Friction, OperationalSpace, Quintic, ReferenceFrame, run,
};

const MASS: [f64; 4] = [2.0, 3.0, 5.0, 7.0];
const WEIGHT: f64 = 5.0 * 9.81;

/// The point on four prismatic joints, its `z` scaled by `z` in the frame: 0 makes the
/// task singular (the origin cannot move in three directions), 1e-6 nearly so.
struct Point {
    z: f64,
}

impl Dynamics<4> for Point {
    fn torque(&self, _: &[f64; 4], _: &[f64; 4], qdd: &[f64; 4]) -> [f64; 4] {
        let mut t: [f64; 4] = core::array::from_fn(|i| MASS[i] * qdd[i]);
        t[2] += WEIGHT;
        t
    }
    fn inertia(&self, _: &[f64; 4]) -> [[f64; 4]; 4] {
        core::array::from_fn(|i| core::array::from_fn(|j| if i == j { MASS[i] } else { 0.0 }))
    }
}

impl Frames<4> for Point {
    fn frame_count(&self) -> usize {
        1
    }
    fn frame_name(&self, frame: usize) -> Option<&str> {
        (frame == 0).then_some("point")
    }
    fn frame_pose(&self, _: usize, q: &[f64; 4]) -> [[f64; 4]; 4] {
        let z = self.z * q[2];
        [
            [1.0, 0.0, 0.0, q[0] + q[3]],
            [0.0, 1.0, 0.0, q[1]],
            [0.0, 0.0, 1.0, z],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
    fn frame_jacobian(&self, _: usize, _: &[f64; 4], _: ReferenceFrame) -> [[f64; 4]; 6] {
        let z = self.z;
        let mut j = [[0.0; 4]; 6];
        (j[0][0], j[0][3], j[1][1], j[2][2]) = (1.0, 1.0, 1.0, z);
        j
    }
    fn frame_jdot_qd(&self, _: usize, _: &[f64; 4], _: &[f64; 4], _: ReferenceFrame) -> [f64; 6] {
        [0.0; 6]
    }
}

fn controller(target: [f64; 3], posture: [f64; 4]) -> OperationalSpace<4> {
    let path = core::array::from_fn(|k| Quintic { start: 0.0, end: target[k], duration: 0.5 });
    OperationalSpace::new(
        0,
        path,
        posture,
        [(1.0, Friction::NONE); 4],
        [0.0; 4],
        [f64::INFINITY; 4],
    )
}

#[test]
fn the_frame_accelerates_as_the_task_law_demands_whatever_the_posture() {
    let model = Point { z: 1.0 };
    let (q, v) = ([0.1, -0.2, 0.3, 0.05], [0.4, -0.1, 0.2, -0.3]);
    let t = 0.2;
    for posture in [[0.0; 4], [1.0, -2.0, 0.5, 3.0]] {
        let mut c = controller([0.3, 0.2, -0.1], posture);
        c.lambda = 0.0; // the estimate is the last difference: exactly v
        let before: [f64; 4] = core::array::from_fn(|i| q[i] - v[i] * c.period);
        c.control(&model, t - c.period, &before);
        let tau = c.control(&model, t, &q);
        let v_hat = c.velocity();
        // By hand: q̈ = M⁻¹ (τ − G), ẍ = J q̈.
        let qdd: [f64; 4] =
            core::array::from_fn(|i| (tau[i] - if i == 2 { WEIGHT } else { 0.0 }) / MASS[i]);
        let xdd = [qdd[0] + qdd[3], qdd[1], qdd[2]];
        let x = [q[0] + q[3], q[1], q[2]];
        let xd = [v_hat[0] + v_hat[3], v_hat[1], v_hat[2]];
        let (pd, vd, ad) = c.demand(t);
        for k in 0..3 {
            let want = ad[k] + c.kp * (pd[k] - x[k]) + c.kd * (vd[k] - xd[k]);
            assert!(
                (xdd[k] - want).abs() < 1e-9 * want.abs().max(1.0),
                "{k}: {} vs {want}",
                xdd[k]
            );
        }
    }
}

#[test]
fn the_move_ends_on_target_with_the_posture_held_in_the_null_space() {
    let model = Point { z: 1.0 };
    let (target, posture) = ([0.3, 0.2, -0.1], [0.5, 0.0, 0.0, -0.2]);
    let mut c = controller(target, posture);
    let mut arm = Arm::new(&model, [0.0; 4], [(1.0, Friction::NONE); 4]);
    let mut tau = [0.0; 4];
    let report = run(&mut arm, &mut [&mut c], &mut tau, 2e-4, 3.0, &mut |_, _, _| {});
    assert!(!report.fault);
    let q = arm.state.q;
    let x = [q[0] + q[3], q[1], q[2]];
    for k in 0..3 {
        assert!((x[k] - target[k]).abs() < 1e-6, "axis {k}: {} vs {}", x[k], target[k]);
    }
    // At rest the posture law has no part outside the task: M (q* − q) lies in the range of
    // Jᵀ, so m₀ (q₀* − q₀) = m₃ (q₃* − q₃).
    let (a, b) = (MASS[0] * (posture[0] - q[0]), MASS[3] * (posture[3] - q[3]));
    assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    // And that is not the trivial split (the posture moved the joints apart).
    assert!((q[0] - q[3]).abs() > 0.1, "{q:?}");
}

#[test]
fn the_task_inertia_is_the_hand_solved_one() {
    let c = controller([0.3, 0.2, -0.1], [0.0; 4]);
    let lambda = c.task_inertia(&Point { z: 1.0 }, &[0.1, 0.2, 0.3, 0.4]).unwrap();
    let want = [1.0 / (1.0 / MASS[0] + 1.0 / MASS[3]), MASS[1], MASS[2]];
    for (r, row) in lambda.iter().enumerate() {
        for (k, x) in row.iter().enumerate() {
            let w = if r == k { want[r] } else { 0.0 };
            assert!((x - w).abs() < 1e-12, "Λ[{r}][{k}] = {x}, want {w}");
        }
    }
}

#[test]
fn a_singular_task_falls_back_to_the_posture_law_and_nothing_is_nan() {
    // Exactly singular, and nearly (the z row 1e-6: J M⁻¹ Jᵀ's determinant 1e-12 of its
    // scale, where Λ would be 10¹² times the others).
    for z in [0.0, 1e-6] {
        let model = Point { z };
        let mut c = controller([0.3, 0.2, -0.1], [0.1; 4]);
        assert_eq!(c.task_inertia(&model, &[0.0; 4]), None, "z {z}");
        c.lambda = 0.0;
        let q = [0.0, 0.0, 0.0, 0.0];
        c.control(&model, 0.0, &q);
        let tau = c.control(&model, 0.1, &q);
        // The posture law M Kp₀ (q* − q) and gravity, nothing of the task.
        for i in 0..4 {
            let want = MASS[i] * c.null_kp * 0.1 + if i == 2 { WEIGHT } else { 0.0 };
            assert!((tau[i] - want).abs() < 1e-12, "z {z}, {i}: {} vs {want}", tau[i]);
        }
    }
    let model = Point { z: 0.0 };
    let mut c = controller([0.3, 0.2, -0.1], [0.1; 4]);
    // A state that is not finite gives no panic.
    let bad = c.control(&model, 0.2, &[f64::NAN; 4]);
    assert_eq!(bad.len(), 4);
}
