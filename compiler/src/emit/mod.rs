//! Emitters: the factored DAGs as Rust source — free functions of a standalone `no_std`
//! crate (`symdyn build`), or associated functions inside an `impl` (the derive macro).
//!
//! Emission is deterministic: it walks the arena in index order and formats with
//! `prettyplease`, so the same model gives byte-identical source.

mod capi;
mod configuration;
mod derivatives;
mod extras;
mod frames;
mod friction;
mod function;
mod item;
mod lanes;
mod nalgebra;
mod package;
mod python;
mod readme;
mod reference;
mod regressor;

pub use extras::Culled;
pub use function::Style;
pub use package::{GeneratedCrate, MARKER, PackageOptions, package};

pub(crate) use derivatives::composes_forward_derivatives;
use function::{Dims, Extra, Inputs, Shape, Spec};
pub(crate) use item::{Family, Function, Item, Len, Ty, render};

use crate::pipeline::Compiled;
use crate::symbolic::SymbolicDynamics;

/// A file formatted as every emitted file is: its inner attributes, then each item laid out
/// by prettyplease on its own with a blank line between items (consecutive `use`s kept
/// together); an inline module's items the same way, one level in. The spacing is the
/// items', not a reading of the lines.
fn format_file(file: &syn::File) -> String {
    let mut out = prettyplease::unparse(&syn::File {
        shebang: None,
        attrs: file.attrs.clone(),
        items: Vec::new(),
    });
    if !out.is_empty() && !out.ends_with('\n') {
        out.push('\n');
    }
    out.push_str(&format_items(&file.items, !out.is_empty()));
    out
}

/// `items` one after another, each laid out alone; `after` when something precedes them.
fn format_items(items: &[syn::Item], after: bool) -> String {
    let mut out = String::new();
    let mut previous: Option<&syn::Item> = None;
    for item in items {
        let uses = matches!((previous, item), (Some(syn::Item::Use(_)), syn::Item::Use(_)));
        if (previous.is_some() || after) && !uses {
            out.push('\n');
        }
        out.push_str(&format_item(item));
        previous = Some(item);
    }
    out
}

/// One item; an inline module's body through [`format_items`], indented.
fn format_item(item: &syn::Item) -> String {
    let alone = |item: syn::Item| {
        prettyplease::unparse(&syn::File { shebang: None, attrs: Vec::new(), items: vec![item] })
    };
    let syn::Item::Mod(module) = item else { return alone(item.clone()) };
    let Some((brace, items)) = &module.content.as_ref().filter(|(_, items)| !items.is_empty())
    else {
        return alone(item.clone());
    };
    let shell = alone(syn::Item::Mod(syn::ItemMod {
        content: Some((*brace, Vec::new())),
        ..module.clone()
    }));
    let inner_attributes = module.attrs.iter().any(|a| matches!(a.style, syn::AttrStyle::Inner(_)));
    let body: String = format_items(items, inner_attributes)
        .lines()
        .map(|line| if line.is_empty() { "\n".to_string() } else { format!("    {line}\n") })
        .collect();
    match shell.strip_suffix("{}\n") {
        Some(head) => format!("{head}{{\n{body}}}\n"),
        None => {
            let head = shell.strip_suffix("}\n").unwrap_or(&shell);
            format!("{head}{body}}}\n")
        }
    }
}

