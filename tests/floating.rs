//! Floating bases through the emitted code: `#[derive(Dynamics)]` with `floating = true`
//! (the emitter `symdyn build --floating` uses) against the numeric reference engine, the
//! runtime's traits of different `q` and `qd` lengths, and momentum through `Arm`.

mod common;

use common::close;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, NumericEngine, Robot, load};
use symdyn_macros::Dynamics;
use symdyn_runtime::{Arm, Derivatives, Dynamics as _, FiniteDifferences, Friction};

/// The three-fingered hand on a free-flyer (its thumb a −0.8 follower on another branch).
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/hand3.urdf", floating = true)]
struct FloatingHand;

/// HyQ (example-robot-data's URDF), floating: 12 joints on four legs.
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "robots/external/hyq.urdf", floating = true, allow_nonphysical = true)]
struct Hyq;

fn robot(file: &str) -> Robot {
    let selection =
        ChainSelection { floating: true, allow_nonphysical: true, ..Default::default() };
    load(&common::root().join("robots").join(file), &selection).unwrap()
}

/// A state: the base anywhere with any orientation (a unit quaternion), the joints within
/// ±π (within their limits where they have them), rates and accelerations moderate.
fn state<const N: usize, const NQ: usize>(
    robot: &Robot,
    rng: &mut ChaCha8Rng,
) -> ([f64; NQ], [f64; N], [f64; N]) {
    let mut q = [0.0; NQ];
    for x in &mut q[..7] {
        *x = rng.random_range(-1.0..1.0);
    }
    let norm = q[3..7].iter().map(|x| x * x).sum::<f64>().sqrt();
    for x in &mut q[3..7] {
        *x /= norm;
    }
    for (x, j) in q[7..].iter_mut().zip(robot.independent()) {
        let (lo, hi) = j.range();
        *x = rng.random_range(lo..=hi);
    }
    let qd = std::array::from_fn(|_| rng.random_range(-2.0..2.0));
    let qdd = std::array::from_fn(|_| rng.random_range(-5.0..5.0));
    (q, qd, qdd)
}

fn check<const N: usize, const NQ: usize, D>(model: &D, file: &str, count: usize)
where
    D: symdyn_runtime::Derivatives<N, NQ> + Copy,
{
    let robot = robot(file);
    assert_eq!((robot.nv(), robot.nq()), (N, NQ));
    let engine = NumericEngine::new(&robot);
    let differences = FiniteDifferences::new(*model);
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let row_major = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
    let flat = |m: &[[f64; N]]| m.iter().flatten().copied().collect::<Vec<_>>();
    for k in 0..count {
        let (q, qd, qdd) = state::<N, NQ>(&robot, &mut rng);
        let e = engine.evaluate(&q, &qd, &qdd).unwrap();
        close(&format!("{file} torque"), &model.torque(&q, &qd, &qdd), e.torque.as_slice(), 1e-11);
        close(&format!("{file} gravity"), &model.gravity(&q), e.gravity.as_slice(), 1e-11);
        close(&format!("{file} coriolis"), &model.coriolis(&q, &qd), e.coriolis.as_slice(), 1e-11);
        close(&format!("{file} inertia"), &flat(&model.inertia(&q)), &row_major(&e.inertia), 1e-11);
        let tau = model.torque(&q, &qd, &qdd);
        close(
            &format!("{file} forward_dynamics"),
            &model.forward_dynamics(&q, &qd, &tau),
            &qdd,
            1e-8,
        );
        if k % 50 == 0 {
            // The derivatives in the tangent space against central differences along
            // `integrate` (the runtime's, on the derived torque).
            let (exact, approx) = (
                model.torque_derivatives(&q, &qd, &qdd),
                differences.torque_derivatives(&q, &qd, &qdd),
            );
            close(&format!("{file} ∂τ/∂q"), &flat(&exact.dq), &flat(&approx.dq), 1e-6);
            close(&format!("{file} ∂τ/∂qd"), &flat(&exact.dqd), &flat(&approx.dqd), 1e-6);
            // HyQ's is composed (past the unrolled size): ∂τ and M⁻¹ in one program, then
            // the products by loops.
            let (f, f_fd) = (
                model.forward_derivatives(&q, &qd, &tau),
                differences.forward_derivatives(&q, &qd, &tau),
            );
            close(&format!("{file} ∂qdd/∂q"), &flat(&f.dq), &flat(&f_fd.dq), 1e-6);
            close(&format!("{file} ∂qdd/∂qd"), &flat(&f.dqd), &flat(&f_fd.dqd), 1e-6);
            let minv = flat(&model.inverse_inertia(&q));
            close(&format!("{file} ∂qdd/∂tau"), &flat(&f.inverse_inertia), &minv, 1e-12);
            // Pinocchio's Coriolis matrix: the numeric engine's (world frame, J̇ by
            // differences), `C qd` the Coriolis torque, and `Ṁ − 2C` skew-symmetric with
            // `Ṁ` central differences of `inertia` along the motion.
            let c = model.coriolis_matrix(&q, &qd);
            let family = engine.family(&q, &qd, &qdd, None).unwrap();
            close(&format!("{file} C"), &flat(&c), &row_major(&family.coriolis_matrix), 1e-6);
            let cv: Vec<f64> =
                c.iter().map(|row| row.iter().zip(&qd).map(|(a, b)| a * b).sum()).collect();
            close(&format!("{file} C qd"), &cv, &model.coriolis(&q, &qd), 1e-12);
            let h = 1e-6;
            let (ahead, behind) = (
                model.inertia(&model.integrate(&q, &qd, h)),
                model.inertia(&model.integrate(&q, &qd, -h)),
            );
            let mut worst = 0.0f64;
            for i in 0..N {
                for j in 0..N {
                    let dm = |i: usize, j: usize| (ahead[i][j] - behind[i][j]) / (2.0 * h);
                    let s = |i: usize, j: usize| dm(i, j) - 2.0 * c[i][j];
                    worst = worst.max((s(i, j) + s(j, i)).abs());
                }
            }
            assert!(worst < 1e-6, "{file}: Ṁ − 2C is not skew-symmetric: {worst:e}");
        }
    }
}

