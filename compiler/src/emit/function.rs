//! One function's body: joint variables unpacked, each `sin`/`cos` once, every shared node
//! bound to a local, single-use nodes inlined with minimal parentheses, all as tokens.

use std::collections::BTreeSet;

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use super::item::{self, Arg, Family, Len, Ty, float, ident};
use crate::expr::{Arena, ExprId, Node, Var};
use crate::model::Angle;

/// The shape of a function's result (matrices row-major in the roots).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shape {
    /// `[f64; DOF]`.
    Vector,
    /// `[[f64; DOF]; DOF]`.
    Square,
    /// `[[f64; DOF]; 6]`.
    Jacobian,
    /// `[[f64; 4]; 4]`.
    Homogeneous,
    /// `[f64; len]`, a flat list (a private helper).
    Flat(usize),
    /// `[[f64; BASE_COUNT]; DOF]` with `BASE_COUNT` = the given count (the regressor).
    Regressor(usize),
    /// A tuple of matrices `[[f64; DOF]; DOF]`, one per name, the roots of each in turn.
    Squares(&'static [&'static str]),
    /// `[f64; 3]`, a point or a linear velocity.
    Point,
    /// `[[f64; DOF]; 3]`, a point's Jacobian.
    PointJacobian,
    /// `f64`.
    Scalar,
    /// `[f64; 6]`, a twist or spatial acceleration (linear then angular).
    Twist,
    /// `[[f64; 6]; 6]`, a spatial inertia.
    Spatial,
}

impl Shape {
    fn rows_cols(self, dof: usize) -> (usize, usize) {
        match self {
            Shape::Vector => (dof, 1),
            Shape::Square => (dof, dof),
            Shape::Jacobian => (6, dof),
            Shape::Homogeneous => (4, 4),
            Shape::Flat(len) => (len, 1),
            Shape::Regressor(params) => (dof, params),
            Shape::Squares(names) => (names.len() * dof, dof),
            Shape::Point => (3, 1),
            Shape::PointJacobian => (3, dof),
            Shape::Scalar => (1, 1),
            Shape::Twist => (6, 1),
            Shape::Spatial => (6, 6),
        }
    }

    /// The result type.
    pub(crate) fn ty(self) -> Ty {
        match self {
            Shape::Vector => Ty::Vector(Len::Dof),
            Shape::Square => Ty::SQUARE,
            Shape::Jacobian => Ty::Matrix { rows: Len::Fixed(6), cols: Len::Dof },
            Shape::Homogeneous => Ty::Matrix { rows: Len::Fixed(4), cols: Len::Fixed(4) },
            Shape::Flat(len) => Ty::Vector(Len::Fixed(len)),
            Shape::Regressor(_) => Ty::Matrix { rows: Len::Dof, cols: Len::BaseCount },
            Shape::Squares(names) => Ty::Tuple(names.iter().map(|n| (*n, Ty::SQUARE)).collect()),
            Shape::Point => Ty::Vector(Len::Fixed(3)),
            Shape::PointJacobian => Ty::Matrix { rows: Len::Fixed(3), cols: Len::Dof },
            Shape::Scalar => Ty::Scalar,
            Shape::Twist => Ty::Vector(Len::Fixed(6)),
            Shape::Spatial => Ty::Matrix { rows: Len::Fixed(6), cols: Len::Fixed(6) },
        }
    }
}

/// The lengths of a function's joint arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Dims {
    /// The configuration `q`'s.
    pub nq: usize,
    /// The velocities', accelerations', torques' (`DOF`).
    pub nv: usize,
}

impl Dims {
    /// The dynamics' (a floating base's `q` is one longer than its velocities).
    pub(crate) fn of(d: &crate::symbolic::SymbolicDynamics) -> Dims {
        Dims { nq: d.nq, nv: d.dof() }
    }

    /// The regressor's (the same as its model's dynamics).
    pub(crate) fn of_regressor(r: &crate::regressor::Regressor) -> Dims {
        Dims { nq: r.nq(), nv: r.dof() }
    }

    /// `q`'s type: `[f64; DOF]`, or `[f64; NQ]` when the lengths differ.
    pub(crate) fn q(self) -> Ty {
        Ty::Vector(if self.nq == self.nv { Len::Dof } else { Len::Nq })
    }
}

/// Which inputs a function takes, in order.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Inputs {
    pub qd: bool,
    pub qdd: bool,
    /// A last argument `tau` (forward dynamics: [`Var::Tau`]).
    pub tau: bool,
    /// A first argument `p: &[f64; BASE_COUNT]` (its entries are [`Var::Param`]).
    pub params: Option<usize>,
}

