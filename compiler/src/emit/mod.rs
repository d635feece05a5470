//! Emitters: the factored DAGs as Rust source — free functions of a standalone `no_std`
//! crate (`symdyn build`), or associated functions inside an `impl` (the derive macro).
//!
//! Emission is deterministic: it walks the arena in index order and formats with
//! `prettyplease`, so the same model gives byte-identical source.

mod derivatives;
mod extras;
mod friction;
mod function;
mod item;
mod lanes;
mod nalgebra;
mod package;
mod readme;
mod reference;
mod regressor;

pub use extras::Culled;
pub use function::Style;
pub use package::{GeneratedCrate, MARKER, PackageOptions, package};

use function::{Extra, Inputs, Shape, Spec};
pub(crate) use item::{Family, Function, Item, Len, Ty, render};

use crate::pipeline::Compiled;
use crate::symbolic::SymbolicDynamics;

/// A file formatted as every emitted file is: prettyplease, then a blank line between items.
fn format_file(file: &syn::File) -> String {
    space_items(&prettyplease::unparse(file))
}

/// A blank line between top-level items (prettyplease leaves none), and between the items
/// of an inline module that start with a doc comment or `#[test]`.
fn space_items(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 256);
    let mut previous = "";
    for line in text.lines() {
        let item_start = !line.starts_with([' ', '}', ')', ']']) && !line.is_empty();
        let previous_ended =
            previous == "}" || (previous.ends_with(';') && !previous.starts_with([' ', '/']));
        let after_inner_attr = previous.starts_with("#![") || previous == ")]";
        let indent = line.len() - line.trim_start().len();
        let nested_item = indent > 0
            && (line.trim_start().starts_with("///") || line.trim_start() == "#[test]")
            && previous.len() - previous.trim_start().len() == indent
            && (previous.trim_start() == "}" || previous.ends_with(';'));
        if nested_item
            || (item_start
                && (previous_ended || after_inner_attr)
                && !line.starts_with("//!")
                && !line.starts_with("#!["))
        {
            out.push('\n');
        }
        out.push_str(line);
        out.push('\n');
        previous = line;
    }
    out
}

/// The contract functions in `style`: the six, and `bias`.
pub(crate) fn contract(dynamics: &SymbolicDynamics, style: Style) -> Vec<Item> {
    let n = dynamics.dof();
    let flat = |m: &Vec<Vec<crate::expr::ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let all = |qd, qdd| Inputs { qd, qdd, tau: false, params: None };
    let (dynamics_, kinematics) = (Family::Dynamics, Family::Kinematics);
    let list = [
        (
            "torque",
            "Joint torques `M(q) qdd + C(q, qd) qd + G(q)` by recursive Newton–Euler, the\nreflected motor armature included, friction not.",
            all(true, true),
            dynamics.torque.clone(),
            Shape::Vector,
            dynamics_,
        ),
        (
            "gravity",
            "Gravity torques `G(q)`.",
            all(false, false),
            dynamics.gravity.clone(),
            Shape::Vector,
            dynamics_,
        ),
        (
            "inertia",
            "The joint-space inertia matrix `M(q)`, armature included (symmetric).",
            all(false, false),
            flat(&dynamics.inertia),
            Shape::Square,
            dynamics_,
        ),
        (
            "coriolis",
            "Coriolis and centripetal torques `C(q, qd) qd`.",
            all(true, false),
            dynamics.coriolis.clone(),
            Shape::Vector,
            dynamics_,
        ),
        (
            "bias",
            "The bias torques `C(q, qd) qd + G(q)` (Pinocchio's `nonLinearEffects`): `torque` at\nzero acceleration, from one pass.",
            all(true, false),
            dynamics.bias.clone(),
            Shape::Vector,
            dynamics_,
        ),
        (
            "jacobian0",
            "The manipulator Jacobian of the tool-frame origin in world axes, rows\n`vx vy vz wx wy wz`.",
            all(false, false),
            flat(&dynamics.jacobian0),
            Shape::Jacobian,
            kinematics,
        ),
        (
            "fkine",
            "Forward kinematics: the world → tool transform, homogeneous.",
            all(false, false),
            flat(&dynamics.fkine),
            Shape::Homogeneous,
            kinematics,
        ),
    ];
    list.into_iter()
        .map(|(name, doc, inputs, roots, shape, family)| {
            let c = dynamics.ops(name);
            let doc = format!(
                "{doc}\n\nCost: {} multiplications, {} additions, {} sin/cos.",
                c.mul, c.add, c.trig
            );
            let spec = Spec {
                name,
                doc,
                inputs,
                roots,
                shape,
                extra: Extra::default(),
                family,
                cost: Some(c),
            };
            Item::Function(function::emit(&dynamics.arena, &spec, n, &dynamics.offsets, style))
        })
        .collect()
}

/// The operation counts `symdyn ops` lists, in the table's order: every function of the
/// derive's table (the crate's without the lanes, the sum-of-products forms and `na`) that
/// has one.
pub(crate) fn costs(compiled: &Compiled) -> Vec<(&'static str, crate::expr::OpCount)> {
    items(compiled, Style::Derive)
        .iter()
        .filter_map(|i| match i {
            Item::Function(f) => Some((f.name, f.cost?)),
            Item::Other { .. } => None,
        })
        .collect()
}

/// Every item the pipeline's DAGs give in `style`, in the crate's order: the contract
/// functions, the lanes (crate only), the identification family and the derivative family.
/// (The identification family only when the model was compiled with
/// [`Dags::Grouped`](crate::Dags::Grouped).)
pub(crate) fn items(compiled: &Compiled, style: Style) -> Vec<Item> {
    let mut items = contract(&compiled.dynamics, style);
    if style == Style::Crate {
        items.extend(lanes::items(&compiled.dynamics, style));
    }
    if let Some(regressor) = &compiled.regressor {
        items.extend(regressor::items(regressor, style));
    }
    items.extend(derivatives::items(compiled, style));
    items
}
