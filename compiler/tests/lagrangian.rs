//! An independent Lagrangian (energy) formulation of the dynamics of chains and trees, written here from
//! the robot data alone (joint transforms, inertial data, armature), checked against the
//! numeric recursive Newton–Euler engine (`shared/spec/dynamics.md`, "How to know it is
//! right": "an independent Lagrangian (energy) formulation gives the same M and G").
//!
//! For every robot file in `robots/` (every `*.yaml` and `*.urdf`, found at test time):
//! - `M(q) = Σ m_i J_viᵀ J_vi + J_ωiᵀ R_i I_i R_iᵀ J_ωi + armature`, with the COM Jacobians
//!   built here by geometric cross products;
//! - `G(q) = ∂V/∂q` with `V(q) = −Σ m_i gᵀ p_ci(q)`, analytically from the COM Jacobians and
//!   by finite differences of `V`;
//! - `C(q, qd) qd = Ṁ qd − ½ ∂(qdᵀ M qd)/∂q`, by finite differences of the `M` built here;
//! - the kinetic energy `½ qdᵀ M qd` against `Σ ½ m v_c² + ½ ωᵀ I ω + ½ qdᵀ armature qd`
//!   with the body velocities taken straight from time derivatives of the body poses.
//!
//! Each robot is checked as loaded and again with a random base, tool and gravity vector.
//! All finite differences are the fourth-order five-point central stencil.

use std::ops::{Add, Mul, Sub};

use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Point3, Rotation3, Translation3, Vector3};
use symdyn_compiler::{JointKind, NumericEngine, Pose, Robot};

mod common;
use common::*;

/// Random states per robot as loaded.
const STATES: usize = 200;
/// Further random states per robot with a random base, tool and gravity.
const MOVED_STATES: usize = 50;
/// Step of the five-point finite differences (rad, m or s).
const H: f64 = 1e-3;
/// Absolute floor for comparisons of quantities that may vanish.
const FLOOR: f64 = 1e-12;

// ---------------------------------------------------------------------------------------
// Robots and random states.

// ---------------------------------------------------------------------------------------
// The Lagrangian formulation, from the joint transforms only.

/// One body at one configuration, in world coordinates.
#[derive(Debug, Clone)]
struct Body {
    mass: f64,
    /// World pose of the body frame.
    pose: Pose,
    /// COM in the world frame.
    com: Vector3<f64>,
    /// Inertia about the COM in world axes, `R I Rᵀ`.
    inertia: Matrix3<f64>,
    /// COM linear velocity Jacobian, 3×n.
    jv: Matrix3xX<f64>,
    /// Angular velocity Jacobian, 3×n.
    jw: Matrix3xX<f64>,
}

/// A joint axis in the world: (kind, direction, a point on it, its column, its factor).
type Axis = (JointKind, Vector3<f64>, Vector3<f64>, usize, f64);

/// Each body's world pose, COM and COM Jacobians: a body moves with the joints on its path
/// from the base (its parent's path and its own joint), over the model's parent array.
fn bodies(robot: &Robot, q: &[f64]) -> Vec<Body> {
    let n = robot.dof();
    // For each body, the joint axes on its path from the base: (kind, axis direction in
    // world, a point on the axis in world, column, factor); a mimic joint's motion is its
    // leader's column, scaled.
    let mut paths: Vec<Vec<Axis>> = Vec::new();
    let mut out: Vec<Body> = Vec::with_capacity(n);
    for (joint, &(qi, column, factor)) in robot.joints.iter().zip(&common::chain_state(robot, q)) {
        let (prev, mut axes) = match joint.parent {
            Some(p) => (out[p].pose, paths[p].clone()),
            None => (robot.base, Vec::new()),
        };
        // The joint frame (before the motion), in which the axis is given; a revolute
        // motion turns about the axis through this frame's origin.
        let joint_frame = prev * joint.origin;
        axes.push((
            joint.kind,
            joint_frame.rotation * joint.axis.into_inner(),
            joint_frame.translation.vector,
            column,
            factor,
        ));
        let pose = prev * joint.transform(qi);
        let r = *pose.rotation.matrix();
        let com = pose.transform_point(&Point3::from(joint.body.com)).coords;
        let mut jv = Matrix3xX::zeros(n);
        let mut jw = Matrix3xX::zeros(n);
        for (kind, z, o, j, f) in &axes {
            let (v, w) = match kind {
                JointKind::Revolute => (z.cross(&(com - o)), *z),
                JointKind::Prismatic => (*z, Vector3::zeros()),
            };
            let (cv, cw) = (jv.column(*j) + v * *f, jw.column(*j) + w * *f);
            jv.set_column(*j, &cv);
            jw.set_column(*j, &cw);
        }
        out.push(Body {
            mass: joint.body.mass,
            pose,
            com,
            inertia: r * joint.body.inertia * r.transpose(),
            jv,
            jw,
        });
        paths.push(axes);
    }
    out
}

