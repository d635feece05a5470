//! `#[derive(Dynamics)]`: the work behind the `symdyn-macros` shim, testable as a function.
//!
//! ```text
//! #[derive(Dynamics)]
//! #[dynamics(model = "puma560.yaml")]   // relative to CARGO_MANIFEST_DIR; base/tip for URDF,
//!                                       // allow_nonphysical = true as --allow-nonphysical
//! struct Puma;
//! ```
//! expands to an inherent `impl Puma` with `DOF` and the six functions, an
//! `impl symdyn_runtime::Dynamics<N> for Puma`, and an `include_bytes!` of the model so that
//! editing it rebuilds the crate.

use std::path::{Path, PathBuf};

use proc_macro2::TokenStream;
use quote::quote;

use crate::emit::{Style, functions};
use crate::frontend::{ChainSelection, load};
use crate::symbolic::SymbolicDynamics;

struct Attr {
    model: syn::LitStr,
    base: Option<String>,
    tip: Option<String>,
    allow_nonphysical: bool,
}

fn attribute(input: &syn::DeriveInput) -> syn::Result<Attr> {
    let mut found = None;
    for attr in input.attrs.iter().filter(|a| a.path().is_ident("dynamics")) {
        if found.is_some() {
            return Err(syn::Error::new_spanned(attr, "only one #[dynamics(...)] attribute"));
        }
        let (mut model, mut base, mut tip, mut allow_nonphysical) = (None, None, None, false);
        attr.parse_nested_meta(|meta| {
            let value = || -> syn::Result<syn::LitStr> { meta.value()?.parse() };
            if meta.path.is_ident("model") {
                model = Some(value()?);
            } else if meta.path.is_ident("base") {
                base = Some(value()?.value());
            } else if meta.path.is_ident("tip") {
                tip = Some(value()?.value());
            } else if meta.path.is_ident("allow_nonphysical") {
                let flag: syn::LitBool = meta.value()?.parse()?;
                allow_nonphysical = flag.value;
            } else {
                return Err(meta.error("expected `model`, `base`, `tip` or `allow_nonphysical`"));
            }
            Ok(())
        })?;
        let model = model.ok_or_else(|| {
            syn::Error::new_spanned(
                attr,
                "expected `model = \"path/to/robot.yaml\"` (relative to the crate's Cargo.toml)",
            )
        })?;
        found = Some(Attr { model, base, tip, allow_nonphysical });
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
        tip: attr.tip.clone(),
        allow_nonphysical: attr.allow_nonphysical,
    };
    let robot = load(&path, &selection).map_err(|e| {
        // Name the file as the user wrote it, not by its absolute path.
        let shown = crate::ModelError { file: PathBuf::from(&relative), ..e };
        syn::Error::new(attr.model.span(), shown.to_string())
    })?;
    let dynamics = SymbolicDynamics::new(&robot)
        .map_err(|e| syn::Error::new(attr.model.span(), e.to_string()))?;
    let style = Style {
        dof: "Self::DOF".into(),
        sin_cos: "::symdyn_runtime::__private::sin_cos".into(),
        vis: "pub".into(),
    };
    let items: TokenStream = functions(&dynamics, &style).parse().map_err(|e| {
        syn::Error::new(attr.model.span(), format!("symdyn emitted invalid Rust (a bug): {e}"))
    })?;
    let n = robot.dof();
    let ident = &input.ident;
    let (impl_generics, ty_generics, where_clause) = input.generics.split_for_impl();
    let absolute = path.canonicalize().unwrap_or(path).to_string_lossy().into_owned();
    let doc = format!("Number of joints of `{}` (from `{relative}`).", robot.name);
    Ok(quote! {
        impl #impl_generics #ident #ty_generics #where_clause {
            #[doc = #doc]
            pub const DOF: usize = #n;
            #items
        }
        impl #impl_generics ::symdyn_runtime::Dynamics<#n> for #ident #ty_generics #where_clause {
            fn torque(q: &[f64; #n], qd: &[f64; #n], qdd: &[f64; #n]) -> [f64; #n] {
                <Self>::torque(q, qd, qdd)
            }
            fn gravity(q: &[f64; #n]) -> [f64; #n] {
                <Self>::gravity(q)
            }
            fn inertia(q: &[f64; #n]) -> [[f64; #n]; #n] {
                <Self>::inertia(q)
            }
            fn coriolis(q: &[f64; #n], qd: &[f64; #n]) -> [f64; #n] {
                <Self>::coriolis(q, qd)
            }
            fn jacobian0(q: &[f64; #n]) -> [[f64; #n]; 6] {
                <Self>::jacobian0(q)
            }
            fn fkine(q: &[f64; #n]) -> [[f64; 4]; 4] {
                <Self>::fkine(q)
            }
        }
        // Rebuild when the model file changes.
        const _: &[u8] = include_bytes!(#absolute);
    })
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
        let d = SymbolicDynamics::new(&robot).unwrap();
        let style = Style {
            dof: "Self::DOF".into(),
            sin_cos: "::symdyn_runtime::__private::sin_cos".into(),
            vis: "pub".into(),
        };
        let items: TokenStream = functions(&d, &style).parse().unwrap();
        assert!(out.contains(&items.to_string()), "the six functions, token for token");
        assert!(out.contains("pub const DOF : usize = 2usize"));
        assert!(out.contains("impl :: symdyn_runtime :: Dynamics < 2usize > for Arm"));
        assert!(out.contains("include_bytes !"));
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
