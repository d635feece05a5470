//! The generated crate's `README.md`, and the example its crate docs run as a doctest.
//!
//! The README lists every public item of the emitted `lib.rs` (read from the parsed file
//! the formatter prints, so it lists exactly what is there), grouped by family, each with
//! the first line of its documentation.

use std::fmt::Write;

use crate::model::Robot;
use crate::pipeline::Compiled;
use crate::symbolic::FUNCTIONS;

use super::package::PackageOptions;

/// One public item of the generated crate.
#[derive(Debug, Clone)]
pub(crate) struct Item {
    name: String,
    /// `fn`, `const`, `struct` or `mod`.
    kind: &'static str,
    /// The first sentence of its doc comment.
    summary: String,
}

/// The public items of `file`, in file order.
pub(crate) fn items(file: &syn::File) -> Vec<Item> {
    let summary = |attrs: &[syn::Attribute]| -> String {
        let mut text = String::new();
        for a in attrs.iter().filter(|a| a.path().is_ident("doc")) {
            if let syn::Meta::NameValue(nv) = &a.meta
                && let syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) = &nv.value
            {
                let line = s.value();
                let line = line.trim();
                // The summary ends at the first paragraph, list or table.
                if line.is_empty() || line.starts_with("- ") || line.starts_with(['|', '#']) {
                    break;
                }
                if !text.is_empty() {
                    text.push(' ');
                }
                text.push_str(line);
            }
        }
        // The first sentence: up to a period followed by a space (or the end).
        match text.find(". ") {
            Some(end) => text[..=end].to_string(),
            None => text,
        }
    };
    let public = |v: &syn::Visibility| matches!(v, syn::Visibility::Public(_));
    file.items
        .iter()
        .filter_map(|item| {
            let (name, kind, attrs) = match item {
                syn::Item::Fn(f) if public(&f.vis) => (f.sig.ident.to_string(), "fn", &f.attrs),
                syn::Item::Const(c) if public(&c.vis) => (c.ident.to_string(), "const", &c.attrs),
                syn::Item::Struct(s) if public(&s.vis) => (s.ident.to_string(), "struct", &s.attrs),
                syn::Item::Mod(m) if public(&m.vis) => (m.ident.to_string(), "mod", &m.attrs),
                _ => return None,
            };
            Some(Item { summary: summary(attrs), name, kind })
        })
        .collect()
}

/// The family an item belongs to, in the README's order.
fn family(item: &Item) -> usize {
    match item.name.as_str() {
        "torque" | "gravity" | "inertia" | "coriolis" | "bias" => 1,
        "jacobian0" | "fkine" => 2,
        "torque_derivatives" | "coriolis_matrix" => 3,
        "forward_dynamics" | "inverse_inertia" | "forward_derivatives" => 4,
        "torque_lanes" | "gravity_lanes" => 5,
        "regressor" | "torque_with" | "base_parameters" => 6,
        "torque_culled" | "coefficients" | "torque_from" | "Coefficients" | "PAIRS" => 7,
        "na" => 8,
        _ if item.kind == "const" && item.name != "DOF" => 6,
        _ => 0,
    }
}

const FAMILIES: [&str; 9] = [
    "The model",
    "Dynamics",
    "Kinematics",
    "Derivatives",
    "Forward dynamics",
    "Many states at once (structure of arrays, each lane bit for bit the scalar function)",
    "Identification (the torque linear in the base parameters)",
    "Culled torque and split form (from the torque's sum of products)",
    "nalgebra",
];

/// Rust lines calling `torque`, `forward_dynamics`, `torque_derivatives` and
/// `torque_lanes` of the crate `krate`, checking what each promises.
pub(crate) fn example(krate: &str) -> String {
    format!(
        "use {krate}::{{DOF, forward_dynamics, torque, torque_derivatives, torque_lanes}};

let (q, qd, qdd) = ([0.1; DOF], [0.2; DOF], [0.3; DOF]);
let tau = torque(&q, &qd, &qdd); // M(q) qdd + C(q, qd) qd + G(q)
// Forward dynamics inverts it.
let back = forward_dynamics(&q, &qd, &tau);
let scale = qdd.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
assert!(back.iter().zip(&qdd).all(|(a, b)| (a - b).abs() <= 1e-6 * scale));
// ∂τ/∂q and ∂τ/∂qd, row = torque, column = variable.
let (dq, dqd) = torque_derivatives(&q, &qd, &qdd);
assert_eq!((dq.len(), dqd[0].len()), (DOF, DOF));
// Four states at once: lane 0 is the state above, bit for bit.
let lanes = |x: [f64; DOF]| x.map(|v| [v, 0.0, -v, 1.0]);
let many = torque_lanes::<4>(&lanes(q), &lanes(qd), &lanes(qdd));
assert!((0..DOF).all(|i| many[i][0] == tau[i]));
"
    )
}

/// The README.
pub(crate) fn readme(
    compiled: &Compiled,
    opts: &PackageOptions,
    header: &str,
    unexpanded: Option<&String>,
    items: &[Item],
) -> String {
    let robot: &Robot = &compiled.robot;
    let mut s = String::new();
    let _ = writeln!(s, "<!-- {header} -->");
    let _ = writeln!(s, "# {}\n", opts.name);
    let _ = writeln!(
        s,
        "Dynamics of the robot `{}` ({} joints, {}), generated by symdyn {} from `{}`.",
        robot.name,
        robot.dof(),
        super::package::kinds(robot),
        env!("CARGO_PKG_VERSION"),
        opts.source
    );
    if let Some(d) = &robot.description {
        let _ = writeln!(s, "\n{}", d.trim());
    }
    let _ = writeln!(
        s,
        "\nStraight-line `#![no_std]` Rust: no allocation, no indexing that could panic, each\n\
         `sin`/`cos` computed once, shared subexpressions bound to locals. No dependency: the\n\
         sines and cosines of all joint angles come from one branch-free, vectorisable kernel\n\
         (`src/trig.rs`, within 1 ulp for |q| ≤ 1.6e6 rad, NaN for non-finite angles), the same\n\
         bits with or without the default feature `std`. Units are SI; joint coordinates in\n\
         radians (revolute) or metres (prismatic); matrices are row-major arrays.\n"
    );
    let _ = writeln!(s, "```rust\n{}```\n", example(&opts.name));
    for (k, title) in FAMILIES.iter().enumerate() {
        let members: Vec<&Item> = items.iter().filter(|i| family(i) == k).collect();
        if members.is_empty() {
            continue;
        }
        let _ = writeln!(s, "## {title}\n");
        for i in members {
            let _ = writeln!(s, "- `{}` ({}): {}", i.name, i.kind, i.summary);
        }
        s.push('\n');
    }
    if let Some(e) = unexpanded {
        let _ = writeln!(
            s,
            "No `torque_culled`, `coefficients` or `torque_from`: they are written from the torque's\n\
             sum of products, and {e}.\n"
        );
    }
    s.push_str("| function | multiplications | additions | sin/cos |\n|---|---|---|---|\n");
    for f in FUNCTIONS {
        let c = compiled.ops(f);
        let _ = writeln!(s, "| `{f}` | {} | {} | {} |", c.mul, c.add, c.trig);
    }
    let _ = writeln!(
        s,
        "\n`cargo test` checks every function against symdyn's numeric reference engine at {}\nstates computed when the crate was generated. Regenerate with `{}`.",
        super::package::STATES,
        opts.command
    );
    s
}
