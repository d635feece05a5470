//! The generated crate's optional `nalgebra` face: a module `na` (behind the crate's feature
//! `nalgebra`) with one wrapper per public function of the crate, same name, taking and
//! returning nalgebra's statically sized `SVector`/`SMatrix` instead of arrays.
//!
//! The wrapper list is read back from the emitted source (every top-level `pub fn`), so a
//! function that exists only for some models or options (`torque_culled`, the split form)
//! gets a wrapper exactly when it is emitted. Array types convert, anything else (the split
//! form's `Coefficients`) passes through unchanged.
//!
//! The layouts: the array API's matrices are row-major, `[[f64; C]; R]` with row `i` at
//! `[i]`, while nalgebra's `From<[[T; R]; C]> for SMatrix<T, R, C>` reads each inner array
//! as a *column*. So a returned matrix is `SMatrix::<f64, C, R>::from(m).transpose()` and a
//! matrix argument goes back as `m.transpose().into()`; vectors convert directly. No
//! indexing, nothing that can panic.

use std::collections::BTreeSet;
use std::fmt::Write;

use quote::ToTokens;

/// The module's name in the generated crate: `puma560::na::torque`. Not `nalgebra`, which
/// would be ambiguous with the crate of that name wherever a user (or the crate's own
/// tests) glob-imports the generated crate.
pub(crate) const MODULE: &str = "na";

/// A type in a wrapped signature.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Ty {
    /// `[f64; N]` ↔ `SVector<f64, N>`.
    Vector(String),
    /// `[[f64; C]; R]` (row-major) ↔ `SMatrix<f64, R, C>`.
    Matrix { rows: String, cols: String },
    /// Anything else, passed through as written (a name from the crate root).
    Other(String),
}

impl Ty {
    fn nalgebra(&self) -> String {
        match self {
            Ty::Vector(n) => format!("SVector<f64, {n}>"),
            Ty::Matrix { rows, cols } => format!("SMatrix<f64, {rows}, {cols}>"),
            Ty::Other(t) => t.clone(),
        }
    }

    fn array(&self) -> String {
        match self {
            Ty::Vector(n) => format!("[f64; {n}]"),
            Ty::Matrix { rows, cols } => format!("[[f64; {cols}]; {rows}]"),
            Ty::Other(t) => t.clone(),
        }
    }

    /// The expression turning the array function's result `value` into this type.
    fn convert_result(&self, value: &str) -> String {
        match self {
            Ty::Vector(_) => format!("SVector::from({value})"),
            Ty::Matrix { rows, cols } => {
                format!("SMatrix::<f64, {cols}, {rows}>::from({value}).transpose()")
            }
            Ty::Other(_) => value.to_string(),
        }
    }
}

/// One argument of a wrapped function.
#[derive(Debug, Clone)]
struct Arg {
    name: String,
    ty: Ty,
    by_ref: bool,
}

impl Arg {
    /// The argument as the array function takes it.
    fn array_argument(&self) -> String {
        let value = match (&self.ty, self.by_ref) {
            (Ty::Vector(_), true) => format!("(*{}).into()", self.name),
            (Ty::Vector(_), false) => format!("{}.into()", self.name),
            (Ty::Matrix { .. }, _) => format!("{}.transpose().into()", self.name),
            (Ty::Other(_), _) => self.name.clone(),
        };
        if self.by_ref && !matches!(self.ty, Ty::Other(_)) { format!("&{value}") } else { value }
    }
}

/// One public function of the generated crate, as its wrapper needs it.
#[derive(Debug, Clone)]
struct Signature {
    name: String,
    args: Vec<Arg>,
    /// One type, or the members of a returned tuple.
    ret: Vec<Ty>,
    tuple: bool,
    /// `#[must_use]`, `#[allow(..)]`: kept on the wrapper.
    attrs: Vec<String>,
}

/// The wrappers for the public functions of a generated `lib.rs`.
#[derive(Debug, Clone)]
pub(crate) struct Wrappers {
    functions: Vec<Signature>,
}

impl Wrappers {
    /// Reads every top-level `pub fn` of `file` (the emitted `lib.rs`). An `Err` is a
    /// signature this emitter cannot translate: a bug to fix here.
    pub(crate) fn of(file: &syn::File) -> Result<Self, String> {
        let mut functions = Vec::new();
        for item in &file.items {
            let syn::Item::Fn(f) = item else { continue };
            // Private items, and the lane-parallel functions (generic over the lane count,
            // structure of arrays: no matrix of nalgebra's is that layout), get no wrapper.
            if !matches!(f.vis, syn::Visibility::Public(_)) || !f.sig.generics.params.is_empty() {
                continue;
            }
            functions.push(signature(f)?);
        }
        Ok(Wrappers { functions })
    }

