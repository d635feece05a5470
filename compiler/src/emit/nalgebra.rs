//! The generated crate's optional `nalgebra` face: a module `na` (behind the crate's feature
//! `nalgebra`) with one wrapper per public function of the crate, same name, taking and
//! returning nalgebra's statically sized `SVector`/`SMatrix` instead of arrays.
//!
//! The wrapper list is the crate's table of functions (every public one not generic over
//! lanes), so a function that exists only for some models or options (`torque_culled`, the
//! split form) gets a wrapper exactly when it is emitted. Array types convert, anything
//! else (the split form's `Coefficients`) passes through unchanged.
//!
//! The layouts: the array API's matrices are row-major, `[[f64; C]; R]` with row `i` at
//! `[i]`, while nalgebra's `From<[[T; R]; C]> for SMatrix<T, R, C>` reads each inner array
//! as a *column*. So a returned matrix is `SMatrix::<f64, C, R>::from(m).transpose()` and a
//! matrix argument goes back as `m.transpose().into()`; vectors convert directly. No
//! indexing, nothing that can panic.

use std::collections::BTreeSet;

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use super::item::{Entry, Function, Ty, doc_attrs, ident};
use super::{Family, Item, Style};

/// The module's name in the generated crate: `puma560::na::torque`. Not `nalgebra`, which
/// would be ambiguous with the crate of that name wherever a user (or the crate's own
/// tests) glob-imports the generated crate.
pub(crate) const MODULE: &str = "na";

/// The wrappers for the public functions of a generated crate.
#[derive(Debug, Clone)]
pub(crate) struct Wrappers<'a> {
    functions: Vec<&'a Function>,
}

/// A member of a result: one type, or each of a tuple's.
fn members(ty: &Ty) -> Vec<&Ty> {
    match ty {
        Ty::Tuple(m) => m.iter().map(|(_, t)| t).collect(),
        other => vec![other],
    }
}

