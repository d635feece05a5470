//! What a kinematic tree adds to a chain, checked structurally: the inertia matrix has the
//! literal zeros of pairs of joints on different branches, forward dynamics factors from
//! the leaves and so keeps them (Featherstone's LTDL: no fill), and the program that factors
//! from the leaves computes what the one from the base does. The values of every function
//! on trees are checked against the numeric engine and the Lagrangian with the other
//! robots (`common::trees` is part of `common::robots`).

mod common;

use symdyn_compiler::{
    CompileOptions, Compiled, Dags, Elimination, ExprId, ForwardProgram, Tape, TapeState, count_ops,
};

fn compiled(robot: &symdyn_compiler::Robot) -> Compiled {
    let options = CompileOptions { dags: Dags::Grouped, ..Default::default() };
    Compiled::new(robot, &options).expect("the tree compiles")
}

#[test]
fn joints_on_different_branches_have_a_literal_zero_in_the_inertia_matrix() {
    for (name, robot) in common::trees() {
        if robot.joints.iter().any(|j| j.mimic.is_some()) {
            continue; // a follower on another branch couples the branches (next test)
        }
        // (The Puma's wrist gearing couples its motors, whichever branch their links are on.)
        let robot = robot.without_motors();
        let c = compiled(&robot);
        let zero = c.dynamics.arena.zero();
        let n = robot.dof();
        let mut zeros = 0;
        for i in 0..n {
            for j in 0..n {
                let related = robot.supports(i, j) || robot.supports(j, i);
                // (A related pair may still vanish by the geometry, as in the MDH Puma.)
                if !related {
                    assert_eq!(c.dynamics.inertia[i][j], zero, "{name}: M[{i}][{j}]");
                    zeros += 1;
                }
            }
        }
        assert!(zeros > 0, "{name} has branches");
    }
}

#[test]
fn a_mimic_joint_on_another_branch_couples_its_leaders_branch() {
    let (name, robot) = common::trees().into_iter().nth(3).expect("the gripper tree");
    assert!(name.starts_with("gripper_mimic"), "{name}");
    let c = compiled(&robot);
    let zero = c.dynamics.arena.zero();
    // Independent joints: shoulder, elbow, screw. The screw hangs from the level joint on
    // the shoulder's other branch, so the elbow and the screw share no body — but the
    // finger, the screw's follower, hangs from the elbow: the pair is coupled through it.
    assert_ne!(c.dynamics.inertia[1][2], zero);
    assert!(c.dynamics.inertia.iter().flatten().all(|&e| e != zero));
}

/// The forward-dynamics program of `c` factored in `order`, in a copy of its arena.
fn program(c: &Compiled, order: Elimination) -> (symdyn_compiler::Arena, ForwardProgram) {
    let mut ar = c.dynamics.arena.clone();
    let p = ForwardProgram::new(
        &mut ar,
        order,
        &c.dynamics.inertia,
        &c.derivatives.bias,
        &c.derivatives.torque_dq,
        &c.derivatives.torque_dqd,
    );
    (ar, p)
}

/// The forward-dynamics program of `c` factored in `order`, evaluated at one state.
fn forward(c: &Compiled, order: Elimination, q: &[f64], qd: &[f64], tau: &[f64]) -> Vec<f64> {
    let (ar, p) = program(c, order);
    let mut roots: Vec<ExprId> = p.forward_dynamics.clone();
    roots.extend(p.inverse_inertia.iter().flatten());
    let tape = Tape::new(&ar, &roots);
    let (sin, cos): (Vec<f64>, Vec<f64>) =
        c.robot.angles().iter().map(|a| a.at(q).sin_cos()).unzip();
    let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd: &[], tau, params: &[] };
    let mut out = vec![0.0; roots.len()];
    tape.eval(&st, &mut Vec::new(), &mut out);
    out
}