    /// The module, unformatted (the caller formats the whole file).
    pub(crate) fn module(&self, crate_name: &str) -> String {
        let mut roots = BTreeSet::new();
        let (mut vector, mut matrix) = (false, false);
        for f in &self.functions {
            for ty in f.args.iter().map(|a| &a.ty).chain(&f.ret) {
                match ty {
                    Ty::Vector(n) => {
                        vector = true;
                        roots.extend(names(n));
                    }
                    Ty::Matrix { rows, cols } => {
                        matrix = true;
                        roots.extend(names(rows));
                        roots.extend(names(cols));
                    }
                    Ty::Other(t) => {
                        roots.insert(t.clone());
                    }
                }
            }
        }
        let mut s = String::new();
        let _ = writeln!(
            s,
            "/// Every public function of this crate on nalgebra's statically sized types (feature\n\
             /// `nalgebra`): same names and values, `[f64; N]` as `SVector<f64, N>` and the\n\
             /// row-major `[[f64; C]; R]` as `SMatrix<f64, R, C>` with `m[(i, j)]` the array's\n\
             /// `[i][j]` (`jacobian0` is 6 × `DOF`, `fkine` a `Matrix4`). Each wrapper copies its\n\
             /// arguments into the array function's and its result out; nothing can panic.\n\
             ///\n\
             /// ```\n\
             /// use {crate_name}::{{{MODULE}, DOF}};\n\
             /// let q = nalgebra::SVector::<f64, DOF>::repeat(0.5);\n\
             /// let j = {MODULE}::jacobian0(&q); // 6 × DOF\n\
             /// assert_eq!(j[(5, 0)], {crate_name}::jacobian0(&q.into())[5][0]);\n\
             /// ```"
        );
        let _ =
            writeln!(s, "#[cfg(feature = \"nalgebra\")]\n#[rustfmt::skip]\npub mod {MODULE} {{");
        let nalgebra: Vec<&str> = [(matrix, "SMatrix"), (vector, "SVector")]
            .iter()
            .filter(|u| u.0)
            .map(|u| u.1)
            .collect();
        if !nalgebra.is_empty() {
            let _ = writeln!(s, "use nalgebra::{{{}}};", nalgebra.join(", "));
        }
        if !roots.is_empty() {
            let _ =
                writeln!(s, "use super::{{{}}};", roots.into_iter().collect::<Vec<_>>().join(", "));
        }
        for f in &self.functions {
            let _ =
                writeln!(s, "\n/// [`{0}`](super::{0}) with nalgebra types.\n#[inline]", f.name);
            for a in &f.attrs {
                let _ = writeln!(s, "{a}");
            }
            let args: Vec<String> = f
                .args
                .iter()
                .map(|a| {
                    format!("{}: {}{}", a.name, if a.by_ref { "&" } else { "" }, a.ty.nalgebra())
                })
                .collect();
            let ret: Vec<String> = f.ret.iter().map(Ty::nalgebra).collect();
            let ret = if f.tuple { format!("({})", ret.join(", ")) } else { ret.join("") };
            let call = format!(
                "super::{}({})",
                f.name,
                f.args.iter().map(Arg::array_argument).collect::<Vec<_>>().join(", ")
            );
            let body = if f.tuple {
                let parts: Vec<String> = (0..f.ret.len()).map(|i| format!("r{i}")).collect();
                let out: Vec<String> =
                    f.ret.iter().zip(&parts).map(|(t, p)| t.convert_result(p)).collect();
                format!("let ({}) = {call};\n({})", parts.join(", "), out.join(", "))
            } else if let Ty::Other(_) = f.ret[0] {
                call
            } else {
                format!("let r = {call};\n{}", f.ret[0].convert_result("r"))
            };
            let _ = writeln!(s, "pub fn {}({}) -> {ret} {{\n{body}\n}}", f.name, args.join(", "));
        }
        s.push_str("}\n");
        s
    }

