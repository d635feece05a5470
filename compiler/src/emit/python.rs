//! The generated crate's Python face (`symdyn build --python`): `src/python.rs` behind the
//! feature `python` (PyO3, abi3 for Python ≥ 3.9, numpy arrays in and out), a
//! `pyproject.toml` whose build backend is maturin (so `pip install ./<name>` builds and
//! installs it), the type stubs `<name>.pyi`, and `tests/python/test_<name>.py`, which
//! checks every function, one state and batched, against the reference data the generator
//! wrote (`tests/reference/data.rs`).
//!
//! Everything is read from the table of [`Function`]s, as `na` and `capi` are. Each public
//! function (but the lanes and those taking a Rust type) becomes a Python function of the
//! same name: an array argument is a float64 array of its Rust shape (one state) or with a
//! leading batch axis `B`; every array argument of a call is one state or all are batches of
//! the same `B`. A batch runs across threads (rayon) with the GIL released, `torque` and
//! `gravity` through their lanes (AVX2 and FMA chosen at run time where the CPU has them).
//! A named result is a tuple of arrays in field order; a scalar result of one state is a
//! float. A wrong type, dtype or shape, mixed batches or an unknown reference raise
//! `ValueError` naming the argument and what was expected; nothing panics.

use std::fmt::Write;

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use super::Style;
use super::item::{Function, Item, Len, Ty, doc_attrs, ident};
use super::reference::{CHECKS, FRAME_MOTIONS, Given, Want};

/// The lane count of the batch path of functions with lanes.
const LANES: usize = 4;

/// The Python functions of a generated crate.
#[derive(Debug, Clone)]
pub(crate) struct Python<'a> {
    krate: String,
    functions: Vec<&'a Function>,
    /// Functions with lanes (`torque_lanes` of `torque`), by the scalar function's name.
    lanes: Vec<&'a Function>,
    /// The crate's constants Python has: name and Python type.
    constants: Vec<(&'a str, &'static str)>,
    left_out: Vec<&'a str>,
}

/// The Python type of a constant's Rust type, for the ones the module has.
fn python_type(rust: &str) -> Option<&'static str> {
    Some(match rust {
        "usize" => "int",
        "bool" => "bool",
        "f64" => "float",
        t if t.starts_with("[&str;") => "tuple[str, ...]",
        t if t.starts_with("[bool;") => "tuple[bool, ...]",
        t if t.starts_with("[f64;") => "NDArray[np.float64]",
        _ => return None,
    })
}

fn plain(ty: &Ty) -> bool {
    matches!(ty, Ty::Vector(_) | Ty::Matrix { .. } | Ty::Scalar)
}

/// The members of a result.
fn members(ty: &Ty) -> Vec<(&'static str, &Ty)> {
    match ty {
        Ty::Tuple(m) => m.iter().map(|(n, t)| (*n, t)).collect(),
        t => vec![("", t)],
    }
}

/// A length as Python prints it (the crate's constants are module attributes).
fn py_len(len: Len) -> String {
    match len {
        Len::Fixed(n) => n.to_string(),
        other => other.name().unwrap_or("L").to_string(),
    }
}

/// The shape of an array type, Python's spelling.
fn py_shape(ty: &Ty) -> String {
    match ty {
        Ty::Vector(n) => format!("({},)", py_len(*n)),
        Ty::Matrix { rows, cols } => format!("({}, {})", py_len(*rows), py_len(*cols)),
        _ => "()".into(),
    }
}

impl<'a> Python<'a> {
    /// Every public function of `items` Python can take.
    pub(crate) fn of(items: &'a [Item], krate: &str) -> Self {
        let (mut functions, mut lanes, mut constants, mut left_out) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for item in items {
            let f = match item {
                Item::Function(f) if f.public => f,
                Item::Other { entry: Some(e), .. } if e.kind == "const" => {
                    if let Some(t) = e.ty.as_deref().and_then(python_type) {
                        constants.push((e.name.as_str(), t));
                    }
                    continue;
                }
                _ => continue,
            };
            if f.lanes {
                lanes.push(f);
                continue;
            }
            let args = f.args.iter().all(|a| plain(&a.ty) || a.ty.by_value());
            if args && members(&f.ret).iter().all(|(_, t)| plain(t)) {
                functions.push(f);
            } else {
                left_out.push(f.name.as_str());
            }
        }
        Python { krate: krate.into(), functions, lanes, constants, left_out }
    }

