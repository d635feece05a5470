//! The configuration space's items, every model's (Pinocchio's names): `neutral`,
//! `integrate` and `difference`; and a floating base's `floating_torque`, printed from its
//! DAG like every other function.
//!
//! On a fixed base the configuration is a vector and the three are written out (`0`,
//! `q + v dt`, `q1 − q0`). A floating base's crate calls `configuration.rs`, the runtime's
//! file written beside `trig.rs` (the exponential and logarithm of SE(3), on `libm`); the
//! derive calls the same file in the runtime.

use proc_macro2::TokenStream;
use quote::quote;

use super::function::{self, Dims, Extra, Inputs, Shape, Spec};
use super::item::{Arg, Function, Len, Ty};
use super::{Family, Item, Style};
use crate::expr::count_ops;
use crate::pipeline::Compiled;

const NEUTRAL: &str = "The reference configuration (Pinocchio's `neutral`): every joint at zero, a floating\nbase at the world's origin, unturned.";
const INTEGRATE: &str = "`q` moved along the velocity `v` for `dt` (Pinocchio's `integrate` of `v dt`): the joints\nby `v dt`, a floating base by the exponential of its body twist, its quaternion\nnormalised.";
const DIFFERENCE: &str = "The velocity that takes `q0` to `q1` in unit time (Pinocchio's `difference`), the\ninverse of `integrate`: `integrate(q0, difference(q0, q1), 1.0)` is `q1` (a floating\nbase's quaternion possibly negated: the same rotation).";

/// The items in `style`: the three of the configuration space, then a floating base's
/// `floating_torque`.
pub(crate) fn items(c: &Compiled, style: Style) -> Vec<Item> {
    let d = &c.dynamics;
    let dims = Dims::of(d);
    let floating = dims.nq != dims.nv;
    // The bodies: written out on a fixed base in a crate, else the runtime's file.
    let path = match style {
        Style::Crate => quote!(configuration),
        Style::Derive => quote!(::symdyn_runtime::configuration),
    };
    let (nq, nv) = match style {
        Style::Crate if floating => (quote!(NQ), quote!(DOF)),
        Style::Crate => (quote!(DOF), quote!(DOF)),
        Style::Derive if floating => (quote!({ Self::NQ }), quote!({ Self::DOF })),
        Style::Derive => (quote!({ Self::DOF }), quote!({ Self::DOF })),
    };
    let (neutral, integrate, difference) = if style == Style::Crate && !floating {
        (
            quote!([0.0; DOF]),
            quote!(core::array::from_fn(|i| q[i] + v[i] * dt)),
            quote!(core::array::from_fn(|i| q1[i] - q0[i])),
        )
    } else {
        (
            quote!(#path::neutral::<#nq, #nv>()),
            quote!(#path::integrate(q, v, dt)),
            quote!(#path::difference(q0, q1)),
        )
    };
    let function = |name: &str, doc: &str, args: Vec<Arg>, ret: Ty, body: TokenStream| {
        Item::Function(Function {
            name: name.into(),
            doc: doc.into(),
            args,
            ret,
            body,
            public: true,
            lanes: false,
            family: Family::Configuration,
            cost: None,
        })
    };
    let (q, v) = (dims.q(), Ty::Vector(Len::Dof));
    let mut items = vec![
        function("neutral", NEUTRAL, Vec::new(), q.clone(), neutral),
        function(
            "integrate",
            INTEGRATE,
            vec![Arg::new("q", q.clone()), Arg::new("v", v.clone()), Arg::new("dt", Ty::Scalar)],
            q.clone(),
            integrate,
        ),
        function(
            "difference",
            DIFFERENCE,
            vec![Arg::new("q0", q.clone()), Arg::new("q1", q)],
            v,
            difference,
        ),
    ];
    if let Some(roots) = &c.floating_torque {
        let k = count_ops(&d.arena, roots);
        let doc = format!(
            "Inverse dynamics with the floating base unactuated (RobCoGen's `id`): for the joints'\naccelerations `qdd[6..]` (the base's six are not read) the base acceleration that\nneeds no force on the base, and the joints' torques there: `[a_base, tau_joints]`.\n\nCost: {} multiplications, {} additions, {} divisions, {} sin/cos.",
            k.mul, k.add, k.div, k.trig
        );
        let spec = Spec {
            name: "floating_torque".into(),
            doc,
            inputs: Inputs { qd: true, qdd: true, tau: false, params: None },
            roots: roots.clone(),
            shape: Shape::Vector,
            extra: Extra::default(),
            family: Family::Configuration,
            cost: Some(k),
        };
        items.push(Item::Function(function::emit(&d.arena, &spec, dims, &d.angles, style)));
    }
    items
}
