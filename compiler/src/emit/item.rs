//! An emitted function as a value: its name, documentation, typed arguments, result type
//! and body, rendered once by `quote!`. The crate's free functions, the derive's associated
//! functions, the `na` wrappers, the README and the reference tests are all read from
//! lists of these, never from emitted source.

use proc_macro2::{Span, TokenStream};
use quote::{format_ident, quote};

use super::Style;

/// An array length in a signature.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Len {
    /// `DOF` (`Self::DOF` inside the derive's impl): the velocity coordinates.
    Dof,
    /// `NQ`: the configuration coordinates of a floating base (`q` only; on a fixed base
    /// `q` is `DOF` long).
    Nq,
    /// `BASE_COUNT`.
    BaseCount,
    /// `STANDARD_COUNT`.
    StandardCount,
    /// `L`, the lane count of the structure-of-arrays functions.
    Lanes,
    /// A number.
    Fixed(usize),
}

impl Len {
    /// The length as `style` spells it.
    pub(crate) fn tokens(self, style: Style) -> TokenStream {
        let name = |n: &str| {
            let id = format_ident!("{n}");
            match style {
                Style::Crate => quote!(#id),
                Style::Derive => quote!(Self::#id),
            }
        };
        match self {
            Len::Dof => name("DOF"),
            Len::Nq => name("NQ"),
            Len::BaseCount => name("BASE_COUNT"),
            Len::StandardCount => name("STANDARD_COUNT"),
            Len::Lanes => quote!(L),
            Len::Fixed(n) => {
                let n = proc_macro2::Literal::usize_unsuffixed(n);
                quote!(#n)
            }
        }
    }

    /// The crate-root constant it names, if any (`na` imports it).
    pub(crate) fn name(self) -> Option<&'static str> {
        match self {
            Len::Dof => Some("DOF"),
            Len::Nq => Some("NQ"),
            Len::BaseCount => Some("BASE_COUNT"),
            Len::StandardCount => Some("STANDARD_COUNT"),
            Len::Lanes | Len::Fixed(_) => None,
        }
    }
}

/// A type in an emitted signature.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Ty {
    /// `[f64; n]`.
    Vector(Len),
    /// `[[f64; cols]; rows]`, row-major.
    Matrix {
        /// The outer length.
        rows: Len,
        /// The inner length.
        cols: Len,
    },
    /// `f64`.
    Scalar,
    /// A tuple of the types, each member named as the runtime's named result names its field
    /// (`dq`, `dqd`, …): what the C functions call their outputs and Python documents.
    Tuple(Vec<(&'static str, Ty)>),
    /// A type of the crate root by name (`Coefficients`).
    Named(&'static str),
    /// `ReferenceFrame`, the axes a frame's functions answer in (the crate's own enum, the
    /// runtime's in the derive), taken by value.
    Reference,
    /// `usize`, an index (of `FRAMES`), taken by value.
    Index,
}

impl Ty {
    /// `[[f64; DOF]; DOF]`.
    pub(crate) const SQUARE: Ty = Ty::Matrix { rows: Len::Dof, cols: Len::Dof };

    /// The array type as `style` spells it.
    pub(crate) fn tokens(&self, style: Style) -> TokenStream {
        match self {
            Ty::Vector(n) => {
                let n = n.tokens(style);
                quote!([f64; #n])
            }
            Ty::Matrix { rows, cols } => {
                let (r, c) = (rows.tokens(style), cols.tokens(style));
                quote!([[f64; #c]; #r])
            }
            Ty::Tuple(members) => {
                let m = members.iter().map(|(_, t)| t.tokens(style));
                quote!((#(#m),*))
            }
            Ty::Named(name) => {
                let id = format_ident!("{name}");
                quote!(#id)
            }
            Ty::Scalar => quote!(f64),
            Ty::Index => quote!(usize),
            Ty::Reference => match style {
                Style::Crate => quote!(ReferenceFrame),
                Style::Derive => quote!(::symdyn_runtime::ReferenceFrame),
            },
        }
    }

    /// An argument of this type is taken by value (a number, a `Copy` enum, an index), not
    /// by reference.
    pub(crate) fn by_value(&self) -> bool {
        matches!(self, Ty::Scalar | Ty::Reference | Ty::Index)
    }
}

/// One argument: `name: &ty`, or `name: ty` for a type taken by value ([`Ty::by_value`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Arg {
    pub name: &'static str,
    pub ty: Ty,
}

impl Arg {
    pub(crate) fn new(name: &'static str, ty: Ty) -> Self {
        Arg { name, ty }
    }
}

/// The README's sections, in its order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Family {
    /// `DOF`.
    Model,
    /// `torque`, `gravity`, `inertia`, `coriolis`, `bias`.
    Dynamics,
    /// `jacobian0`, `fkine`.
    Kinematics,
    /// `ReferenceFrame`, `FRAMES` and each named frame's `pose_F`, `jacobian_F`, … .
    Frames,
    /// `TOTAL_MASS`, `com`, `com_jacobian`, `com_velocity`, `kinetic_energy`,
    /// `potential_energy`.
    Mass,
    /// `torque_derivatives`, `coriolis_matrix`.
    Derivatives,
    /// `forward_dynamics`, `inverse_inertia`, `forward_derivatives`.
    Forward,
    /// `neutral`, `integrate`, `difference`, a floating base's `floating_torque`.
    Configuration,
    /// `torque_lanes`, `gravity_lanes`.
    Lanes,
    /// The parameter constants, `regressor`, `torque_with`, … .
    Identification,
    /// `torque_culled` and the split form.
    Sums,
    /// The module `na`.
    Nalgebra,
    /// The module `capi` (`symdyn build --c`).
    C,
    /// The Python module (`symdyn build --python`).
    Python,
}

impl Family {
    /// Every family in the README's order, with its heading.
    pub(crate) const ALL: [(Family, &'static str); 14] = [
        (Family::Model, "The model"),
        (Family::Dynamics, "Dynamics"),
        (Family::Kinematics, "Kinematics"),
        (Family::Frames, "Frames (Pinocchio's frame Jacobians, velocities and accelerations)"),
        (Family::Mass, "Centre of mass, centroidal momentum and energy"),
        (Family::Derivatives, "Derivatives"),
        (Family::Forward, "Forward dynamics"),
        (Family::Configuration, "Configuration space (and a floating base's inverse dynamics)"),
        (
            Family::Lanes,
            "Many states at once (structure of arrays, each lane bit for bit the scalar function)",
        ),
        (Family::Identification, "Identification (the torque linear in the base parameters)"),
        (Family::Sums, "Culled torque and split form (from the torque's sum of products)"),
        (Family::Nalgebra, "nalgebra"),
        (Family::C, "C (feature `capi`; `include/<name>.h`, the libraries from `capi/`)"),
        (Family::Python, "Python (feature `python`; `pip install .` builds it with maturin)"),
    ];
}

/// One emitted function.
#[derive(Debug, Clone)]
pub(crate) struct Function {
    pub name: String,
    /// Its documentation, lines separated by `\n`.
    pub doc: String,
    pub args: Vec<Arg>,
    pub ret: Ty,
    /// The statements and the result expression.
    pub body: TokenStream,
    /// `pub` (a private helper is not).
    pub public: bool,
    /// Generic over `const L: usize` (the lanes).
    pub lanes: bool,
    pub family: Family,
    /// The operation count `symdyn ops` lists for it (`None`: not listed).
    pub cost: Option<crate::expr::OpCount>,
}

impl Function {
    /// The item as `style` spells it.
    pub(crate) fn tokens(&self, style: Style) -> TokenStream {
        let doc = doc_attrs(&self.doc);
        let name = format_ident!("{}", self.name);
        let vis = if self.public { quote!(pub) } else { quote!() };
        let generics = if self.lanes { quote!(<const L: usize>) } else { quote!() };
        let args = self.args.iter().map(|a| {
            let (n, t) = (format_ident!("{}", a.name), a.ty.tokens(style));
            if a.ty.by_value() { quote!(#n: #t) } else { quote!(#n: &#t) }
        });
        let ret = self.ret.tokens(style);
        let allow = self.allow();
        let body = &self.body;
        quote! {
            #doc
            #[must_use]
            #[rustfmt::skip]
            #allow
            #vis fn #name #generics(#(#args),*) -> #ret {
                #body
            }
        }
    }

    /// `#[allow(clippy::type_complexity)]` for a tuple of more than two matrices.
    pub(crate) fn allow(&self) -> TokenStream {
        match &self.ret {
            Ty::Tuple(m) if m.len() > 2 => quote!(#[allow(clippy::type_complexity)]),
            _ => quote!(),
        }
    }
}

/// What the README says of an item that is not a [`Function`].
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    pub name: String,
    /// `const`, `struct` or `mod`.
    pub kind: &'static str,
    pub doc: String,
    pub family: Family,
    /// A constant's Rust type (`usize`, `[f64; 40]`), what the Python stubs translate.
    pub ty: Option<String>,
}

/// One item of the emitted code.
#[derive(Debug, Clone)]
pub(crate) enum Item {
    Function(Function),
    /// Any other item, already rendered, and its README entry (`None`: not listed).
    Other {
        tokens: TokenStream,
        entry: Option<Entry>,
    },
}

impl Item {
    /// A documented public constant `name: ty = value`.
    pub(crate) fn constant(
        name: &str,
        doc: &str,
        ty: TokenStream,
        value: TokenStream,
        family: Family,
    ) -> Item {
        let (attrs, id) = (doc_attrs(doc), ident(name));
        Item::Other {
            tokens: quote! {
                #attrs
                #[rustfmt::skip]
                pub const #id: #ty = #value;
            },
            entry: Some(Entry {
                name: name.into(),
                kind: "const",
                doc: doc.into(),
                family,
                ty: Some(ty.to_string().replace(' ', "")),
            }),
        }
    }

    /// The item as `style` spells it.
    pub(crate) fn tokens(&self, style: Style) -> TokenStream {
        match self {
            Item::Function(f) => f.tokens(style),
            Item::Other { tokens, .. } => tokens.clone(),
        }
    }

    /// `(name, kind, doc, family)` of a listed item.
    pub(crate) fn entry(&self) -> Option<(&str, &'static str, &str, Family)> {
        match self {
            Item::Function(f) if f.public => Some((&f.name, "fn", &f.doc, f.family)),
            Item::Other { entry: Some(e), .. } => Some((&e.name, e.kind, &e.doc, e.family)),
            _ => None,
        }
    }
}

/// The items in `style`, one token stream.
pub(crate) fn render(items: &[Item], style: Style) -> TokenStream {
    items.iter().map(|i| i.tokens(style)).collect()
}

/// `#[doc = " line"]` per line, as `/// line` parses.
pub(crate) fn doc_attrs(doc: &str) -> TokenStream {
    let lines = doc.lines().map(|l| format!(" {l}"));
    quote!(#(#[doc = #lines])*)
}

/// `//! line` per line, as inner attributes.
pub(crate) fn inner_doc_attrs(doc: &str) -> TokenStream {
    let lines = doc.lines().map(|l| format!(" {l}"));
    quote!(#(#![doc = #lines])*)
}

/// The first sentence of a doc comment: up to the first paragraph, list or table, then to
/// a period followed by a space (or the end).
pub(crate) fn summary(doc: &str) -> String {
    let mut text = String::new();
    for line in doc.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with("- ") || line.starts_with(['|', '#']) {
            break;
        }
        if !text.is_empty() {
            text.push(' ');
        }
        text.push_str(line);
    }
    match text.find(". ") {
        Some(end) => text[..=end].to_string(),
        None => text,
    }
}

/// A float literal with today's spelling (`{:?}`, `.0` added to an integer), bit-exact
/// when parsed back; a non-finite value as `f64::NAN`/`f64::INFINITY`. `-x` is `-` and
/// the literal of `x`.
pub(crate) fn float(v: f64) -> TokenStream {
    if v.is_nan() {
        return quote!(f64::NAN);
    }
    let magnitude = if v.is_infinite() {
        quote!(f64::INFINITY)
    } else {
        let mut s = format!("{:?}", v.abs());
        if !s.contains(['.', 'e']) {
            s.push_str(".0");
        }
        let lit = syn::LitFloat::new(&s, Span::call_site());
        quote!(#lit)
    };
    if v.is_sign_negative() { quote!(-#magnitude) } else { magnitude }
}

/// A name as an identifier.
pub(crate) fn ident(name: &str) -> proc_macro2::Ident {
    format_ident!("{name}")
}

/// The emitted tokens as a file, formatted (an `Err` is a bug of the emitter).
pub(crate) fn file(tokens: TokenStream) -> Result<syn::File, String> {
    syn::parse2(tokens).map_err(|e| format!("emitted Rust does not parse: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_parse_back_to_their_bits() {
        for v in [0.0, 1.0, -2.5, 1e-20, 0.3333333333333333, 6.02e23, -1e300, f64::MIN_POSITIVE] {
            let text = float(v).to_string().replace(' ', "");
            let back: f64 = text.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{text}");
        }
        assert_eq!(float(f64::NAN).to_string(), "f64 :: NAN");
    }

    #[test]
    fn a_function_renders_its_signature_in_both_styles() {
        let f = Function {
            name: "pair".into(),
            doc: "Two.\n\nMore.".into(),
            args: vec![
                Arg::new("p", Ty::Vector(Len::BaseCount)),
                Arg::new("q", Ty::Vector(Len::Dof)),
            ],
            ret: Ty::Tuple(vec![
                ("a", Ty::SQUARE),
                ("b", Ty::SQUARE),
                ("c", Ty::Matrix { rows: Len::Fixed(6), cols: Len::Dof }),
            ]),
            body: quote!(todo!()),
            public: true,
            lanes: false,
            family: Family::Dynamics,
            cost: None,
        };
        let text = prettyplease::unparse(&file(f.tokens(Style::Crate)).unwrap());
        for want in [
            "/// Two.\n///\n/// More.\n#[must_use]\n#[rustfmt::skip]\n#[allow(clippy::type_complexity)]\npub fn pair(",
            "p: &[f64; BASE_COUNT],",
            ") -> ([[f64; DOF]; DOF], [[f64; DOF]; DOF], [[f64; DOF]; 6]) {",
        ] {
            assert!(text.contains(want), "{want} missing from\n{text}");
        }
        let derive = f.tokens(Style::Derive).to_string();
        assert!(derive.contains("p : & [f64 ; Self :: BASE_COUNT]"), "{derive}");
        assert_eq!(summary(&f.doc), "Two.");
    }
}
