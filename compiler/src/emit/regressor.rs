//! The identification family's items: the parameter constants, `regressor`, `torque_with`
//! and `base_parameters` (see `crate::regressor` for what the parameters are).

use proc_macro2::TokenStream;
use quote::quote;

use super::function::{self, Dims, Extra, Inputs, Shape, Spec, Wrap, pattern};
use super::item::{Arg, Function, Len, Ty, float, ident};
use super::{Family, Item, Style};
use crate::expr::{ExprId, Var};
use crate::regressor::{Kind, Regressor};

/// The items in `style`.
pub(crate) fn items(reg: &Regressor, style: Style) -> Vec<Item> {
    let p = reg.base.len();
    let (standard, base) = (Len::StandardCount.tokens(style), Len::BaseCount.tokens(style));
    let names = |v: Vec<String>| quote!([#(#v),*]);
    let floats = |v: Vec<f64>| {
        let v = v.into_iter().map(float);
        quote!([#(#v),*])
    };
    let friction = reg.standard.iter().any(|x| matches!(x.kind, Kind::Friction { .. }));
    let id = Family::Identification;
    let constant = |name: &str, doc: &str, ty: TokenStream, value: TokenStream| {
        Item::constant(name, doc, ty, value, id)
    };
    let mut items = vec![
        constant(
            "STANDARD_COUNT",
            &format!(
                "Number of standard parameters: {}per link `XX XY XZ YY YZ ZZ MX MY MZ M` about its frame\norigin in its frame, per joint the armature `Ia`{} (names in `STANDARD_NAMES`).",
                if reg.velocity_offset() > 0 {
                    "the floating base's ten first (`XX0 … M0`), then "
                } else {
                    ""
                },
                if friction { " and friction" } else { "" }
            ),
            quote!(usize),
            count(reg.standard.len()),
        ),
        constant(
            "STANDARD_NAMES",
            "The standard parameters' names.",
            quote!([&str; #standard]),
            names(reg.standard.iter().map(|x| x.name.clone()).collect()),
        ),
        constant(
            "STANDARD_VALUES",
            "The standard parameters' values in the model file.",
            quote!([f64; #standard]),
            floats(reg.standard.iter().map(|x| x.value).collect()),
        ),
        constant(
            "BASE_COUNT",
            &format!(
                "Number of base parameters: the independent combinations of standard ones the torque\ndepends on ({}).",
                match reg.grouping {
                    crate::regressor::Grouping::Symbolic => "found from the sum-of-products form",
                    crate::regressor::Grouping::Sampled =>
                        "found from the regressor sampled at random states",
                }
            ),
            quote!(usize),
            count(p),
        ),
        constant(
            "BASE_NAMES",
            "The base parameters' names (`R` marks one with others folded in).",
            quote!([&str; #base]),
            names(reg.base.iter().map(|b| b.name.clone()).collect()),
        ),
        constant(
            "BASE_VALUES",
            &std::iter::once("Each base parameter in standard ones:".to_string())
                .chain(reg.base.iter().map(|b| format!("- `{} = {}`", b.name, reg.expression(b))))
                .collect::<Vec<_>>()
                .join("\n"),
            quote!([f64; #base]),
            floats(reg.base.iter().map(|b| b.value).collect()),
        ),
        constant(
            "BASE_IS_FRICTION",
            "Which base parameters are friction coefficients (the rigid-body functions ignore them).",
            quote!([bool; #base]),
            {
                let flags = reg
                    .base
                    .iter()
                    .map(|b| matches!(reg.standard[b.terms[0].0].kind, Kind::Friction { .. }));
                quote!([#(#flags),*])
            },
        ),
    ];

    // regressor: the kept columns, friction filled in after.
    let roots = reg.roots();
    let (c, with_count) = reg.ops();
    let (motors, extra) = friction_code(reg, false);
    let regressor = Spec {
        name: "regressor".into(),
        doc: format!(
            "The base regressor `Y(q, qd, qdd)`: `torque_with(p, ..) = Y p`, row = {}, column =\nbase parameter (`BASE_NAMES`).\n\nCost: {} multiplications, {} additions, {} sin/cos{motors}.",
            if reg.velocity_offset() > 0 {
                "the torque's entry (the base's wrench first)"
            } else {
                "joint"
            },
            c.mul,
            c.add,
            c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: None },
        roots,
        shape: Shape::Regressor(p),
        extra,
        family: id,
        cost: Some(c),
    };
    let c = with_count;
    let (motors, extra) = friction_code(reg, true);
    let torque_with = Spec {
        name: "torque_with".into(),
        doc: format!(
            "Joint torques for base parameters `p` (`BASE_VALUES` gives `torque`{}): the recursion of\n`torque` with the parameters as inputs.\n\nCost: {} multiplications, {} additions, {} sin/cos{motors}.",
            if friction { " plus friction" } else { "" },
            c.mul,
            c.add,
            c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: Some(p) },
        roots: reg.torque_with.clone(),
        shape: Shape::Vector,
        extra,
        family: id,
        cost: Some(c),
    };
    for f in [&regressor, &torque_with] {
        items.push(Item::Function(function::emit(
            &reg.arena,
            f,
            Dims::of_regressor(reg),
            &reg.angles,
            style,
        )));
    }
    items.push(torque_with_derivatives(reg, p, style));
    items.push(Item::Function(base_parameters(reg)));
    items
}

/// An unsuffixed integer literal.
fn count(k: usize) -> TokenStream {
    let k = proc_macro2::Literal::usize_unsuffixed(k);
    quote!(#k)
}

/// `base_parameters`: a linear map of the standard parameters.
fn base_parameters(reg: &Regressor) -> Function {
    let used = (0..reg.standard.len()).map(|k| {
        pattern(reg.base.iter().any(|b| b.terms.iter().any(|t| t.0 == k)), &format!("s{k}"))
    });
    let values = reg.base.iter().map(|b| {
        let mut e = TokenStream::new();
        for (i, &(k, c)) in b.terms.iter().enumerate() {
            let mag = c.abs();
            match (i, c < 0.0) {
                (_, true) => e.extend(quote!(-)),
                (0, false) => {}
                (_, false) => e.extend(quote!(+)),
            }
            let s = ident(&format!("s{k}"));
            if mag == 1.0 {
                e.extend(quote!(#s));
            } else {
                let m = float(mag);
                e.extend(quote!(#m * #s));
            }
        }
        e
    });
    Function {
        name: "base_parameters".into(),
        doc: "The base parameters of standard parameters (`STANDARD_NAMES` order): a payload or a\nchanged link enters here, then `torque_with`.".into(),
        args: vec![Arg::new("standard", Ty::Vector(Len::StandardCount))],
        ret: Ty::Vector(Len::BaseCount),
        body: quote! {
            let [#(#used),*] = *standard;
            [#(#values),*]
        },
        public: true,
        lanes: false,
        family: Family::Identification,
        cost: None,
    }
}

/// `torque_with_derivatives`: `(∂τ/∂q, ∂τ/∂qd)` of `torque_with`'s DAG (the rigid-body
/// recursion in the base parameters; the friction terms are source around it, not nodes),
/// forward mode (`expr::tangent`) in a copy of the regressor's arena, one sweep per
/// variable, seeded as `torque_derivatives` is (`derivatives::tangent_seeds`: on a floating
/// base in the tangent space).
fn torque_with_derivatives(reg: &Regressor, p: usize, style: Style) -> Item {
    let n = reg.dof();
    let mut ar = reg.arena.clone();
    // One tangent per variable: the q_j (a floating base's six directions first), then
    // the qd_j; each gives column j of a matrix.
    let mut columns: Vec<Vec<ExprId>> = Vec::with_capacity(2 * n);
    for k in 0..n {
        let seeds = crate::derivatives::tangent_seeds(
            &mut ar,
            &reg.angles,
            reg.kinds(),
            reg.velocity_offset(),
            k,
        );
        columns.push(crate::expr::tangent(&mut ar, &reg.torque_with, &seeds));
    }
    for j in 0..n as u8 {
        let one = ar.one();
        columns.push(crate::expr::tangent(&mut ar, &reg.torque_with, &[(Var::Qd(j), one)]));
    }
    // Row-major: ∂τ/∂q, then ∂τ/∂qd.
    let roots: Vec<ExprId> = columns
        .chunks(n.max(1))
        .flat_map(|matrix| (0..n).flat_map(move |i| matrix.iter().map(move |col| col[i])))
        .collect();
    let c = crate::expr::count_ops(&ar, &roots);
    let f = Spec {
        name: "torque_with_derivatives".into(),
        doc: format!(
            "`(∂τ/∂q, ∂τ/∂qd)` of `torque_with` at base parameters `p`, friction terms left out\n(exact for `p` without friction: the derivatives of the rigid-body torque `p` gives),\nrow i = joint torque i, column j = variable j. Differentiated symbolically (forward\nmode), then factored.\n\nCost: {} multiplications, {} additions, {} sin/cos.",
            c.mul, c.add, c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: Some(p) },
        roots,
        shape: Shape::Squares(&["dq", "dqd"]),
        extra: Extra::default(),
        family: Family::Identification,
        cost: Some(c),
    };
    Item::Function(function::emit(&ar, &f, Dims::of_regressor(reg), &reg.angles, style))
}

/// The friction columns as tokens around the arena's expressions: per motor `k` with
/// friction parameters its link-equivalent velocity `u{k} = r_k · qd`, per friction base
/// parameter `b` its factor `f{b}` (the law's one definition, `Law::piecewise`); in the
/// regressor the entries `r_ik f{b}`, in `torque_with` the terms `+ p{b} · r_ik f{b}` on
/// each row. Also a note for the cost line.
fn friction_code(reg: &Regressor, with: bool) -> (String, Extra) {
    let n = reg.dof();
    let p = reg.base.len();
    // The motor rows are over the joints, which come after a floating base's six.
    let first = reg.velocity_offset();
    let mut extra = Extra { wrap: vec![None; if with { n } else { n * p }], ..Extra::default() };
    let mut motors = std::collections::BTreeSet::new();
    let mut rows: Vec<Vec<TokenStream>> = vec![Vec::new(); n];
    for (b, base) in reg.base.iter().enumerate() {
        let Kind::Friction { joint, law } = reg.standard[base.terms[0].0].kind else {
            continue;
        };
        let r = &reg.rows[joint];
        let u = ident(&format!("u{joint}"));
        if motors.insert(joint) {
            let terms: Vec<TokenStream> = r
                .iter()
                .enumerate()
                .filter(|(_, x)| **x != 0.0)
                .map(|(j, &x)| {
                    let v = Var::Qd((first + j) as u8);
                    extra.vars.push(v);
                    let qd = super::function::var_ident(v);
                    if x == 1.0 {
                        quote!(#qd)
                    } else {
                        let x = float(x);
                        quote!(#x * #qd)
                    }
                })
                .collect();
            extra.prelude.extend(quote!(let #u = #(#terms)+*;));
        }
        let factor = law.piecewise().tokens(&u);
        let f = ident(&format!("f{b}"));
        extra.prelude.extend(quote!(let #f = #factor;));
        if with {
            extra.vars.push(Var::Param(b as u16));
        }
        for (i, &x) in r.iter().enumerate() {
            if x == 0.0 {
                continue;
            }
            let i = first + i;
            let scaled = if x == 1.0 {
                quote!(#f)
            } else {
                let x = float(x);
                quote!(#x * #f)
            };
            if with {
                let pb = ident(&format!("p{b}"));
                rows[i].push(quote!(#pb * #scaled));
            } else {
                extra.wrap[i * p + b] = Some(Wrap::Replace(scaled));
            }
        }
    }
    if with {
        for (i, terms) in rows.into_iter().enumerate() {
            if !terms.is_empty() {
                extra.wrap[i] = Some(Wrap::Append(terms));
            }
        }
    }
    let note =
        if motors.is_empty() { String::new() } else { ", plus the friction columns".to_string() };
    (note, extra)
}