/// The nalgebra type of an array type (crate style).
fn nalgebra(ty: &Ty) -> TokenStream {
    let style = Style::Crate;
    match ty {
        Ty::Vector(n) => {
            let n = n.tokens(style);
            quote!(SVector<f64, #n>)
        }
        Ty::Matrix { rows, cols } => {
            let (r, c) = (rows.tokens(style), cols.tokens(style));
            quote!(SMatrix<f64, #r, #c>)
        }
        Ty::Tuple(m) => {
            let m = m.iter().map(|(_, t)| nalgebra(t));
            quote!((#(#m),*))
        }
        Ty::Named(_) | Ty::Scalar | Ty::Reference | Ty::Index => ty.tokens(style),
    }
}

/// The expression turning the array function's result `value` into `ty`'s nalgebra type.
fn convert_result(ty: &Ty, value: &Ident) -> TokenStream {
    match ty {
        Ty::Vector(_) => quote!(SVector::from(#value)),
        Ty::Matrix { rows, cols } => {
            let (r, c) = (rows.tokens(Style::Crate), cols.tokens(Style::Crate));
            quote!(SMatrix::<f64, #c, #r>::from(#value).transpose())
        }
        Ty::Tuple(_) | Ty::Named(_) | Ty::Scalar | Ty::Reference | Ty::Index => quote!(#value),
    }
}

/// The argument `name: &ty` as the array function takes it.
fn array_argument(name: &Ident, ty: &Ty) -> TokenStream {
    match ty {
        Ty::Vector(_) => quote!(&(*#name).into()),
        Ty::Matrix { .. } => quote!(&#name.transpose().into()),
        Ty::Tuple(_) | Ty::Named(_) | Ty::Scalar | Ty::Reference | Ty::Index => quote!(#name),
    }
}

impl<'a> Wrappers<'a> {
    /// Every public function of `items` that is not generic over lanes. An `Err` is a
    /// signature this emitter cannot translate: a bug to fix here.
    pub(crate) fn of(items: &'a [Item]) -> Result<Self, String> {
        let mut functions = Vec::new();
        for item in items {
            let Item::Function(f) = item else { continue };
            if !f.public || f.lanes {
                continue;
            }
            let nested = |t: &Ty| matches!(t, Ty::Tuple(_));
            if f.args.iter().any(|a| nested(&a.ty)) || members(&f.ret).into_iter().any(nested) {
                return Err(format!("no nalgebra wrapper for `{}`: a nested tuple", f.name));
            }
            functions.push(f);
        }
        Ok(Wrappers { functions })
    }

    /// The module `na`, with its README entry.
    pub(crate) fn module(&self, crate_name: &str) -> Item {
        let mut roots = BTreeSet::new();
        let (mut vector, mut matrix) = (false, false);
        for f in &self.functions {
            for ty in f.args.iter().map(|a| &a.ty).chain(members(&f.ret)) {
                match ty {
                    Ty::Vector(n) => {
                        vector = true;
                        roots.extend(n.name());
                    }
                    Ty::Matrix { rows, cols } => {
                        matrix = true;
                        roots.extend(rows.name());
                        roots.extend(cols.name());
                    }
                    Ty::Named(t) => {
                        roots.insert(*t);
                    }
                    Ty::Reference => {
                        roots.insert("ReferenceFrame");
                    }
                    Ty::Tuple(_) | Ty::Scalar | Ty::Index => {}
                }
            }
        }
        // A floating base's `q` is `NQ` long.
        let q = if roots.contains("NQ") { "NQ" } else { "DOF" };
        let doc = format!(
            "Every public function of this crate but the lanes on nalgebra's statically sized\n\
             types (feature `nalgebra`): same names and values, `[f64; N]` as `SVector<f64, N>`\n\
             and the row-major `[[f64; C]; R]` as `SMatrix<f64, R, C>` with `m[(i, j)]`\n\
             the array's `[i][j]` (`jacobian0` is 6 × `DOF`, `fkine` a `Matrix4`).\n\
             Each wrapper copies its arguments into the array function's and its result out;\n\
             nothing can panic.\n\
             \n\
             ```\n\
             use {crate_name}::{{{MODULE}, {q}}};\n\
             let q = nalgebra::SVector::<f64, {q}>::repeat(0.5);\n\
             let j = {MODULE}::jacobian0(&q); // 6 × DOF\n\
             assert_eq!(j[(5, 0)], {crate_name}::jacobian0(&q.into())[5][0]);\n\
             ```"
        );
        let attrs = doc_attrs(&doc);
        let module = ident(MODULE);
        let types: Vec<Ident> = [(matrix, "SMatrix"), (vector, "SVector")]
            .iter()
            .filter(|u| u.0)
            .map(|u| ident(u.1))
            .collect();
        let uses_nalgebra = (!types.is_empty()).then(|| quote!(use nalgebra::{#(#types),*};));
        let roots: Vec<Ident> = roots.into_iter().map(ident).collect();
        let uses_root = (!roots.is_empty()).then(|| quote!(use super::{#(#roots),*};));
        let wrappers = self.functions.iter().map(|f| wrapper(f));
        let tokens = quote! {
            #attrs
            #[cfg(feature = "nalgebra")]
            #[rustfmt::skip]
            pub mod #module {
                #uses_nalgebra
                #uses_root
                #(#wrappers)*
            }
        };
        Item::Other {
            tokens,
            entry: Some(Entry {
                name: MODULE.into(),
                kind: "mod",
                doc,
                family: Family::Nalgebra,
                ty: None,
            }),
        }
    }

    /// The generated crate's tests of the wrappers (behind the feature): each against its
    /// array function at every test state, entry by entry (`m[(i, j)]` against `[i][j]`, bit
    /// for bit), with the nalgebra arguments built entry by entry too (the helpers of the
    /// template `reference/nalgebra.rs`), so neither side leans on the conversions under
    /// test and a transposed matrix fails. `Err`: an argument this emitter has no test
    /// value for.
    pub(crate) fn tests(&self, crate_name: &str) -> Result<TokenStream, String> {
        let krate = ident(crate_name);
        let module = ident(MODULE);
        let mut tests = Vec::new();
        for f in &self.functions {
            let name = ident(&f.name);
            let mut lets = Vec::new();
            let (mut array_args, mut na_args) = (Vec::new(), Vec::new());
            for a in &f.args {
                let value = test_value(&krate, a.name, &a.ty).ok_or_else(|| {
                    format!(
                        "no test value for argument `{}: {}` of `{}`",
                        a.name,
                        a.ty.tokens(Style::Crate).to_string().replace(' ', ""),
                        f.name
                    )
                })?;
                let (id, ty) = (ident(a.name), a.ty.tokens(Style::Crate));
                lets.push(quote!(let #id: #ty = #value;));
                array_args.push(if a.ty.by_value() { quote!(#id) } else { quote!(&#id) });
                na_args.push(match &a.ty {
                    Ty::Vector(_) => quote!(&vector(&#id)),
                    Ty::Matrix { .. } => quote!(&matrix(&#id)),
                    Ty::Reference | Ty::Index | Ty::Scalar => quote!(#id),
                    Ty::Tuple(_) | Ty::Named(_) => quote!(&#id),
                });
            }
            let ret = members(&f.ret);
            let tuple = matches!(f.ret, Ty::Tuple(_));
            let parts = |prefix: &str| -> Vec<Ident> {
                if tuple {
                    (0..ret.len()).map(|i| ident(&format!("{prefix}{i}"))).collect()
                } else {
                    vec![ident(prefix)]
                }
            };
            let (want, got) = (parts("want"), parts("got"));
            let pattern = |p: &[Ident]| if tuple { quote!((#(#p),*)) } else { quote!(#(#p)*) };
            let (want_pat, got_pat) = (pattern(&want), pattern(&got));
            let checks = ret.iter().enumerate().map(|(i, ty)| {
                let what = if tuple { format!("{}.{i}", f.name) } else { f.name.to_string() };
                let (g, w) = (&got[i], &want[i]);
                match ty {
                    Ty::Vector(_) => quote!(same_vector(#what, k, &#g, &#w);),
                    Ty::Matrix { .. } => quote!(same_matrix(#what, k, &#g, &#w);),
                    Ty::Tuple(_) | Ty::Named(_) | Ty::Scalar | Ty::Reference | Ty::Index => {
                        let message = format!("{what}, state {{k}}");
                        quote!(assert_eq!(#g, #w, #message);)
                    }
                }
            });
            tests.push(quote! {
                #[test]
                fn #name() {
                    for k in 0..Q.len() {
                        #(#lets)*
                        let #want_pat = #krate::#name(#(#array_args),*);
                        let #got_pat = #krate::#module::#name(#(#na_args),*);
                        #(#checks)*
                    }
                }
            });
        }
        Ok(quote!(#(#tests)*))
    }
}

/// One wrapper: `[`name`](super::name) with nalgebra types`.
fn wrapper(f: &Function) -> TokenStream {
    let name = ident(&f.name);
    let doc = format!(" [`{0}`](super::{0}) with nalgebra types.", f.name);
    let allow = f.allow();
    let args = f.args.iter().map(|a| {
        let (id, ty) = (ident(a.name), nalgebra(&a.ty));
        if a.ty.by_value() { quote!(#id: #ty) } else { quote!(#id: &#ty) }
    });
    let ret = nalgebra(&f.ret);
    let call_args = f.args.iter().map(|a| array_argument(&ident(a.name), &a.ty));
    let call = quote!(super::#name(#(#call_args),*));
    let body = match &f.ret {
        Ty::Tuple(m) => {
            let parts: Vec<Ident> = (0..m.len()).map(|i| ident(&format!("r{i}"))).collect();
            let out = m.iter().zip(&parts).map(|((_, t), p)| convert_result(t, p));
            quote! {
                let (#(#parts),*) = #call;
                (#(#out),*)
            }
        }
        Ty::Named(_) | Ty::Scalar | Ty::Reference | Ty::Index => call,
        ty => {
            let r = ident("r");
            let out = convert_result(ty, &r);
            quote! {
                let r = #call;
                #out
            }
        }
    };
    quote! {
        #[doc = #doc]
        #[inline]
        #[must_use]
        #allow
        pub fn #name(#(#args),*) -> #ret {
            #body
        }
    }
}

/// The value an argument gets in the tests at state `k`: the test states by the argument's
/// name and type, the split form's coefficients at `Q[k]`, deterministic filler otherwise.
pub(crate) fn test_value(krate: &Ident, name: &str, ty: &Ty) -> Option<TokenStream> {
    use super::item::Len;
    let filler = quote!(0.25 + 0.125 * (i + k) as f64);
    Some(match ty {
        Ty::Vector(n) => match (name, n) {
            ("q", Len::Dof | Len::Nq) => quote!(Q[k]),
            ("qd", Len::Dof) => quote!(QD[k]),
            ("qdd", Len::Dof) => quote!(QDD[k]),
            ("tau", Len::Dof) => quote!(TORQUE[k]),
            ("p", Len::BaseCount) => quote!(BASE_VALUES),
            ("standard", Len::StandardCount) => quote!(STANDARD_VALUES),
            _ => quote!(core::array::from_fn(|i| #filler)),
        },
        Ty::Matrix { cols, .. } => {
            let cols = cols.tokens(Style::Crate);
            quote!(core::array::from_fn(|r| core::array::from_fn(|j| { let i = r * #cols + j; #filler })))
        }
        Ty::Named("Coefficients") => quote!(#krate::coefficients(&Q[k])),
        Ty::Scalar => quote!(0.5 + 0.25 * k as f64),
        // Every frame in turn, and one past the last (NaN).
        Ty::Index => quote!(k % (#krate::FRAMES.len() + 1)),
        // Each of the three in turn.
        Ty::Reference => quote!(
            [ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned,]
                [k % 3]
        ),
        Ty::Named(_) | Ty::Tuple(_) => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::item::{Arg, Len};

    fn function(name: &'static str, args: Vec<Arg>, ret: Ty) -> Item {
        Item::Function(Function {
            name: name.into(),
            doc: "Doc.".into(),
            args,
            ret,
            body: quote!(todo!()),
            public: name != "private",
            lanes: false,
            family: Family::Dynamics,
            cost: None,
        })
    }

    fn table() -> Vec<Item> {
        let v = || Ty::Vector(Len::Dof);
        vec![
            function("torque", vec![Arg::new("q", v()), Arg::new("qd", v())], v()),
            function(
                "jacobian0",
                vec![Arg::new("q", v())],
                Ty::Matrix { rows: Len::Fixed(6), cols: Len::Dof },
            ),
            function(
                "triple",
                vec![Arg::new("q", v())],
                Ty::Tuple(vec![("a", Ty::SQUARE), ("b", Ty::SQUARE), ("c", v())]),
            ),
            function(
                "torque_from",
                vec![Arg::new("c", Ty::Named("Coefficients")), Arg::new("qd", v())],
                v(),
            ),
            function("private", vec![Arg::new("q", v())], v()),
        ]
    }

    #[test]
    fn every_public_function_gets_a_wrapper_and_only_those() {
        let items = table();
        let w = Wrappers::of(&items).unwrap();
        let names: Vec<&str> = w.functions.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["torque", "jacobian0", "triple", "torque_from"]);
        let Item::Other { tokens, .. } = w.module("robot") else { unreachable!() };
        let module = crate::emit::format_file(&crate::emit::item::file(tokens).unwrap());
        for want in [
            "pub fn torque(q: &SVector<f64, DOF>, qd: &SVector<f64, DOF>) -> SVector<f64, DOF>",
            "let r = super::torque(&(*q).into(), &(*qd).into());\n        SVector::from(r)",
            "pub fn jacobian0(q: &SVector<f64, DOF>) -> SMatrix<f64, 6, DOF>",
            "SMatrix::<f64, DOF, 6>::from(r).transpose()",
            "-> (SMatrix<f64, DOF, DOF>, SMatrix<f64, DOF, DOF>, SVector<f64, DOF>)",
            "#[allow(clippy::type_complexity)]",
            "pub fn torque_from(c: &Coefficients, qd: &SVector<f64, DOF>)",
            "super::torque_from(c, &(*qd).into())",
            "use super::{Coefficients, DOF};",
            "use nalgebra::{SMatrix, SVector};",
            "/// [`torque`](super::torque) with nalgebra types.",
        ] {
            assert!(module.contains(want), "{want} missing from\n{module}");
        }
        assert!(!module.contains("fn private("));
        let tests =
            prettyplease::unparse(&crate::emit::item::file(w.tests("robot").unwrap()).unwrap());
        assert!(tests.contains("same_matrix(\"jacobian0\", k, &got, &want);"), "{tests}");
        assert!(tests.contains("let c: Coefficients = robot::coefficients(&Q[k]);"), "{tests}");
    }

    #[test]
    fn an_argument_without_a_test_value_is_an_error() {
        let items = vec![function("f", vec![Arg::new("s", Ty::Named("S"))], Ty::Vector(Len::Dof))];
        let w = Wrappers::of(&items).unwrap();
        assert!(w.tests("robot").unwrap_err().contains("`s: S`"));
    }

    /// The conversion the emitted code relies on: nalgebra reads `[[T; R]; C]` as columns, so
    /// a row-major array becomes its matrix through the transpose, and goes back the same way.
    #[test]
    fn a_row_major_array_becomes_its_matrix_through_the_transpose() {
        let rows = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]];
        let m = nalgebra::SMatrix::<f64, 3, 2>::from(rows).transpose();
        for (i, row) in rows.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert_eq!(m[(i, j)], *x);
            }
        }
        let back: [[f64; 3]; 2] = m.transpose().into();
        assert_eq!(back, rows);
        let v: [f64; 3] = nalgebra::SVector::<f64, 3>::from([1.0, 2.0, 3.0]).into();
        assert_eq!(v, [1.0, 2.0, 3.0]);
    }
}
