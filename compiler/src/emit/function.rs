//! One function's body: joint variables unpacked, each `sin`/`cos` once, every shared node
//! bound to a local, single-use nodes inlined with minimal parentheses.

use std::collections::BTreeSet;
use std::fmt::Write;

use crate::expr::{Arena, ExprId, Node, Var};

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
    /// `[f64; len]`, a flat list.
    Flat(usize),
    /// `[[f64; BASE_COUNT]; DOF]` with `BASE_COUNT` = the given count (the regressor).
    Regressor(usize),
    /// A tuple of `k` matrices `[[f64; DOF]; DOF]`, the roots of each in turn.
    Squares(usize),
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
            Shape::Squares(k) => (k * dof, dof),
        }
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
    /// The array length in signatures.
    pub fn dof(self) -> &'static str {
        match self {
            Style::Crate => "DOF",
            Style::Derive => "Self::DOF",
        }
    }

    /// What names a sibling item (`Self::` inside an impl).
    pub fn prefix(self) -> &'static str {
        match self {
            Style::Crate => "",
            Style::Derive => "Self::",
        }
    }

    /// The function computing `([sin x…], [cos x…])` of an array of angles.
    pub fn sin_cos(self) -> &'static str {
        match self {
            Style::Crate => "trig::sin_cos_array",
            Style::Derive => "::symdyn_runtime::__private::sin_cos_array",
        }
    }

    /// The function computing `a * b + c` (fused where the target has FMA).
    pub fn fma(self) -> &'static str {
        match self {
            Style::Crate => "fma",
            Style::Derive => "::symdyn_runtime::__private::fma",
        }
    }

    /// The function computing `1 / d` for `d > 0`, NaN otherwise (the `LDLᵀ` pivots).
    pub fn recip(self) -> &'static str {
        match self {
            Style::Crate => "recip",
            Style::Derive => "::symdyn_runtime::__private::recip",
        }
    }

    /// Visibility before `fn`.
    pub fn vis(self) -> &'static str {
        "pub"
    }
}

pub(crate) struct Function<'a> {
    pub name: &'a str,
    pub doc: String,
    pub inputs: Inputs,
    pub roots: Vec<ExprId>,
    pub shape: Shape,
    /// What the arena cannot express (the friction columns' signs).
    pub extra: Extra,
}

/// Source around a function's expressions, for what the arena cannot express.
#[derive(Debug, Clone, Default)]
pub(crate) struct Extra {
    /// Statements after the inputs and the trigonometry (they may use the unpacked names
    /// `qd1`…, `p0`…).
    pub prelude: String,
    /// Per root, a template whose `{}` is the root's expression (`None`: the expression).
    pub wrap: Vec<Option<String>>,
    /// Inputs the prelude or the templates use, unpacked even when no node uses them.
    pub vars: Vec<Var>,
}

const PREC_ADD: u8 = 1;
const PREC_MUL: u8 = 2;
const PREC_NEG: u8 = 3;
const PREC_ATOM: u8 = 4;

struct Printer<'a> {
    arena: &'a Arena,
    names: Vec<Option<String>>,
    uses: &'a [u32],
    fma: &'a str,
    recip: &'a str,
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
    fn expr(&self, id: ExprId) -> (String, u8) {
        if let Some(name) = &self.names[id.index()] {
            return (name.clone(), PREC_ATOM);
        }
        self.node(id)
    }

    fn node(&self, id: ExprId) -> (String, u8) {
        match self.arena.node(id) {
            Node::Const(bits) => literal(f64::from_bits(bits)),
            Node::Var(v) => (var_name(v), PREC_ATOM),
            Node::Neg(a) => (format!("-{}", self.operand(a, PREC_NEG)), PREC_NEG),
            Node::Recip(a) => (format!("{}({})", self.recip, self.expr(a).0), PREC_ATOM),
            Node::Mul(a, b) => {
                (format!("{} * {}", self.operand(a, PREC_MUL), self.operand(b, PREC_NEG)), PREC_MUL)
            }
            Node::Add(a, b) => {
                // A product beside the addition fuses with it: `fma(x, y, c)`.
                if let Some(text) = self.fused(a, b).or_else(|| self.fused(b, a)) {
                    return (text, PREC_ATOM);
                }
                // a + -b is a subtraction; -a + b is b - a. A sum on the right keeps its
                // parentheses: floating-point addition does not reassociate.
                let (na, nb) = (self.negated(a), self.negated(b));
                match (na, nb) {
                    (_, Some(y)) => (
                        format!("{} - {}", self.operand(a, PREC_ADD), self.operand(y, PREC_MUL)),
                        PREC_ADD,
                    ),
                    (Some(x), None) => (
                        format!("{} - {}", self.operand(b, PREC_ADD), self.operand(x, PREC_MUL)),
                        PREC_ADD,
                    ),
                    (None, None) => (
                        format!("{} + {}", self.operand(a, PREC_ADD), self.operand(b, PREC_MUL)),
                        PREC_ADD,
                    ),
                }
            }
        }
    }

    /// `fma(x, y, other)` when `product` is an unnamed `x * y` or `-(x * y)`.
    fn fused(&self, product: ExprId, other: ExprId) -> Option<String> {
        let (negated, x, y) = fusable(self.arena, self.uses, product)?;
        let first =
            if negated { format!("-{}", self.operand(x, PREC_NEG + 1)) } else { self.expr(x).0 };
        Some(format!("{}({first}, {}, {})", self.fma, self.expr(y).0, self.expr(other).0))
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
    fn operand(&self, id: ExprId, min: u8) -> String {
        let (s, p) = self.expr(id);
        if p >= min { s } else { format!("({s})") }
    }
}