#[test]
fn the_derived_floating_models_are_the_numeric_engine() {
    check::<12, 13, _>(&FloatingHand, "hand3.urdf", 2000);
    check::<18, 19, _>(&Hyq, "external/hyq.urdf", 2000);
}

/// The interpreted model of the grouped DAGs (the customised Newton–Euler, through the
/// floating base's base parameters) runs the derived type's nodes: the same bits (the
/// derive never fuses).
fn same_bits_as_interpreted<const N: usize, const NQ: usize, D: Derivatives<N, NQ>>(
    model: &D,
    file: &str,
) {
    let robot = robot(file);
    let interpreted =
        symdyn_compiler::Interpreted::<N, NQ>::with_dags(&robot, symdyn_compiler::Dags::Grouped)
            .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    let flat = |m: &[[f64; N]]| m.iter().flatten().copied().collect::<Vec<_>>();
    for _ in 0..200 {
        let (q, qd, qdd) = state::<N, NQ>(&robot, &mut rng);
        assert_eq!(
            bits(&model.torque(&q, &qd, &qdd)),
            bits(&interpreted.torque(&q, &qd, &qdd)),
            "{file} torque"
        );
        assert_eq!(
            bits(&flat(&model.inertia(&q))),
            bits(&flat(&interpreted.inertia(&q))),
            "{file} inertia"
        );
        let tau = model.torque(&q, &qd, &qdd);
        assert_eq!(
            bits(&model.forward_dynamics(&q, &qd, &tau)),
            bits(&interpreted.forward_dynamics(&q, &qd, &tau)),
            "{file} forward_dynamics"
        );
        let (a, b) = (
            model.torque_derivatives(&q, &qd, &qdd),
            interpreted.torque_derivatives(&q, &qd, &qdd),
        );
        assert_eq!(bits(&flat(&a.dq)), bits(&flat(&b.dq)), "{file} ∂τ/∂q");
        assert_eq!(bits(&flat(&a.dqd)), bits(&flat(&b.dqd)), "{file} ∂τ/∂qd");
        let (c, d) = (model.coriolis_matrix(&q, &qd), interpreted.coriolis_matrix(&q, &qd));
        assert_eq!(bits(&flat(&c)), bits(&flat(&d)), "{file} coriolis_matrix");
        // HyQ's is composed (crate, derive and interpreted model alike), the hand's unrolled.
        let (f, g) = (
            model.forward_derivatives(&q, &qd, &tau),
            interpreted.forward_derivatives(&q, &qd, &tau),
        );
        assert_eq!(bits(&flat(&f.dq)), bits(&flat(&g.dq)), "{file} ∂qdd/∂q");
        assert_eq!(bits(&flat(&f.dqd)), bits(&flat(&g.dqd)), "{file} ∂qdd/∂qd");
    }
}

