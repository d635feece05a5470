//! The derivative family's items: `torque_derivatives` and `coriolis_matrix`, and the
//! forward-dynamics program (`forward_dynamics`, `inverse_inertia`, `forward_derivatives`:
//! the unrolled `LDLᵀ` of `symbolic/ldlt.rs`), each printed from its DAG like every other
//! function.
//!
//! The factorisation divides through `recip`: a pivot that is not positive (which no valid
//! model gives) makes its reciprocal NaN, so the results are NaN — never a trap or a panic.
//!
//! `forward_derivatives` is unrolled up to [`UNROLLED_FORWARD_DERIVATIVES`] operations
//! (the fixed-base HyQ: 2.8 k); past it (the floating HyQ: 40 k; a humanoid's 36
//! velocities: 265 k, megabytes of source that take many minutes to build) it is one
//! program for `∂τ` at the accelerations and `M⁻¹` (the trigonometry, `M` and its factors
//! shared), and the two products `−M⁻¹ ∂τ` as loops over arrays: `2 n³` operations, a few
//! lines of source. (A solve through the sparse factors instead, `2 nnz(L) + n` row
//! operations, halves the Atlas's operations there but ran 10–20 % slower: short rows of
//! dependent updates against the dense product's streaming multiply-adds.)

use proc_macro2::TokenStream;
use quote::quote;

use super::function::{self, Dims, Extra, Inputs, Shape, Spec};
use super::{Family, Item, Style};
use crate::expr::{OpCount, count_ops};
use crate::pipeline::Compiled;

/// Most operations (multiplications and additions) an unrolled `forward_derivatives` may
/// have; past it the function composes the crate's own.
pub(crate) const UNROLLED_FORWARD_DERIVATIVES: usize = 20_000;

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
            name: name.into(),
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
    let coriolis_doc = if c.robot.floating.is_some() {
        "The Coriolis matrix `C(q, qd)` of Pinocchio's `computeCoriolisMatrix`: `C qd =\ncoriolis(q, qd)` and `Ṁ − 2C` skew-symmetric. (A floating base's velocity is a\nquasi-velocity, its twist in its own axes, for which the Christoffel form does not exist:\nthis is `Σᵢ Jᵢᵀ (Iᵢ J̇ᵢ + Bᵢ Jᵢ)` over the bodies, `Bᵢ` skew-symmetric.)"
    } else {
        "The Coriolis matrix `C(q, qd)` of the Christoffel form: `C qd = coriolis(q, qd)` and\n`Ṁ = C + Cᵀ` (so `Ṁ − 2C` is skew-symmetric)."
    };
    let list = [
        function(
            "torque_derivatives",
            "`(∂τ/∂q, ∂τ/∂qd)` of `torque` (∂τ/∂qdd is `inertia`): row i = joint torque i,\ncolumn j = variable j. Differentiated symbolically (forward mode), then factored.",
            inputs(true, true, false),
            Shape::Squares(&["dq", "dqd"]),
        ),
        function("coriolis_matrix", coriolis_doc, inputs(true, false, false), Shape::Square),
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
            Shape::Squares(&["dq", "dqd", "inverse_inertia"]),
        ),
    ];
    // A kinematics-only model has no M⁻¹: the forward family (Family::Forward) is left out.
    let invertible = c.has_inverse_inertia();
    list.iter()
        .filter(|f| invertible || f.family != Family::Forward)
        .map(|f| {
            let mut emitted = function::emit(&d.arena, f, Dims::of(d), &d.angles, style);
            let k = f.cost.unwrap_or_default();
            if f.name == "forward_derivatives" && composes_forward_derivatives(c) {
                let roots = c.roots("forward_derivatives_parts");
                let parts = count_ops(&d.arena, &roots);
                let n = d.dof();
                let products = 2 * n * n * n;
                let total =
                    OpCount { mul: parts.mul + products, add: parts.add + products, ..parts };
                emitted.doc = format!(
                    "`(∂qdd/∂q, ∂qdd/∂qd, ∂qdd/∂tau = M⁻¹)` of `forward_dynamics` at `(q, qd, tau)`:\n`−M⁻¹ ∂τ/∂q` and `−M⁻¹ ∂τ/∂qd` at the accelerations it gives. Unrolled it would be\n{} operations, past symdyn's {UNROLLED_FORWARD_DERIVATIVES}: one program gives `∂τ/∂q` and `∂τ/∂qd` at\nthe accelerations and `M⁻¹` (the trigonometry, `M` and its factors shared), and loops\nform the two products.\n\nCost: {}.",
                    k.mul + k.add,
                    cost(total)
                );
                let spec = Spec {
                    name: f.name.clone(),
                    doc: String::new(),
                    inputs: f.inputs,
                    roots,
                    shape: f.shape,
                    extra: Extra::default(),
                    family: f.family,
                    cost: None,
                };
                let program = function::emit(&d.arena, &spec, Dims::of(d), &d.angles, style);
                emitted.body = composed(program.body, style);
                emitted.cost = Some(total);
            }
            Item::Function(emitted)
        })
        .collect()
}

/// Whether `forward_derivatives` is composed (past [`UNROLLED_FORWARD_DERIVATIVES`]
/// operations unrolled): the crate, the derive and the interpreted model alike.
pub(crate) fn composes_forward_derivatives(c: &Compiled) -> bool {
    let k = count_ops(&c.dynamics.arena, &c.roots("forward_derivatives"));
    k.mul + k.add > UNROLLED_FORWARD_DERIVATIVES
}

/// `forward_derivatives` from `program` (`(∂τ/∂q, ∂τ/∂qd)` at the accelerations, and
/// `M⁻¹`) and two loop products (no indexing: rows and columns are zipped).
fn composed(program: TokenStream, style: Style) -> TokenStream {
    let dof = super::item::Len::Dof.tokens(style);
    quote! {
        let (dq, dqd, minv) = { #program };
        // −M⁻¹ x, row by row: out_i = −Σ_k minv_ik x_k.
        let product = |x: &[[f64; #dof]; #dof]| {
            minv.map(|row| {
                let mut out = [0.0; #dof];
                for (m, xk) in row.iter().zip(x) {
                    for (o, v) in out.iter_mut().zip(xk) {
                        *o -= m * v;
                    }
                }
                out
            })
        };
        (product(&dq), product(&dqd), minv)
    }
}