/// The rigid-body part `Σ m Jvᵀ Jv + Jωᵀ (R I Rᵀ) Jω`.
fn rigid_mass_matrix(robot: &Robot, q: &[f64]) -> DMatrix<f64> {
    let n = robot.dof();
    let mut m = DMatrix::zeros(n, n);
    for b in bodies(robot, q) {
        let jvt = b.jv.transpose();
        let jwt = b.jw.transpose();
        m += (&jvt * &b.jv) * b.mass + jwt * b.inertia * &b.jw;
    }
    m
}

/// `M(q) = Σ m Jvᵀ Jv + Jωᵀ (R I Rᵀ) Jω + armature`.
fn mass_matrix(robot: &Robot, q: &[f64]) -> DMatrix<f64> {
    rigid_mass_matrix(robot, q) + robot.armature()
}

/// `V(q) = −Σ m gᵀ p_c`.
fn potential(robot: &Robot, q: &[f64]) -> f64 {
    bodies(robot, q).iter().map(|b| -b.mass * robot.gravity.dot(&b.com)).sum()
}

/// `G(q) = ∂V/∂q = −Σ m Jvᵀ g`, and a scale for it: `Σ m |g| ‖Jv‖`.
fn gravity_analytic(robot: &Robot, q: &[f64]) -> (DVector<f64>, f64) {
    let mut g = DVector::zeros(robot.dof());
    let mut scale = 0.0;
    for b in bodies(robot, q) {
        g -= b.jv.transpose() * robot.gravity * b.mass;
        scale += b.mass * robot.gravity.norm() * b.jv.norm();
    }
    (g, scale)
}

/// Five-point central difference from the samples at −2h, −h, +h, +2h.
fn stencil<T>(samples: [T; 4], h: f64) -> T
where
    T: Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>,
{
    let [m2, m1, p1, p2] = samples;
    ((m2 - p2) + (p1 - m1) * 8.0) * (1.0 / (12.0 * h))
}

/// `d/ds f(s)` at `s = 0`.
fn derivative<T>(f: impl Fn(f64) -> T, h: f64) -> T
where
    T: Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>,
{
    stencil([f(-2.0 * h), f(-h), f(h), f(2.0 * h)], h)
}
fn along(q: &[f64], dir: &[f64], t: f64) -> Vec<f64> {
    q.iter().zip(dir).map(|(a, b)| a + b * t).collect()
}

/// `G(q)` by central differences of the potential.
fn gravity_fd(robot: &Robot, q: &[f64]) -> DVector<f64> {
    DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|k| derivative(|s| potential(robot, &shifted(q, k, s)), H)),
    )
}

/// `C(q, qd) qd = Ṁ qd − ½ ∂(qdᵀ M qd)/∂q`, with `∂M/∂q_k` by central differences (of the
/// rigid-body part: the armature is constant and would only add round-off), and a scale
/// for it: `max_k ‖∂M/∂q_k‖ ‖qd‖²`.
fn coriolis_lagrange(robot: &Robot, q: &[f64], qd: &[f64]) -> (DVector<f64>, f64) {
    let n = robot.dof();
    let dm: Vec<DMatrix<f64>> =
        (0..n).map(|k| derivative(|s| rigid_mass_matrix(robot, &shifted(q, k, s)), H)).collect();
    let v = DVector::from_column_slice(qd);
    let mdot = dm.iter().zip(qd).fold(DMatrix::zeros(n, n), |acc, (d, &w)| acc + d * w);
    let half_grad = DVector::from_iterator(n, dm.iter().map(|d| 0.5 * v.dot(&(d * &v))));
    let scale = dm.iter().map(DMatrix::norm).fold(0.0, f64::max) * v.norm_squared();
    (mdot * &v - half_grad, scale)
}