fn literal(v: f64) -> (String, u8) {
    let mut s = format!("{:?}", v.abs());
    if !s.contains(['.', 'e']) {
        s.push_str(".0");
    }
    if v < 0.0 { (format!("-{s}"), PREC_NEG) } else { (s, PREC_ATOM) }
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

/// The Rust source of one function.
pub(crate) fn emit(
    arena: &Arena,
    f: &Function<'_>,
    dof: usize,
    offsets: &[f64],
    style: &Style,
) -> String {
    let n = arena.len();
    let (reach, uses) = crate::expr::reach(arena, &f.roots);
    let vars: BTreeSet<Var> = (0..n)
        .filter(|&i| reach[i])
        .filter_map(|i| match arena.nodes()[i] {
            Node::Var(v) => Some(v),
            _ => None,
        })
        .collect();

    let mut body = String::new();
    // Unpack the inputs (no indexing, nothing that can panic).
    let unpack = |body: &mut String,
                  array: &str,
                  used: &dyn Fn(usize) -> bool,
                  name: &dyn Fn(usize) -> String| {
        let items: Vec<String> =
            (0..dof).map(|j| if used(j) { name(j) } else { "_".to_string() }).collect();
        let _ = writeln!(body, "let [{}] = *{array};", items.join(", "));
    };
    let has = |v: Var| vars.contains(&v) || f.extra.vars.contains(&v);
    if let Some(count) = f.inputs.params {
        let items: Vec<String> = (0..count)
            .map(|k| if has(Var::Param(k as u16)) { format!("p{k}") } else { "_".to_string() })
            .collect();
        let _ = writeln!(body, "let [{}] = *p;", items.join(", "));
    }
    unpack(
        &mut body,
        "q",
        &|j| has(Var::Sin(j as u8)) || has(Var::Cos(j as u8)) || has(Var::Q(j as u8)),
        &|j| format!("q{}", j + 1),
    );
    if f.inputs.qd {
        unpack(&mut body, "qd", &|j| has(Var::Qd(j as u8)), &|j| format!("qd{}", j + 1));
    }
    if f.inputs.qdd {
        unpack(&mut body, "qdd", &|j| has(Var::Qdd(j as u8)), &|j| format!("qdd{}", j + 1));
    }
    if f.inputs.tau {
        unpack(&mut body, "tau", &|j| has(Var::Tau(j as u8)), &|j| format!("tau{}", j + 1));
    }
    // The sines and cosines the function uses, all in one call of the array kernel.
    let (mut angles, mut sines, mut cosines) = (Vec::new(), Vec::new(), Vec::new());
    for (j, &offset) in offsets.iter().enumerate().take(dof) {
        let (s, c) = (has(Var::Sin(j as u8)), has(Var::Cos(j as u8)));
        if s || c {
            angles.push(if offset == 0.0 {
                format!("q{}", j + 1)
            } else {
                let (lit, _) = literal(offset.abs());
                format!("q{} {} {lit}", j + 1, if offset < 0.0 { "-" } else { "+" })
            });
            sines.push(if s { format!("s{}", j + 1) } else { "_".into() });
            cosines.push(if c { format!("c{}", j + 1) } else { "_".into() });
        }
    }
    if !angles.is_empty() {
        let _ = writeln!(
            body,
            "let ([{}], [{}]) = {}([{}]);",
            sines.join(", "),
            cosines.join(", "),
            style.sin_cos(),
            angles.join(", ")
        );
    }

    body.push_str(&f.extra.prelude);

    // Shared interior nodes become locals, in arena (dependency) order.
    let mut printer = Printer {
        arena,
        names: vec![None; n],
        uses: &uses,
        fma: style.fma(),
        recip: style.recip(),
    };
    let mut next = 0usize;
    for i in 0..n {
        if !reach[i] || uses[i] < 2 {
            continue;
        }
        if matches!(arena.nodes()[i], Node::Const(_) | Node::Var(_)) {
            continue;
        }
        let (text, _) = printer.node(ExprId::from_index(i));
        let name = format!("x{next}");
        next += 1;
        let _ = writeln!(body, "let {name} = {text};");
        printer.names[i] = Some(name);
    }

    let wrapped = |k: usize, id: ExprId| {
        let text = printer.expr(id).0;
        match f.extra.wrap.get(k).and_then(|w| w.as_ref()) {
            Some(template) => template.replace("{}", &text),
            None => text,
        }
    };
    let result = match f.shape {
        Shape::Vector | Shape::Flat(_) => {
            let items: Vec<String> =
                f.roots.iter().enumerate().map(|(k, &r)| wrapped(k, r)).collect();
            format!("[{}]", items.join(", "))
        }
        Shape::Squares(k) => {
            let square = |first: usize| {
                let rows: Vec<String> = (0..dof)
                    .map(|r| {
                        let row: Vec<String> = (0..dof)
                            .map(|c| {
                                let k = first + r * dof + c;
                                wrapped(k, f.roots[k])
                            })
                            .collect();
                        format!("[{}]", row.join(", "))
                    })
                    .collect();
                format!("[{}]", rows.join(", "))
            };
            let squares: Vec<String> = (0..k).map(|m| square(m * dof * dof)).collect();
            format!("({})", squares.join(", "))
        }
        shape => {
            let (rows, cols) = shape.rows_cols(dof);
            let rows: Vec<String> = (0..rows)
                .map(|r| {
                    let row: Vec<String> =
                        (0..cols).map(|c| wrapped(r * cols + c, f.roots[r * cols + c])).collect();
                    format!("[{}]", row.join(", "))
                })
                .collect();
            format!("[{}]", rows.join(", "))
        }
    };
    let _ = writeln!(body, "{result}");

    let d = style.dof();
    let prefix = style.prefix();
    let mut params = Vec::new();
    if f.inputs.params.is_some() {
        params.push(format!("p: &[f64; {prefix}BASE_COUNT]"));
    }
    params.push(format!("q: &[f64; {d}]"));
    if f.inputs.qd {
        params.push(format!("qd: &[f64; {d}]"));
    }
    if f.inputs.qdd {
        params.push(format!("qdd: &[f64; {d}]"));
    }
    if f.inputs.tau {
        params.push(format!("tau: &[f64; {d}]"));
    }
    let ret = match f.shape {
        Shape::Vector => format!("[f64; {d}]"),
        Shape::Square => format!("[[f64; {d}]; {d}]"),
        Shape::Jacobian => format!("[[f64; {d}]; 6]"),
        Shape::Homogeneous => "[[f64; 4]; 4]".to_string(),
        Shape::Flat(len) => format!("[f64; {len}]"),
        Shape::Regressor(_) => format!("[[f64; {prefix}BASE_COUNT]; {d}]"),
        Shape::Squares(k) => {
            let squares = vec![format!("[[f64; {d}]; {d}]"); k];
            format!("({})", squares.join(", "))
        }
    };
    let doc: String = f.doc.lines().map(|l| format!("/// {l}\n")).collect();
    let vis = if matches!(f.shape, Shape::Flat(_)) { "" } else { style.vis() };
    let allow = if matches!(f.shape, Shape::Squares(k) if k > 2) {
        "#[allow(clippy::type_complexity)]\n"
    } else {
        ""
    };
    format!(
        "{doc}#[must_use]\n#[rustfmt::skip]\n{allow}{vis} fn {}({}) -> {ret} {{\n{body}}}\n",
        f.name,
        params.join(", ")
    )
}