/// `impl_dynamics!(T, krate)` over a module shaped as a floating crate (its free
/// functions are the derived HyQ's): the traits forward every function.
mod hyq_crate {
    use super::Hyq;
    pub const DOF: usize = 18;
    pub const NQ: usize = 19;
    pub const BASE_COUNT: usize = Hyq::BASE_COUNT;
    pub const BASE_VALUES: [f64; BASE_COUNT] = Hyq::BASE_VALUES;
    pub const BASE_IS_FRICTION: [bool; BASE_COUNT] = Hyq::BASE_IS_FRICTION;
    pub fn torque_with(
        p: &[f64; BASE_COUNT],
        q: &[f64; NQ],
        qd: &[f64; DOF],
        qdd: &[f64; DOF],
    ) -> [f64; DOF] {
        Hyq::torque_with(p, q, qd, qdd)
    }
    pub fn torque_with_derivatives(
        p: &[f64; BASE_COUNT],
        q: &[f64; NQ],
        qd: &[f64; DOF],
        qdd: &[f64; DOF],
    ) -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF]) {
        Hyq::torque_with_derivatives(p, q, qd, qdd)
    }
    pub fn regressor(q: &[f64; NQ], qd: &[f64; DOF], qdd: &[f64; DOF]) -> [[f64; BASE_COUNT]; DOF] {
        Hyq::regressor(q, qd, qdd)
    }
    pub fn torque(q: &[f64; NQ], qd: &[f64; DOF], qdd: &[f64; DOF]) -> [f64; DOF] {
        Hyq::torque(q, qd, qdd)
    }
    pub fn inertia(q: &[f64; NQ]) -> [[f64; DOF]; DOF] {
        Hyq::inertia(q)
    }
    pub fn gravity(q: &[f64; NQ]) -> [f64; DOF] {
        Hyq::gravity(q)
    }
    pub fn coriolis(q: &[f64; NQ], qd: &[f64; DOF]) -> [f64; DOF] {
        Hyq::coriolis(q, qd)
    }
    pub fn bias(q: &[f64; NQ], qd: &[f64; DOF]) -> [f64; DOF] {
        Hyq::bias(q, qd)
    }
    pub fn forward_dynamics(q: &[f64; NQ], qd: &[f64; DOF], tau: &[f64; DOF]) -> [f64; DOF] {
        Hyq::forward_dynamics(q, qd, tau)
    }
    pub fn inverse_inertia(q: &[f64; NQ]) -> [[f64; DOF]; DOF] {
        Hyq::inverse_inertia(q)
    }
    pub fn jacobian0(q: &[f64; NQ]) -> [[f64; DOF]; 6] {
        Hyq::jacobian0(q)
    }
    pub fn fkine(q: &[f64; NQ]) -> [[f64; 4]; 4] {
        Hyq::fkine(q)
    }
    pub use symdyn_runtime::ReferenceFrame;
    pub const FRAMES: [&str; Hyq::FRAMES.len()] = Hyq::FRAMES;
    pub fn frame_pose(frame: usize, q: &[f64; NQ]) -> [[f64; 4]; 4] {
        Hyq::frame_pose(frame, q)
    }
    pub fn frame_jacobian(frame: usize, q: &[f64; NQ], r: ReferenceFrame) -> [[f64; DOF]; 6] {
        Hyq::frame_jacobian(frame, q, r)
    }
    pub fn frame_jdot_qd(
        frame: usize,
        q: &[f64; NQ],
        qd: &[f64; DOF],
        r: ReferenceFrame,
    ) -> [f64; 6] {
        Hyq::frame_jdot_qd(frame, q, qd, r)
    }
    pub fn torque_derivatives(
        q: &[f64; NQ],
        qd: &[f64; DOF],
        qdd: &[f64; DOF],
    ) -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF]) {
        Hyq::torque_derivatives(q, qd, qdd)
    }
    pub fn coriolis_matrix(q: &[f64; NQ], qd: &[f64; DOF]) -> [[f64; DOF]; DOF] {
        Hyq::coriolis_matrix(q, qd)
    }
    #[allow(clippy::type_complexity)]
    pub fn forward_derivatives(
        q: &[f64; NQ],
        qd: &[f64; DOF],
        tau: &[f64; DOF],
    ) -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF], [[f64; DOF]; DOF]) {
        Hyq::forward_derivatives(q, qd, tau)
    }
}

