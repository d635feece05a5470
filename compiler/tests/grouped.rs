//! The customised Newton–Euler (`Dags::Grouped`: base parameters folded into the
//! recursion as constants) against the general one, on every robot in `robots/` (prismatic,
//! modified DH, URDF, mimic, coupled wrist), as given and moved: torque, gravity, the bias `C q̇ + G`, the Coriolis torques (from the recursion without
//! gravity), the inertia matrix (composite bodies in the base parameters) and the derivatives differentiated from them, at 10⁴ random states.
//! It must give the same values to rounding and fewer operations.

mod common;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{CompileOptions, Compiled, Dags, ExprId, Robot, Tape, TapeState, count_ops};

/// torque, gravity, bias, coriolis, inertia, ∂τ/∂q, ∂τ/∂q̇ of `c`, as one tape.
fn family(c: &Compiled) -> (Tape, usize, usize) {
    let (d, der) = (&c.dynamics, &c.derivatives);
    let mut roots: Vec<ExprId> = Vec::new();
    roots.extend(&d.torque);
    roots.extend(&d.gravity);
    roots.extend(&d.bias);
    roots.extend(&d.coriolis);
    roots.extend(d.inertia.iter().flatten());
    roots.extend(der.torque_dq.iter().flatten());
    roots.extend(der.torque_dqd.iter().flatten());
    let c = |r: &[ExprId]| {
        let c = count_ops(&d.arena, r);
        c.mul + c.add
    };
    let dq: Vec<ExprId> = der.torque_dq.iter().flatten().copied().collect();
    (Tape::new(&d.arena, &roots), c(&d.torque) + c(&d.gravity), c(&dq))
}

fn check(name: &str, robot: &Robot) {
    let compile = |dags| {
        Compiled::new(robot, &CompileOptions { dags, friction: false, ..Default::default() })
            .unwrap()
    };
    let (a, ops_a, dq_a) = family(&compile(Dags::General));
    let (b, ops_b, dq_b) = family(&compile(Dags::Grouped));
    assert!(ops_b <= ops_a, "{name}: grouped torque + gravity {ops_b} > general {ops_a}");
    assert!(dq_b <= dq_a + dq_a / 4, "{name}: grouped ∂τ/∂q {dq_b} against general {dq_a}");
    let n = robot.dof();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let states = 10_000;
    let (mut x, mut y) = (vec![0.0; a.outputs()], vec![0.0; b.outputs()]);
    let mut worst: f64 = 0.0;
    for _ in 0..states {
        let q = common::random_q(robot, &mut rng);
        let qd = common::random_rates(robot, &mut rng);
        let qdd = common::random_rates(robot, &mut rng);
        let (sin, cos) = common::trig(robot, &q);
        let st =
            TapeState { sin: &sin, cos: &cos, q: &q, qd: &qd, qdd: &qdd, tau: &[], params: &[] };
        a.eval(&st, &mut Vec::new(), &mut x);
        b.eval(&st, &mut Vec::new(), &mut y);
        // Each block (torque, gravity, bias, coriolis, inertia, ∂τ/∂q, ∂τ/∂q̇) relative to
        // its own size.
        let sizes = [n, n, n, n, n * n, n * n, n * n];
        let ends = sizes.iter().scan(0, |end, s| {
            *end += s;
            Some((*end - s, *end))
        });
        for (k, (xs, ys)) in ends.map(|(lo, hi)| (&x[lo..hi], &y[lo..hi])).enumerate() {
            let scale = xs.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let err = xs.iter().zip(ys).fold(0.0_f64, |m, (u, v)| m.max((u - v).abs()));
            worst = worst.max(err / scale);
            assert!(err <= 1e-12 * scale, "{name}: block {k}: {err:e} (scale {scale:e})");
        }
    }
    eprintln!(
        "{name}: torque + gravity {ops_a} → {ops_b}, ∂τ/∂q {dq_a} → {dq_b}, worst {worst:.1e}"
    );
}

#[test]
fn the_grouped_recursion_is_the_general_one_on_every_robot() {
    for (name, robot) in common::robots() {
        check(&name, &robot);
    }
}

#[test]
fn the_grouped_recursion_is_the_general_one_on_moved_robots() {
    // A random base, tool and gravity direction: the grouping depends on all three.
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for (name, robot) in common::robots() {
        check(&format!("{name} moved"), &common::moved(&robot, &mut rng));
    }
}