/// `Σ ½ m v_c² + ½ ωᵀ I ω + ½ qdᵀ armature qd`, with `v_c` and `ω` from time derivatives
/// of the body poses along `q + t qd` (`ω` from the skew part of `Ṙ Rᵀ`).
fn kinetic_direct(robot: &Robot, q: &[f64], qd: &[f64]) -> f64 {
    let at = |t: f64| bodies(robot, &along(q, qd, t));
    let samples = [at(-2.0 * H), at(-H), at(H), at(2.0 * H)];
    let now = bodies(robot, q);
    let mut t = 0.0;
    for (i, b) in now.iter().enumerate() {
        let v = stencil(std::array::from_fn(|k| samples[k][i].com), H);
        let rdot = stencil(std::array::from_fn(|k| *samples[k][i].pose.rotation.matrix()), H);
        let omega_hat = rdot * b.pose.rotation.matrix().transpose();
        let w = Vector3::new(
            omega_hat[(2, 1)] - omega_hat[(1, 2)],
            omega_hat[(0, 2)] - omega_hat[(2, 0)],
            omega_hat[(1, 0)] - omega_hat[(0, 1)],
        ) * 0.5;
        t += 0.5 * b.mass * v.norm_squared() + 0.5 * w.dot(&(b.inertia * w));
    }
    let v = DVector::from_column_slice(qd);
    t + 0.5 * v.dot(&(robot.armature() * &v))
}

// ---------------------------------------------------------------------------------------
// Bookkeeping of the worst relative error seen.

#[derive(Debug, Default)]
struct Worst {
    ratio: f64,
}

impl Worst {
    /// Asserts `err ≤ tol·scale + FLOOR` (`context` describes the state on failure) and
    /// keeps the largest `err / scale` seen.
    fn check(&mut self, what: &str, err: f64, scale: f64, tol: f64, context: impl Fn() -> String) {
        let ratio = if scale > 0.0 { err / scale } else { err };
        assert!(
            err <= tol * scale + FLOOR,
            "{what}: error {err:e} exceeds {tol:e} × scale {scale:e} (ratio {ratio:e}) at {}",
            context()
        );
        self.ratio = self.ratio.max(ratio);
    }
}

fn state_text(q: &[f64], qd: &[f64]) -> String {
    format!("q = {q:?}, qd = {qd:?}")
}

// ---------------------------------------------------------------------------------------
// The tests.

#[test]
fn joint_transform_is_origin_then_motion_about_the_axis() {
    // The Lagrangian below is built on this reading of `Joint::transform`.
    for (name, robot, states, mut rng) in cases(1, STATES, MOVED_STATES) {
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            for (joint, &(qi, _, _)) in robot.joints.iter().zip(&chain_state(&robot, &q)) {
                let s = qi + joint.offset;
                let motion = match joint.kind {
                    JointKind::Revolute => Pose::from_parts(
                        Translation3::identity(),
                        Rotation3::new(joint.axis.into_inner() * s),
                    ),
                    JointKind::Prismatic => Pose::from_parts(
                        Translation3::from(joint.axis.into_inner() * s),
                        Rotation3::identity(),
                    ),
                };
                let want = (joint.origin * motion).to_homogeneous();
                let got = joint.transform(qi).to_homogeneous();
                assert!(
                    (got - want).norm() <= 1e-12 * want.norm(),
                    "{name}, joint {}: transform({qi}) = {got} but origin·motion = {want}",
                    joint.name
                );
            }
        }
    }
}

#[test]
fn forward_kinematics_matches_the_chain_composed_here() {
    for (name, robot, states, mut rng) in cases(2, STATES, MOVED_STATES) {
        let engine = NumericEngine::new(&robot);
        let mut worst = Worst::default();
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let last = bodies(&robot, &q).last().map_or(robot.base, |b| b.pose);
            let want = (last * robot.tool).to_homogeneous();
            let got = engine.fkine(&q).expect("fkine");
            worst.check("fkine", (got - want).norm(), want.norm(), 1e-12, || format!("q = {q:?}"));
        }
        println!("{name}: fkine worst relative error {:.2e}", worst.ratio);
    }
}