struct HyqModel;
symdyn_runtime::impl_dynamics!(HyqModel, hyq_crate);

#[test]
fn impl_dynamics_takes_a_floating_crate() {
    use symdyn_runtime::Kinematics;
    let robot = robot("external/hyq.urdf");
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (q, qd, qdd) = state::<18, 19>(&robot, &mut rng);
    assert_eq!(HyqModel.torque(&q, &qd, &qdd), Hyq.torque(&q, &qd, &qdd));
    assert_eq!(HyqModel.bias(&q, &qd), Hyq.bias(&q, &qd));
    assert_eq!(HyqModel.fkine(&q), Hyq.fkine(&q));
    assert_eq!(HyqModel.forward_derivatives(&q, &qd, &qdd), Hyq.forward_derivatives(&q, &qd, &qdd));
    assert_eq!(HyqModel.integrate(&q, &qd, 0.1), Hyq::integrate(&q, &qd, 0.1));
    use symdyn_runtime::Parameterised;
    let p = Hyq::BASE_VALUES;
    assert_eq!(HyqModel.torque_with(&p, &q, &qd, &qdd), Hyq::torque_with(&p, &q, &qd, &qdd));
    assert_eq!(HyqModel.regressor(&q, &qd, &qdd), Hyq::regressor(&q, &qd, &qdd));
}

#[test]
fn the_interpreted_floating_models_are_the_derived_ones_bit_for_bit() {
    same_bits_as_interpreted::<12, 13, _>(&FloatingHand, "hand3.urdf");
    same_bits_as_interpreted::<18, 19, _>(&Hyq, "external/hyq.urdf");
}

#[test]
fn the_derived_floating_torque_is_the_numeric_engines() {
    let robot = robot("external/hyq.urdf");
    let engine = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..500 {
        let (q, qd, qdd) = state::<18, 19>(&robot, &mut rng);
        let want = engine.floating_torque(&q, &qd, &qdd).unwrap().unwrap();
        close("hyq floating_torque", &Hyq::floating_torque(&q, &qd, &qdd), want.as_slice(), 1e-10);
    }
    assert_eq!(Hyq::JOINT_NAMES[0], "root_joint");
    assert_eq!((Hyq::NQ, Hyq::NV, Hyq::DOF, Hyq::FLOATING), (19, 18, 18, true));
}

/// The world-frame linear momentum and the angular momentum about the centre of mass, from
/// the base's rows of `M v` (the base's momentum in its own frame, about its origin), and
/// the total mass.
fn momentum<const N: usize, const NQ: usize, D: symdyn_runtime::Dynamics<N, NQ>>(
    model: &D,
    q: &[f64; NQ],
    v: &[f64; N],
) -> ([f64; 3], [f64; 3], f64) {
    let m = model.inertia(q);
    let h = model.inertia_times(q, v);
    let mass = m[0][0];
    // The base-frame centre of mass from the coupling block, M[0..3][3..6] = −m [c]×.
    let c = [m[1][5] / mass, m[2][3] / mass, m[0][4] / mass];
    let r = rotation(q);
    let rot =
        |x: [f64; 3]| -> [f64; 3] { std::array::from_fn(|i| (0..3).map(|j| r[i][j] * x[j]).sum()) };
    let (p, l) = (rot([h[0], h[1], h[2]]), rot([h[3], h[4], h[5]]));
    // About the world origin, then about the centre of mass.
    let origin = [q[0], q[1], q[2]];
    let com: [f64; 3] = {
        let rc = rot(c);
        std::array::from_fn(|i| origin[i] + rc[i])
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    };
    let lo: [f64; 3] = {
        let op = cross(origin, p);
        std::array::from_fn(|i| l[i] + op[i])
    };
    let cp = cross(com, p);
    (p, std::array::from_fn(|i| lo[i] - cp[i]), mass)
}

fn rotation(q: &[f64]) -> [[f64; 3]; 3] {
    let n = (q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]).sqrt();
    let (x, y, z, w) = (q[3] / n, q[4] / n, q[5] / n, q[6] / n);
    [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ]
}

