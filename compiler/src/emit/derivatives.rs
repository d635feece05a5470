//! The derivative family's items: `torque_derivatives` and `coriolis_matrix`, and the
//! forward-dynamics program (`forward_dynamics`, `inverse_inertia`, `forward_derivatives`:
//! the unrolled `LDLᵀ` of `symbolic/ldlt.rs`), each printed from its DAG like every other
//! function.
//!
//! The factorisation divides through `recip`: a pivot that is not positive (which no valid
//! model gives) makes its reciprocal NaN, so the results are NaN — never a trap or a panic.

use super::function::{self, Dims, Extra, Inputs, Shape, Spec};
use super::{Family, Item, Style};
use crate::expr::{OpCount, count_ops};
use crate::pipeline::Compiled;

/// The items in `style`.
pub(crate) fn items(c: &Compiled, style: Style) -> Vec<Item> {
    let d = &c.dynamics;
    let cost = |k: OpCount| {
        let div = if k.div > 0 { format!(", {} divisions", k.div) } else { String::new() };
        format!("{} multiplications, {} additions{div}, {} sin/cos", k.mul, k.add, k.trig)
    };
    let function = |name: &'static str, doc: &str, inputs: Inputs, shape: Shape| {
        let roots = c.roots(name);
        let family = match name {
            "torque_derivatives" | "coriolis_matrix" => Family::Derivatives,
            _ => Family::Forward,
        };
        let k = count_ops(&d.arena, &roots);
        Spec {
            name,
            doc: format!("{doc}\n\nCost: {}.", cost(k)),
            inputs,
            cost: Some(k),
            roots,
            shape,
            extra: Extra::default(),
            family,
        }
    };
    let inputs = |qd, qdd, tau| Inputs { qd, qdd, tau, params: None };
    let list = [
        function(
            "torque_derivatives",
            "`(∂τ/∂q, ∂τ/∂qd)` of `torque` (∂τ/∂qdd is `inertia`): row i = joint torque i,\ncolumn j = variable j. Differentiated symbolically (forward mode), then factored.",
            inputs(true, true, false),
            Shape::Squares(2),
        ),
        function(
            "coriolis_matrix",
            "The Coriolis matrix `C(q, qd)` of the Christoffel form: `C qd = coriolis(q, qd)` and\n`Ṁ = C + Cᵀ` (so `Ṁ − 2C` is skew-symmetric).",
            inputs(true, false, false),
            Shape::Square,
        ),
        function(
            "forward_dynamics",
            "Forward dynamics `qdd = M(q)⁻¹ (tau − C(q, qd) qd − G(q))`, armature included, friction\nnot: an unrolled `LDLᵀ` of `M` and its solve, one program with `M` and the bias (NaN,\nnever a panic, if `M` is not positive definite).",
            inputs(true, false, true),
            Shape::Vector,
        ),
        function(
            "inverse_inertia",
            "`M(q)⁻¹`, by an unrolled `LDLᵀ` of `inertia` (NaN if `M` is not positive definite).",
            inputs(false, false, false),
            Shape::Square,
        ),
        function(
            "forward_derivatives",
            "`(∂qdd/∂q, ∂qdd/∂qd, ∂qdd/∂tau = M⁻¹)` of `forward_dynamics` at `(q, qd, tau)`:\n`−M⁻¹ ∂τ/∂q` and `−M⁻¹ ∂τ/∂qd` at the accelerations it gives, from the same factors.",
            inputs(true, false, true),
            Shape::Squares(3),
        ),
    ];
    list.iter()
        .map(|f| Item::Function(function::emit(&d.arena, f, Dims::of(d), &d.angles, style)))
        .collect()
}