    /// The lanes function of `f`, when it has one taking the same arguments.
    fn lanes_of(&self, f: &Function) -> Option<&'a Function> {
        let name = format!("{}_lanes", f.name);
        let vectors = f.args.iter().all(|a| matches!(a.ty, Ty::Vector(_)));
        self.lanes
            .iter()
            .copied()
            .find(|l| vectors && l.name == name && l.args.len() == f.args.len())
    }

    /// The docstring: the Rust documentation, then the arguments' and results' shapes.
    fn docstring(f: &Function) -> String {
        let mut s = f.doc.clone();
        s.push_str(
            "\n\nArguments (float64 arrays: one state, or a batch with a leading axis B):\n",
        );
        for a in &f.args {
            let what = match &a.ty {
                Ty::Scalar => "a float".to_string(),
                Ty::Index => "an int, an index of FRAMES".to_string(),
                Ty::Reference => {
                    "'local', 'world' or 'local_world_aligned' (the default)".to_string()
                }
                ty => py_shape(ty),
            };
            let _ = writeln!(s, "- {}: {what}", a.name);
        }
        s.push_str("\nReturns");
        match &f.ret {
            Ty::Tuple(m) => {
                s.push_str(" a tuple:\n");
                for (n, t) in m {
                    let _ = writeln!(s, "- {n}: {} (B first for a batch)", py_shape(t));
                }
            }
            Ty::Scalar => s.push_str(": a float for one state, (B,) for a batch.\n"),
            t => {
                let _ = writeln!(s, ": {} (B first for a batch).", py_shape(t));
            }
        }
        s
    }

    /// One `#[pyfunction]`.
    fn function(&self, f: &Function) -> TokenStream {
        let name = ident(&f.name);
        let doc = doc_attrs(&Self::docstring(f));
        let mut params = Vec::new();
        let mut signature = Vec::new();
        let mut reads = Vec::new();
        let (mut batches, mut values) = (Vec::new(), Vec::new());
        let mut one = Vec::new();
        let mut many = Vec::new();
        for a in &f.args {
            let id = ident(a.name);
            let text = a.name;
            match &a.ty {
                Ty::Scalar => {
                    params.push(quote!(#id: f64));
                    signature.push(quote!(#id));
                    one.push(quote!(#id));
                    many.push(quote!(#id));
                }
                Ty::Index => {
                    params.push(quote!(#id: usize));
                    signature.push(quote!(#id));
                    one.push(quote!(#id));
                    many.push(quote!(#id));
                }
                Ty::Reference => {
                    params.push(quote!(#id: &str));
                    signature.push(quote!(#id = "local_world_aligned"));
                    reads.push(quote!(let #id = reference_frame(#text, #id)?;));
                    one.push(quote!(#id));
                    many.push(quote!(#id));
                }
                ty => {
                    let t = ty.tokens(Style::Crate);
                    params.push(quote!(#id: &Bound<'py, PyAny>));
                    signature.push(quote!(#id));
                    reads.push(quote!(let #id = input::<#t>(#text, #id)?;));
                    batches.push(quote!((#text, #id.batch)));
                    let v = format_ident!("{}_values", a.name);
                    values.push(quote!(let #v = #id.values()?; let #v = #v.slice();));
                    one.push(quote!(&#id.one::<#t>()));
                    many.push(quote!(&<#t as Plain>::read(&#v[k * <#t as Plain>::LEN..])));
                }
            }
        }
        let outs = members(&f.ret);
        let k = outs.len();
        let results: Vec<Ident> = (0..k).map(|i| format_ident!("r{i}")).collect();
        let pattern = if k > 1 { quote!((#(#results),*)) } else { quote!(#(#results)*) };
        let types: Vec<TokenStream> = outs.iter().map(|(_, t)| t.tokens(Style::Crate)).collect();
        let single = if k > 1 {
            quote!(Ok(PyTuple::new(py, [#(single(py, &#results)?),*])?.into_any()))
        } else {
            quote!(single(py, &r0))
        };
        let arrays: Vec<Ident> = (0..k).map(|i| format_ident!("a{i}")).collect();
        let slices: Vec<Ident> = (0..k).map(|i| format_ident!("o{i}")).collect();
        let batched = match self.lanes_of(f) {
            Some(lanes) if k == 1 => {
                let (lanes_name, fast) = (ident(&lanes.name), format_ident!("{}_avx2", lanes.name));
                let l = proc_macro2::Literal::usize_unsuffixed(LANES);
                let gathers = f.args.iter().map(|a| {
                    let id = format_ident!("{}_values", a.name);
                    let lane = format_ident!("{}_lanes", a.name);
                    let n = match a.ty {
                        Ty::Vector(n) => n.tokens(Style::Crate),
                        _ => quote!(0),
                    };
                    quote!(let #lane = gather::<#n, #l>(#id, start, count);)
                });
                let lane_args: Vec<TokenStream> = f
                    .args
                    .iter()
                    .map(|a| {
                        let lane = format_ident!("{}_lanes", a.name);
                        quote!(&#lane)
                    })
                    .collect();
                let t0 = &types[0];
                quote! {
                    let avx2 = avx2();
                    groups::<#l>(o0, <#t0 as Plain>::LEN, |start, count, out| {
                        #(#gathers)*
                        #[cfg(target_arch = "x86_64")]
                        let r = if avx2 {
                            // SAFETY: the CPU has AVX2 and FMA (checked at run time).
                            unsafe { #fast::<#l>(#(#lane_args),*) }
                        } else {
                            super::#lanes_name::<#l>(#(#lane_args),*)
                        };
                        #[cfg(not(target_arch = "x86_64"))]
                        let r = { let _ = avx2; super::#lanes_name::<#l>(#(#lane_args),*) };
                        scatter(&r, count, out);
                    });
                }
            }
            _ => {
                let writes = results.iter().zip(&slices).map(|(r, o)| quote!(#r.write(#o);));
                quote! {
                    each(b, [#(#slices),*], [#(<#types as Plain>::LEN),*], |k, [#(#slices),*]| {
                        let #pattern = super::#name(#(#many),*);
                        #(#writes)*
                    });
                }
            }
        };
        let result = if k > 1 {
            quote!(Ok(PyTuple::new(py, [#(#arrays.into_any()),*])?.into_any()))
        } else {
            quote!(Ok(a0.into_any()))
        };
        let sig = quote!(#(#signature),*);
        let body = if batches.is_empty() {
            quote! {
                let #pattern = super::#name(#(#one),*);
                #single
            }
        } else {
            quote! {
                match batch(&[#(#batches),*])? {
                    None => {
                        let #pattern = super::#name(#(#one),*);
                        #single
                    }
                    Some(b) => {
                        #(#values)*
                        #(let (#arrays, #slices) = output::<#types>(py, b)?;)*
                        py.detach(|| {
                            #batched
                        });
                        #result
                    }
                }
            }
        };
        quote! {
            #doc
            #[pyfunction]
            #[pyo3(signature = (#sig))]
            fn #name<'py>(py: Python<'py>, #(#params),*) -> PyResult<Bound<'py, PyAny>> {
                #(#reads)*
                #body
            }
        }
    }

    /// `src/python.rs`.
    pub(crate) fn module(&self, banner: &str) -> TokenStream {
        let krate = ident(&self.krate);
        let functions = self.functions.iter().map(|f| self.function(f));
        let adds = self.functions.iter().map(|f| {
            let n = ident(&f.name);
            quote!(m.add_function(wrap_pyfunction!(#n, m)?)?;)
        });
        let constants = self.constants.iter().map(|(c, _)| {
            let id = ident(c);
            quote!(Constant::add(&super::#id, m, #c)?;)
        });
        // The lanes with a run-time choice of AVX2 and FMA: the same body compiled for them.
        let fast = self.functions.iter().filter_map(|f| self.lanes_of(f)).map(|lanes| {
            let copy = Function {
                name: format!("{}_avx2", lanes.name),
                doc: format!(
                    "`{}` compiled for AVX2 and FMA (the same bits: nothing is fused).",
                    lanes.name
                ),
                public: false,
                ..lanes.clone()
            };
            let tokens = copy.tokens(Style::Crate);
            quote! {
                #[cfg(target_arch = "x86_64")]
                #[target_feature(enable = "avx2,fma")]
                #[allow(clippy::too_many_lines, unused_unsafe)]
                #tokens
            }
        });
        // What the signatures and the lanes' copies name at the crate root (not a glob: the
        // Python functions have the Rust functions' names).
        let mut names = std::collections::BTreeSet::new();
        for f in self.functions.iter().chain(&self.lanes) {
            for ty in
                f.args.iter().map(|a| &a.ty).chain(members(&f.ret).into_iter().map(|(_, t)| t))
            {
                match ty {
                    Ty::Vector(n) => names.extend(n.name()),
                    Ty::Matrix { rows, cols } => {
                        names.extend(rows.name().into_iter().chain(cols.name()))
                    }
                    Ty::Reference => {
                        names.insert("ReferenceFrame");
                    }
                    _ => {}
                }
            }
        }
        if self.functions.iter().any(|f| self.lanes_of(f).is_some()) {
            names.extend([
                "fma",
                "trig",
                "lane_add",
                "lane_mul",
                "lane_neg",
                "lane_fma",
                "lane_sin_cos",
            ]);
        }
        let roots: Vec<Ident> = names.into_iter().map(ident).collect();
        let doc = super::item::inner_doc_attrs(&format!(
            "{banner}\n\nThe Python module `{}` (feature `python`): every function of the crate on numpy float64\narrays, one state or a batch (a leading axis), batches across threads with the GIL released.",
            self.krate
        ));
        quote! {
            #doc
            #![allow(clippy::needless_range_loop, clippy::type_complexity)]

            // The crate is `no_std` with `std` linked: its prelude and macros by name.
            use std::prelude::rust_2021::*;
            use std::{format, vec};

            use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
            use pyo3::types::PyAnyMethods;
            use pyo3::exceptions::PyValueError;
            use pyo3::prelude::*;
            use pyo3::types::{PyFloat, PyTuple};
            use rayon::prelude::*;

            #[allow(unused_imports)]
            use super::{#(#roots),*};

            /// A value of fixed shape made of `f64`s, read from and written to memory order.
            trait Plain: Sized {
                /// Its number of `f64`s.
                const LEN: usize;
                /// Its shape, appended to `out`.
                fn shape(out: &mut Vec<usize>);
                /// It from the first `LEN` entries of `s`.
                fn read(s: &[f64]) -> Self;
                /// It into the first `LEN` entries of `out`.
                fn write(&self, out: &mut [f64]);
                /// Whether `dims` is its shape.
                fn matches(dims: &[usize]) -> bool;
            }

            impl Plain for f64 {
                const LEN: usize = 1;
                fn shape(_: &mut Vec<usize>) {}
                fn read(s: &[f64]) -> Self {
                    s[0]
                }
                fn write(&self, out: &mut [f64]) {
                    out[0] = *self;
                }
                fn matches(dims: &[usize]) -> bool {
                    dims.is_empty()
                }
            }

            impl<T: Plain, const N: usize> Plain for [T; N] {
                const LEN: usize = N * T::LEN;
                fn shape(out: &mut Vec<usize>) {
                    out.push(N);
                    T::shape(out);
                }
                fn read(s: &[f64]) -> Self {
                    core::array::from_fn(|i| T::read(&s[i * T::LEN..]))
                }
                fn write(&self, out: &mut [f64]) {
                    for (i, x) in self.iter().enumerate() {
                        x.write(&mut out[i * T::LEN..]);
                    }
                }
                fn matches(dims: &[usize]) -> bool {
                    dims.first() == Some(&N) && T::matches(&dims[1..])
                }
            }

            fn shape_of<T: Plain>() -> Vec<usize> {
                let mut s = Vec::new();
                T::shape(&mut s);
                s
            }

            /// A shape as Python prints it.
            fn spell(shape: &[usize]) -> String {
                match shape {
                    [n] => format!("({n},)"),
                    _ => format!("({})", shape.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")),
                }
            }

            /// What a rejected argument was: its type, and an array's dtype and shape.
            fn describe(obj: &Bound<'_, PyAny>) -> String {
                let kind = obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "an object".into());
                match (obj.getattr("dtype"), obj.getattr("shape")) {
                    (Ok(d), Ok(s)) => format!("a {kind} of dtype {d} and shape {s}"),
                    _ => format!("a {kind}"),
                }
            }

            /// An array argument: one state, or a batch of `batch` states.
            struct Input<'py> {
                name: &'static str,
                array: Bound<'py, PyArrayDyn<f64>>,
                batch: Option<usize>,
            }

            /// A batch's entries in C order: the array itself, borrowed read-only (numpy's
            /// borrow checking) while the GIL is released, or a copy of a strided one.
            enum Values<'py> {
                Borrowed(PyReadonlyArrayDyn<'py, f64>),
                Owned(Vec<f64>),
            }

            impl Values<'_> {
                fn slice(&self) -> &[f64] {
                    match self {
                        Values::Borrowed(r) => r.as_slice().unwrap_or(&[]),
                        Values::Owned(v) => v,
                    }
                }
            }

            impl<'py> Input<'py> {
                /// The one state (the GIL held: read and copied at once; numpy's borrow
                /// checking is skipped on this path, the one Python thread that runs here
                /// cannot write the array meanwhile).
                fn one<T: Plain>(&self) -> T {
                    // SAFETY: the GIL is held for the whole read, and the array is float64 of
                    // `T`'s shape (checked by `input`).
                    let view = unsafe { self.array.as_array() };
                    match view.as_slice() {
                        Some(s) => T::read(s),
                        None => T::read(&view.iter().copied().collect::<Vec<_>>()),
                    }
                }

                /// The batch's entries, for the threads (the GIL released).
                fn values(&self) -> PyResult<Values<'py>> {
                    let ro = self.array.try_readonly().map_err(|e| {
                        PyValueError::new_err(format!("{}: {e}", self.name))
                    })?;
                    // (`as_slice` also takes a Fortran-ordered array, in its memory order.)
                    if ro.is_c_contiguous() && ro.as_slice().is_ok() {
                        Ok(Values::Borrowed(ro))
                    } else {
                        Ok(Values::Owned(ro.as_array().iter().copied().collect()))
                    }
                }
            }

            /// The error of an argument that is not a float64 array of `T`'s shape or a batch.
            fn mismatch<T: Plain>(name: &str, found: String) -> PyErr {
                let shape = shape_of::<T>();
                let inner = shape.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ");
                PyValueError::new_err(format!(
                    "{name}: expected a numpy float64 array of shape {} (one state) or (B, {inner}) (a batch), found {found}",
                    spell(&shape)
                ))
            }

            /// The argument `name` as a float64 array of `T`'s shape, or a batch of them.
            fn input<'py, T: Plain>(name: &'static str, obj: &Bound<'py, PyAny>) -> PyResult<Input<'py>> {
                let array = obj.cast::<PyArrayDyn<f64>>().map_err(|_| mismatch::<T>(name, describe(obj)))?;
                let dims = array.shape();
                let batch = if T::matches(dims) {
                    None
                } else if !dims.is_empty() && T::matches(&dims[1..]) {
                    Some(dims[0])
                } else {
                    return Err(mismatch::<T>(name, format!("shape {}", spell(dims))));
                };
                Ok(Input { name, array: array.clone(), batch })
            }

            /// The batch size the arguments agree on (`None`: one state each).
            fn batch(args: &[(&str, Option<usize>)]) -> PyResult<Option<usize>> {
                let first = args.iter().find_map(|(n, b)| b.map(|b| (*n, b)));
                for (name, b) in args {
                    match (b, first) {
                        (Some(b), Some((n0, b0))) if *b != b0 => {
                            return Err(PyValueError::new_err(format!("{name}: a batch of {b} states, but {n0} is a batch of {b0}")));
                        }
                        (None, Some((n0, b0))) => {
                            return Err(PyValueError::new_err(format!("{name}: one state, but {n0} is a batch of {b0}: pass every array argument as a batch or none")));
                        }
                        _ => {}
                    }
                }
                Ok(first.map(|(_, b)| b))
            }

            /// `reference` as the crate's `ReferenceFrame`.
            #[allow(dead_code)]
            fn reference_frame(name: &str, r: &str) -> PyResult<ReferenceFrame> {
                match r {
                    "local" => Ok(ReferenceFrame::Local),
                    "world" => Ok(ReferenceFrame::World),
                    "local_world_aligned" => Ok(ReferenceFrame::LocalWorldAligned),
                    _ => Err(PyValueError::new_err(format!("{name}: expected 'local', 'world' or 'local_world_aligned', found {r:?}"))),
                }
            }

            /// A new, uninitialised C-ordered float64 array and its entries.
            fn fresh<'py>(py: Python<'py>, dims: Vec<usize>) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, &'py mut [f64])> {
                // SAFETY: a new array no one else holds; every entry is written before it is
                // returned to Python (`Plain::write` writes all of a value's).
                let array = unsafe { PyArrayDyn::<f64>::new(py, dims, false) };
                let entries = unsafe { array.as_slice_mut() }
                    .map_err(|e| PyValueError::new_err(e.to_string()))?;
                // SAFETY: the entries live as long as the array, which lives for 'py here.
                let entries = unsafe { core::slice::from_raw_parts_mut(entries.as_mut_ptr(), entries.len()) };
                Ok((array, entries))
            }

            /// One state's result: an array of its shape, a float for a scalar.
            fn single<'py, T: Plain>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
                let shape = shape_of::<T>();
                if shape.is_empty() {
                    let mut x = [0.0];
                    value.write(&mut x);
                    return Ok(PyFloat::new(py, x[0]).into_any());
                }
                let (array, entries) = fresh(py, shape)?;
                value.write(entries);
                Ok(array.into_any())
            }

            /// A batch's result array, `(b, …T's shape)`, and its entries.
            fn output<'py, T: Plain>(py: Python<'py>, b: usize) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, &'py mut [f64])> {
                let mut dims = vec![b];
                T::shape(&mut dims);
                fresh(py, dims)
            }

            /// States per task of the thread pool.
            const CHUNK: usize = 512;

            /// `f(k, outputs of state k)` for every state `k < n`, across threads.
            #[allow(dead_code)]
            fn each<const K: usize>(
                n: usize,
                outs: [&mut [f64]; K],
                lens: [usize; K],
                f: impl Fn(usize, [&mut [f64]; K]) + Sync,
            ) {
                let mut per: Vec<Vec<&mut [f64]>> = Vec::new();
                for (o, len) in outs.into_iter().zip(lens) {
                    per.push(o.chunks_mut(CHUNK * len.max(1)).collect());
                }
                let tasks = n.div_ceil(CHUNK);
                let mut chunks: Vec<[&mut [f64]; K]> = Vec::with_capacity(tasks);
                let mut iters: Vec<_> = per.into_iter().map(Vec::into_iter).collect();
                for _ in 0..tasks {
                    let next: Vec<&mut [f64]> = iters.iter_mut().filter_map(Iterator::next).collect();
                    if let Ok(next) = <[&mut [f64]; K]>::try_from(next) {
                        chunks.push(next);
                    }
                }
                chunks.into_par_iter().enumerate().for_each(|(c, mut outs)| {
                    let count = n.saturating_sub(c * CHUNK).min(CHUNK);
                    for i in 0..count {
                        let mut j = 0;
                        let state = outs.each_mut().map(|o| {
                            let len = lens[j];
                            j += 1;
                            &mut o[i * len..(i + 1) * len]
                        });
                        f(c * CHUNK + i, state);
                    }
                });
            }

            /// `f(start, count, outputs)` for groups of `L` states (the last may be shorter),
            /// across threads.
            #[allow(dead_code)]
            fn groups<const L: usize>(out: &mut [f64], len: usize, f: impl Fn(usize, usize, &mut [f64]) + Sync) {
                out.par_chunks_mut(CHUNK * len.max(1)).enumerate().for_each(|(c, o)| {
                    for (g, group) in o.chunks_mut(L * len.max(1)).enumerate() {
                        f(c * CHUNK + g * L, group.len() / len.max(1), group);
                    }
                });
            }

            /// States `start..start + count` of a batch of `N`-vectors as structure of arrays
            /// (`x[j][l]`: entry `j` of state `start + l`), the lanes past `count` zero.
            #[allow(dead_code)]
            fn gather<const N: usize, const L: usize>(values: &[f64], start: usize, count: usize) -> [[f64; L]; N] {
                let mut x = [[0.0; L]; N];
                for l in 0..count.min(L) {
                    let state = &values[(start + l) * N..(start + l + 1) * N];
                    for j in 0..N {
                        x[j][l] = state[j];
                    }
                }
                x
            }

            /// The first `count` lanes of `r` into `out`, state after state.
            #[allow(dead_code)]
            fn scatter<const N: usize, const L: usize>(r: &[[f64; L]; N], count: usize, out: &mut [f64]) {
                for l in 0..count.min(L) {
                    for j in 0..N {
                        out[l * N + j] = r[j][l];
                    }
                }
            }

            /// Whether this CPU has AVX2 and FMA.
            #[allow(dead_code)]
            fn avx2() -> bool {
                #[cfg(target_arch = "x86_64")]
                {
                    std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
                }
                #[cfg(not(target_arch = "x86_64"))]
                {
                    false
                }
            }

            /// A module attribute of a crate constant (`f64` arrays as numpy arrays).
            trait Constant {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()>;
            }
            impl Constant for usize {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, *self)
                }
            }
            impl Constant for bool {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, *self)
                }
            }
            impl Constant for f64 {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, *self)
                }
            }
            impl<const N: usize> Constant for [&str; N] {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, PyTuple::new(m.py(), self.iter())?)
                }
            }
            impl<const N: usize> Constant for [bool; N] {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, PyTuple::new(m.py(), self.iter())?)
                }
            }
            impl<const N: usize> Constant for [f64; N] {
                fn add(&self, m: &Bound<'_, PyModule>, name: &str) -> PyResult<()> {
                    m.add(name, numpy::PyArray1::from_slice(m.py(), self))
                }
            }

            #(#fast)*

            #(#functions)*

            #[pymodule]
            fn #krate(m: &Bound<'_, PyModule>) -> PyResult<()> {
                #(#constants)*
                #(#adds)*
                Ok(())
            }
        }
    }
}

impl Python<'_> {
    /// `<name>.pyi`: the module's type stubs, from the same table.
    pub(crate) fn stubs(&self, banner: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# {banner}\n\"\"\"The dynamics of `{}` on numpy float64 arrays: one state, or a batch with a leading axis.\"\"\"\n",
            self.krate
        );
        s.push_str("import numpy as np\nfrom numpy.typing import NDArray\n\nArray = NDArray[np.float64]\n\n");
        for (c, t) in &self.constants {
            let _ = writeln!(s, "{c}: {}", t.replace("NDArray[np.float64]", "Array"));
        }
        s.push('\n');
        for f in &self.functions {
            let args: Vec<String> = f
                .args
                .iter()
                .map(|a| match &a.ty {
                    Ty::Scalar => format!("{}: float", a.name),
                    Ty::Index => format!("{}: int", a.name),
                    Ty::Reference => format!("{}: str = \"local_world_aligned\"", a.name),
                    _ => format!("{}: Array", a.name),
                })
                .collect();
            let ret = match &f.ret {
                Ty::Tuple(m) => format!("tuple[{}]", vec!["Array"; m.len()].join(", ")),
                Ty::Scalar => "float | Array".into(),
                _ => "Array".into(),
            };
            let doc = Self::docstring(f).replace('\\', "\\\\").replace("\"\"\"", "'''");
            let doc: Vec<String> = doc
                .lines()
                .map(|l| if l.is_empty() { String::new() } else { format!("    {l}") })
                .collect();
            let _ = writeln!(
                s,
                "def {}({}) -> {ret}:\n    \"\"\"\n{}\n    \"\"\"\n    ...\n",
                f.name,
                args.join(", "),
                doc.join("\n")
            );
        }
        if !self.left_out.is_empty() {
            let _ = writeln!(
                s,
                "# Rust only (taking or returning a Rust type): {}.",
                self.left_out.join(", ")
            );
        }
        s
    }

    /// `pyproject.toml`: maturin builds the crate with its feature `python`.
    pub(crate) fn pyproject(&self, banner: &str, description: &str) -> String {
        format!(
            "# {banner}\n\
             [build-system]\n\
             requires = [\"maturin>=1.5,<2\"]\n\
             build-backend = \"maturin\"\n\
             \n\
             [project]\n\
             name = \"{k}\"\n\
             version = \"0.1.0\"\n\
             description = \"{description}\"\n\
             requires-python = \">=3.9\"\n\
             dependencies = [\"numpy>=1.21\"]\n\
             \n\
             [tool.maturin]\n\
             # The bindings (src/python.rs) and their dependencies: pyo3 (abi3), numpy, rayon.\n\
             features = [\"python\"]\n",
            k = self.krate
        )
    }

    /// `tests/python/test_<name>.py`: the functions the reference data covers, one state
    /// and batched, against it; every function's batch bit for bit its states one by one;
    /// and the errors.
    pub(crate) fn test_script(&self, banner: &str, frames: &[String]) -> String {
        let k = &self.krate;
        let has = |n: &str| self.functions.iter().any(|f| f.name == n);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# {banner}\n\"\"\"The Python module `{k}` against symdyn's numeric reference engine at the states of\ntests/reference/data.rs (read here), one state and batched. Run: python tests/python/test_{k}.py\"\"\"\n"
        );
        s.push_str(PY_HELPERS);
        let _ = writeln!(
            s,
            "\n\ndef main():\n    import {k} as m\n\n    d = reference_data()\n    n = len(d[\"Q\"])"
        );
        let given = |g: &Given| match g {
            Given::Data(d) => format!("d['{d}'][k]"),
            Given::Number(n) => (*n).to_string(),
        };
        let args =
            |given_args: &[Given]| given_args.iter().map(given).collect::<Vec<_>>().join(", ");
        for c in CHECKS.iter().filter(|c| has(c.function)) {
            let wants: Vec<String> = c
                .want
                .iter()
                .map(|w| match w {
                    Want::Data(d) => format!("d['{d}'][k]"),
                    Want::Sum(a, b) => format!("d['{a}'][k] + d['{b}'][k]"),
                })
                .collect();
            let want =
                if wants.len() > 1 { format!("({})", wants.join(", ")) } else { wants.concat() };
            let _ = writeln!(
                s,
                "    check_reference(\"{0}\", lambda k: m.{0}({1}), lambda k: {want}, n, {2})",
                c.function,
                args(c.args),
                c.tol
            );
        }
        for f in frames {
            let up = f.to_uppercase();
            if has(&format!("pose_{f}")) {
                let _ = writeln!(
                    s,
                    "    check_reference(\"pose_{f}\", lambda k: m.pose_{f}(d['Q'][k]), lambda k: d['POSE_{up}'][k], n, 1e-9)"
                );
            }
            let _ = writeln!(s, "    for r, reference in enumerate(REFERENCES):");
            let _ = writeln!(
                s,
                "        check_reference(\"jacobian_{f}\", lambda k: m.jacobian_{f}(d['Q'][k], reference), lambda k: d['JACOBIAN_{up}'][k][r], n, 1e-9)"
            );
            for (i, (g, given_args)) in FRAME_MOTIONS.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "        check_reference(\"{g}_{f}\", lambda k: m.{g}_{f}({}, reference), lambda k: d['MOTION_{up}'][k][r][{i}], n, 1e-9)",
                    args(given_args)
                );
            }
        }
        // Every function: a batch is its states one by one, bit for bit.
        let _ = writeln!(s, "    q, qd, qdd = d[\"Q\"], d[\"QD\"], d[\"QDD\"]");
        for f in self
            .functions
            .iter()
            .filter(|f| f.args.iter().any(|a| plain(&a.ty) && a.ty != Ty::Scalar))
        {
            let args: Vec<String> = f
                .args
                .iter()
                .map(|a| match (&a.ty, a.name) {
                    (Ty::Scalar, _) => "0.25".into(),
                    (Ty::Index, _) => "0".into(),
                    (Ty::Reference, _) => "\"world\"".into(),
                    (Ty::Vector(Len::Dof | Len::Nq), "q" | "q0") => "q".into(),
                    (Ty::Vector(Len::Dof), "qd" | "v") => "qd".into(),
                    (Ty::Vector(Len::Dof), "qdd" | "tau") => "qdd".into(),
                    (ty, _) => format!("filler(n, {})", py_shape_of(ty)),
                })
                .collect();
            let _ = writeln!(s, "    check_batch(\"{0}\", m.{0}, [{1}])", f.name, args.join(", "));
        }
        s.push_str(
            "    check_errors(m)\n    report()\n\n\nif __name__ == \"__main__\":\n    main()\n",
        );
        s
    }
}

/// A shape as a Python tuple of numbers and module constants (`(m.DOF,)`).
fn py_shape_of(ty: &Ty) -> String {
    let len = |l: Len| match l {
        Len::Fixed(n) => n.to_string(),
        other => format!("m.{}", other.name().unwrap_or("L")),
    };
    match ty {
        Ty::Vector(n) => format!("({},)", len(*n)),
        Ty::Matrix { rows, cols } => format!("({}, {})", len(*rows), len(*cols)),
        _ => "()".into(),
    }
}

/// The test script's helpers (plain Python, numpy only): reading `data.rs`, the checks.
const PY_HELPERS: &str = include_str!("../../templates/python/helpers.py");