impl Inputs {
    /// The arguments, in order.
    pub(crate) fn args(self, dims: Dims) -> Vec<Arg> {
        let v = || Ty::Vector(Len::Dof);
        let mut args = Vec::new();
        if self.params.is_some() {
            args.push(Arg::new("p", Ty::Vector(Len::BaseCount)));
        }
        args.push(Arg::new("q", dims.q()));
        for (on, name) in [(self.qd, "qd"), (self.qdd, "qdd"), (self.tau, "tau")] {
            if on {
                args.push(Arg::new(name, v()));
            }
        }
        args
    }
}

/// Where emitted functions live, which decides how they spell what is around them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Free functions of a crate written by `symdyn build`, beside its `DOF`, `trig`
    /// module, `fma` and `recip`.
    Crate,
    /// Associated functions inside the derive's `impl` block, calling the runtime's kernel.
    Derive,
}

impl Style {
    /// The function computing `([sin x…], [cos x…])` of an array of angles.
    pub(crate) fn sin_cos(self) -> TokenStream {
        match self {
            Style::Crate => quote!(trig::sin_cos_array),
            Style::Derive => quote!(::symdyn_runtime::__private::sin_cos_array),
        }
    }

    /// The function computing `a * b + c` (fused where the target has FMA).
    pub(crate) fn fma(self) -> TokenStream {
        match self {
            Style::Crate => quote!(fma),
            Style::Derive => quote!(::symdyn_runtime::__private::fma),
        }
    }

