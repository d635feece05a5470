//! The named frames' items: the enum `ReferenceFrame` (a crate's own; the derive takes the
//! runtime's), `FRAMES`, and per frame `F` chosen (`symdyn build --frames`) `pose_F`,
//! `jacobian_F`, `velocity_F`, `acceleration_F`, `classical_acceleration_F` and `jdot_qd_F`
//! — Pinocchio's `updateFramePlacements`, `getFrameJacobian`, `getFrameVelocity`,
//! `getFrameAcceleration`, `getFrameClassicalAcceleration`.
//!
//! Every function but the pose takes the reference by value; its body is a `match` with
//! one arm per reference, each arm that reference's DAG printed as every function is
//! (`symbolic/frames.rs` builds the three), so no arm pays for a change of axes at run time.

use quote::quote;

use super::function::{self, Dims, Extra, Inputs, Shape, Spec};
use super::item::{Arg, Entry, Function, Ty, doc_attrs};
use super::{Family, Item, Style};
use crate::expr::{ExprId, count_ops};
use crate::model::Reference;
use crate::pipeline::Compiled;
use crate::symbolic::FrameDags;

const REFERENCE: &str = "The axes (and the point) a frame's Jacobian, velocity and acceleration are expressed in:\nPinocchio's `ReferenceFrame`, with its meanings (by default `LocalWorldAligned`, what\n`jacobian0` means, as the runtime's).";

/// What the references mean, in every frame function's documentation.
const REFERENCES: &str = "`reference`: `Local` — the frame's own axes at its origin (the body twist);\n`LocalWorldAligned` — the world's axes at the frame's origin (the linear part is the\norigin's velocity in the world, as `jacobian0` gives the tool's); `World` — the world's\naxes at the world's origin (the spatial twist). Vectors are linear then angular.";

