//! The derivative family's items: `torque_derivatives` and `coriolis_matrix` from their
//! DAGs, and `forward_dynamics`, `inverse_inertia`, `forward_derivatives` as unrolled
//! `LDLᵀ` code on `M` and the bias `C q̇ + G` (a private `mass_and_bias` DAG function).
//!
//! The factorisation divides: a pivot that is not positive (which no valid model gives)
//! makes its reciprocal NaN, so the results are NaN — never a trap or a panic.

use std::fmt::Write;

use super::Style;
use super::function::{self, Extra, Function, Inputs, Shape};
use crate::derivatives::Derivatives;
use crate::expr::{Arena, ExprId, count_ops};
use crate::symbolic::SymbolicDynamics;

/// The items in `style` (unformatted source).
pub(crate) fn items(d: &SymbolicDynamics, der: &Derivatives, style: &Style) -> String {
    let n = d.dof();
    let prefix = style.dof.strip_suffix("DOF").unwrap_or("");
    let vis = &style.vis;
    let dof = &style.dof;
    let ar: &Arena = &d.arena;
    let cost = |roots: &[ExprId]| {
        let c = count_ops(ar, roots);
        format!("{} multiplications, {} additions, {} sin/cos", c.mul, c.add, c.trig)
    };
    let flat = |m: &Vec<Vec<ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
    let mut pair = flat(&der.torque_dq);
    pair.extend(flat(&der.torque_dqd));
    let upper: Vec<ExprId> =
        (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).map(|(i, j)| d.inertia[i][j]).collect();
    let mut mass_bias = upper.clone();
    mass_bias.extend(&der.bias);
    let k = mass_bias.len();
    let list = [
        Function {
            name: "torque_derivatives",
            doc: format!(
                "`(∂τ/∂q, ∂τ/∂qd)` of `torque` (∂τ/∂qdd is `inertia`): row i = joint torque i,\ncolumn j = variable j. Differentiated symbolically (forward mode), then factored.\n\nCost: {}.",
                cost(&pair)
            ),
            inputs: Inputs { qd: true, qdd: true, params: None },
            roots: pair,
            shape: Shape::Pair,
            extra: Extra::default(),
        },
        Function {
            name: "coriolis_matrix",
            doc: format!(
                "The Coriolis matrix `C(q, qd)` of the Christoffel form: `C qd = coriolis(q, qd)` and\n`Ṁ = C + Cᵀ` (so `Ṁ − 2C` is skew-symmetric).\n\nCost: {}.",
                cost(&flat(&der.coriolis_matrix))
            ),
            inputs: Inputs { qd: true, qdd: false, params: None },
            roots: flat(&der.coriolis_matrix),
            shape: Shape::Square,
            extra: Extra::default(),
        },
        Function {
            name: "mass_and_bias",
            doc: format!(
                "`M(q)`'s upper triangle (row by row), then `C(q, qd) qd + G(q)`.\n\nCost: {}.",
                cost(&mass_bias)
            ),
            inputs: Inputs { qd: true, qdd: false, params: None },
            roots: mass_bias,
            shape: Shape::Flat(k),
            extra: Extra::default(),
        },
    ];
    let mut s: String = list
        .iter()
        .map(|f| function::emit(ar, f, n, &d.offsets, style))
        .collect::<Vec<_>>()
        .join("\n");

    let unpack_flat = |s: &mut String| {
        let mut names: Vec<String> =
            (0..n).flat_map(|i| (i..n).map(move |j| format!("m{i}_{j}"))).collect();
        names.extend((0..n).map(|i| format!("h{i}")));
        let _ = writeln!(s, "let [{}] = {prefix}mass_and_bias(q, qd);", names.join(", "));
    };
    let tau_minus_h = |s: &mut String| {
        let t: Vec<String> = (0..n).map(|i| format!("t{i}")).collect();
        let _ = writeln!(s, "let [{}] = *tau;", t.join(", "));
        for i in 0..n {
            let _ = writeln!(s, "let b{i} = t{i} - h{i};");
        }
    };

    // forward_dynamics
    let la = linear_algebra_counts(n);
    let mut body = String::new();
    unpack_flat(&mut body);
    tau_minus_h(&mut body);
    body.push_str(&factor(n));
    body.push_str(&solve(n));
    let _ = writeln!(body, "[{}]", (0..n).map(|i| format!("x{i}")).collect::<Vec<_>>().join(", "));
    let _ = writeln!(
        s,
        "\n/// Forward dynamics `qdd = M(q)⁻¹ (tau − C(q, qd) qd − G(q))`, armature included, friction\n/// not: `M` and the bias from one DAG, then an unrolled `LDLᵀ` solve (NaN, never a panic, if\n/// `M` is not positive definite).\n///\n/// Cost: `mass_and_bias` and {} multiplications, {} additions, {} divisions.\n#[must_use]\n#[rustfmt::skip]\n{vis} fn forward_dynamics(q: &[f64; {dof}], qd: &[f64; {dof}], tau: &[f64; {dof}]) -> [f64; {dof}] {{\n{body}}}",
        la[0].0 + la[1].0,
        la[0].1 + la[1].1,
        la[0].2
    );

    // inverse_inertia
    let mut body = String::new();
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let row: Vec<String> =
                (0..n).map(|j| if j >= i { format!("m{i}_{j}") } else { "_".into() }).collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    let _ = writeln!(body, "let [{}] = {prefix}inertia(q);", rows.join(", "));
    body.push_str(&factor(n));
    body.push_str(&inverse(n));
    let _ = writeln!(body, "{}", symmetric(n));
    let _ = writeln!(
        s,
        "\n/// `M(q)⁻¹`, by an unrolled `LDLᵀ` of `inertia` (NaN if `M` is not positive definite).\n///\n/// Cost: `inertia` and {} multiplications, {} additions, {} divisions.\n#[must_use]\n#[rustfmt::skip]\n{vis} fn inverse_inertia(q: &[f64; {dof}]) -> [[f64; {dof}]; {dof}] {{\n{body}}}",
        la[0].0 + la[2].0,
        la[0].1 + la[2].1,
        la[0].2
    );

    // forward_derivatives
    let mut body = String::new();
    unpack_flat(&mut body);
    tau_minus_h(&mut body);
    body.push_str(&factor(n));
    body.push_str(&solve(n));
    body.push_str(&inverse(n));
    let _ = writeln!(
        body,
        "let qdd = [{}];\nlet minv = {};\nlet (a, b) = {prefix}torque_derivatives(q, qd, &qdd);\n({prefix}neg_product(&minv, &a), {prefix}neg_product(&minv, &b), minv)",
        (0..n).map(|i| format!("x{i}")).collect::<Vec<_>>().join(", "),
        symmetric(n)
    );
    let _ = writeln!(
        s,
        "\n/// `(∂qdd/∂q, ∂qdd/∂qd, ∂qdd/∂tau = M⁻¹)` of `forward_dynamics` at `(q, qd, tau)`:\n/// `−M⁻¹ ∂τ/∂q` and `−M⁻¹ ∂τ/∂qd` at the accelerations it gives.\n#[must_use]\n#[rustfmt::skip]\n#[allow(clippy::type_complexity)]\n{vis} fn forward_derivatives(q: &[f64; {dof}], qd: &[f64; {dof}], tau: &[f64; {dof}]) -> ([[f64; {dof}]; {dof}], [[f64; {dof}]; {dof}], [[f64; {dof}]; {dof}]) {{\n{body}}}"
    );
    let _ = writeln!(
        s,
        "\n/// `−a b` for square matrices.\n#[must_use]\n#[rustfmt::skip]\nfn neg_product(a: &[[f64; {dof}]; {dof}], b: &[[f64; {dof}]; {dof}]) -> [[f64; {dof}]; {dof}] {{\nlet mut out = [[0.0; {dof}]; {dof}];\nfor (o, ar) in out.iter_mut().zip(a) {{\nfor (aik, br) in ar.iter().zip(b) {{\nfor (x, bkj) in o.iter_mut().zip(br) {{\n*x -= aik * bkj;\n}}\n}}\n}}\nout\n}}"
    );
    s
}

