//! Lane-parallel versions of `torque` and `gravity` (structure of arrays): every joint
//! variable is a `[f64; L]` of `L` states, every node of the DAG one statement over the
//! lanes, written as loops over fixed-length arrays that LLVM vectorises on stable Rust.
//!
//! A lane computes exactly what the scalar function computes: the same nodes in the same
//! order, and a product fused into an addition (`fma`) exactly where `function.rs` fuses
//! it (a product used once, beside an addition), so lane `k` of `torque_lanes` is
//! bit-identical to `torque` of state `k`.

use std::fmt::Write;

use super::Style;
use super::function::{fusable, var_name};
use crate::expr::{Arena, ExprId, Node, Var};
use crate::symbolic::SymbolicDynamics;

/// The lane helpers (private to the crate) and `torque_lanes`, `gravity_lanes`.
pub(crate) fn items(d: &SymbolicDynamics, style: &Style) -> String {
    let mut s = HELPERS.replace("{fma}", style.fma()).replace("{sin_cos}", style.sin_cos());
    s.push_str(&function(
        &d.arena,
        "torque_lanes",
        "`torque` of `L` states at once (structure of arrays: `q[j][k]` is joint `j` of state\n`k`); lane `k` of the result is bit for bit `torque` of state `k`.",
        &d.torque,
        true,
        &d.offsets,
        style,
    ));
    s.push_str(&function(
        &d.arena,
        "gravity_lanes",
        "`gravity` of `L` states at once (structure of arrays); lane `k` is bit for bit\n`gravity` of state `k`.",
        &d.gravity,
        false,
        &d.offsets,
        style,
    ));
    s
}

const HELPERS: &str = r#"
/// `a + b` lane by lane.
#[inline(always)]
#[rustfmt::skip]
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
fn lane_fma<const L: usize>(a: [f64; L], b: [f64; L], c: [f64; L]) -> [f64; L] {
    let mut out = c;
    for ((x, y), z) in out.iter_mut().zip(a).zip(b) {
        *x = {fma}(y, z, *x);
    }
    out
}

/// `(sin, cos)` of each lane: the crate's kernel, elementwise, over the lanes.
#[inline(always)]
#[rustfmt::skip]
fn lane_sin_cos<const L: usize>(a: [f64; L]) -> ([f64; L], [f64; L]) {
    {sin_cos}(a)
}
"#;

/// A product `(negated, x, y)`: `x * y`, or `-(x * y)` when `negated`.
type Product = (bool, ExprId, ExprId);

fn function(
    ar: &Arena,
    name: &str,
    doc: &str,
    roots: &[ExprId],
    rates: bool,
    offsets: &[f64],
    style: &Style,
) -> String {
    let n = ar.len();
    let dof = style.dof();
    let vis = style.vis();
    let (reach, uses) = crate::expr::reach(ar, roots);
    let vars: std::collections::BTreeSet<Var> = (0..n)
        .filter(|&i| reach[i])
        .filter_map(|i| match ar.nodes()[i] {
            Node::Var(v) => Some(v),
            _ => None,
        })
        .collect();
    let used = |v: Var| vars.contains(&v);
    let mut body = String::new();
    let unpack = |body: &mut String, array: &str, has: &dyn Fn(usize) -> bool, prefix: &str| {
        let items: Vec<String> = (0..offsets.len())
            .map(|j| if has(j) { format!("{prefix}{}", j + 1) } else { "_".into() })
            .collect();
        let _ = writeln!(body, "let [{}] = *{array};", items.join(", "));
    };
    unpack(
        &mut body,
        "q",
        &|j| used(Var::Sin(j as u8)) || used(Var::Cos(j as u8)) || used(Var::Q(j as u8)),
        "q",
    );
    if rates {
        unpack(&mut body, "qd", &|j| used(Var::Qd(j as u8)), "qd");
        unpack(&mut body, "qdd", &|j| used(Var::Qdd(j as u8)), "qdd");
    }
    for (j, offset) in offsets.iter().enumerate() {
        let (s, c) = (used(Var::Sin(j as u8)), used(Var::Cos(j as u8)));
        if s || c {
            let sn = if s { format!("s{}", j + 1) } else { "_".into() };
            let cn = if c { format!("c{}", j + 1) } else { "_".into() };
            let angle = if *offset == 0.0 {
                format!("q{}", j + 1)
            } else {
                format!("lane_add(q{}, [{offset:?}; L])", j + 1)
            };
            let _ = writeln!(body, "let ({sn}, {cn}) = lane_sin_cos({angle});");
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
    let local = |id: ExprId| -> String {
        match ar.node(id) {
            Node::Const(bits) => format!("[{:?}; L]", f64::from_bits(bits)),
            Node::Var(v) => var_name(v),
            _ => format!("t{}", id.index()),
        }
    };
    for i in 0..n {
        if !reach[i] || consumed[i] || matches!(ar.nodes()[i], Node::Const(_) | Node::Var(_)) {
            continue;
        }
        let text = match (ar.nodes()[i], fused[i]) {
            (Node::Add(..), Some(((negated, x, y), other))) => {
                let x = if negated { format!("lane_neg({})", local(x)) } else { local(x) };
                format!("lane_fma({x}, {}, {})", local(y), local(other))
            }
            (Node::Add(a, b), _) => format!("lane_add({}, {})", local(a), local(b)),
            (Node::Mul(a, b), _) => format!("lane_mul({}, {})", local(a), local(b)),
            (Node::Neg(a), _) => format!("lane_neg({})", local(a)),
            // Never reached: the lanes are torque and gravity, which do not divide.
            (Node::Recip(a), _) => format!("lane_recip({})", local(a)),
            (Node::Const(_) | Node::Var(_), _) => continue,
        };
        let _ = writeln!(body, "let t{i} = {text};");
    }
    let result: Vec<String> = roots.iter().map(|&r| local(r)).collect();
    let _ = writeln!(body, "[{}]", result.join(", "));
    let params = if rates {
        format!("q: &[[f64; L]; {dof}], qd: &[[f64; L]; {dof}], qdd: &[[f64; L]; {dof}]")
    } else {
        format!("q: &[[f64; L]; {dof}]")
    };
    let doc: String = doc.lines().map(|l| format!("/// {l}\n")).collect();
    format!(
        "\n{doc}#[must_use]\n#[rustfmt::skip]\n{vis} fn {name}<const L: usize>({params}) -> [[f64; L]; {dof}] {{\n{body}}}\n"
    )
}
