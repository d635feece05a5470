//! The generated crate's C face (`symdyn build --c`): a module `capi` behind the crate's
//! feature `capi`, one `extern "C"` function per public function of the crate's table, the
//! header `include/<name>.h` declaring them, and the package `capi/` that links them into a
//! static and a shared library, with its tests (each C function against its Rust function
//! bit for bit, and a C program compiled with the system `cc` against the static library,
//! checking the values at the reference states).
//!
//! Everything is read from the table of [`Function`]s, as `na` is: `<name>_<function>`
//! takes its inputs as `const double *` (matrices row-major, the lengths in the header), a
//! scalar as `double`, a frame index as `size_t`, a reference frame as `int`, in the Rust
//! argument order; then one `double *` per output (a named result's fields in order);
//! returns `void`. A null pointer anywhere makes the call write nothing; a reference that is
//! none of the three writes NaN into every output. Nothing allocates, nothing can unwind
//! into C. Functions the header cannot spell (generic over lanes, or taking the split form's
//! `Coefficients`) are left out, and the header says which.
//!
//! Why a package of its own: a crate's `crate-type` cannot depend on a feature, and Cargo
//! builds every listed crate type for each dependent; a `staticlib` needs `std`'s panic
//! handler, so listing it in the model's crate would break every `no_std` user of it.

use std::fmt::Write;

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use super::item::{Entry, Function, Len, Ty, doc_attrs, ident};
use super::reference::{CHECKS, FRAME_MOTIONS, Given, Want, checked_data};
use super::{Family, Item, Style};

/// The module's name in the generated crate: `puma560::capi::puma560_torque`.
pub(crate) const MODULE: &str = "capi";

/// The values of the lengths the header defines.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sizes {
    pub dof: usize,
    pub nq: usize,
    /// `BASE_COUNT` and `STANDARD_COUNT` (none without the identification family).
    pub params: Option<(usize, usize)>,
}

/// The C functions of a generated crate.
#[derive(Debug, Clone)]
pub(crate) struct Capi<'a> {
    krate: String,
    functions: Vec<&'a Function>,
    /// Public functions with no C form, by name.
    left_out: Vec<&'a str>,
}

/// What a C function's argument or output is.
fn plain(ty: &Ty) -> bool {
    matches!(ty, Ty::Vector(_) | Ty::Matrix { .. } | Ty::Scalar)
}

/// The outputs of `f`: a named result's fields, or one output named by what it holds.
fn outputs(f: &Function) -> Vec<(&'static str, &Ty)> {
    match &f.ret {
        Ty::Tuple(m) => m.iter().map(|(n, t)| (*n, t)).collect(),
        ty => {
            let name = match (f.family, ty) {
                (
                    Family::Dynamics | Family::Identification | Family::Sums,
                    Ty::Vector(Len::Dof),
                ) => "tau",
                (Family::Forward, Ty::Vector(Len::Dof)) => "qdd",
                _ => "out",
            };
            vec![(name, ty)]
        }
    }
}

/// The number of `f64`s of an array type, as the header spells it.
fn c_length(ty: &Ty, prefix: &str) -> String {
    let len = |l: Len| match l {
        Len::Fixed(n) => n.to_string(),
        other => format!("{prefix}_{}", other.name().unwrap_or("L")),
    };
    match ty {
        Ty::Vector(n) => len(*n),
        Ty::Matrix { rows, cols } => format!("{} * {}", len(*rows), len(*cols)),
        _ => "1".into(),
    }
}

/// The Rust type of a pointer's target: the array itself (`f64` for a scalar).
fn target(ty: &Ty) -> TokenStream {
    ty.tokens(Style::Crate)
}

/// NaN of an array type.
fn nan(ty: &Ty) -> TokenStream {
    value(ty, quote!(f64::NAN))
}

/// A sentinel of an array type, what the tests fill the outputs with.
fn fill(ty: &Ty) -> TokenStream {
    value(ty, quote!(0.25_f64))
}

