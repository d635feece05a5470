//! Lane-parallel versions of `torque` and `gravity` (structure of arrays): every joint
//! variable is a `[f64; L]` of `L` states, every node of the DAG one statement over the
//! lanes, written as loops over fixed-length arrays that LLVM vectorises on stable Rust.
//!
//! A lane computes exactly what the scalar function computes: the same nodes in the same
//! order, and a product fused into an addition (`fma`) exactly where `function.rs` fuses
//! it (a product used once, beside an addition), so lane `k` of `torque_lanes` is
//! bit-identical to `torque` of state `k`.

use proc_macro2::TokenStream;
use quote::quote;

use super::function::{Dims, bindings, fusable, pattern, unpack, var_ident};
use super::item::{Arg, Function, Len, Ty, float, ident};
use super::{Family, Item, Style};
use crate::expr::{Arena, ExprId, Node, Var};
use crate::model::Angle;
use crate::symbolic::SymbolicDynamics;

/// The lane helpers (private to the crate) and `torque_lanes`, `gravity_lanes`.
pub(crate) fn items(d: &SymbolicDynamics, style: Style) -> Vec<Item> {
    vec![
        Item::Other { tokens: helpers(style), entry: None },
        Item::Function(function(
            &d.arena,
            "torque_lanes",
            "`torque` of `L` states at once (structure of arrays: `q[j][k]` is joint `j` of state\n`k`); lane `k` of the result is bit for bit `torque` of state `k`.",
            &d.torque,
            true,
            &d.angles,
            Dims::of(d),
        )),
        Item::Function(function(
            &d.arena,
            "gravity_lanes",
            "`gravity` of `L` states at once (structure of arrays); lane `k` is bit for bit\n`gravity` of state `k`.",
            &d.gravity,
            false,
            &d.angles,
            Dims::of(d),
        )),
    ]
}

fn helpers(style: Style) -> TokenStream {
    let (fma, sin_cos) = (style.fma(), style.sin_cos());
    quote! {
        /// `a + b` lane by lane.
        #[inline(always)]
        #[rustfmt::skip]
        #[allow(dead_code)]
        fn lane_add<const L: usize>(a: [f64; L], b: [f64; L]) -> [f64; L] {
            let mut out = a;
            for (x, y) in out.iter_mut().zip(b) {
                *x += y;
            }
            out
        }

        /// `a * b` lane by lane.
        #[inline(always)]
        #[rustfmt::skip]
        #[allow(dead_code)]
        fn lane_mul<const L: usize>(a: [f64; L], b: [f64; L]) -> [f64; L] {
            let mut out = a;
            for (x, y) in out.iter_mut().zip(b) {
                *x *= y;
            }
            out
        }

        /// `-a` lane by lane.
        #[inline(always)]
        #[rustfmt::skip]
        #[allow(dead_code)]
        fn lane_neg<const L: usize>(a: [f64; L]) -> [f64; L] {
            let mut out = a;
            for x in out.iter_mut() {
                *x = -*x;
            }
            out
        }

        /// `a * b + c` lane by lane, fused as the scalar functions fuse it.
        #[inline(always)]
        #[rustfmt::skip]
        #[allow(dead_code)]
        fn lane_fma<const L: usize>(a: [f64; L], b: [f64; L], c: [f64; L]) -> [f64; L] {
            let mut out = c;
            for ((x, y), z) in out.iter_mut().zip(a).zip(b) {
                *x = #fma(y, z, *x);
            }
            out
        }

        /// `(sin, cos)` of each lane: the crate's kernel, elementwise, over the lanes.
        #[inline(always)]
        #[rustfmt::skip]
        #[allow(dead_code)]
        fn lane_sin_cos<const L: usize>(a: [f64; L]) -> ([f64; L], [f64; L]) {
            #sin_cos(a)
        }
    }
}

/// A product `(negated, x, y)`: `x * y`, or `-(x * y)` when `negated`.
type Product = (bool, ExprId, ExprId);