    /// A call's path to the emitted function `name`: the crate's free function, or the
    /// derive's associated one (`Self::name`).
    pub(crate) fn call(self, name: &str) -> TokenStream {
        let f = quote::format_ident!("{name}");
        match self {
            Style::Crate => quote!(#f),
            Style::Derive => quote!(Self::#f),
        }
    }

    /// The function computing `1 / d` for `d > 0`, NaN otherwise (the `LDLᵀ` pivots).
    pub(crate) fn recip(self) -> TokenStream {
        match self {
            Style::Crate => quote!(recip),
            Style::Derive => quote!(::symdyn_runtime::__private::recip),
        }
    }
}

/// A function to emit from DAG roots.
pub(crate) struct Spec {
    pub name: String,
    pub doc: String,
    pub inputs: Inputs,
    pub roots: Vec<ExprId>,
    pub shape: Shape,
    /// What the arena cannot express (the friction columns' signs).
    pub extra: Extra,
    pub family: Family,
    /// The operation count `symdyn ops` lists for it (`None`: not listed).
    pub cost: Option<crate::expr::OpCount>,
}

/// Tokens around a function's expressions, for what the arena cannot express.
#[derive(Debug, Clone, Default)]
pub(crate) struct Extra {
    /// Statements after the inputs and the trigonometry (they may use the unpacked names
    /// `qd1`…, `p0`…).
    pub prelude: TokenStream,
    /// Per root, what becomes of the root's expression (`None`: the expression).
    pub wrap: Vec<Option<Wrap>>,
    /// Inputs the prelude or the wrappers use, unpacked even when no node uses them.
    pub vars: Vec<Var>,
}

/// What becomes of a root's expression.
#[derive(Debug, Clone)]
pub(crate) enum Wrap {
    /// These tokens instead.
    Replace(TokenStream),
    /// The expression plus each of these terms (`e + t0 + t1`).
    Append(Vec<TokenStream>),
}

const PREC_ADD: u8 = 1;
const PREC_MUL: u8 = 2;
const PREC_NEG: u8 = 3;
const PREC_ATOM: u8 = 4;

struct Printer<'a> {
    arena: &'a Arena,
    names: Vec<Option<Ident>>,
    uses: &'a [u32],
    fma: TokenStream,
    recip: TokenStream,
}
/// The product an addition fuses with into `fma`: `(negated, x, y)` when `id` is `x * y`
/// or `-(x * y)` used once each (so inlined, not bound to a local). The one rule for the
/// scalar functions and the lanes, which must fuse alike to agree bit for bit.
pub(crate) fn fusable(ar: &Arena, uses: &[u32], id: ExprId) -> Option<(bool, ExprId, ExprId)> {
    let single = |id: ExprId| uses[id.index()] < 2;
    let (negated, m) = match ar.node(id) {
        Node::Neg(x) if single(id) => (true, x),
        _ => (false, id),
    };
    match ar.node(m) {
        Node::Mul(x, y) if single(m) => Some((negated, x, y)),
        _ => None,
    }
}

impl Printer<'_> {
    /// The expression with the precedence of its top operator.
    fn expr(&self, id: ExprId) -> (TokenStream, u8) {
        if let Some(name) = &self.names[id.index()] {
            return (quote!(#name), PREC_ATOM);
        }
        self.node(id)
    }

    fn node(&self, id: ExprId) -> (TokenStream, u8) {
        match self.arena.node(id) {
            Node::Const(bits) => literal(f64::from_bits(bits)),
            Node::Var(v) => {
                let v = var_ident(v);
                (quote!(#v), PREC_ATOM)
            }
            Node::Neg(a) => {
                let a = self.operand(a, PREC_NEG);
                (quote!(-#a), PREC_NEG)
            }
            Node::Recip(a) => {
                let (recip, a) = (&self.recip, self.expr(a).0);
                (quote!(#recip(#a)), PREC_ATOM)
            }
            Node::Mul(a, b) => {
                let (a, b) = (self.operand(a, PREC_MUL), self.operand(b, PREC_NEG));
                (quote!(#a * #b), PREC_MUL)
            }
            Node::Add(a, b) => {
                // A product beside the addition fuses with it: `fma(x, y, c)`.
                if let Some(tokens) = self.fused(a, b).or_else(|| self.fused(b, a)) {
                    return (tokens, PREC_ATOM);
                }
                // a + -b is a subtraction; -a + b is b - a. A sum on the right keeps its
                // parentheses: floating-point addition does not reassociate.
                let (na, nb) = (self.negated(a), self.negated(b));
                let tokens = match (na, nb) {
                    (_, Some(y)) => {
                        let (a, y) = (self.operand(a, PREC_ADD), self.operand(y, PREC_MUL));
                        quote!(#a - #y)
                    }
                    (Some(x), None) => {
                        let (b, x) = (self.operand(b, PREC_ADD), self.operand(x, PREC_MUL));
                        quote!(#b - #x)
                    }
                    (None, None) => {
                        let (a, b) = (self.operand(a, PREC_ADD), self.operand(b, PREC_MUL));
                        quote!(#a + #b)
                    }
                };
                (tokens, PREC_ADD)
            }
        }
    }

    /// `fma(x, y, other)` when `product` is an unnamed `x * y` or `-(x * y)`.
    fn fused(&self, product: ExprId, other: ExprId) -> Option<TokenStream> {
        let (negated, x, y) = fusable(self.arena, self.uses, product)?;
        let first = if negated {
            let x = self.operand(x, PREC_NEG + 1);
            quote!(-#x)
        } else {
            self.expr(x).0
        };
        let (fma, y, other) = (&self.fma, self.expr(y).0, self.expr(other).0);
        Some(quote!(#fma(#first, #y, #other)))
    }

    /// `x` when `id` is an unnamed `-x`.
    fn negated(&self, id: ExprId) -> Option<ExprId> {
        if self.names[id.index()].is_some() {
            return None;
        }
        match self.arena.node(id) {
            Node::Neg(x) => Some(x),
            _ => None,
        }
    }

    /// The expression, parenthesised unless its precedence is at least `min`.
    fn operand(&self, id: ExprId, min: u8) -> TokenStream {
        let (s, p) = self.expr(id);
        if p >= min { s } else { quote!((#s)) }
    }
}

/// A constant: a negative one is a negation (`-0.0` is written `0.0`, as it always was).
fn literal(v: f64) -> (TokenStream, u8) {
    if v < 0.0 { (float(v), PREC_NEG) } else { (float(v.abs()), PREC_ATOM) }
}

pub(crate) fn var_name(v: Var) -> String {
    match v {
        Var::Sin(j) => format!("s{}", j + 1),
        Var::Cos(j) => format!("c{}", j + 1),
        Var::Q(j) => format!("q{}", j + 1),
        Var::Qd(j) => format!("qd{}", j + 1),
        Var::Qdd(j) => format!("qdd{}", j + 1),
        Var::Tau(j) => format!("tau{}", j + 1),
        Var::Param(k) => format!("p{k}"),
    }
}

pub(crate) fn var_ident(v: Var) -> Ident {
    ident(&var_name(v))
}

/// Most `let`s a function binds one after another; past it they are bound in groups.
/// rustc's debug information opens one lexical scope per `let`, nested, and LLVM recurses
/// once per scope: a debug build of a function with a few thousand (the floating HyQ's
/// `torque_derivatives` has 3 188) overflows its stack.
const FLAT_LOCALS: usize = 1024;

/// Locals per group past [`FLAT_LOCALS`]: the scopes nest about `count / GROUP + GROUP` deep.
const GROUP: usize = 256;

/// The locals' `let`s, in order: one after another, or past [`FLAT_LOCALS`] in groups, each
/// `let (x0, …) = { let x0 = …; …; (x0, …) };` (the same values, computed in the same order).
pub(crate) fn bindings(locals: &[(Ident, TokenStream)]) -> TokenStream {
    let flat = |chunk: &[(Ident, TokenStream)]| -> TokenStream {
        chunk.iter().map(|(n, v)| quote!(let #n = #v;)).collect()
    };
    if locals.len() <= FLAT_LOCALS {
        return flat(locals);
    }
    locals
        .chunks(GROUP)
        .map(|chunk| {
            if chunk.len() == 1 {
                return flat(chunk);
            }
            let names: Vec<&Ident> = chunk.iter().map(|(n, _)| n).collect();
            let lets = flat(chunk);
            // A local used only inside its own group is bound again outside unused.
            quote! {
                #[allow(unused_variables)]
                let (#(#names),*) = { #lets (#(#names),*) };
            }
        })
        .collect()
}

/// `name` when `used`, `_` otherwise (a pattern in a destructuring `let`).
pub(crate) fn pattern(used: bool, name: &str) -> TokenStream {
    if used {
        let id = ident(name);
        quote!(#id)
    } else {
        quote!(_)
    }
}

/// `let [q1, _, q3] = *q;`.
pub(crate) fn unpack(
    array: &str,
    used: impl Fn(usize) -> bool,
    prefix: &str,
    n: usize,
) -> TokenStream {
    let items = (0..n).map(|j| pattern(used(j), &format!("{prefix}{}", j + 1)));
    let array = ident(array);
    quote!(let [#(#items),*] = *#array;)
}

/// An angle as the source computes it: `q3`, `q3 - 1.5707963267948966`, or for a mimic
/// joint's own angle `0.5 * q2 + 0.1` (`-(0.5 * q2)` for a negative multiplier).
pub(crate) fn angle(a: &Angle) -> TokenStream {
    let q = ident(&format!("q{}", a.coordinate + 1));
    let scaled = if a.multiplier == 1.0 {
        quote!(#q)
    } else {
        let m = float(a.multiplier.abs());
        if a.multiplier < 0.0 { quote!(-(#m * #q)) } else { quote!(#m * #q) }
    };
    if a.offset == 0.0 {
        scaled
    } else {
        let lit = float(a.offset.abs());
        if a.offset < 0.0 { quote!(#scaled - #lit) } else { quote!(#scaled + #lit) }
    }
}

/// Whether coordinate `j` is read: its `q`, or an angle that moves with it.
pub(crate) fn reads_q(angles: &[Angle], j: usize, used: impl Fn(Var) -> bool) -> bool {
    used(Var::Q(j as u8))
        || angles
            .iter()
            .enumerate()
            .any(|(k, a)| a.coordinate == j && (used(Var::Sin(k as u8)) || used(Var::Cos(k as u8))))
}

/// The function of `f`'s roots, its body printed from the arena.
pub(crate) fn emit(
    arena: &Arena,
    f: &Spec,
    dims: Dims,
    angles: &[Angle],
    style: Style,
) -> item::Function {
    let dof = dims.nv;
    let n = arena.len();
    let (reach, uses) = crate::expr::reach(arena, &f.roots);
    let vars: BTreeSet<Var> = (0..n)
        .filter(|&i| reach[i])
        .filter_map(|i| match arena.nodes()[i] {
            Node::Var(v) => Some(v),
            _ => None,
        })
        .collect();

    let mut body = TokenStream::new();
    // Unpack the inputs (no indexing, nothing that can panic).
    let has = |v: Var| vars.contains(&v) || f.extra.vars.contains(&v);
    if let Some(count) = f.inputs.params {
        let items = (0..count).map(|k| pattern(has(Var::Param(k as u16)), &format!("p{k}")));
        body.extend(quote!(let [#(#items),*] = *p;));
    }
    let joint = |j: usize| j as u8;
    body.extend(unpack("q", |j| reads_q(angles, j, has), "q", dims.nq));
    if f.inputs.qd {
        body.extend(unpack("qd", |j| has(Var::Qd(joint(j))), "qd", dof));
    }
    if f.inputs.qdd {
        body.extend(unpack("qdd", |j| has(Var::Qdd(joint(j))), "qdd", dof));
    }
    if f.inputs.tau {
        body.extend(unpack("tau", |j| has(Var::Tau(joint(j))), "tau", dof));
    }
    // The sines and cosines the function uses, all in one call of the array kernel.
    let (mut values, mut sines, mut cosines) = (Vec::new(), Vec::new(), Vec::new());
    for (j, a) in angles.iter().enumerate() {
        let (s, c) = (has(Var::Sin(joint(j))), has(Var::Cos(joint(j))));
        if s || c {
            values.push(angle(a));
            sines.push(pattern(s, &format!("s{}", j + 1)));
            cosines.push(pattern(c, &format!("c{}", j + 1)));
        }
    }
    if !values.is_empty() {
        let sin_cos = style.sin_cos();
        body.extend(quote!(let ([#(#sines),*], [#(#cosines),*]) = #sin_cos([#(#values),*]);));
    }

    body.extend(f.extra.prelude.clone());

    // Shared interior nodes become locals, in arena (dependency) order.
    let mut printer = Printer {
        arena,
        names: vec![None; n],
        uses: &uses,
        fma: style.fma(),
        recip: style.recip(),
    };
    let mut locals = Vec::new();
    for i in 0..n {
        if !reach[i] || uses[i] < 2 {
            continue;
        }
        if matches!(arena.nodes()[i], Node::Const(_) | Node::Var(_)) {
            continue;
        }
        let (value, _) = printer.node(ExprId::from_index(i));
        let name = ident(&format!("x{}", locals.len()));
        locals.push((name.clone(), value));
        printer.names[i] = Some(name);
    }
    body.extend(bindings(&locals));

    let wrapped = |k: usize, id: ExprId| {
        let e = printer.expr(id).0;
        match f.extra.wrap.get(k).and_then(|w| w.as_ref()) {
            Some(Wrap::Replace(tokens)) => tokens.clone(),
            Some(Wrap::Append(terms)) => quote!(#e #(+ #terms)*),
            None => e,
        }
    };
    let matrix = |first: usize, rows: usize, cols: usize| {
        let rows = (0..rows).map(|r| {
            let row = (0..cols).map(|c| {
                let k = first + r * cols + c;
                wrapped(k, f.roots[k])
            });
            quote!([#(#row),*])
        });
        quote!([#(#rows),*])
    };
    let result = match f.shape {
        Shape::Scalar => wrapped(0, f.roots[0]),
        Shape::Vector | Shape::Flat(_) | Shape::Point | Shape::Twist => {
            let items = f.roots.iter().enumerate().map(|(k, &r)| wrapped(k, r));
            quote!([#(#items),*])
        }
        Shape::Squares(names) => {
            let squares = (0..names.len()).map(|m| matrix(m * dof * dof, dof, dof));
            quote!((#(#squares),*))
        }
        shape => {
            let (rows, cols) = shape.rows_cols(dof);
            matrix(0, rows, cols)
        }
    };
    body.extend(result);

    item::Function {
        name: f.name.clone(),
        doc: f.doc.clone(),
        args: f.inputs.args(dims),
        ret: f.shape.ty(),
        body,
        public: !matches!(f.shape, Shape::Flat(_)),
        lanes: false,
        family: f.family,
        cost: f.cost,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::ToTokens;

    /// 1100 locals, each the one before plus one: grouped (4 groups of 256 and one of 76),
    /// every name still bound outside its group, and the value chain intact.
    #[test]
    fn many_locals_are_bound_in_groups() {
        let locals: Vec<(Ident, TokenStream)> = (0..1100)
            .map(|i| {
                let value = if i == 0 {
                    quote!(1.0)
                } else {
                    let p = ident(&format!("x{}", i - 1));
                    quote!(#p + 1.0)
                };
                (ident(&format!("x{i}")), value)
            })
            .collect();
        let body = bindings(&locals);
        let f: syn::ItemFn = syn::parse2(quote!(fn f() -> f64 { #body x1099 })).unwrap();
        assert_eq!(f.block.stmts.len(), 5 + 1, "five grouped lets and the result");
        let first = f.block.stmts[0].to_token_stream().to_string();
        assert!(first.starts_with("# [allow (unused_variables)] let (x0 , x1 ,"), "{first}");
        assert!(first.contains("x255)") && !first.contains("x256 "), "{first}");
        // Up to the limit, one `let` each.
        let flat = bindings(&locals[..FLAT_LOCALS]).to_string();
        assert_eq!(flat.matches("let ").count(), FLAT_LOCALS);
    }
}
