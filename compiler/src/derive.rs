//! `#[derive(Dynamics)]`: the work behind the `symdyn-macros` shim, testable as a function.
//!
//! ```text
//! #[derive(Dynamics)]
//! #[dynamics(model = "puma560.yaml")]   // relative to CARGO_MANIFEST_DIR; base/tip for URDF
//!                                       // (tip = "a", tip = "b" as --tip a --tip b),
//!                                       // allow_nonphysical = true as --allow-nonphysical,
//!                                       // friction = true as build --friction,
//!                                       // floating = true as --floating (URDF),
//!                                       // frames = ["a", "b"] (or "all") as --frames
//! struct Puma;
//! ```
//! expands to an inherent `impl Puma` with `DOF`, the six functions and the identification
//! family (`STANDARD_COUNT`, `BASE_COUNT`, `BASE_VALUES`, `BASE_NAMES`, `regressor`, `torque_with`,
//! `base_parameters`), an
//! `impl symdyn_runtime::{Dynamics, Kinematics, Derivatives}<N> for Puma`, an `impl symdyn_runtime::Parameterised<N, P>`,
//! and an `include_bytes!` of the model so that
//! editing it rebuilds the crate.

use std::path::{Path, PathBuf};

use proc_macro2::TokenStream;
use quote::quote;

use crate::emit::{Function, Item, Len, Style, Ty, render};
use crate::frontend::{ChainSelection, load};
use crate::pipeline::{CompileOptions, Compiled, Dags};

struct Attr {
    model: syn::LitStr,
    base: Option<String>,
    tips: Vec<String>,
    allow_nonphysical: bool,
    friction: bool,
    floating: bool,
    frames: crate::model::FrameSelection,
}

fn attribute(input: &syn::DeriveInput) -> syn::Result<Attr> {
    let mut found = None;
    for attr in input.attrs.iter().filter(|a| a.path().is_ident("dynamics")) {
        if found.is_some() {
            return Err(syn::Error::new_spanned(attr, "only one #[dynamics(...)] attribute"));
        }
        let (mut model, mut base, mut tips) = (None, None, Vec::new());
        let (mut allow_nonphysical, mut friction, mut floating) = (false, false, false);
        let mut frames = crate::model::FrameSelection::Tips;
        attr.parse_nested_meta(|meta| {
            let value = || -> syn::Result<syn::LitStr> { meta.value()?.parse() };
            if meta.path.is_ident("model") {
                model = Some(value()?);
            } else if meta.path.is_ident("base") {
                base = Some(value()?.value());
            } else if meta.path.is_ident("tip") {
                // Repeatable, as --tip: each one more link to keep.
                tips.push(value()?.value());
            } else if meta.path.is_ident("allow_nonphysical") {
                let flag: syn::LitBool = meta.value()?.parse()?;
                allow_nonphysical = flag.value;
            } else if meta.path.is_ident("friction") {
                let flag: syn::LitBool = meta.value()?.parse()?;
                friction = flag.value;
            } else if meta.path.is_ident("floating") {
                let flag: syn::LitBool = meta.value()?.parse()?;
                floating = flag.value;
            } else if meta.path.is_ident("frames") {
                // `frames = ["a", "b"]`, or `frames = "all"` / `"tips"` as --frames.
                let value = meta.value()?;
                frames = if value.peek(syn::LitStr) {
                    crate::model::FrameSelection::parse(&value.parse::<syn::LitStr>()?.value())
                } else {
                    let list: syn::ExprArray = value.parse()?;
                    let names = list.elems.iter().map(|e| match e {
                        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => Ok(s.value()),
                        other => Err(syn::Error::new_spanned(other, "expected a frame name, a string")),
                    });
                    crate::model::FrameSelection::Named(names.collect::<syn::Result<_>>()?)
                };
            } else {
                return Err(meta.error(
                    "expected `model`, `base`, `tip`, `allow_nonphysical`, `friction`, `floating` or `frames`",
                ));
            }
            Ok(())
        })?;
        let model = model.ok_or_else(|| {
            syn::Error::new_spanned(
                attr,
                "expected `model = \"path/to/robot.yaml\"` (relative to the crate's Cargo.toml)",
            )
        })?;
        found = Some(Attr { model, base, tips, allow_nonphysical, friction, floating, frames });
    }
    found.ok_or_else(|| {
        syn::Error::new_spanned(
            &input.ident,
            "#[derive(Dynamics)] needs #[dynamics(model = \"path/to/robot.yaml\")]",
        )
    })
}