/// HyQ thrown tumbling, its legs driven by joint torques alone for 2 s through `Arm` (RK4
/// on the configuration space): gravity changes the linear momentum by `m g t` exactly and
/// leaves the angular momentum about the centre of mass alone; both hold to 1e-9.
#[test]
fn a_free_floating_hyq_keeps_its_momentum_through_the_arm() {
    let q0 = {
        let mut q = Hyq.neutral();
        q[7..].copy_from_slice(&[0.1, 0.6, -1.2, -0.1, 0.6, -1.2, 0.1, -0.6, 1.2, -0.1, -0.6, 1.2]);
        q
    };
    // Whatever friction is passed for the base's six coordinates, they get no motor.
    let mut arm = Arm::new(Hyq, q0, [(1.0, Friction::viscous(5.0)); 18]);
    assert!(arm.motors[..6].iter().all(|m| *m == Friction::NONE), "the base has no motor");
    assert!((0..6).all(|i| arm.gear[i][i] == 0.0) && arm.motors[6] == Friction::viscous(5.0));
    // The joints' motors then frictionless, so that the momentum is the rigid body's alone.
    arm.motors = [Friction::NONE; 18];
    arm.stuck = [false; 18];
    arm.state.qd = [
        0.5, -0.3, 1.0, 0.8, -0.4, 0.6, 1.0, -1.0, 0.5, -0.5, 1.0, -1.0, 0.3, 0.2, -0.4, 0.1, 0.5,
        -0.2,
    ];
    drive_and_keep_momentum(&mut arm, &robot("external/hyq.urdf"), &q0, 2.5e-4, &[2.0; 18]);
}