/// Operations of the unrolled linear algebra for `n` joints: `(mul, add, div)` of the
/// factorisation, of one solve (with the `tau − h` subtractions), and of the inverse from
/// the factors.
pub fn linear_algebra_counts(n: usize) -> [(usize, usize, usize); 3] {
    let (mut fm, mut fa) = (0, 0);
    for i in 0..n {
        for j in 0..i {
            fm += j + 1;
            fa += j;
        }
        fm += i;
        fa += i;
    }
    let (mut sm, mut sa) = (0, n);
    for i in 0..n {
        sm += i + 1 + (n - 1 - i);
        sa += i + (n - 1 - i);
    }
    let (mut im, mut ia) = (0, 0);
    for j in 0..n {
        for i in j + 1..n {
            im += i - j - 1;
            ia += i - j - 1;
        }
    }
    for i in 0..n {
        for j in i..n {
            for k in j..n {
                im += usize::from(k != i) + usize::from(k != j);
            }
            ia += n - j - 1;
        }
    }
    [(fm, fa, n), (sm, sa, 0), (im, ia, 0)]
}

/// `M = L D Lᵀ` from the upper-triangle names `m{i}_{j}` (`i ≤ j`): `l{i}_{j}` (`i > j`),
/// `e{i}_{j} = l{i}_{j} d{j}`, `d{i}` and `r{i} = 1/d{i}` (NaN unless `d{i} > 0`).
fn factor(n: usize) -> String {
    let mut s = String::new();
    for i in 0..n {
        for j in 0..i {
            let mut e = format!("m{j}_{i}");
            for k in 0..j {
                e += &format!(" - e{i}_{k} * l{j}_{k}");
            }
            let _ = writeln!(s, "let e{i}_{j} = {e};");
            let _ = writeln!(s, "let l{i}_{j} = e{i}_{j} * r{j};");
        }
        let mut d = format!("m{i}_{i}");
        for k in 0..i {
            d += &format!(" - e{i}_{k} * l{i}_{k}");
        }
        let _ = writeln!(s, "let d{i} = {d};");
        let _ = writeln!(s, "let r{i} = if d{i} > 0.0 {{ 1.0 / d{i} }} else {{ f64::NAN }};");
    }
    s
}