    /// The generated crate's tests of the wrappers (behind the feature): each against its
    /// array function at every test state, entry by entry (`m[(i, j)]` against `[i][j]`, bit
    /// for bit), with the nalgebra arguments built entry by entry too, so neither side leans
    /// on the conversions under test and a transposed matrix fails. `Err`: an argument this
    /// emitter has no test value for.
    pub(crate) fn tests(&self, crate_name: &str) -> Result<String, String> {
        let uses =
            |m: fn(&Ty) -> bool| self.functions.iter().any(|f| f.args.iter().any(|a| m(&a.ty)));
        let returns = |m: fn(&Ty) -> bool| self.functions.iter().any(|f| f.ret.iter().any(m));
        let is_vector = |t: &Ty| matches!(t, Ty::Vector(_));
        let is_matrix = |t: &Ty| matches!(t, Ty::Matrix { .. });
        let mut s = String::from(
            r#"
/// The `nalgebra` wrappers against the array functions, entry by entry.
#[cfg(feature = "nalgebra")]
#[rustfmt::skip]
mod nalgebra_wrappers {
    use super::*;
"#,
        );
        let types: Vec<&str> = [
            (uses(is_matrix) || returns(is_matrix), "SMatrix"),
            (uses(is_vector) || returns(is_vector), "SVector"),
        ]
        .iter()
        .filter(|t| t.0)
        .map(|t| t.1)
        .collect();
        if !types.is_empty() {
            let _ = writeln!(s, "use nalgebra::{{{}}};", types.join(", "));
        }
        if uses(is_vector) {
            s.push_str(
                r#"
    /// Built entry by entry, not by the conversion under test.
    fn vector<const N: usize>(a: &[f64; N]) -> SVector<f64, N> {
        SVector::from_fn(|i, _| a[i])
    }
"#,
            );
        }
        if uses(is_matrix) {
            s.push_str(
                r#"
    /// Built entry by entry: `m[(i, j)] = a[i][j]`.
    fn matrix<const R: usize, const C: usize>(a: &[[f64; C]; R]) -> SMatrix<f64, R, C> {
        SMatrix::from_fn(|i, j| a[i][j])
    }
"#,
            );
        }
        if returns(is_vector) {
            s.push_str(
                r#"
    /// Bit for bit: the wrapper only copies.
    fn same_vector<const N: usize>(what: &str, k: usize, got: &SVector<f64, N>, want: &[f64; N]) {
        for i in 0..N {
            let (g, w) = (got[i], want[i]);
            assert_eq!(g.to_bits(), w.to_bits(), "{what}, state {k}, entry {i}: {g} vs {w}");
        }
    }
"#,
            );
        }
        if returns(is_matrix) {
            s.push_str(
                r#"
    /// Bit for bit, `got[(i, j)]` against `want[i][j]`.
    fn same_matrix<const R: usize, const C: usize>(what: &str, k: usize, got: &SMatrix<f64, R, C>, want: &[[f64; C]; R]) {
        for i in 0..R {
            for j in 0..C {
                let (g, w) = (got[(i, j)], want[i][j]);
                assert_eq!(g.to_bits(), w.to_bits(), "{what}, state {k}, entry ({i}, {j}): {g} vs {w}");
            }
        }
    }
"#,
            );
        }
        for f in &self.functions {
            let name = &f.name;
            let _ = writeln!(s, "\n#[test]\nfn {name}() {{\nfor k in 0..Q.len() {{");
            let mut array_args = Vec::new();
            let mut na_args = Vec::new();
            for a in &f.args {
                let value = test_value(crate_name, a).ok_or_else(|| {
                    format!("no test value for argument `{}: {}` of `{name}`", a.name, a.ty.array())
                })?;
                let _ = writeln!(s, "let {}: {} = {value};", a.name, a.ty.array());
                let (reference, na) = match &a.ty {
                    Ty::Vector(_) => (a.name.clone(), format!("vector(&{})", a.name)),
                    Ty::Matrix { .. } => (a.name.clone(), format!("matrix(&{})", a.name)),
                    Ty::Other(_) => (a.name.clone(), a.name.clone()),
                };
                let amp = if a.by_ref { "&" } else { "" };
                array_args.push(format!("{amp}{reference}"));
                na_args.push(if a.by_ref && !matches!(a.ty, Ty::Other(_)) {
                    format!("&{na}")
                } else {
                    format!("{amp}{na}")
                });
            }
            let parts = |prefix: &str| -> String {
                if f.tuple {
                    let p: Vec<String> = (0..f.ret.len()).map(|i| format!("{prefix}{i}")).collect();
                    format!("({})", p.join(", "))
                } else {
                    prefix.to_string()
                }
            };
            let _ = writeln!(
                s,
                "let {} = {crate_name}::{name}({});",
                parts("want"),
                array_args.join(", ")
            );
            let _ = writeln!(
                s,
                "let {} = {crate_name}::{MODULE}::{name}({});",
                parts("got"),
                na_args.join(", ")
            );
            for (i, ty) in f.ret.iter().enumerate() {
                let (got, want, what) = if f.tuple {
                    (format!("got{i}"), format!("want{i}"), format!("{name}.{i}"))
                } else {
                    ("got".into(), "want".into(), name.clone())
                };
                let _ = match ty {
                    Ty::Vector(_) => writeln!(s, "same_vector(\"{what}\", k, &{got}, &{want});"),
                    Ty::Matrix { .. } => {
                        writeln!(s, "same_matrix(\"{what}\", k, &{got}, &{want});")
                    }
                    Ty::Other(_) => {
                        writeln!(s, "assert_eq!({got}, {want}, \"{what}, state {{k}}\");")
                    }
                };
            }
            s.push_str("}\n}\n");
        }
        s.push_str("}\n");
        Ok(s)
    }
}

/// The value an argument gets in the tests at state `k`: the test states by the argument's
/// name and length, the split form's coefficients at `Q[k]`, deterministic filler otherwise.
fn test_value(crate_name: &str, a: &Arg) -> Option<String> {
    let filler = "0.25 + 0.125 * (i + k) as f64";
    Some(match &a.ty {
        Ty::Vector(n) => match (a.name.as_str(), n.as_str()) {
            ("q", "DOF") => "Q[k]".into(),
            ("qd", "DOF") => "QD[k]".into(),
            ("qdd", "DOF") => "QDD[k]".into(),
            ("tau", "DOF") => "TORQUE[k]".into(),
            ("p", "BASE_COUNT") => "BASE_VALUES".into(),
            ("standard", "STANDARD_COUNT") => "STANDARD_VALUES".into(),
            _ => format!("core::array::from_fn(|i| {filler})"),
        },
        Ty::Matrix { cols, .. } => {
            format!(
                "core::array::from_fn(|r| core::array::from_fn(|j| {{ let i = r * {cols} + j; {filler} }}))"
            )
        }
        Ty::Other(t) if t == "Coefficients" => format!("{crate_name}::coefficients(&Q[k])"),
        Ty::Other(_) => return None,
    })
}

/// The names a length expression uses (they come from the crate root).
fn names(len: &str) -> Option<String> {
    (!len.chars().all(|c| c.is_ascii_digit())).then(|| len.to_string())
}

fn signature(f: &syn::ItemFn) -> Result<Signature, String> {
    let name = f.sig.ident.to_string();
    let unsupported = |what: &str| format!("no nalgebra wrapper for `{name}`: {what}");
    if !f.sig.generics.params.is_empty() || f.sig.asyncness.is_some() || f.sig.unsafety.is_some() {
        return Err(unsupported("generic, async or unsafe"));
    }
    let mut args = Vec::new();
    for input in &f.sig.inputs {
        let syn::FnArg::Typed(t) = input else { return Err(unsupported("a receiver")) };
        let syn::Pat::Ident(id) = &*t.pat else { return Err(unsupported("a pattern argument")) };
        let (ty, by_ref) = match &*t.ty {
            syn::Type::Reference(r) if r.mutability.is_none() && r.lifetime.is_none() => {
                (&*r.elem, true)
            }
            other => (other, false),
        };
        let ty = classify(ty).ok_or_else(|| unsupported("an argument type"))?;
        args.push(Arg { name: id.ident.to_string(), ty, by_ref });
    }
    let syn::ReturnType::Type(_, out) = &f.sig.output else {
        return Err(unsupported("no result"));
    };
    let (ret, tuple) = match &**out {
        syn::Type::Tuple(t) => (t.elems.iter().map(classify).collect::<Option<Vec<_>>>(), true),
        other => (classify(other).map(|t| vec![t]), false),
    };
    let ret = ret.ok_or_else(|| unsupported("a result type"))?;
    if ret.is_empty() {
        return Err(unsupported("an empty tuple"));
    }
    let attrs = f
        .attrs
        .iter()
        .filter(|a| a.path().is_ident("must_use") || a.path().is_ident("allow"))
        .map(|a| a.to_token_stream().to_string())
        .collect();
    Ok(Signature { name, args, ret, tuple, attrs })
}

/// `[f64; N]`, `[[f64; C]; R]` or a plain name; `None` for anything else.
fn classify(ty: &syn::Type) -> Option<Ty> {
    match ty {
        syn::Type::Array(outer) => {
            let outer_len = length(&outer.len)?;
            match &*outer.elem {
                syn::Type::Array(inner) if is_f64(&inner.elem) => {
                    Some(Ty::Matrix { rows: outer_len, cols: length(&inner.len)? })
                }
                elem if is_f64(elem) => Some(Ty::Vector(outer_len)),
                _ => None,
            }
        }
        syn::Type::Path(p) if p.qself.is_none() => {
            let id = p.path.get_ident()?.to_string();
            (id != "f64").then_some(Ty::Other(id))
        }
        _ => None,
    }
}

/// An array length that is a name (`DOF`) or an integer (`6`).
fn length(e: &syn::Expr) -> Option<String> {
    match e {
        syn::Expr::Path(p) if p.qself.is_none() => Some(p.path.get_ident()?.to_string()),
        syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) => {
            Some(i.base10_digits().into())
        }
        _ => None,
    }
}