fn function(
    ar: &Arena,
    name: &'static str,
    doc: &str,
    roots: &[ExprId],
    rates: bool,
    angles: &[Angle],
    dims: Dims,
) -> Function {
    let dof = dims.nv;
    let n = ar.len();
    let (reach, uses) = crate::expr::reach(ar, roots);
    let vars: std::collections::BTreeSet<Var> = (0..n)
        .filter(|&i| reach[i])
        .filter_map(|i| match ar.nodes()[i] {
            Node::Var(v) => Some(v),
            _ => None,
        })
        .collect();
    let used = |v: Var| vars.contains(&v);
    let joint = |j: usize| j as u8;
    let mut body = unpack("q", |j| super::function::reads_q(angles, j, used), "q", dims.nq);
    if rates {
        body.extend(unpack("qd", |j| used(Var::Qd(joint(j))), "qd", dof));
        body.extend(unpack("qdd", |j| used(Var::Qdd(joint(j))), "qdd", dof));
    }
    for (j, a) in angles.iter().enumerate() {
        let (s, c) = (used(Var::Sin(joint(j))), used(Var::Cos(joint(j))));
        if s || c {
            let sn = pattern(s, &format!("s{}", j + 1));
            let cn = pattern(c, &format!("c{}", j + 1));
            let q = ident(&format!("q{}", a.coordinate + 1));
            // The scalar code's `m * q + offset` (`-(|m| * q)`, the same bits as `m * q`).
            let scaled = if a.multiplier == 1.0 {
                quote!(#q)
            } else {
                let m = float(a.multiplier);
                quote!(lane_mul([#m; L], #q))
            };
            let angle = if a.offset == 0.0 {
                scaled
            } else {
                let o = float(a.offset);
                quote!(lane_add(#scaled, [#o; L]))
            };
            body.extend(quote!(let (#sn, #cn) = lane_sin_cos(#angle);));
        }
    }
    // A product used once beside an addition is fused into it, by `function.rs`'s rule.
    let product = |id: ExprId| fusable(ar, &uses, id);
    // Which additions fuse which product (decided first: the products come earlier).
    let mut fused: Vec<Option<(Product, ExprId)>> = vec![None; n];
    let mut consumed = vec![false; n];
    for i in 0..n {
        if let (true, Node::Add(a, b)) = (reach[i], ar.nodes()[i]) {
            let pick = product(a).map(|p| (p, a, b)).or_else(|| product(b).map(|p| (p, b, a)));
            if let Some((p, taken, other)) = pick {
                fused[i] = Some((p, other));
                consumed[taken.index()] = true;
                if let Node::Neg(m) = ar.node(taken) {
                    consumed[m.index()] = true;
                }
            }
        }
    }
    let local = |id: ExprId| -> TokenStream {
        match ar.node(id) {
            Node::Const(bits) => {
                let v = float(f64::from_bits(bits));
                quote!([#v; L])
            }
            Node::Var(v) => {
                let v = var_ident(v);
                quote!(#v)
            }
            _ => {
                let t = ident(&format!("t{}", id.index()));
                quote!(#t)
            }
        }
    };
    let mut locals = Vec::new();
    for i in 0..n {
        if !reach[i] || consumed[i] || matches!(ar.nodes()[i], Node::Const(_) | Node::Var(_)) {
            continue;
        }
        let value = match (ar.nodes()[i], fused[i]) {
            (Node::Add(..), Some(((negated, x, y), other))) => {
                let x = if negated {
                    let x = local(x);
                    quote!(lane_neg(#x))
                } else {
                    local(x)
                };
                let (y, other) = (local(y), local(other));
                quote!(lane_fma(#x, #y, #other))
            }
            (Node::Add(a, b), _) => {
                let (a, b) = (local(a), local(b));
                quote!(lane_add(#a, #b))
            }
            (Node::Mul(a, b), _) => {
                let (a, b) = (local(a), local(b));
                quote!(lane_mul(#a, #b))
            }
            (Node::Neg(a), _) => {
                let a = local(a);
                quote!(lane_neg(#a))
            }
            // A floating base's torque and gravity divide by the quaternion's squared norm:
            // the crate's `recip`, lane by lane (no helper of its own).
            (Node::Recip(a), _) => {
                let a = local(a);
                quote!(core::array::from_fn(|k| {
                    let d = #a[k];
                    core::hint::select_unpredictable(d > 0.0, 1.0 / d, f64::NAN)
                }))
            }
            (Node::Const(_) | Node::Var(_), _) => continue,
        };
        locals.push((ident(&format!("t{i}")), value));
    }
    body.extend(bindings(&locals));
    let result = roots.iter().map(|&r| local(r));
    body.extend(quote!([#(#result),*]));
    let lanes = Ty::Matrix { rows: Len::Dof, cols: Len::Lanes };
    let configuration = match dims.q() {
        Ty::Vector(rows) => Ty::Matrix { rows, cols: Len::Lanes },
        _ => lanes.clone(),
    };
    let mut args = vec![Arg::new("q", configuration)];
    if rates {
        args.push(Arg::new("qd", lanes.clone()));
        args.push(Arg::new("qdd", lanes.clone()));
    }
    Function {
        name: name.into(),
        doc: doc.into(),
        args,
        ret: lanes,
        body,
        public: true,
        lanes: true,
        family: Family::Lanes,
        cost: None,
    }
}