/// `x{i}` solving `L D Lᵀ x = b` for the names `b{i}`.
fn solve(n: usize) -> String {
    let mut s = String::new();
    for i in 0..n {
        let mut y = format!("b{i}");
        for k in 0..i {
            y += &format!(" - l{i}_{k} * y{k}");
        }
        let _ = writeln!(s, "let y{i} = {y};");
    }
    for i in (0..n).rev() {
        let mut x = format!("y{i} * r{i}");
        for k in i + 1..n {
            x += &format!(" - l{k}_{i} * x{k}");
        }
        let _ = writeln!(s, "let x{i} = {x};");
    }
    s
}

/// `v{i}_{j}` (`i ≤ j`) of `M⁻¹ = Wᵀ D⁻¹ W` with `W = L⁻¹` (`w{i}_{j}`, unit lower).
fn inverse(n: usize) -> String {
    let mut s = String::new();
    let w = |i: usize, j: usize| if i == j { None } else { Some(format!("w{i}_{j}")) };
    for j in 0..n {
        for i in j + 1..n {
            let mut e = format!("-l{i}_{j}");
            for k in j + 1..i {
                e += &format!(" - l{i}_{k} * w{k}_{j}");
            }
            let _ = writeln!(s, "let w{i}_{j} = {e};");
        }
    }
    for i in 0..n {
        for j in i..n {
            let mut terms = Vec::new();
            for k in j..n {
                let t = match (w(k, i), w(k, j)) {
                    (None, None) => format!("r{k}"),
                    (Some(a), None) | (None, Some(a)) => format!("{a} * r{k}"),
                    (Some(a), Some(b)) => format!("{a} * {b} * r{k}"),
                };
                terms.push(t);
            }
            let _ = writeln!(s, "let v{i}_{j} = {};", terms.join(" + "));
        }
    }
    s
}

/// The symmetric matrix of the names `v{i}_{j}` (`i ≤ j`).
fn symmetric(n: usize) -> String {
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let row: Vec<String> = (0..n)
                .map(|j| if i <= j { format!("v{i}_{j}") } else { format!("v{j}_{i}") })
                .collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(mul, add, div)` as written in the source: binary ` * `, ` + ` / ` - `, ` / `.
    fn written(src: &str) -> (usize, usize, usize) {
        (
            src.matches(" * ").count(),
            src.matches(" + ").count() + src.matches(" - ").count(),
            src.matches(" / ").count(),
        )
    }

    #[test]
    fn the_counts_are_what_the_unrolled_code_does() {
        for n in 1..=12 {
            let [f, s, i] = linear_algebra_counts(n);
            assert_eq!(written(&factor(n)), f, "factor, n = {n}");
            let (m, a, d) = written(&solve(n));
            assert_eq!((m, a + n, d), s, "solve and tau − h, n = {n}");
            assert_eq!(written(&inverse(n)), i, "inverse, n = {n}");
        }
    }

    #[test]
    fn every_name_is_bound_once() {
        // What the statements compute is tested where they run: the generated crate's
        // `forward_dynamics(q, qd, torque(q, qd, qdd)) = qdd` and `inverse_inertia · M = I`.
        for n in 1..=12 {
            let src = factor(n) + &solve(n) + &inverse(n);
            for line in src.lines() {
                let name = line.trim_start_matches("let ").split(' ').next().unwrap_or("");
                assert_eq!(src.matches(&format!("let {name} ")).count(), 1, "{name}, n = {n}");
            }
        }
    }
}