/// Expands the derive for `input`, reading model paths relative to `manifest_dir`.
pub fn expand_derive(input: &syn::DeriveInput, manifest_dir: &Path) -> syn::Result<TokenStream> {
    let attr = attribute(input)?;
    let relative = attr.model.value();
    let path: PathBuf = manifest_dir.join(&relative);
    if !path.is_file() {
        return Err(syn::Error::new(
            attr.model.span(),
            format!(
                "model file `{relative}` not found (paths are relative to the directory of the crate's Cargo.toml)"
            ),
        ));
    }
    let selection = ChainSelection {
        base: attr.base.clone(),
        tips: attr.tips.clone(),
        allow_nonphysical: attr.allow_nonphysical,
        floating: attr.floating,
    };
    let robot = load(&path, &selection).map_err(|e| {
        // Name the file as the user wrote it, not by its absolute path.
        let shown = crate::ModelError { file: PathBuf::from(&relative), ..e };
        syn::Error::new(attr.model.span(), shown.to_string())
    })?;
    let options = CompileOptions {
        dags: Dags::Grouped,
        friction: attr.friction,
        frames: attr.frames.clone(),
    };
    let compiled = Compiled::new(&robot, &options)
        .map_err(|e| syn::Error::new(attr.model.span(), e.to_string()))?;
    let regressor = compiled.regressor.as_ref();
    let style = Style::Derive;
    let table = crate::emit::items(&compiled, style);
    let items = render(&table, style);
    let (n, nq) = (robot.nv(), robot.nq());
    let floating = robot.floating.is_some();
    let ident = &input.ident;
    let (impl_generics, ty_generics, where_clause) = input.generics.split_for_impl();
    let absolute = path.canonicalize().unwrap_or(path).to_string_lossy().into_owned();
    let doc = if floating {
        format!(
            "Number of velocity coordinates of `{}` (from `{relative}`): the floating base's six and one per joint.",
            robot.name
        )
    } else {
        format!("Number of joints of `{}` (from `{relative}`).", robot.name)
    };
    let params = regressor.map_or(0, |r| r.base.len());
    let mut joint_names: Vec<String> = robot.independent().iter().map(|j| j.name.clone()).collect();
    if floating {
        joint_names.insert(0, "root_joint".into());
    }
    let names = joint_names.len();
    // A kinematics-only model's table has no `forward_dynamics` or `inverse_inertia`: the
    // trait's own (NaN for its singular `M`) stand in, and there is no `Derivatives` impl.
    let invertible = compiled.has_inverse_inertia();
    let methods = |names: &[(&str, Returns)]| -> syn::Result<TokenStream> {
        names
            .iter()
            .filter(|(name, _)| {
                invertible
                    || table.iter().any(|i| matches!(i, Item::Function(f) if f.name == *name))
            })
            .map(|&(name, result)| {
                let f = table
                    .iter()
                    .find_map(|i| match i {
                        Item::Function(f) if f.name == name => Some(f),
                        _ => None,
                    })
                    .ok_or_else(|| {
                        syn::Error::new(
                            attr.model.span(),
                            format!("symdyn emitted no `{name}` (a bug)"),
                        )
                    })?;
                Ok(method(f, result, Sizes { n, nq, params }))
            })
            .collect()
    };
    let [dynamics, kinematics, derivatives] =
        [&DYNAMICS[..], &KINEMATICS, &DERIVATIVES].map(methods);
    let (dynamics, kinematics, derivatives) = (dynamics?, kinematics?, derivatives?);
    // The trait parameters: `<N>` on a fixed base, `<N, NQ>` on a floating one.
    let shape = if floating { quote!(#n, #nq) } else { quote!(#n) };
    let frames = if compiled.dynamics.frames.is_empty() {
        quote!()
    } else {
        let methods = methods(&FRAMES)?;
        quote! {
            impl #impl_generics ::symdyn_runtime::Frames<#shape> for #ident #ty_generics #where_clause {
                fn frame_count(&self) -> usize {
                    <Self>::FRAMES.len()
                }
                fn frame_name(&self, frame: usize) -> Option<&str> {
                    <Self>::FRAMES.get(frame).copied()
                }
                #methods
            }
        }
    };
    let derivatives = if invertible {
        quote! {
            impl #impl_generics ::symdyn_runtime::Derivatives<#shape> for #ident #ty_generics #where_clause {
                #derivatives
            }
        }
    } else {
        quote!()
    };
    let parameters = if floating { quote!(#n, #params, #nq) } else { quote!(#n, #params) };
    let parameterised = match regressor {
        Some(_) => {
            let methods = methods(&PARAMETERISED)?;
            quote! {
                impl #impl_generics ::symdyn_runtime::Parameterised<#parameters> for #ident #ty_generics #where_clause {
                    const BASE_VALUES: [f64; #params] = <Self>::BASE_VALUES;
                    const BASE_IS_FRICTION: [bool; #params] = <Self>::BASE_IS_FRICTION;
                    #methods
                }
            }
        }
        None => quote!(),
    };
    let floating_doc = if floating {
        "Whether the base is floating (a free-flyer joint at the root): this one is, its coordinates first."
    } else {
        "Whether the base is floating (a free-flyer joint at the root); this one is fixed."
    };
    Ok(quote! {
        impl #impl_generics #ident #ty_generics #where_clause {
            #[doc = #doc]
            pub const DOF: usize = #n;
            /// Number of configuration coordinates (the length of `q`).
            pub const NQ: usize = #nq;
            /// Number of velocity coordinates (the length of `qd`, `qdd` and the torques).
            pub const NV: usize = #n;
            #[doc = #floating_doc]
            pub const FLOATING: bool = #floating;
            /// The joints' names, in coordinate order (as the model file names them; a
            /// floating base first, as `root_joint`, for its seven and six coordinates).
            pub const JOINT_NAMES: [&'static str; #names] = [#(#joint_names),*];
            #items
        }
        impl #impl_generics ::symdyn_runtime::Dynamics<#shape> for #ident #ty_generics #where_clause {
            #dynamics
        }
        impl #impl_generics ::symdyn_runtime::Kinematics<#shape> for #ident #ty_generics #where_clause {
            #kinematics
        }
        #frames
        #derivatives
        #parameterised
        // Rebuild when the model file changes.
        const _: &[u8] = include_bytes!(#absolute);
    })
}

/// What a trait method returns: the associated function's result, or its tuple as the
/// runtime's named struct (`TorqueDerivatives { dq, dqd }`).
#[derive(Clone, Copy)]
enum Returns {
    Same,
    Named(&'static str, &'static [&'static str]),
}

const TORQUE_DERIVATIVES: Returns = Returns::Named("TorqueDerivatives", &["dq", "dqd"]);

/// The table's functions each runtime trait takes, in the traits' order.
const DYNAMICS: [(&str, Returns); 7] = [
    ("torque", Returns::Same),
    ("inertia", Returns::Same),
    ("gravity", Returns::Same),
    ("coriolis", Returns::Same),
    ("bias", Returns::Same),
    ("forward_dynamics", Returns::Same),
    ("inverse_inertia", Returns::Same),
];
const KINEMATICS: [(&str, Returns); 2] = [("jacobian0", Returns::Same), ("fkine", Returns::Same)];
const DERIVATIVES: [(&str, Returns); 3] = [
    ("torque_derivatives", TORQUE_DERIVATIVES),
    ("coriolis_matrix", Returns::Same),
    (
        "forward_derivatives",
        Returns::Named("ForwardDerivatives", &["dq", "dqd", "inverse_inertia"]),
    ),
];
const FRAMES: [(&str, Returns); 3] = [
    ("frame_pose", Returns::Same),
    ("frame_jacobian", Returns::Same),
    ("frame_jdot_qd", Returns::Same),
];
const PARAMETERISED: [(&str, Returns); 3] = [
    ("torque_with", Returns::Same),
    ("torque_with_derivatives", TORQUE_DERIVATIVES),
    ("regressor", Returns::Same),
];

/// The model's numbers: `DOF` (the velocity coordinates), `NQ`, `BASE_COUNT`.
#[derive(Clone, Copy)]
struct Sizes {
    n: usize,
    nq: usize,
    params: usize,
}

/// A length with the model's numbers.
fn concrete(len: Len, sizes: Sizes) -> TokenStream {
    let Sizes { n, nq, params } = sizes;
    match len {
        Len::Dof => quote!(#n),
        Len::Nq => quote!(#nq),
        Len::BaseCount => quote!(#params),
        // Inside the trait impls: `Self::STANDARD_COUNT` (the type's own constant), `L`, a number.
        other => other.tokens(Style::Derive),
    }
}

/// A type with the model's numbers.
fn concrete_ty(ty: &Ty, sizes: Sizes) -> TokenStream {
    match ty {
        Ty::Vector(len) => {
            let len = concrete(*len, sizes);
            quote!([f64; #len])
        }
        Ty::Matrix { rows, cols } => {
            let (r, c) = (concrete(*rows, sizes), concrete(*cols, sizes));
            quote!([[f64; #c]; #r])
        }
        Ty::Tuple(m) => {
            let m = m.iter().map(|(_, t)| concrete_ty(t, sizes));
            quote!((#(#m),*))
        }
        Ty::Named(_) | Ty::Scalar | Ty::Index => ty.tokens(Style::Crate),
        Ty::Reference => ty.tokens(Style::Derive),
    }
}

/// The trait method forwarding to the associated function `f`.
fn method(f: &Function, result: Returns, sizes: Sizes) -> TokenStream {
    let n = sizes.n;
    let name = quote::format_ident!("{}", f.name);
    let args: Vec<_> = f.args.iter().map(|a| quote::format_ident!("{}", a.name)).collect();
    let types = f.args.iter().map(|a| {
        let ty = concrete_ty(&a.ty, sizes);
        if a.ty.by_value() { ty } else { quote!(&#ty) }
    });
    let call = quote!(<Self>::#name(#(#args),*));
    let (ret, body) = match result {
        Returns::Same => (concrete_ty(&f.ret, sizes), call),
        Returns::Named(ty, fields) => {
            let (ty, fields) = (
                quote::format_ident!("{ty}"),
                fields.iter().map(|x| quote::format_ident!("{x}")).collect::<Vec<_>>(),
            );
            (
                quote!(::symdyn_runtime::#ty<#n>),
                quote! {
                    let (#(#fields),*) = #call;
                    ::symdyn_runtime::#ty { #(#fields),* }
                },
            )
        }
    };
    quote! {
        fn #name(&self, #(#args: #types),*) -> #ret {
            #body
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    #[test]
    fn the_expansion_holds_the_emitted_functions_and_the_trait_impl() {
        let input: syn::DeriveInput =
            syn::parse_quote! { #[dynamics(model = "robots/planar2.yaml")] struct Arm; };
        let out = expand_derive(&input, &root()).unwrap().to_string();
        let robot = load(&root().join("robots/planar2.yaml"), &ChainSelection::default()).unwrap();
        // What it emits: the customised recursion (base parameters folded in).
        let options = CompileOptions { dags: Dags::Grouped, friction: false, ..Default::default() };
        let compiled = Compiled::new(&robot, &options).unwrap();
        let regressor = compiled.regressor.as_ref().unwrap();
        let items =
            render(&crate::emit::contract(&compiled.dynamics, Style::Derive), Style::Derive);
        assert!(out.contains(&items.to_string()), "the contract functions, token for token");
        assert!(out.contains("pub const DOF : usize = 2usize"));
        assert!(out.contains("impl :: symdyn_runtime :: Dynamics < 2usize > for Arm"));
        assert!(out.contains("fn torque (& self , q : & [f64 ; 2usize]"), "methods on &self");
        assert!(out.contains("< Self > :: torque (q , qd , qdd)"), "calling the inherent items");
        let p = regressor.base.len();
        let wanted = [
            format!("impl :: symdyn_runtime :: Parameterised < 2usize , {p}usize > for Arm"),
            format!("const BASE_VALUES : [f64 ; {p}usize] = < Self > :: BASE_VALUES"),
            format!("const BASE_IS_FRICTION : [bool ; {p}usize] = < Self > :: BASE_IS_FRICTION"),
        ];
        for w in &wanted {
            assert!(out.contains(w.as_str()), "{w}");
        }
        assert!(out.contains("< Self > :: torque_with (p , q , qd , qdd)"));
        assert!(out.contains("< Self > :: regressor (q , qd , qdd)"));
        assert!(out.contains("include_bytes !"));
    }

    #[test]
    fn tip_may_be_given_several_times_as_the_cli_flag() {
        let input: syn::DeriveInput = syn::parse_quote! {
            #[dynamics(model = "robots/hand3.urdf", tip = "f1_tip", base = "base", tip = "f2_tip")]
            struct Hand;
        };
        let attr = attribute(&input).unwrap();
        assert_eq!(attr.tips, ["f1_tip", "f2_tip"]);
        assert_eq!(attr.base.as_deref(), Some("base"));
        let none: syn::DeriveInput =
            syn::parse_quote! { #[dynamics(model = "robots/hand3.urdf")] struct Hand; };
        assert!(attribute(&none).unwrap().tips.is_empty());
    }

    #[test]
    fn errors_point_at_the_attribute_with_the_model_error() {
        let cases: Vec<(syn::DeriveInput, &str)> = vec![
            (syn::parse_quote! { struct A; }, "needs #[dynamics"),
            (syn::parse_quote! { #[dynamics(modle = "x.yaml")] struct A; }, "expected `model`"),
            (syn::parse_quote! { #[dynamics(model = "robots/none.yaml")] struct A; }, "not found"),
            (
                syn::parse_quote! { #[dynamics(model = "robots/puma560.urdf", tip = "nope")] struct A; },
                "--tip",
            ),
        ];
        for (input, want) in cases {
            let err = expand_derive(&input, &root()).unwrap_err().to_string();
            assert!(err.contains(want), "{err}");
        }
    }
}
