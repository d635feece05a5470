//! Operation counts of every function `symdyn build` emits (book Table 2.23), for
//! `symdyn ops`.

use crate::{FUNCTIONS, OpCount, Robot, SymbolicDynamics};

/// The operation counts of a model's emitted functions.
#[derive(Debug, Clone)]
pub struct FunctionCounts {
    /// Per function, in the order `symdyn ops` lists them: the contract functions, the
    /// identification family (rigid-body parts) and the derivative family (the unrolled
    /// `LDLᵀ`'s divisions, one per joint, not counted).
    pub counts: Vec<(&'static str, OpCount)>,
    /// The general recursion's torque, gravity, coriolis and the general composite-body
    /// inertia, before the base parameters fold in.
    pub general: [(&'static str, OpCount); 4],
    /// Sum-of-products terms per joint, or why the torque did not expand.
    pub terms: Result<Vec<usize>, String>,
    /// Seconds the expansion took.
    pub expand_seconds: f64,
    /// Seconds the symbolic model took to build.
    pub build_seconds: f64,
}

/// Counts every function of `robot` as `symdyn build` would emit it: the customised
/// (grouped) recursion where it is cheaper. An error if the symbolic model or the regressor
/// cannot be built.
pub fn function_counts(robot: &Robot) -> Result<FunctionCounts, String> {
    let general = SymbolicDynamics::new(robot).map_err(|e| e.to_string())?;
    let regressor = crate::regressor::Regressor::new(robot, false).map_err(|e| e.to_string())?;
    // What `symdyn build` emits: the customised recursion where it is cheaper.
    let dynamics = crate::regressor::group(&general, &regressor);
    let mut counts: Vec<(&str, OpCount)> =
        FUNCTIONS.iter().map(|f| (*f, dynamics.ops(f))).collect();
    // The identification family (rigid-body parts, without friction columns).
    let (y, with) = regressor.ops();
    counts.push(("regressor", y));
    counts.push(("torque_with", with));
    // The derivative family: DAGs, and the unrolled LDLᵀ on top (its divisions, one per
    // joint, are not in the counts).
    let mut family = dynamics.clone();
    let der = crate::Derivatives::new(&mut family, robot);
    let flat = |m: &Vec<Vec<crate::ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let mut pair = flat(&der.torque_dq);
    pair.extend(flat(&der.torque_dqd));
    counts.push(("torque_derivatives", crate::count_ops(&family.arena, &pair)));
    counts.push(("coriolis_matrix", crate::count_ops(&family.arena, &flat(&der.coriolis_matrix))));
    let n_ = robot.dof();
    let upper: Vec<crate::ExprId> = (0..n_)
        .flat_map(|i| (i..n_).map(move |j| (i, j)))
        .map(|(i, j)| family.inertia[i][j])
        .chain(der.bias.iter().copied())
        .collect();
    let [factor, solve, inverse] = crate::linear_algebra_counts(n_);
    let plus = |c: OpCount, a: (usize, usize, usize), b: (usize, usize, usize)| OpCount {
        mul: c.mul + a.0 + b.0,
        add: c.add + a.1 + b.1,
        trig: c.trig,
    };
    counts.push(("forward_dynamics", plus(crate::count_ops(&family.arena, &upper), factor, solve)));
    counts.push(("inverse_inertia", plus(dynamics.ops("inertia"), factor, inverse)));
    let start = std::time::Instant::now();
    // The expansion is combinatorial: a long chain may not fit. The counts of the factored
    // functions stand without it, so that is a note, not a failure.
    let terms: Result<Vec<usize>, String> =
        crate::expand(&general.arena, &general.torque, robot.dof())
            .map(|e| e.iter().map(|p| p.len()).collect())
            .map_err(|e| e.to_string());
    let expand_seconds = start.elapsed().as_secs_f64();
    Ok(FunctionCounts {
        counts,
        general: ["torque", "gravity", "coriolis", "inertia"].map(|f| (f, general.ops(f))),
        terms,
        expand_seconds,
        build_seconds: dynamics.build_seconds,
    })
}