#[test]
fn factoring_from_the_leaves_keeps_the_branch_zeros_and_the_values() {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    for (name, robot) in common::trees() {
        let c = compiled(&robot);
        if robot.is_chain() {
            continue;
        }
        assert_eq!(Elimination::of(&robot), Elimination::FromLeaves, "{name}");
        let ops = |order| {
            let (ar, p) = program(&c, order);
            let inertia: Vec<ExprId> = c.dynamics.inertia.iter().flatten().copied().collect();
            let total = |c: symdyn_compiler::OpCount| c.mul + c.add + c.div;
            let base = total(count_ops(&ar, &inertia));
            let mut roots = inertia.clone();
            roots.extend(p.inverse_inertia.iter().flatten());
            total(count_ops(&ar, &roots)) - base
        };
        let (leaves, from_base) = (ops(Elimination::FromLeaves), ops(Elimination::FromBase));
        println!(
            "{name}: M⁻¹ from M in {leaves} operations from the leaves, {from_base} from the base"
        );
        // Where M's zeros are exactly the branches' (no pair vanishing by the geometry,
        // no follower coupling branches), the base-first order fills them in.
        let zero = c.dynamics.arena.zero();
        let n = robot.dof();
        let exact = (0..n).all(|i| {
            (0..n).all(|j| {
                let related = robot.supports(i, j) || robot.supports(j, i);
                (c.dynamics.inertia[i][j] == zero) != related
            })
        });
        if exact && robot.joints.iter().all(|j| j.mimic.is_none()) {
            assert!(leaves < from_base, "{name}: {leaves} vs {from_base}");
        }
        for _ in 0..200 {
            let (q, qd, tau) = common::random_state(&robot, &mut rng);
            let a = forward(&c, Elimination::FromLeaves, &q, &qd, &tau);
            let b = forward(&c, Elimination::FromBase, &q, &qd, &tau);
            common::close(&format!("{name}: both orders"), &a, &b, 1e-9);
        }
    }
}

#[test]
fn a_chain_factors_from_the_base() {
    for file in ["puma560.yaml", "stanford.yaml", "arm7.urdf"] {
        assert_eq!(Elimination::of(&common::robot(file)), Elimination::FromBase, "{file}");
    }
}

#[test]
fn hyq_on_a_fixed_base_is_four_legs_whose_inertia_blocks_do_not_touch() {
    use rand::SeedableRng;
    let path = common::robots_dir().join("external/hyq.urdf");
    let selection =
        symdyn_compiler::ChainSelection { allow_nonphysical: true, ..Default::default() };
    let robot = symdyn_compiler::load(&path, &selection).expect("HyQ loads");
    assert_eq!(robot.dof(), 12);
    assert_eq!(robot.leaves(), [2, 5, 8, 11], "one leaf per leg, depth-first");
    let parents: Vec<Option<usize>> = robot.joints.iter().map(|j| j.parent).collect();
    for leg in 0..4 {
        assert_eq!(parents[3 * leg..3 * leg + 3], [None, Some(3 * leg), Some(3 * leg + 1)]);
    }
    let c = compiled(&robot);
    let zero = c.dynamics.arena.zero();
    for i in 0..12 {
        for j in 0..12 {
            assert_eq!(c.dynamics.inertia[i][j] == zero, i / 3 != j / 3, "M[{i}][{j}]");
        }
    }
    // The symbolic engine against the numeric reference, the family included.
    let symbolic = symdyn_compiler::SymbolicEngine::new(&robot).expect("compiles");
    let numeric = symdyn_compiler::NumericEngine::new(&robot);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
    for _ in 0..200 {
        let (q, qd, qdd) = common::random_state(&robot, &mut rng);
        let a = symbolic.evaluate(&q, &qd, &qdd).expect("evaluates");
        let b = numeric.evaluate(&q, &qd, &qdd).expect("evaluates");
        common::close("torque", a.torque.as_slice(), b.torque.as_slice(), 1e-12);
        common::close("inertia", a.inertia.as_slice(), b.inertia.as_slice(), 1e-12);
        common::close("jacobian0", a.jacobian0.as_slice(), b.jacobian0.as_slice(), 1e-12);
        let f = symbolic.family(&q, &qd, &qdd, Some(a.torque.as_slice())).expect("family");
        let forward = f.forward.expect("a torque was given");
        common::close("forward dynamics", forward.qdd.as_slice(), &qdd, 1e-9);
    }
}
