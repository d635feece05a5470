//! Operation counts of every function `symdyn build` emits (book Table 2.23), for
//! `symdyn ops`.

use crate::pipeline::{CompileOptions, Compiled, Dags};
use crate::{OpCount, Robot};

/// The operation counts of a model's emitted functions.
#[derive(Debug, Clone)]
pub struct FunctionCounts {
    /// Per function, in the order `symdyn ops` lists them: the contract functions, the
    /// identification family (rigid-body parts) and the derivative family (divisions in
    /// [`OpCount::div`]).
    pub counts: Vec<(String, OpCount)>,
    /// The general recursion's torque, gravity, coriolis and the general composite-body
    /// inertia, before the base parameters fold in.
    pub general: [(&'static str, OpCount); 4],
    /// Sum-of-products terms per joint, or why the torque did not expand.
    pub terms: Result<Vec<usize>, String>,
    /// Seconds the expansion took.
    pub expand_seconds: f64,
    /// Seconds the pipeline (`Compiled::new`: every family) took.
    pub build_seconds: f64,
}

/// Counts every function of `robot` as `symdyn build` emits it (the pipeline's grouped
/// DAGs). An error if the model cannot be compiled.
pub fn function_counts(robot: &Robot) -> Result<FunctionCounts, String> {
    let start = std::time::Instant::now();
    let compiled = Compiled::new(
        robot,
        &CompileOptions { dags: Dags::Grouped, friction: false, ..Default::default() },
    )
    .map_err(|e| e.to_string())?;
    let build_seconds = start.elapsed().as_secs_f64();
    Ok(counts_of(&compiled, build_seconds))
}

/// [`function_counts`] of a model already compiled (with [`Dags::Grouped`] for the
/// identification family's counts).
pub(crate) fn counts_of(compiled: &Compiled, build_seconds: f64) -> FunctionCounts {
    // The emitted table's counted functions (the contract's seven, the identification
    // family's rigid-body parts, the derivative family), as their documentation states them.
    let counts = crate::emit::costs(compiled);
    let general = &compiled.general;
    let start = std::time::Instant::now();
    // The expansion is combinatorial: a long chain may not fit. The counts of the factored
    // functions stand without it, so that is a note, not a failure.
    let terms: Result<Vec<usize>, String> = if compiled.robot.floating.is_some() {
        Err("a floating base's torque has no sum of products: its rotation divides by the quaternion's squared norm".into())
    } else {
        crate::expand(&general.arena, &general.torque, general.dof())
            .map(|e| e.iter().map(|p| p.len()).collect())
            .map_err(|e| e.to_string())
    };
    let expand_seconds = start.elapsed().as_secs_f64();
    FunctionCounts {
        counts,
        general: ["torque", "gravity", "coriolis", "inertia"].map(|f| (f, general.ops(f))),
        terms,
        expand_seconds,
        build_seconds,
    }
}