/// Drives `arm`'s joints (not its base) with smooth torques (`amplitude` each) for 2 s at
/// `dt` and checks that the linear momentum grows as `m g t` and the angular momentum about
/// the centre of mass stays, to 1e-9 of their sizes (RK4's error falls as dt⁴ here: at 1e-3, 1e-9 of the
/// linear momentum and 4e-8 of the angular on HyQ), and that the joints moved.
fn drive_and_keep_momentum<const N: usize, const NQ: usize, D>(
    arm: &mut Arm<N, D, NQ>,
    robot: &Robot,
    q0: &[f64; NQ],
    dt: f64,
    amplitude: &[f64; N],
) where
    D: symdyn_runtime::Dynamics<N, NQ>,
{
    let (p0, l0, mass) = momentum(&arm.model, &arm.state.q, &arm.state.qd);
    let g = robot.gravity;
    let (mut p_scale, mut l_scale) = (0.0_f64, 0.0_f64);
    let mut worst = (0.0_f64, 0.0_f64);
    for step in 1..=(2.0 / dt).round() as usize {
        let t = step as f64 * dt;
        let tau: [f64; N] = std::array::from_fn(|i| {
            if i < 6 { 0.0 } else { amplitude[i] * (3.0 * t + i as f64).sin() }
        });
        arm.step(dt, &tau);
        assert!(!arm.fault);
        let (p, l, _) = momentum(&arm.model, &arm.state.q, &arm.state.qd);
        let norm = |x: [f64; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        p_scale = p_scale.max(norm(p));
        l_scale = l_scale.max(norm(l));
        let dp: [f64; 3] = std::array::from_fn(|i| p[i] - p0[i] - mass * g[i] * t);
        let dl: [f64; 3] = std::array::from_fn(|i| l[i] - l0[i]);
        worst = (worst.0.max(norm(dp)), worst.1.max(norm(dl)));
    }
    // The limbs moved: the joint angles are far from where they started.
    let moved =
        arm.state.q[7..].iter().zip(&q0[7..]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(moved > 0.1, "{moved}");
    assert!(worst.0 <= 1e-9 * p_scale, "linear momentum drifted {} of {p_scale}", worst.0);
    assert!(worst.1 <= 1e-9 * l_scale, "angular momentum drifted {} of {l_scale}", worst.1);
}

/// Atlas (rbd-benchmarks, 30 joints, floating: 36 velocities), thrown tumbling under
/// gravity with its joints driven, through the interpreted model (the general DAGs run
/// by the tape; a derived Atlas would take a minute and a half to build in every test run):
/// the same momentum checks as HyQ's.
#[test]
fn a_free_floating_atlas_keeps_its_momentum_through_the_arm() {
    let robot = robot("external/rbd-benchmarks/atlas.urdf");
    let model = symdyn_compiler::Interpreted::<36, 37>::new(&robot).unwrap();
    let mut q0 = model.neutral();
    for (x, j) in q0[7..].iter_mut().zip(robot.independent()) {
        let (lo, hi) = j.range();
        *x = lo + 0.3 * (hi - lo);
    }
    let mut arm = Arm::new(model, q0, [(1.0, Friction::NONE); 36]);
    arm.stuck = [false; 36];
    // Tumbling, the limbs at rest to start with.
    arm.state.qd =
        std::array::from_fn(|i| if i < 6 { 0.3 * ((i as f64) * 1.7).sin() } else { 0.0 });
    // Its joints see effective inertias from 1e-5 kg·m² (the talus) to about 1 (the back,
    // which turns the light pelvis and legs against the heavy torso): each driven at
    // about 2 rad/s², its torque scaled by `1 / (M⁻¹)ᵢᵢ`, as HyQ's legs are by 2 N m.
    let minv = arm.model.inverse_inertia(&q0);
    let amplitude: [f64; 36] = std::array::from_fn(|i| 2.0 / minv[i][i]);
    drive_and_keep_momentum(&mut arm, &robot, &q0, 2.5e-4, &amplitude);
}

/// The Puma's table on a floating base, with its directional motor friction
/// (`tests/models/puma560_floating.yaml`).
#[derive(Debug, Clone, Copy, Dynamics)]
#[dynamics(model = "tests/models/puma560_floating.yaml", friction = true)]
struct FloatingPuma;

/// The emitted friction columns of a floating base sit on the joints' rates and rows (after
/// the base's six): `regressor · BASE_VALUES` and `torque_with(BASE_VALUES)` are the numeric
/// engine's torque plus the motors' friction, `Gᵀ τ_f(G qd)` on the joints' rows, written
/// here from the model's motor-side values (the Puma's differ by direction).
#[test]
fn a_floating_bases_friction_columns_are_the_motors_friction() {
    let robot =
        load(&common::root().join("tests/models/puma560_floating.yaml"), &Default::default())
            .unwrap();
    let engine = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let mut moving = 0;
    for _ in 0..500 {
        let (q, qd, qdd) = state::<12, 13>(&robot, &mut rng);
        let mut want: Vec<f64> = engine.torque(&q, &qd, &qdd).unwrap().as_slice().to_vec();
        // The joints' rows feel the motors' friction; the base's six none.
        let friction = common::motor_friction(&robot, &qd[6..]);
        for (w, f) in want[6..].iter_mut().zip(&friction) {
            *w += f;
        }
        moving += usize::from(friction.iter().any(|f| *f != 0.0));
        let y = FloatingPuma::regressor(&q, &qd, &qdd);
        let yp: Vec<f64> = y
            .iter()
            .map(|row| row.iter().zip(&FloatingPuma::BASE_VALUES).map(|(a, b)| a * b).sum())
            .collect();
        close("regressor · BASE_VALUES", &yp, &want, 1e-10);
        let with = FloatingPuma::torque_with(&FloatingPuma::BASE_VALUES, &q, &qd, &qdd);
        close("torque_with", &with, &want, 1e-10);
    }
    assert!(moving > 400, "the motors' friction was exercised: {moving}");
    assert_eq!((FloatingPuma::NQ, FloatingPuma::DOF), (13, 12));
}

/// The runtime's adapters give a floating base Pinocchio's Coriolis matrix, as the emitted
/// one is (from `∂τ/∂qd` and `M` by `coriolis_matrix_from`): `FiniteDifferences` from
/// differences of `coriolis`, `WithParameters` from `torque_with_derivatives` — not
/// `½ ∂(C qd)/∂qd`, which misses `½ M[:, 0..6] (v_b×)` by the size of the base's rates.
#[test]
fn the_adapters_give_a_floating_base_the_emitted_coriolis_matrix() {
    let robot = robot("external/hyq.urdf");
    let differences = FiniteDifferences::new(Hyq);
    let with = symdyn_runtime::WithParameters::new(Hyq, Hyq::BASE_VALUES);
    let flat = |m: &[[f64; 18]]| m.iter().flatten().copied().collect::<Vec<_>>();
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    for _ in 0..50 {
        let (q, qd, _) = state::<18, 19>(&robot, &mut rng);
        let c = flat(&Hyq.coriolis_matrix(&q, &qd));
        close("FiniteDifferences C", &flat(&differences.coriolis_matrix(&q, &qd)), &c, 1e-6);
        close("WithParameters C", &flat(&with.coriolis_matrix(&q, &qd)), &c, 1e-10);
    }
}