fn is_f64(ty: &syn::Type) -> bool {
    matches!(ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = r#"
pub const DOF: usize = 2;
pub struct Coefficients;
/// Doc.
#[must_use]
#[rustfmt::skip]
pub fn torque(q: &[f64; DOF], qd: &[f64; DOF]) -> [f64; DOF] { *q }
#[must_use]
pub fn jacobian0(q: &[f64; DOF]) -> [[f64; DOF]; 6] { [*q; 6] }
#[must_use]
#[allow(clippy::type_complexity)]
pub fn pair(q: &[f64; DOF]) -> ([[f64; DOF]; DOF], [f64; DOF]) { ([*q; DOF], *q) }
pub fn torque_from(c: &Coefficients, qd: &[f64; DOF]) -> [f64; DOF] { *qd }
fn private(q: &[f64; DOF]) -> [f64; DOF] { *q }
"#;

    #[test]
    fn every_public_function_gets_a_wrapper_and_only_those() {
        let w = Wrappers::of(&syn::parse_file(SOURCE).unwrap()).unwrap();
        let names: Vec<&str> = w.functions.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["torque", "jacobian0", "pair", "torque_from"]);
        let module = crate::emit::format_source(&format!("{SOURCE}{}", w.module("robot"))).unwrap();
        for want in [
            "pub fn torque(q: &SVector<f64, DOF>, qd: &SVector<f64, DOF>) -> SVector<f64, DOF>",
            "let r = super::torque(&(*q).into(), &(*qd).into());\n        SVector::from(r)",
            "pub fn jacobian0(q: &SVector<f64, DOF>) -> SMatrix<f64, 6, DOF>",
            "SMatrix::<f64, DOF, 6>::from(r).transpose()",
            "-> (SMatrix<f64, DOF, DOF>, SVector<f64, DOF>)",
            "#[allow(clippy::type_complexity)]",
            "pub fn torque_from(c: &Coefficients, qd: &SVector<f64, DOF>)",
            "super::torque_from(c, &(*qd).into())",
            "use super::{Coefficients, DOF};",
            "use nalgebra::{SMatrix, SVector};",
            "/// [`torque`](super::torque) with nalgebra types.",
        ] {
            assert!(module.contains(want), "{want} missing from\n{module}");
        }
        assert!(!module.contains("fn private(q: &SVector"));
        let tests = crate::emit::format_source(&w.tests("robot").unwrap()).unwrap();
        assert!(tests.contains("same_matrix(\"jacobian0\", k, &got, &want);"), "{tests}");
        assert!(tests.contains("let c: Coefficients = robot::coefficients(&Q[k]);"), "{tests}");
    }

    #[test]
    fn a_signature_it_cannot_translate_is_an_error() {
        let err = Wrappers::of(
            &syn::parse_file("pub fn f(x: &[u8; 3]) -> [f64; 3] { [0.0; 3] }").unwrap(),
        )
        .unwrap_err();
        assert!(err.contains("`f`"), "{err}");
        let w = Wrappers::of(
            &syn::parse_file("pub struct S; pub fn f(s: &S) -> [f64; 3] { [0.0; 3] }").unwrap(),
        )
        .unwrap();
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
