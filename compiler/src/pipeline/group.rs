//! The customised Newton–Euler: the torque with the model's base parameters folded in.
//!
//! The one Newton–Euler (`symbolic::rne`) and composite-body method (`symbolic::crba`) run
//! on the base parameters: each kept standard parameter its group's value, the dependent
//! ones zero — `torque_with`'s recursion with the model's values (the same DAG but where the
//! values make the last body symmetric about its axis, `symbolic/inertials.rs`). Every
//! product of an eliminated parameter vanishes and every grouped one is a single constant:
//! the same torque (to rounding, the values being sums of the standard ones) in fewer
//! operations. On the Puma 560 `torque` falls from 380 to 326 operations and `gravity` from
//! 97 to 40. The general recursion stays
//! the reference (`symdyn ops` reports it) and the one the sum-of-products analyses expand:
//! their term counts are the book's, with no rounding residue of a grouping in them.

use crate::expr::{Arena, ExprId, Var, count_ops, transfer};
use crate::model::Robot;
use crate::regressor::Regressor;
use crate::symbolic::SymbolicDynamics;
use crate::symbolic::chain;
use crate::symbolic::crba;
use crate::symbolic::inertials::Inertials;
use crate::symbolic::rne::{self, Inputs};

/// Replaces `torque`, `gravity`, `bias`, `coriolis` and `inertia` of `d` (the general
/// recursion of `robot`) by the same recursions on the model's base-parameter values, each
/// where that needs fewer operations (on the Puma 560: torque 380 → 326, gravity 97 → 40,
/// coriolis 314 → 268, inertia 243 → 196). The general roots stay in the arena for whoever
/// kept them.
///
/// The recursions run on the base parameters as symbols (`Var::Param(b)`, the dependent
/// ones zero) in a scratch arena, and are then folded into `d`'s arena at the values:
/// folding the finished symbolic DAG finds a few more common factors than running the
/// recursion on the constants directly (the Stanford arm's inertia 127 operations against
/// 130; equal on the others).
pub(crate) fn group(d: &mut SymbolicDynamics, robot: &Robot, regressor: &Regressor) {
    let mut scratch = Arena::default();
    let joints = chain::chain(&mut scratch, robot);
    let values: Vec<f64> = regressor.base.iter().map(|b| b.value).collect();
    let base = Inertials::base(
        &mut scratch,
        robot,
        &regressor.standard,
        &regressor.kept_as(),
        Some(&values),
    );
    let ar = &mut scratch;
    let run = |ar: &mut Arena, inputs: Inputs| rne::torque(ar, robot, &joints, &base, inputs);
    let symbolic = [
        run(ar, Inputs::ALL),
        run(ar, Inputs::GRAVITY),
        run(ar, Inputs::BIAS),
        run(ar, Inputs::CORIOLIS),
        crba::inertia(ar, robot, &joints, &base).into_iter().flatten().collect(),
    ];
    let [torque, gravity, bias, coriolis, inertia] = symbolic.map(|roots| {
        transfer(&scratch, &roots, &mut d.arena, &mut |ar, v| match v {
            Var::Param(k) => ar.constant(values.get(usize::from(k)).copied().unwrap_or(0.0)),
            v => ar.var(v),
        })
    });
    let cost = |ar: &Arena, roots: &[ExprId]| {
        let c = count_ops(ar, roots);
        c.mul + c.add
    };
    let pick = |ar: &Arena, general: &mut Vec<ExprId>, grouped: Vec<ExprId>| {
        if cost(ar, &grouped) < cost(ar, general) {
            *general = grouped;
        }
    };
    pick(&d.arena, &mut d.torque, torque);
    pick(&d.arena, &mut d.gravity, gravity);
    pick(&d.arena, &mut d.bias, bias);
    pick(&d.arena, &mut d.coriolis, coriolis);
    let n = d.inertia.len();
    let mut general: Vec<ExprId> = d.inertia.iter().flatten().copied().collect();
    pick(&d.arena, &mut general, inertia);
    d.inertia = general.chunks(n.max(1)).map(<[ExprId]>::to_vec).collect();
}