/// The frame items of `c` in `style` (none without frames).
pub(crate) fn items(c: &Compiled, style: Style) -> Vec<Item> {
    let d = &c.dynamics;
    if d.frames.is_empty() {
        return Vec::new();
    }
    let ids = c.robot.frame_identifiers();
    let mut items = Vec::new();
    if style == Style::Crate {
        let attrs = doc_attrs(REFERENCE);
        let variants = Reference::ALL.map(|r| {
            let doc = doc_attrs(match r {
                Reference::Local => "The frame's own axes, at its origin (the body twist).",
                Reference::World => "The world's axes, at the world's origin (the spatial twist: the velocity of the body\npoint passing through the world's origin).",
                Reference::LocalWorldAligned => "The world's axes, at the frame's origin: the linear part is the origin's velocity in\nthe world (what `jacobian0` gives of the tool).",
            });
            let id = super::item::ident(r.variant());
            // The default, as the runtime's: what `jacobian0` means.
            let default = (r == Reference::LocalWorldAligned).then(|| quote!(#[default]));
            quote!(#doc #default #id)
        });
        items.push(Item::Other {
            tokens: quote! {
                #attrs
                #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
                pub enum ReferenceFrame { #(#variants),* }
            },
            entry: Some(Entry {
                name: "ReferenceFrame".into(),
                kind: "enum",
                doc: REFERENCE.into(),
                family: Family::Frames,
                ty: None,
            }),
        });
    }
    let names: Vec<&str> = d.frames.iter().map(|f| c.robot.frames[f.frame].name.as_str()).collect();
    let count = proc_macro2::Literal::usize_unsuffixed(names.len());
    items.push(Item::constant(
        "FRAMES",
        "The frames with functions here, as the model file names them (`pose_F` and the others\nspell each as an identifier: lower case, `_` for any other character).",
        match style {
            Style::Crate => quote!([&str; #count]),
            Style::Derive => quote!([&'static str; #count]),
        },
        quote!([#(#names),*]),
        Family::Frames,
    ));
    for f in &d.frames {
        items.extend(frame(c, f, &ids[f.frame], style));
    }
    let chosen: Vec<&str> = d.frames.iter().map(|f| ids[f.frame].as_str()).collect();
    items.extend(by_index(&chosen, Dims::of(d), style));
    if d.dof() >= 3 && c.has_inverse_inertia() {
        items.push(task_inertia(style));
    }
    items
}

/// One function of a frame: its name's stem, documentation, whether it reads `qd` and
/// `qdd`, its roots per reference and its shape.
type Kind = (&'static str, String, bool, bool, [Vec<ExprId>; 3], Shape);

/// One frame's functions.
fn frame(c: &Compiled, f: &FrameDags, id: &str, style: Style) -> Vec<Item> {
    let d = &c.dynamics;
    let name = &c.robot.frames[f.frame].name;
    let dims = Dims::of(d);
    let flat = |m: &Vec<Vec<ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let inputs = |qd, qdd| Inputs { qd, qdd, tau: false, params: None };
    let spec = |function: String, doc: String, inputs, roots: Vec<ExprId>, shape| Spec {
        name: function,
        doc,
        inputs,
        cost: Some(count_ops(&d.arena, &roots)),
        roots,
        shape,
        extra: Extra::default(),
        family: Family::Frames,
    };
    let emit = |s: &Spec| function::emit(&d.arena, s, dims, &d.angles, style);
    let cost = |c: crate::expr::OpCount| {
        format!("{} multiplications, {} additions, {} sin/cos", c.mul, c.add, c.trig)
    };
    let pose = spec(
        format!("pose_{id}"),
        String::new(),
        inputs(false, false),
        flat(&f.pose),
        Shape::Homogeneous,
    );
    let pose_doc = format!(
        "The world → `{name}` transform, homogeneous (Pinocchio's `oMf` after\n`updateFramePlacements`).\n\nCost: {}.",
        cost(pose.cost.unwrap_or_default())
    );
    let mut out = vec![Item::Function(Function { doc: pose_doc, ..emit(&pose) })];
    let classical = "the spatial acceleration's linear part plus `ω × v` (in `LocalWorldAligned` the second derivative of\nthe origin's position, `p̈`; what a point-tracking controller wants), the angular part the\nspatial one's";
    let kinds: Vec<Kind> = vec![
        (
            "jacobian",
            format!(
                "The Jacobian of `{name}`, 6 × `DOF`: `velocity_{id}(q, qd, r) = J(q, r) qd` (Pinocchio's\n`getFrameJacobian`)."
            ),
            false,
            false,
            f.jacobian.clone().map(|m| flat(&m)),
            Shape::Jacobian,
        ),
        (
            "velocity",
            format!(
                "The spatial velocity (twist) of `{name}`, `J qd` (Pinocchio's `getFrameVelocity`)."
            ),
            true,
            false,
            f.velocity.clone(),
            Shape::Twist,
        ),
        (
            "acceleration",
            format!(
                "The spatial acceleration of `{name}`, `J qdd + J̇ qd` (Pinocchio's `getFrameAcceleration`):\nthe rate of the twist in a fixed frame, not the origin's second derivative (for that, see\n`classical_acceleration_{id}`)."
            ),
            true,
            true,
            f.acceleration.clone(),
            Shape::Twist,
        ),
        (
            "classical_acceleration",
            format!(
                "The classical acceleration of `{name}` (Pinocchio's `getFrameClassicalAcceleration`):\n{classical}."
            ),
            true,
            true,
            f.classical_acceleration.clone(),
            Shape::Twist,
        ),
        (
            "jdot_qd",
            format!(
                "The drift `J̇ qd` of `{name}`: `classical_acceleration_{id}` at `qdd = 0`, so that the\nframe's classical acceleration is `J qdd + jdot_qd` (in `LocalWorldAligned` Pinocchio's\n`getFrameJacobianTimeVariation(…) · v`; in `Local` and `World` that is the spatial drift\ninstead)."
            ),
            true,
            false,
            f.jdot_qd.clone(),
            Shape::Twist,
        ),
    ];
    for (kind, doc, qd, qdd, roots, shape) in kinds {
        let function = format!("{kind}_{id}");
        let arms: Vec<Function> = roots
            .into_iter()
            .map(|r| emit(&spec(function.clone(), String::new(), inputs(qd, qdd), r, shape)))
            .collect();
        let costs: Vec<String> = Reference::ALL
            .iter()
            .zip(&arms)
            .map(|(r, a)| format!("`{}` {}", r.variant(), cost(a.cost.unwrap_or_default())))
            .collect();
        let doc = format!("{doc}\n\n{REFERENCES}\n\nCost: {}.", costs.join("; "));
        let enum_path = Ty::Reference.tokens(style);
        let bodies = arms.iter().zip(Reference::ALL).map(|(a, r)| {
            let (variant, body) = (super::item::ident(r.variant()), &a.body);
            quote!(#enum_path::#variant => { #body })
        });
        let mut args = arms[0].args.clone();
        args.push(Arg::new("reference", Ty::Reference));
        out.push(Item::Function(Function {
            name: function,
            doc,
            args,
            body: quote!(match reference { #(#bodies)* }),
            cost: arms[Reference::LocalWorldAligned.index()].cost,
            public: true,
            ..arms[0].clone()
        }));
    }
    // Λ and J̄ from `inverse_inertia` and the Jacobian by `task_inertia`'s loops (as DAGs
    // they would print `M⁻¹` once per reference and task).
    let nv = dims.nv;
    let singular = "where the task is singular (fewer than its rows of independent motion, or `M` not\npositive definite) `Λ`'s entries in the directions whose `L D Lᵀ` pivots are not\npositive are NaN, and `J̄`'s that depend on them (check any entry).";
    let (minv, task) = (style.call("inverse_inertia"), style.call("task_inertia"));
    let jac = style.call(&format!("jacobian_{id}"));
    // A kinematics-only model has no `M⁻¹`: no task inertia.
    let tasks = if c.has_inverse_inertia() { 2 } else { 0 };
    for (function, k, doc) in [
        (
            format!("operational_inertia_{id}"),
            6usize,
            format!(
                "The task-space inertia of `{name}`'s 6-D task, `Λ = (J M⁻¹ Jᵀ)⁻¹` (Khatib), and the\ndynamically consistent inverse `J̄ = M⁻¹ Jᵀ Λ` (`DOF` × 6), of `jacobian_{id}(q, reference)`;\n{singular}"
            ),
        ),
        (
            format!("linear_operational_inertia_{id}"),
            3,
            format!(
                "`operational_inertia_{id}` of the 3-D linear task (the Jacobian's first three rows):\n`Λ` 3 × 3 and `J̄` `DOF` × 3; {singular}"
            ),
        ),
    ]
    .into_iter()
    .take(tasks)
    {
        // A task of more rows than velocity coordinates is always singular: not emitted.
        if nv < k {
            continue;
        }
        let rows = if k == 6 { quote!(j) } else { quote!([j[0], j[1], j[2]]) };
        let products = k * nv * nv + k * (k + 1) / 2 * nv + nv * k * k + k * k * k;
        let doc = format!(
            "{doc}\n\n{REFERENCES}\n\nCost: `inverse_inertia`'s and `jacobian_{id}`'s, then about {products} multiplications\n(`task_inertia`)."
        );
        let q = dims.q();
        let (kk, cols) = (super::item::Len::Fixed(k), super::item::Len::Dof);
        out.push(Item::Function(Function {
            name: function,
            doc,
            args: vec![Arg::new("q", q), Arg::new("reference", Ty::Reference)],
            ret: Ty::Tuple(vec![
                ("lambda", Ty::Matrix { rows: kk, cols: kk }),
                ("bar", Ty::Matrix { rows: cols, cols: kk }),
            ]),
            body: quote! {
                let j = #jac(q, reference);
                #task(&#rows, &#minv(q))
            },
            public: true,
            lanes: false,
            family: Family::Frames,
            cost: None,
        }));
    }
    out
}

/// `frame_pose`, `frame_jacobian` and `frame_jdot_qd`: the functions of frame `FRAMES[i]`
/// by its index `i` (what the runtime's `Frames` trait calls, and a task-space controller
/// that picks its frame at run time), NaN past the last.
fn by_index(ids: &[&str], dims: Dims, style: Style) -> Vec<Item> {
    use super::item::Len;
    let q = dims.q();
    let (frame, reference) = (Arg::new("frame", Ty::Index), Arg::new("reference", Ty::Reference));
    let functions = [
        ("pose", "`pose_F(q)`", vec![frame.clone(), Arg::new("q", q.clone())], Shape::Homogeneous),
        (
            "jacobian",
            "`jacobian_F(q, reference)`",
            vec![frame.clone(), Arg::new("q", q.clone()), reference.clone()],
            Shape::Jacobian,
        ),
        (
            "jdot_qd",
            "`jdot_qd_F(q, qd, reference)`",
            vec![frame, Arg::new("q", q), Arg::new("qd", Ty::Vector(Len::Dof)), reference],
            Shape::Twist,
        ),
    ];
    functions
        .into_iter()
        .map(|(stem, what, args, shape)| {
            let ret = shape.ty();
            // NaN of the result's type, past the last frame.
            let nan = match &ret {
                Ty::Vector(n) => {
                    let n = n.tokens(style);
                    quote!([f64::NAN; #n])
                }
                Ty::Matrix { rows, cols } => {
                    let (r, c) = (rows.tokens(style), cols.tokens(style));
                    quote!([[f64::NAN; #c]; #r])
                }
                other => unreachable!("a frame function returns an array, not {other:?}"),
            };
            let names = args[1..].iter().map(|a| super::item::ident(a.name));
            let names: Vec<_> = names.collect();
            let arms = ids.iter().enumerate().map(|(i, id)| {
                let (i, f) = (proc_macro2::Literal::usize_unsuffixed(i), style.call(&format!("{stem}_{id}")));
                quote!(#i => #f(#(#names),*),)
            });
            Item::Function(Function {
                name: format!("frame_{stem}"),
                doc: format!(
                    "{what} of the frame `FRAMES[frame]`, chosen at run time by its index in\n`FRAMES` (NaN everywhere past the last)."
                ),
                args,
                ret,
                body: quote!(match frame { #(#arms)* _ => #nan }),
                public: true,
                lanes: false,
                family: Family::Frames,
                cost: None,
            })
        })
        .collect()
}

/// `task_inertia`, private: `(Λ, J̄)` of a task's Jacobian rows `j` and `M⁻¹`, by loops —
/// `B = M⁻¹ Jᵀ`, `A = J B`, `A = L D Lᵀ` (Banachiewicz, `recip` of each pivot: NaN unless
/// positive), `Λ = A⁻¹` column by column, `J̄ = B Λ`.
fn task_inertia(style: Style) -> Item {
    let dof = super::item::Len::Dof.tokens(style);
    let recip = style.recip();
    let vis = quote!();
    let tokens = quote! {
        /// `(Λ, J̄)` of the task with Jacobian rows `j`, for `M⁻¹ = minv`: `Λ = (J M⁻¹ Jᵀ)⁻¹`
        /// by `L D Lᵀ` (NaN where a pivot is not positive), `J̄ = M⁻¹ Jᵀ Λ`.
        #[must_use]
        #[allow(clippy::needless_range_loop)]
        #vis fn task_inertia<const K: usize>(
            j: &[[f64; #dof]; K],
            minv: &[[f64; #dof]; #dof],
        ) -> ([[f64; K]; K], [[f64; K]; #dof]) {
            let mut b = [[0.0; K]; #dof];
            for i in 0..#dof {
                for c in 0..K {
                    let mut acc = 0.0;
                    for m in 0..#dof {
                        acc += minv[i][m] * j[c][m];
                    }
                    b[i][c] = acc;
                }
            }
            let mut a = [[0.0; K]; K];
            for r in 0..K {
                for c in r..K {
                    let mut acc = 0.0;
                    for m in 0..#dof {
                        acc += j[r][m] * b[m][c];
                    }
                    a[r][c] = acc;
                    a[c][r] = acc;
                }
            }
            // A = L D Lᵀ: l below the diagonal, r[i] = 1 / d_i.
            let mut l = [[0.0; K]; K];
            let mut e = [[0.0; K]; K];
            let mut r = [0.0; K];
            for i in 0..K {
                for c in 0..i {
                    let mut acc = a[c][i];
                    for m in 0..c {
                        acc -= e[i][m] * l[c][m];
                    }
                    e[i][c] = acc;
                    l[i][c] = acc * r[c];
                }
                let mut d = a[i][i];
                for m in 0..i {
                    d -= e[i][m] * l[i][m];
                }
                r[i] = #recip(d);
            }
            let mut lambda = [[0.0; K]; K];
            for c in 0..K {
                let mut y = [0.0; K];
                for i in 0..K {
                    let mut acc = if i == c { 1.0 } else { 0.0 };
                    for m in 0..i {
                        acc -= l[i][m] * y[m];
                    }
                    y[i] = acc;
                }
                for i in (0..K).rev() {
                    let mut acc = y[i] * r[i];
                    for m in i + 1..K {
                        acc -= l[m][i] * lambda[m][c];
                    }
                    lambda[i][c] = acc;
                }
            }
            let mut bar = [[0.0; K]; #dof];
            for i in 0..#dof {
                for c in 0..K {
                    let mut acc = 0.0;
                    for m in 0..K {
                        acc += b[i][m] * lambda[m][c];
                    }
                    bar[i][c] = acc;
                }
            }
            (lambda, bar)
        }
    };
    Item::Other { tokens, entry: None }
}
