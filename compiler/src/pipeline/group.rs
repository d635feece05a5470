//! The customised Newton–Euler: the torque with the model's base parameters folded in.
//!
//! `torque_with` is the recursion in the base parameters, the dependent ones zero. With the
//! model's own values substituted as constants, every product of an eliminated parameter
//! vanishes and every grouped one is a single constant: the same torque (to rounding, the
//! values being sums of the standard ones) in fewer operations. On the Puma 560 `torque`
//! falls from 456 to 355 operations and `gravity` from 121 to 40. The general recursion stays
//! the reference (`symdyn ops` reports it) and the one the sum-of-products analyses expand:
//! their term counts are the book's, with no rounding residue of a grouping in them.

use crate::expr::{Arena, ExprId, Var, count_ops, transfer};
use crate::regressor::Regressor;
use crate::symbolic::SymbolicDynamics;

/// Which rates a folded recursion keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Rates {
    /// `q̇` and `q̈`: the torque.
    Both,
    /// `q̈ = 0`: `C q̇ + G`.
    Velocity,
    /// `q̇ = q̈ = 0`: the gravity.
    None,
}

/// `roots` of the regressor's arena at the model's base-parameter values, built into `into`
/// (a `SymbolicDynamics`'s arena: the joint variables are shared), the rates `rates` drops
/// zero.
fn fold(regressor: &Regressor, roots: &[ExprId], into: &mut Arena, rates: Rates) -> Vec<ExprId> {
    let values: Vec<f64> = regressor.base.iter().map(|b| b.value).collect();
    transfer(&regressor.arena, roots, into, &mut |ar, v| match v {
        Var::Param(k) => ar.constant(values.get(usize::from(k)).copied().unwrap_or(0.0)),
        Var::Qd(_) if rates == Rates::None => ar.zero(),
        Var::Qdd(_) if rates != Rates::Both => ar.zero(),
        v => ar.var(v),
    })
}

/// Replaces `torque`, `gravity`, `bias`, `coriolis` and `inertia` of `d` (the general
/// recursion) by their grouped forms, each where that needs fewer operations: `torque_with`
/// at the base values for the first three, `weightless_with` at `q̈ = 0` for `C q̇`, and
/// the composite bodies in the base parameters for `M` (on the Puma 560: torque 456 → 355,
/// gravity 121 → 40, coriolis 392 → 297, inertia 243 → 197). The general roots stay in the
/// arena for whoever kept them.
pub(crate) fn group(d: &mut SymbolicDynamics, regressor: &Regressor) {
    let ar = &mut d.arena;
    let torque = fold(regressor, &regressor.torque_with, ar, Rates::Both);
    let gravity = fold(regressor, &regressor.torque_with, ar, Rates::None);
    let bias = fold(regressor, &regressor.torque_with, ar, Rates::Velocity);
    let coriolis = fold(regressor, &regressor.weightless_with, ar, Rates::Velocity);
    let inertia = fold(regressor, &regressor.inertia_with, ar, Rates::None);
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
