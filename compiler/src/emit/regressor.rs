//! The identification family's items: the parameter constants, `regressor`, `torque_with`
//! and `base_parameters` (see `crate::regressor` for what the parameters are).

use std::fmt::Write;

use super::Style;
use super::function::{self, Extra, Function, Inputs, Shape};
use crate::expr::{ExprId, Var};
use crate::regressor::{Kind, Law, Regressor};

/// The items in `style` (unformatted source).
pub(crate) fn items(reg: &Regressor, style: &Style) -> String {
    let n = reg.dof();
    let p = reg.base.len();
    let prefix = style.prefix();
    let vis = style.vis();
    let mut s = String::new();
    let names = |v: &mut dyn Iterator<Item = String>| {
        v.map(|n| format!("{n:?}")).collect::<Vec<_>>().join(", ")
    };
    let floats = |v: &mut dyn Iterator<Item = f64>| v.map(literal).collect::<Vec<_>>().join(", ");
    let friction = reg.standard.iter().any(|x| matches!(x.kind, Kind::Friction { .. }));
    let _ = writeln!(
        s,
        "/// Number of standard parameters: per link `XX XY XZ YY YZ ZZ MX MY MZ M` about its frame\n/// origin in its frame, per joint the armature `Ia`{} (names in `STANDARD_NAMES`).\n#[rustfmt::skip]\n{vis} const STANDARD_COUNT: usize = {};",
        if friction { " and friction" } else { "" },
        reg.standard.len()
    );
    let _ = writeln!(
        s,
        "/// The standard parameters' names.\n#[rustfmt::skip]\n{vis} const STANDARD_NAMES: [&str; {prefix}STANDARD_COUNT] = [{}];",
        names(&mut reg.standard.iter().map(|x| x.name.clone()))
    );
    let _ = writeln!(
        s,
        "/// The standard parameters' values in the model file.\n#[rustfmt::skip]\n{vis} const STANDARD_VALUES: [f64; {prefix}STANDARD_COUNT] = [{}];",
        floats(&mut reg.standard.iter().map(|x| x.value))
    );
    let _ = writeln!(
        s,
        "/// Number of base parameters: the independent combinations of standard ones the torque\n/// depends on ({}).\n#[rustfmt::skip]\n{vis} const BASE_COUNT: usize = {p};",
        match reg.grouping {
            crate::regressor::Grouping::Symbolic => "found from the sum-of-products form",
            crate::regressor::Grouping::Sampled =>
                "found from the regressor sampled at random states",
        }
    );
    let _ = writeln!(
        s,
        "/// The base parameters' names (`R` marks one with others folded in).\n#[rustfmt::skip]\n{vis} const BASE_NAMES: [&str; {prefix}BASE_COUNT] = [{}];",
        names(&mut reg.base.iter().map(|b| b.name.clone()))
    );
    let _ = writeln!(s, "/// Each base parameter in standard ones:");
    for b in &reg.base {
        let _ = writeln!(s, "/// - `{} = {}`", b.name, reg.expression(b));
    }
    let _ = writeln!(
        s,
        "#[rustfmt::skip]\n{vis} const BASE_VALUES: [f64; {prefix}BASE_COUNT] = [{}];",
        floats(&mut reg.base.iter().map(|b| b.value))
    );
    let _ = writeln!(
        s,
        "/// Which base parameters are friction coefficients (the rigid-body functions ignore them).\n#[rustfmt::skip]\n{vis} const BASE_IS_FRICTION: [bool; {prefix}BASE_COUNT] = [{}];",
        reg.base
            .iter()
            .map(|b| matches!(reg.standard[b.terms[0].0].kind, Kind::Friction { .. }).to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );

    // regressor: the kept columns, friction filled in after.
    let roots = reg.roots();
    let (c, with_count) = reg.ops();
    let (motors, extra) = friction_code(reg, false);
    let regressor = Function {
        name: "regressor",
        doc: format!(
            "The base regressor `Y(q, qd, qdd)`: `torque_with(p, ..) = Y p`, row = joint, column =\nbase parameter (`BASE_NAMES`).\n\nCost: {} multiplications, {} additions, {} sin/cos{motors}.",
            c.mul, c.add, c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: None },
        roots,
        shape: Shape::Regressor(p),
        extra,
    };
    let c = with_count;
    let (motors, extra) = friction_code(reg, true);
    let torque_with = Function {
        name: "torque_with",
        doc: format!(
            "Joint torques for base parameters `p` (`BASE_VALUES` gives `torque`{}): the recursion of\n`torque` with the parameters as inputs.\n\nCost: {} multiplications, {} additions, {} sin/cos{motors}.",
            if friction { " plus friction" } else { "" },
            c.mul,
            c.add,
            c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: Some(p) },
        roots: reg.torque_with.clone(),
        shape: Shape::Vector,
        extra,
    };
    s.push_str(&function::emit(&reg.arena, &regressor, n, &reg.offsets, style));
    s.push('\n');
    s.push_str(&function::emit(&reg.arena, &torque_with, n, &reg.offsets, style));
    s.push('\n');
    s.push_str(&torque_with_derivatives(reg, p, style));
    s.push('\n');

    // base_parameters: a linear map.
    let used: Vec<bool> = (0..reg.standard.len())
        .map(|k| reg.base.iter().any(|b| b.terms.iter().any(|t| t.0 == k)))
        .collect();
    let unpack: Vec<String> = used
        .iter()
        .enumerate()
        .map(|(k, u)| if *u { format!("s{k}") } else { "_".into() })
        .collect();
    let values: Vec<String> = reg
        .base
        .iter()
        .map(|b| {
            let mut e = String::new();
            for (i, &(k, c)) in b.terms.iter().enumerate() {
                let (sign, mag) = if c < 0.0 { ("-", -c) } else { ("+", c) };
                match (i, sign) {
                    (0, "-") => e.push('-'),
                    (0, _) => {}
                    _ => e.push_str(&format!(" {sign} ")),
                }
                if mag == 1.0 {
                    e.push_str(&format!("s{k}"));
                } else {
                    e.push_str(&format!("{} * s{k}", literal(mag)));
                }
            }
            e
        })
        .collect();
    let _ = writeln!(
        s,
        "/// The base parameters of standard parameters (`STANDARD_NAMES` order): a payload or a\n/// changed link enters here, then `torque_with`.\n#[must_use]\n#[rustfmt::skip]\n{vis} fn base_parameters(standard: &[f64; {prefix}STANDARD_COUNT]) -> [f64; {prefix}BASE_COUNT] {{\nlet [{}] = *standard;\n[{}]\n}}",
        unpack.join(", "),
        values.join(", ")
    );
    s
}

/// `torque_with_derivatives`: `(∂τ/∂q, ∂τ/∂qd)` of `torque_with`'s DAG (the rigid-body
/// recursion in the base parameters; the friction terms are source around it, not nodes),
/// forward mode (`expr::tangent`) in a copy of the regressor's arena, one sweep per
/// variable. The seed of `∂/∂q_j` is `S_j → C_j`, `C_j → −S_j`, `q_j → 1` together: a
/// revolute joint's angle enters only through `S_j, C_j` and a prismatic one's only
/// through `q_j`, so the unused half is never reached.
fn torque_with_derivatives(reg: &Regressor, p: usize, style: &Style) -> String {
    let n = reg.dof();
    let mut ar = reg.arena.clone();
    // One tangent per variable: the q_j, then the qd_j; each gives column j of a matrix.
    let mut columns: Vec<Vec<ExprId>> = Vec::with_capacity(2 * n);
    for j in 0..n as u8 {
        let (sj, cj, one) = (ar.var(Var::Sin(j)), ar.var(Var::Cos(j)), ar.one());
        let minus_s = ar.neg(sj);
        let seeds = [(Var::Sin(j), cj), (Var::Cos(j), minus_s), (Var::Q(j), one)];
        columns.push(crate::expr::tangent(&mut ar, &reg.torque_with, &seeds));
    }
    for j in 0..n as u8 {
        let one = ar.one();
        columns.push(crate::expr::tangent(&mut ar, &reg.torque_with, &[(Var::Qd(j), one)]));
    }
    // Row-major: ∂τ/∂q, then ∂τ/∂qd.
    let roots: Vec<ExprId> = columns
        .chunks(n.max(1))
        .flat_map(|matrix| (0..n).flat_map(move |i| matrix.iter().map(move |col| col[i])))
        .collect();
    let c = crate::expr::count_ops(&ar, &roots);
    let f = Function {
        name: "torque_with_derivatives",
        doc: format!(
            "`(∂τ/∂q, ∂τ/∂qd)` of `torque_with` at base parameters `p`, friction terms left out\n(exact for `p` without friction: the derivatives of the rigid-body torque `p` gives),\nrow i = joint torque i, column j = variable j. Differentiated symbolically (forward\nmode), then factored.\n\nCost: {} multiplications, {} additions, {} sin/cos.",
            c.mul, c.add, c.trig
        ),
        inputs: Inputs { qd: true, qdd: true, tau: false, params: Some(p) },
        roots,
        shape: Shape::Squares(2),
        extra: Extra::default(),
    };
    function::emit(&ar, &f, n, &reg.offsets, style)
}

/// The friction columns as source around the arena's expressions: per motor `k` with
/// friction parameters its link-equivalent velocity `u{k} = r_k · qd`, per friction base
/// parameter `b` its factor `f{b}`; in the regressor the entries `r_ik f{b}`, in
/// `torque_with` the terms `+ p{b} · r_ik f{b}` on each row. Also a note for the cost line.
fn friction_code(reg: &Regressor, with: bool) -> (String, Extra) {
    let n = reg.dof();
    let p = reg.base.len();
    let mut extra = Extra { wrap: vec![None; if with { n } else { n * p }], ..Extra::default() };
    let mut motors = std::collections::BTreeSet::new();
    let mut rows: Vec<Vec<String>> = vec![Vec::new(); n];
    for (b, base) in reg.base.iter().enumerate() {
        let Kind::Friction { joint, law } = reg.standard[base.terms[0].0].kind else {
            continue;
        };
        let r = &reg.rows[joint];
        if motors.insert(joint) {
            let u: Vec<String> = r
                .iter()
                .enumerate()
                .filter(|(_, x)| **x != 0.0)
                .map(|(j, &x)| {
                    extra.vars.push(Var::Qd(j as u8));
                    if x == 1.0 {
                        format!("qd{}", j + 1)
                    } else {
                        format!("{} * qd{}", literal(x), j + 1)
                    }
                })
                .collect();
            let _ = writeln!(extra.prelude, "let u{joint} = {};", u.join(" + "));
        }
        let u = format!("u{joint}");
        let factor = match law {
            Law::Viscous => u.clone(),
            Law::Coulomb => {
                format!("if {u} > 0.0 {{ 1.0 }} else if {u} < 0.0 {{ -1.0 }} else {{ 0.0 }}")
            }
            Law::ViscousPos => format!("if {u} > 0.0 {{ {u} }} else {{ 0.0 }}"),
            Law::ViscousNeg => format!("if {u} < 0.0 {{ {u} }} else {{ 0.0 }}"),
            Law::CoulombPos => format!("if {u} > 0.0 {{ 1.0 }} else {{ 0.0 }}"),
            Law::CoulombNeg => format!("if {u} < 0.0 {{ 1.0 }} else {{ 0.0 }}"),
        };
        let _ = writeln!(extra.prelude, "let f{b} = {factor};");
        if with {
            extra.vars.push(Var::Param(b as u16));
        }
        for (i, &x) in r.iter().enumerate() {
            if x == 0.0 {
                continue;
            }
            let scaled = if x == 1.0 { format!("f{b}") } else { format!("{} * f{b}", literal(x)) };
            if with {
                rows[i].push(format!("p{b} * {scaled}"));
            } else {
                extra.wrap[i * p + b] = Some(scaled);
            }
        }
    }
    if with {
        for (i, terms) in rows.iter().enumerate() {
            if !terms.is_empty() {
                extra.wrap[i] = Some(format!("{{}} + {}", terms.join(" + ")));
            }
        }
    }
    let note =
        if motors.is_empty() { String::new() } else { ", plus the friction columns".to_string() };
    (note, extra)
}

fn literal(v: f64) -> String {
    let mut s = format!("{v:?}");
    if !s.contains(['.', 'e', 'N', 'i']) {
        s.push_str(".0");
    }
    s
}
