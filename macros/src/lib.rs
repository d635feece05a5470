//! # symdyn-macros
//!
//! `#[derive(Dynamics)]` compiles a robot model file into the type's associated functions
//! at build time: `DOF`, `torque`, `gravity`, `inertia`, `coriolis`, `jacobian0`, `fkine`,
//! the identification family (`BASE_COUNT`, `BASE_VALUES`, `BASE_IS_FRICTION`, `torque_with`,
//! `regressor`, …), and implementations of `symdyn_runtime::{Dynamics, Kinematics,
//! Derivatives}<DOF>` (methods on `&self` calling those functions) and
//! `symdyn_runtime::Parameterised<DOF, BASE_COUNT>`.
//!
//! ```ignore
//! use symdyn_macros::Dynamics;
//!
//! #[derive(Dynamics)]
//! #[dynamics(model = "robots/puma560.yaml")] // relative to this crate's Cargo.toml
//! struct Puma;
//!
//! let g = Puma::gravity(&[0.0; Puma::DOF]);
//! ```
//!
//! For URDF, `base = "link"` and `tip = "link"` choose the chain. A bad path or model is a
//! compile error at the attribute, carrying the model error (file:line:column).
#![deny(missing_docs)]

use proc_macro::TokenStream;

/// Derives the dynamics of the robot in `#[dynamics(model = "...")]`.
#[proc_macro_derive(Dynamics, attributes(dynamics))]
pub fn derive_dynamics(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    let dir =
        std::env::var_os("CARGO_MANIFEST_DIR").map(std::path::PathBuf::from).unwrap_or_default();
    symdyn_compiler::expand_derive(&input, &dir)
        .unwrap_or_else(syn::Error::into_compile_error)
        .into()
}