#[test]
fn inertia_matrix_matches_the_lagrangian() {
    for (name, robot, states, mut rng) in cases(3, STATES, MOVED_STATES) {
        let engine = NumericEngine::new(&robot);
        let mut worst = Worst::default();
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let want = mass_matrix(&robot, &q);
            let got = engine.inertia(&q).expect("inertia");
            worst.check("M(q)", (&got - &want).norm(), want.norm(), 1e-10, || {
                format!("q = {q:?}\nengine {got}Lagrangian {want}")
            });
        }
        println!("{name}: M worst ‖ΔM‖/‖M‖ = {:.2e}", worst.ratio);
    }
}

#[test]
fn gravity_matches_the_gradient_of_the_potential() {
    for (name, robot, states, mut rng) in cases(4, STATES, MOVED_STATES) {
        let engine = NumericEngine::new(&robot);
        let mut analytic_vs_engine = Worst::default();
        let mut analytic_vs_fd = Worst::default();
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let (want, scale) = gravity_analytic(&robot, &q);
            let got = engine.gravity(&q).expect("gravity");
            analytic_vs_engine.check("G(q)", (&got - &want).norm(), scale, 1e-10, || {
                format!("q = {q:?}\nengine {got}Lagrangian {want}")
            });
            let fd = gravity_fd(&robot, &q);
            analytic_vs_fd.check("∂V/∂q", (&fd - &want).norm(), scale, 1e-8, || {
                format!("q = {q:?}\nfinite differences {fd}analytic {want}")
            });
        }
        println!(
            "{name}: G worst ‖ΔG‖/scale engine vs analytic {:.2e}, analytic vs FD of V {:.2e}",
            analytic_vs_engine.ratio, analytic_vs_fd.ratio
        );
    }
}

#[test]
fn coriolis_matches_the_lagrangian() {
    for (name, robot, states, mut rng) in cases(5, STATES, MOVED_STATES) {
        let engine = NumericEngine::new(&robot);
        let mut worst = Worst::default();
        let mut worst_plain = 0.0_f64;
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let qd = random_rates(&robot, &mut rng);
            let (want, scale) = coriolis_lagrange(&robot, &q, &qd);
            let got = engine.coriolis(&q, &qd).expect("coriolis");
            let err = (&got - &want).norm();
            worst.check("C(q, qd) qd", err, scale, 1e-7, || {
                format!("{}\nengine {got}Lagrangian {want}", state_text(&q, &qd))
            });
            if got.norm() > 1e-3 * scale {
                worst_plain = worst_plain.max(err / got.norm());
            }
        }
        println!(
            "{name}: C qd worst ‖ΔC‖/(max‖∂M/∂q_k‖·‖qd‖²) = {:.2e}, ‖ΔC‖/‖C‖ = {:.2e}",
            worst.ratio, worst_plain
        );
    }
}

#[test]
fn kinetic_energy_matches_the_body_velocities() {
    for (name, robot, states, mut rng) in cases(6, STATES, MOVED_STATES) {
        let engine = NumericEngine::new(&robot);
        let mut mine = Worst::default();
        let mut theirs = Worst::default();
        for _ in 0..states {
            let q = random_q(&robot, &mut rng);
            let qd = random_rates(&robot, &mut rng);
            let v = DVector::from_column_slice(&qd);
            let direct = kinetic_direct(&robot, &q, &qd);
            let lagrangian = 0.5 * v.dot(&(mass_matrix(&robot, &q) * &v));
            let engine_ke = 0.5 * v.dot(&(engine.inertia(&q).expect("inertia") * &v));
            let at = || state_text(&q, &qd);
            mine.check("½ qdᵀ M_lagrangian qd", (lagrangian - direct).abs(), direct, 1e-9, at);
            theirs.check("½ qdᵀ M_engine qd", (engine_ke - direct).abs(), direct, 1e-9, at);
        }
        println!(
            "{name}: kinetic energy worst relative error, Lagrangian M {:.2e}, engine M {:.2e}",
            mine.ratio, theirs.ratio
        );
    }
}