/// The contract functions in `style`: the six, `bias`, and the mass family.
pub(crate) fn contract(dynamics: &SymbolicDynamics, style: Style) -> Vec<Item> {
    let flat = |m: &Vec<Vec<crate::expr::ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let all = |qd, qdd| Inputs { qd, qdd, tau: false, params: None };
    let (dynamics_, kinematics, mass) = (Family::Dynamics, Family::Kinematics, Family::Mass);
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
        (
            "com",
            "The centre of mass of the moving bodies (a floating base's own included) in the\nworld, m (Pinocchio's `centerOfMass`).",
            all(false, false),
            dynamics.mass.com.clone(),
            Shape::Point,
            mass,
        ),
        (
            "com_jacobian",
            "The centre of mass's Jacobian, 3 × `DOF`: `com_velocity(q, qd) = J qd` (Pinocchio's\n`jacobianCenterOfMass`; a floating base's columns along `integrate`).",
            all(false, false),
            flat(&dynamics.mass.com_jacobian),
            Shape::PointJacobian,
            mass,
        ),
        (
            "com_velocity",
            "The centre of mass's velocity in the world, m/s.",
            all(true, false),
            dynamics.mass.com_velocity.clone(),
            Shape::Point,
            mass,
        ),
        (
            "kinetic_energy",
            "The kinetic energy `½ qdᵀ M(q) qd`, J, the motors' rotors (armature) included.",
            all(true, false),
            vec![dynamics.mass.kinetic_energy],
            Shape::Scalar,
            mass,
        ),
        (
            "potential_energy",
            "The potential energy `−m gᵀ com(q)`, J (zero with the centre of mass at the\nworld's origin; Pinocchio's `computePotentialEnergy`).",
            all(false, false),
            vec![dynamics.mass.potential_energy],
            Shape::Scalar,
            mass,
        ),
        (
            "centroidal_map",
            "The centroidal momentum matrix `A_G`, 6 × `DOF` (Pinocchio's `computeCentroidalMap`):\n`A_G qd` is the robot's linear momentum, then its angular momentum about the centre of\nmass, in world axes (the motors' rotors are not bodies here).",
            all(false, false),
            flat(&dynamics.centroidal.map),
            Shape::Jacobian,
            mass,
        ),
        (
            "centroidal_bias",
            "`Ȧ_G qd`, the rate of the centroidal momentum at `qdd = 0` (Pinocchio's\n`computeCentroidalMapTimeVariation` times `v`): `ḣ_G = A_G qdd + centroidal_bias`.",
            all(true, false),
            dynamics.centroidal.bias.clone(),
            Shape::Twist,
            mass,
        ),
        (
            "centroidal_inertia",
            "The composite rigid-body inertia at the centre of mass in world axes, 6 × 6,\n`[m 1, 0; 0, I_G]` (Pinocchio's `data.Ig` after `ccrba`).",
            all(false, false),
            flat(&dynamics.centroidal.inertia),
            Shape::Spatial,
            mass,
        ),
    ];
    let total = dynamics.mass.total;
    let total_mass = Item::constant(
        "TOTAL_MASS",
        "The total mass of the moving bodies (a floating base's own included), kg.",
        quote::quote!(f64),
        item::float(total),
        mass,
    );
    let functions = list.into_iter().map(|(name, doc, inputs, roots, shape, family)| {
        let c = dynamics.ops(name);
        let doc = format!(
            "{doc}\n\nCost: {} multiplications, {} additions, {} sin/cos.",
            c.mul, c.add, c.trig
        );
        let spec = Spec {
            name: name.into(),
            doc,
            inputs,
            roots,
            shape,
            extra: Extra::default(),
            family,
            cost: Some(c),
        };
        Item::Function(function::emit(
            &dynamics.arena,
            &spec,
            Dims::of(dynamics),
            &dynamics.angles,
            style,
        ))
    });
    let mut items: Vec<Item> = functions.collect();
    // The mass family's constant before its functions.
    let at = items.iter().position(|i| i.entry().is_some_and(|e| e.3 == mass)).unwrap_or(0);
    items.insert(at, total_mass);
    items
}

/// The operation counts `symdyn ops` lists, in the table's order: every function of the
/// derive's table (the crate's without the lanes, the sum-of-products forms and `na`) that
/// has one.
pub(crate) fn costs(compiled: &Compiled) -> Vec<(String, crate::expr::OpCount)> {
    items(compiled, Style::Derive)
        .into_iter()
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
    items.extend(frames::items(compiled, style));
    if style == Style::Crate {
        items.extend(lanes::items(&compiled.dynamics, style));
    }
    if let Some(regressor) = &compiled.regressor {
        items.extend(regressor::items(regressor, style));
    }
    items.extend(derivatives::items(compiled, style));
    items.extend(configuration::items(compiled, style));
    items
}

#[cfg(test)]
mod tests {
    #[test]
    fn items_are_spaced_by_what_they_are() {
        let file: syn::File = syn::parse_quote! {
            #![no_std]
            use a::b;
            use c::d;
            /// One.
            pub fn one() {}
            const TWO: u8 = 2;
            pub mod inner {
                #![allow(unused)]
                use e::f;
                pub fn three() {}
                #[test]
                fn four() {}
            }
            mod empty {}
        };
        let want = "#![no_std]\n\nuse a::b;\nuse c::d;\n\n/// One.\npub fn one() {}\n\nconst TWO: u8 = 2;\n\npub mod inner {\n    #![allow(unused)]\n\n    use e::f;\n\n    pub fn three() {}\n\n    #[test]\n    fn four() {}\n}\n\nmod empty {}\n";
        assert_eq!(super::format_file(&file), want);
    }
}