/// `x` in every entry of an array type.
fn value(ty: &Ty, x: TokenStream) -> TokenStream {
    match ty {
        Ty::Vector(n) => {
            let n = n.tokens(Style::Crate);
            quote!([#x; #n])
        }
        Ty::Matrix { rows, cols } => {
            let (r, c) = (rows.tokens(Style::Crate), cols.tokens(Style::Crate));
            quote!([[#x; #c]; #r])
        }
        _ => x,
    }
}

impl<'a> Capi<'a> {
    /// Every public function of `items` the header can spell.
    pub(crate) fn of(items: &'a [Item], krate: &str) -> Self {
        let (mut functions, mut left_out) = (Vec::new(), Vec::new());
        for item in items {
            let Item::Function(f) = item else { continue };
            if !f.public {
                continue;
            }
            let args = f.args.iter().all(|a| plain(&a.ty) || a.ty.by_value());
            let ret = match &f.ret {
                Ty::Tuple(m) => m.iter().all(|(_, t)| plain(t)),
                t => plain(t),
            };
            if args && ret && !f.lanes {
                functions.push(f);
            } else {
                left_out.push(f.name.as_str());
            }
        }
        Capi { krate: krate.into(), functions, left_out }
    }

    /// The C name of `f`.
    fn name(&self, f: &Function) -> String {
        format!("{}_{}", self.krate, f.name)
    }

    /// The module `capi`, with its README entry.
    pub(crate) fn module(&self) -> Item {
        let doc = format!(
            "Every public function of this crate as an `extern \"C\"` function over plain `f64`\n\
             arrays (feature `capi`; declared in `include/{0}.h`, linked into a static and a\n\
             shared library by the package `capi/`): `{0}_<function>`, its inputs as pointers to\n\
             the arrays (matrices row-major) in the Rust argument order, then one pointer per\n\
             output (a named result's fields in order). A null pointer makes the call write\n\
             nothing; a `reference` other than 0 (`Local`), 1 (`World`), 2\n\
             (`LocalWorldAligned`) writes NaN into every output.",
            self.krate
        );
        let attrs = doc_attrs(&doc);
        let module = ident(MODULE);
        let functions = self.functions.iter().map(|f| self.function(f));
        let reference =
            self.functions.iter().any(|f| f.args.iter().any(|a| a.ty == Ty::Reference)).then(
                || {
                    quote! {
                        /// The crate's `ReferenceFrame` of a C `int`: 0, 1, 2 in the enum's order.
                        fn reference_frame(r: core::ffi::c_int) -> Option<ReferenceFrame> {
                            match r {
                                0 => Some(ReferenceFrame::Local),
                                1 => Some(ReferenceFrame::World),
                                2 => Some(ReferenceFrame::LocalWorldAligned),
                                _ => None,
                            }
                        }
                    }
                },
            );
        let tokens = quote! {
            #attrs
            #[cfg(feature = "capi")]
            #[rustfmt::skip]
            #[allow(clippy::missing_safety_doc)]
            pub mod #module {
                #[allow(unused_imports)]
                use super::*;
                #reference
                #(#functions)*
            }
        };
        Item::Other {
            tokens,
            entry: Some(Entry {
                name: MODULE.into(),
                kind: "mod",
                doc,
                family: Family::C,
                ty: None,
            }),
        }
    }

    /// One `extern "C"` function.
    fn function(&self, f: &Function) -> TokenStream {
        let c_name = format_ident!("{}", self.name(f));
        let name = ident(&f.name);
        let doc = format!(
            " [`{0}`](super::{0}) for C: `{1}` in `include/{2}.h`.\n\n # Safety\n\n Each pointer is null (then nothing is read or written) or points to as many\n `f64`s as the header says, the inputs readable, the outputs writable.",
            f.name,
            self.name(f),
            self.krate
        );
        let doc = doc.lines().map(|l| l.strip_prefix(' ').unwrap_or(l).to_string());
        let doc = doc_attrs(&doc.collect::<Vec<_>>().join("\n"));
        let outs = outputs(f);
        let mut params = Vec::new();
        let mut pointers: Vec<Ident> = Vec::new();
        let mut reads = Vec::new();
        let mut call = Vec::new();
        let mut refuse = None;
        for a in &f.args {
            let id = ident(a.name);
            match &a.ty {
                Ty::Scalar => {
                    params.push(quote!(#id: f64));
                    call.push(quote!(#id));
                }
                Ty::Index => {
                    params.push(quote!(#id: usize));
                    call.push(quote!(#id));
                }
                Ty::Reference => {
                    params.push(quote!(#id: core::ffi::c_int));
                    let writes = outs.iter().map(|(o, t)| {
                        let (o, t, v) = (ident(o), target(t), nan(t));
                        quote!(unsafe { #o.cast::<#t>().write_unaligned(#v) };)
                    });
                    refuse = Some(quote! {
                        let Some(#id) = reference_frame(#id) else {
                            #(#writes)*
                            return;
                        };
                    });
                    call.push(quote!(#id));
                }
                ty => {
                    let t = target(ty);
                    params.push(quote!(#id: *const f64));
                    pointers.push(id.clone());
                    reads.push(quote!(let #id = unsafe { #id.cast::<#t>().read_unaligned() };));
                    call.push(quote!(&#id));
                }
            }
        }
        for (o, _) in &outs {
            let o = ident(o);
            params.push(quote!(#o: *mut f64));
            pointers.push(o);
        }
        let results: Vec<Ident> = (0..outs.len()).map(|i| format_ident!("r{i}")).collect();
        let pattern = if outs.len() > 1 { quote!((#(#results),*)) } else { quote!(#(#results)*) };
        let writes = outs.iter().zip(&results).map(|((o, t), r)| {
            let (o, t) = (ident(o), target(t));
            quote!(unsafe { #o.cast::<#t>().write_unaligned(#r) };)
        });
        quote! {
            #doc
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn #c_name(#(#params),*) {
                if #(#pointers.is_null())||* {
                    return;
                }
                #refuse
                #(#reads)*
                let #pattern = super::#name(#(#call),*);
                #(#writes)*
            }
        }
    }

    /// `include/<name>.h`.
    pub(crate) fn header(&self, banner: &str, sizes: Sizes, frames: &[String]) -> String {
        let up = self.krate.to_uppercase();
        let mut s = String::new();
        let _ = writeln!(s, "/* {banner} */");
        let _ = writeln!(
            s,
            "/*\n * C interface of the Rust crate `{0}` (its feature `capi`; the libraries are built by\n * `cargo build --release --manifest-path capi/Cargo.toml`: capi/target/release/lib{0}.a\n * and lib{0}.so).\n *\n * Each function takes its inputs as `const double *` in the Rust argument order\n * (matrices row-major), then one `double *` per output, and returns nothing. A null\n * pointer makes the call write nothing; a `reference` that is not one of\n * {up}_LOCAL, {up}_WORLD, {up}_LOCAL_WORLD_ALIGNED writes NaN into every output.\n * Nothing allocates; the functions are reentrant.\n */",
            self.krate
        );
        let _ = writeln!(s, "#ifndef {up}_H\n#define {up}_H\n\n#include <stddef.h>\n");
        let _ = writeln!(s, "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n");
        let define = |s: &mut String, name: &str, value: String, doc: &str| {
            let _ = writeln!(s, "/* {doc} */\n#define {up}_{name} {value}");
        };
        define(
            &mut s,
            "DOF",
            sizes.dof.to_string(),
            "Velocity coordinates: the length of qd, qdd and the torques.",
        );
        define(&mut s, "NV", sizes.dof.to_string(), "The same as DOF.");
        define(&mut s, "NQ", sizes.nq.to_string(), "Configuration coordinates: the length of q.");
        if let Some((base, standard)) = sizes.params {
            define(&mut s, "BASE_COUNT", base.to_string(), "Base parameters: the length of p.");
            define(
                &mut s,
                "STANDARD_COUNT",
                standard.to_string(),
                "Standard parameters: the length of `standard`.",
            );
        }
        define(&mut s, "FRAME_COUNT", frames.len().to_string(), "Frames with functions.");
        for (k, f) in frames.iter().enumerate() {
            define(
                &mut s,
                &format!("FRAME_{}", f.to_uppercase()),
                k.to_string(),
                &format!("The index of frame `{f}` (the `frame` of {}_frame_*).", self.krate),
            );
        }
        if self.functions.iter().any(|f| f.args.iter().any(|a| a.ty == Ty::Reference)) {
            let _ = writeln!(
                s,
                "/* The axes a frame's functions answer in (Pinocchio's ReferenceFrame). */\n#define {up}_LOCAL 0\n#define {up}_WORLD 1\n#define {up}_LOCAL_WORLD_ALIGNED 2"
            );
        }
        s.push('\n');
        for f in &self.functions {
            let _ = writeln!(s, "/*");
            for line in f.doc.lines() {
                let line = line.replace("*/", "* /");
                let _ = writeln!(s, "{}", format!(" * {line}").trim_end());
            }
            let _ = writeln!(s, " *");
            let mut params = Vec::new();
            for a in &f.args {
                let (param, what) = match &a.ty {
                    Ty::Scalar => (format!("double {}", a.name), "a number".to_string()),
                    Ty::Index => (
                        format!("size_t {}", a.name),
                        format!("a frame index, below {up}_FRAME_COUNT (NaN past the last)"),
                    ),
                    Ty::Reference => (
                        format!("int {}", a.name),
                        format!("{up}_LOCAL, {up}_WORLD or {up}_LOCAL_WORLD_ALIGNED"),
                    ),
                    ty => (
                        format!("const double *{}", a.name),
                        format!("{} doubles in", c_length(ty, &up)),
                    ),
                };
                let _ = writeln!(s, " * {}: {what}", a.name);
                params.push(param);
            }
            for (o, ty) in outputs(f) {
                let _ = writeln!(s, " * {o}: {} doubles out", c_length(ty, &up));
                params.push(format!("double *{o}"));
            }
            let _ = writeln!(s, " */\nvoid {}({});\n", self.name(f), params.join(", "));
        }
        if !self.left_out.is_empty() {
            let _ = writeln!(
                s,
                "/* Rust only (generic over lanes, or taking a Rust type): {}. */\n",
                self.left_out.join(", ")
            );
        }
        let _ = writeln!(s, "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {up}_H */");
        s
    }

    /// The Rust tests of the C functions (`capi/tests/functions.rs`'s body): each through its
    /// pointers against the Rust function at every test state, bit for bit; then with a null
    /// input (nothing written), a null last output (no other output written) and, taking a
    /// reference, an unknown one (NaN everywhere). The helpers `Flat`, `bits` and
    /// `c_reference` are the file's own.
    pub(crate) fn tests(&self) -> Result<TokenStream, String> {
        let krate = ident(&self.krate);
        let mut tests = Vec::new();
        for f in &self.functions {
            let (name, c_name) = (ident(&f.name), format_ident!("{}", self.name(f)));
            let mut lets = Vec::new();
            let (mut rust_args, mut c_args) = (Vec::new(), Vec::new());
            for a in &f.args {
                let value =
                    super::nalgebra::test_value(&krate, a.name, &a.ty).ok_or_else(|| {
                        format!("no test value for argument `{}` of `{}`", a.name, f.name)
                    })?;
                let (id, ty) = (ident(a.name), a.ty.tokens(Style::Crate));
                lets.push(quote!(let #id: #ty = #value;));
                rust_args.push(if a.ty.by_value() { quote!(#id) } else { quote!(&#id) });
                c_args.push(match &a.ty {
                    Ty::Scalar | Ty::Index => quote!(#id),
                    Ty::Reference => quote!(c_reference(#id)),
                    _ => quote!(#id.as_ptr().cast::<f64>()),
                });
            }
            let outs = outputs(f);
            let got: Vec<Ident> = (0..outs.len()).map(|i| format_ident!("got{i}")).collect();
            let want: Vec<Ident> = (0..outs.len()).map(|i| format_ident!("want{i}")).collect();
            let fills: Vec<TokenStream> = outs.iter().map(|(_, t)| fill(t)).collect();
            let types: Vec<TokenStream> = outs.iter().map(|(_, t)| target(t)).collect();
            let pattern = if outs.len() > 1 { quote!((#(#want),*)) } else { quote!(#(#want)*) };
            let out_ptrs: Vec<TokenStream> =
                got.iter().map(|g| quote!(#g.as_mut_ptr().cast::<f64>())).collect();
            let what = f.name.as_str();
            let reset = quote!(#(#got = [#fills];)*);
            let untouched = |skip_last: bool| {
                let n = if skip_last { got.len() - 1 } else { got.len() };
                let g = &got[..n];
                let fills = &fills[..n];
                quote!(#(assert_eq!(bits(&#g[0]), bits(&#fills), "{}: a null pointer wrote", #what);)*)
            };
            let mut checks = Vec::new();
            if let Some(first) = f.args.iter().position(|a| !a.ty.by_value()) {
                let args = c_args
                    .iter()
                    .enumerate()
                    .map(|(i, c)| if i == first { quote!(core::ptr::null()) } else { c.clone() });
                let keep = untouched(false);
                checks.push(quote! {
                    #reset
                    unsafe { #c_name(#(#args,)* #(#out_ptrs),*) };
                    #keep
                });
            }
            let front = &out_ptrs[..out_ptrs.len() - 1];
            let keep = untouched(true);
            let reset_front =
                got[..got.len() - 1].iter().zip(&fills).map(|(g, v)| quote!(#g = [#v];));
            checks.push(quote! {
                #(#reset_front)*
                unsafe { #c_name(#(#c_args,)* #(#front,)* core::ptr::null_mut()) };
                #keep
            });
            if f.args.iter().any(|a| a.ty == Ty::Reference) {
                let bad = f
                    .args
                    .iter()
                    .zip(&c_args)
                    .map(|(a, c)| if a.ty == Ty::Reference { quote!(3) } else { c.clone() });
                checks.push(quote! {
                    unsafe { #c_name(#(#bad,)* #(#out_ptrs),*) };
                    #(assert!(bits(&#got[0]).iter().all(|b| f64::from_bits(*b).is_nan()), "{}: an unknown reference gives NaN", #what);)*
                });
            }
            tests.push(quote! {
                #[test]
                fn #name() {
                    for k in 0..Q.len() {
                        #(#lets)*
                        let #pattern = #krate::#name(#(#rust_args),*);
                        #(let mut #got: [#types; 1] = [#fills];)*
                        unsafe { #c_name(#(#c_args,)* #(#out_ptrs),*) };
                        #(assert_eq!(bits(&#got[0]), bits(&#want), "{}, state {}", #what, k);)*
                        #(#checks)*
                    }
                }
            });
        }
        Ok(quote!(#(#tests)*))
    }

    /// `capi/tests/reference.c`: the C program the harness compiles against the static
    /// library, checking the functions the reference data covers at every state.
    pub(crate) fn program(&self, frames: &[String]) -> String {
        let (k, up) = (&self.krate, self.krate.to_uppercase());
        let has = |n: &str| self.functions.iter().any(|f| f.name == n);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "/* The C interface of `{k}` against symdyn's numeric reference engine at the states of\n * tests/reference/data.rs (reference_data.h is written from it by tests/c.rs). */\n#include <math.h>\n#include <stdio.h>\n#include <string.h>\n\n#include \"{k}.h\"\n#include \"reference_data.h\"\n"
        );
        s.push_str(
            "static int failures = 0;\n\n\
             static void check(const char *what, int k, const double *got, const double *want, size_t n, double tol) {\n\
             \x20   for (size_t i = 0; i < n; i++) {\n\
             \x20       double scale = fabs(want[i]) > 1.0 ? fabs(want[i]) : 1.0;\n\
             \x20       if (!(fabs(got[i] - want[i]) <= tol * scale)) {\n\
             \x20           fprintf(stderr, \"%s, state %d, entry %zu: %.17g vs %.17g\\n\", what, k, i, got[i], want[i]);\n\
             \x20           failures++;\n\
             \x20       }\n\
             \x20   }\n\
             }\n\n",
        );
        let _ = writeln!(s, "int main(void) {{\n    for (int k = 0; k < STATES; k++) {{");
        let _ = writeln!(
            s,
            "        double v[6 * {up}_DOF > 36 ? 6 * {up}_DOF : 36], w[6 * {up}_DOF > 36 ? 6 * {up}_DOF : 36];"
        );
        let dof = format!("{up}_DOF");
        let given = |g: &Given| match g {
            Given::Data(d) => format!("{d}[k]"),
            Given::Number(n) => (*n).to_string(),
        };
        for c in &CHECKS {
            let Some(f) = self.functions.iter().find(|f| f.name == c.function) else { continue };
            let outs = outputs(f);
            let _ = writeln!(s, "        {{");
            for (i, (_, ty)) in outs.iter().enumerate() {
                let _ = writeln!(s, "            double o{i}[{}];", c_length(ty, &up));
            }
            let mut args: Vec<String> = c.args.iter().map(given).collect();
            args.extend((0..outs.len()).map(|i| format!("o{i}")));
            let _ = writeln!(s, "            {k}_{}({});", c.function, args.join(", "));
            for (i, ((name, ty), want)) in outs.iter().zip(c.want).enumerate() {
                let n = c_length(ty, &up);
                let what = if outs.len() > 1 {
                    format!("{}.{name}", c.function)
                } else {
                    c.function.to_string()
                };
                let data = match want {
                    Want::Data(d) => format!("{d}[k]"),
                    Want::Sum(a, b) => {
                        let _ = writeln!(
                            s,
                            "            for (size_t i = 0; i < {n}; i++) w[i] = {a}[k][i] + {b}[k][i];"
                        );
                        "w".into()
                    }
                };
                let _ =
                    writeln!(s, "            check(\"{what}\", k, o{i}, {data}, {n}, {});", c.tol);
            }
            let _ = writeln!(s, "        }}");
        }
        for f in frames {
            let big = f.to_uppercase();
            if has(&format!("pose_{f}")) {
                let _ = writeln!(
                    s,
                    "        {k}_pose_{f}(Q[k], v);\n        check(\"pose_{f}\", k, v, POSE_{big}[k], 16, 1e-9);"
                );
            }
            let _ = writeln!(s, "        for (int r = 0; r < 3; r++) {{");
            let _ = writeln!(
                s,
                "            {k}_jacobian_{f}(Q[k], r, v);\n            check(\"jacobian_{f}\", k, v, JACOBIAN_{big}[k] + r * 6 * {dof}, 6 * {dof}, 1e-9);"
            );
            for (m, (g, args)) in FRAME_MOTIONS.iter().enumerate() {
                let args: Vec<String> = args.iter().map(given).collect();
                let _ = writeln!(
                    s,
                    "            {k}_{g}_{f}({}, r, v);\n            check(\"{g}_{f}\", k, v, MOTION_{big}[k] + (r * 4 + {m}) * 6, 6, 1e-9);",
                    args.join(", ")
                );
            }
            let _ = writeln!(s, "        }}");
        }
        // A null output: nothing written, nothing read; an unknown reference: NaN.
        let _ = writeln!(
            s,
            "        memcpy(w, v, sizeof v);\n        {k}_gravity(Q[k], NULL);\n        {k}_gravity(NULL, v);\n        if (memcmp(w, v, sizeof v) != 0) {{ fprintf(stderr, \"a null pointer wrote\\n\"); failures++; }}"
        );
        if let Some(f) = frames.first() {
            let _ = writeln!(
                s,
                "        {k}_jacobian_{f}(Q[k], 3, v);\n        for (int i = 0; i < 6 * {dof}; i++) if (!isnan(v[i])) {{ fprintf(stderr, \"an unknown reference did not give NaN\\n\"); failures++; break; }}"
            );
        }
        let _ = writeln!(
            s,
            "    }}\n    if (failures) {{\n        fprintf(stderr, \"%d mismatches\\n\", failures);\n        return 1;\n    }}\n    printf(\"the C interface of {k} matches the reference at %d states\\n\", STATES);\n    return 0;\n}}"
        );
        s
    }

    /// The package `capi/` and the header: `(path, contents)` relative to the crate root.
    pub(crate) fn files(
        &self,
        banner: &str,
        sizes: Sizes,
        frames: &[String],
    ) -> Result<Vec<(String, String)>, String> {
        let k = &self.krate;
        let cargo = format!(
            "# {banner}\n\
             # The C libraries of `{k}`: `cargo build --release --manifest-path capi/Cargo.toml`\n\
             # writes capi/target/release/lib{k}.a and lib{k}.so; include/{k}.h declares them.\n\
             [package]\n\
             name = \"{k}-capi\"\n\
             version = \"0.1.0\"\n\
             edition = \"2021\"\n\
             description = \"The C interface of {k}, generated by symdyn\"\n\
             publish = false\n\
             \n\
             [lib]\n\
             name = \"{k}\"\n\
             crate-type = [\"staticlib\", \"cdylib\", \"rlib\"]\n\
             \n\
             [dependencies]\n\
             # The model's crate with its `extern \"C\"` functions (and `std`, the libraries' panic handler).\n\
             model = {{ package = \"{k}\", path = \"..\", features = [\"capi\", \"std\"] }}\n\
             \n\
             # Its own workspace: the libraries build alone, wherever the model's crate lives.\n\
             [workspace]\n\
             \n\
             [profile.release]\n\
             panic = \"abort\"\n"
        );
        let lib = quote! {
            #![doc = " The C libraries of the model's crate: its `capi` module, re-exported so the static\n and shared libraries export every `extern \"C\"` function (declared in `include/*.h`)."]
            #![no_std]
            pub use model::capi::*;
        };
        let krate = ident(k);
        let tests = self.tests()?;
        let functions = quote! {
            #![doc = " Each C function, called through its pointers, against the Rust function it wraps (bit\n for bit), with null pointers (nothing written) and an unknown reference (NaN)."]
            #![allow(unused_imports, clippy::needless_range_loop)]
            use model as #krate;
            use model::*;
            use model::capi::*;
            #[path = "../../tests/reference/data.rs"]
            #[allow(dead_code)]
            mod data;
            use data::*;

            mod common;
            use common::Flat;
            /// The bits of every entry.
            fn bits<T: Flat>(x: &T) -> Vec<u64> {
                let mut out = Vec::new();
                x.flat(&mut out);
                out.iter().map(|v| v.to_bits()).collect()
            }
            /// The header's `int` of a reference.
            #[allow(dead_code)]
            fn c_reference(r: ReferenceFrame) -> core::ffi::c_int {
                match r {
                    ReferenceFrame::Local => 0,
                    ReferenceFrame::World => 1,
                    ReferenceFrame::LocalWorldAligned => 2,
                }
            }
            #tests
        };
        let mut tables: Vec<String> = checked_data().into_iter().map(String::from).collect();
        for f in frames {
            let up = f.to_uppercase();
            tables.extend(["POSE", "JACOBIAN", "MOTION"].map(|t| format!("{t}_{up}")));
        }
        let tables = tables.iter().map(|t| {
            let id = ident(t);
            quote!(header.push_str(&table(#t, &data::#id));)
        });
        let harness = quote! {
            #![doc = " The C program `tests/reference.c`, compiled with the system `cc` (or `$CC`) against the\n static library and `include/*.h`, checks the functions at the reference states of\n `tests/reference/data.rs` (written here as `reference_data.h`)."]
            use model::{DOF, NQ};
            use std::path::{Path, PathBuf};
            use std::process::Command;
            #[path = "../../tests/reference/data.rs"]
            #[allow(dead_code)]
            mod data;

            mod common;
            use common::Flat;

            /// `const double NAME[states][n] = {…};`, each value exact (`{:e}` round-trips).
            fn table<T: Flat, const S: usize>(name: &str, per_state: &[T; S]) -> String {
                let rows: Vec<Vec<f64>> = per_state.iter().map(|x| { let mut v = Vec::new(); x.flat(&mut v); v }).collect();
                let n = rows.first().map_or(0, Vec::len);
                let rows: Vec<String> = rows.iter().map(|r| {
                    let v: Vec<String> = r.iter().map(|x| if x.is_nan() { "NAN".to_string() } else { format!("{x:e}") }).collect();
                    format!("{{{}}}", v.join(", "))
                }).collect();
                format!("const double {name}[{S}][{n}] = {{\n{}\n}};\n", rows.join(",\n"))
            }

            /// The static library cargo built for this test run: the newest `lib<name>*.a` beside
            /// the test executable (cargo keeps a dependency's artifacts in `deps/`).
            fn static_library() -> PathBuf {
                let exe = std::env::current_exe().expect("the test executable");
                let deps = exe.parent().expect("the test executable's folder");
                let name = format!("lib{}", #k);
                let mut found: Vec<(std::time::SystemTime, PathBuf)> = Vec::new();
                for dir in [deps, deps.parent().unwrap_or(deps)] {
                    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
                        let path = entry.path();
                        let file = path.file_name().and_then(|f| f.to_str()).unwrap_or("");
                        if file.starts_with(&name) && file.ends_with(".a") {
                            let rest = &file[name.len()..file.len() - 2];
                            if rest.is_empty() || rest.starts_with('-') {
                                let time = entry.metadata().and_then(|m| m.modified()).unwrap_or(std::time::UNIX_EPOCH);
                                found.push((time, path));
                            }
                        }
                    }
                }
                found.sort();
                found.pop().map(|(_, p)| p).expect("cargo builds the static library for the tests")
            }

            #[test]
            fn the_c_program_matches_the_reference() {
                let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
                let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c");
                std::fs::create_dir_all(&out).unwrap();
                let mut header = format!("/* From tests/reference/data.rs (DOF = {DOF}, NQ = {NQ}). */\n#include <math.h>\n#define STATES {}\n", data::Q.len());
                #(#tables)*
                std::fs::write(out.join("reference_data.h"), header).unwrap();
                let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
                let program = out.join("reference");
                let mut command = Command::new(&cc);
                command
                    .args(["-std=c99", "-O1", "-Wall", "-Wextra", "-Werror", "-pedantic"])
                    .arg("-I").arg(manifest.join("../include"))
                    .arg("-I").arg(&out)
                    .arg(manifest.join("tests/reference.c"))
                    .arg(static_library())
                    .arg("-o").arg(&program);
                // What a Rust static library needs from the system (`rustc --print native-static-libs`).
                if cfg!(target_os = "macos") {
                    command.args(["-framework", "CoreFoundation", "-lSystem"]);
                } else {
                    command.args(["-lpthread", "-ldl", "-lm"]);
                }
                let built = command.output().unwrap_or_else(|e| panic!("{cc}: {e}"));
                assert!(built.status.success(), "{cc} failed:\n{}", String::from_utf8_lossy(&built.stderr));
                let ran = Command::new(&program).output().unwrap();
                assert!(
                    ran.status.success(),
                    "{}{}",
                    String::from_utf8_lossy(&ran.stdout),
                    String::from_utf8_lossy(&ran.stderr)
                );
            }
        };
        let common = quote! {
            #![doc = " What both test files read the reference data with."]
            /// Every entry of an array, in memory order.
            pub trait Flat {
                /// The entries, appended to `out`.
                fn flat(&self, out: &mut Vec<f64>);
            }
            impl Flat for f64 {
                fn flat(&self, out: &mut Vec<f64>) {
                    out.push(*self);
                }
            }
            impl<T: Flat, const N: usize> Flat for [T; N] {
                fn flat(&self, out: &mut Vec<f64>) {
                    for x in self {
                        x.flat(out);
                    }
                }
            }
        };
        let rust = |t: TokenStream| -> Result<String, String> {
            Ok(super::format_file(&super::item::file(t)?))
        };
        Ok(vec![
            (format!("include/{k}.h"), self.header(banner, sizes, frames)),
            ("capi/Cargo.toml".into(), cargo),
            ("capi/src/lib.rs".into(), rust(lib)?),
            ("capi/tests/common/mod.rs".into(), rust(common)?),
            ("capi/tests/functions.rs".into(), rust(functions)?),
            ("capi/tests/c.rs".into(), rust(harness)?),
            ("capi/tests/reference.c".into(), self.program(frames)),
        ])
    }
}
