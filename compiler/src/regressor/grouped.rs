//! The customised Newton–Euler: the torque with the model's base parameters folded in.
//!
//! `torque_with` is the recursion in the base parameters, the dependent ones zero. With the
//! model's own values substituted as constants, every product of an eliminated parameter
//! vanishes and every grouped one is a single constant: the same torque (to rounding, the
//! values being sums of the standard ones) in fewer operations. On the Puma 560 `torque`
//! falls from 484 to 373 operations, `gravity` from 121 to 40, and `∂τ/∂q`, differentiated
//! from it, from 1467 to 943. The general recursion stays the reference (`symdyn ops`
//! reports it) and the one the sum-of-products analyses expand: their term counts are the
//! book's, with no rounding residue of a grouping in them.

use super::Regressor;
use crate::expr::{Arena, ExprId, Var, count_ops, transfer};
use crate::symbolic::SymbolicDynamics;

/// Which rates `Regressor::grouped` keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rates {
    /// `q̇` and `q̈`: the torque.
    Both,
    /// `q̈ = 0`: `C q̇ + G`.
    Velocity,
    /// `q̇ = q̈ = 0`: the gravity.
    None,
}

impl Regressor {
    /// `torque_with` at the model's base-parameter values, built into `into` (a
    /// `SymbolicDynamics`'s arena: the joint variables are shared), with the rates `rates`
    /// leaves (the others zero).
    pub fn grouped(&self, into: &mut Arena, rates: Rates) -> Vec<ExprId> {
        let values: Vec<f64> = self.base.iter().map(|b| b.value).collect();
        transfer(&self.arena, &self.torque_with, into, &mut |ar, v| match v {
            Var::Param(k) => ar.constant(values.get(usize::from(k)).copied().unwrap_or(0.0)),
            Var::Qd(_) if rates == Rates::None => ar.zero(),
            Var::Qdd(_) if rates != Rates::Both => ar.zero(),
            v => ar.var(v),
        })
    }
}

/// `dynamics` with `torque`, `gravity` and `bias` in their grouped forms, each where that
/// needs fewer operations than the general one (it always has on the robots here): what
/// the emitters write. `inertia` stays the composite-body DAG (differentiating the grouped
/// torque by `q̈` costs more) and `coriolis` the general pass.
pub fn group(dynamics: &SymbolicDynamics, regressor: &Regressor) -> SymbolicDynamics {
    let mut d = dynamics.clone();
    let pick = |ar: &mut Arena, general: &[ExprId], rates: Rates| {
        let grouped = regressor.grouped(ar, rates);
        let cost = |roots: &[ExprId]| {
            let c = count_ops(ar, roots);
            c.mul + c.add
        };
        if cost(&grouped) < cost(general) { grouped } else { general.to_vec() }
    };
    d.torque = pick(&mut d.arena, &dynamics.torque, Rates::Both);
    d.gravity = pick(&mut d.arena, &dynamics.gravity, Rates::None);
    d.bias = pick(&mut d.arena, &dynamics.bias, Rates::Velocity);
    d
}
