//! The customised Newton–Euler: the torque with the model's base parameters folded in.
//!
//! `torque_with` is the recursion in the base parameters, the dependent ones zero. With the
//! model's own values substituted as constants, every product of an eliminated parameter
//! vanishes and every grouped one is a single constant: the same torque (to rounding, the
//! values being sums of the standard ones) in fewer operations. On the Puma 560 `torque`
//! falls from 456 to 355 operations, `gravity` from 121 to 40, and `∂τ/∂q`, differentiated
//! from it, from 1333 to 899. The general recursion stays the reference (`symdyn ops`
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
        self.fold(&self.torque_with, into, rates)
    }

    /// The Coriolis and centripetal torques `C q̇` so: `weightless_with` at `q̈ = 0`.
    pub fn grouped_coriolis(&self, into: &mut Arena) -> Vec<ExprId> {
        self.fold(&self.weightless_with, into, Rates::Velocity)
    }

    /// `M(q)` so, row-major: `inertia_with` at the model's base values.
    pub fn grouped_inertia(&self, into: &mut Arena) -> Vec<ExprId> {
        self.fold(&self.inertia_with, into, Rates::None)
    }

    fn fold(&self, roots: &[ExprId], into: &mut Arena, rates: Rates) -> Vec<ExprId> {
        let values: Vec<f64> = self.base.iter().map(|b| b.value).collect();
        transfer(&self.arena, roots, into, &mut |ar, v| match v {
            Var::Param(k) => ar.constant(values.get(usize::from(k)).copied().unwrap_or(0.0)),
            Var::Qd(_) if rates == Rates::None => ar.zero(),
            Var::Qdd(_) if rates != Rates::Both => ar.zero(),
            v => ar.var(v),
        })
    }
}

/// `dynamics` with `torque`, `gravity`, `bias`, `coriolis` and `inertia` in their grouped
/// forms, each where that needs fewer operations than the general one: what the emitters
/// write. On the Puma 560: torque 456 → 355, gravity 121 → 40, coriolis 392 → 297, inertia
/// 243 → 197 (its composite bodies in the base parameters; the grouped recursion at unit
/// `q̈` would take 337).
pub fn group(dynamics: &SymbolicDynamics, regressor: &Regressor) -> SymbolicDynamics {
    let mut d = dynamics.clone();
    let ar = &mut d.arena;
    let [torque, gravity, bias, coriolis] = [
        regressor.grouped(ar, Rates::Both),
        regressor.grouped(ar, Rates::None),
        regressor.grouped(ar, Rates::Velocity),
        regressor.grouped_coriolis(ar),
    ];
    let inertia = regressor.grouped_inertia(ar);
    let cost = |roots: &[ExprId]| {
        let c = count_ops(&d.arena, roots);
        c.mul + c.add
    };
    let pick = |general: &[ExprId], grouped: Vec<ExprId>| {
        if cost(&grouped) < cost(general) { grouped } else { general.to_vec() }
    };
    let chosen = (
        pick(&dynamics.torque, torque),
        pick(&dynamics.gravity, gravity),
        pick(&dynamics.bias, bias),
        pick(&dynamics.coriolis, coriolis),
    );
    let general: Vec<ExprId> = dynamics.inertia.iter().flatten().copied().collect();
    let inertia = pick(&general, inertia);
    (d.torque, d.gravity, d.bias, d.coriolis) = chosen;
    d.inertia = inertia.chunks(d.inertia.len().max(1)).map(<[ExprId]>::to_vec).collect();
    d
}
