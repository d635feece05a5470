//! What the generated crate offers beyond the six functions: the culled torque (book §2.6.3)
//! and the split form of the book's controllers (§2.5, §8.2),
//! `tau = M(q) qdd + Σ c_jk(q) qd_j qd_k + G(q)` with the q-dependent coefficients computed
//! at a lower rate.

use std::fmt::Write;

use super::Style;
use super::function::{self, Extra, Function, Inputs, Shape};
use crate::expr::{Arena, ExprId, Var};
use crate::significance::{MonteCarlo, horner};
use crate::sop::{Monomial, Poly, split};
use crate::symbolic::SymbolicDynamics;

/// The culled torque to emit: per joint the kept terms, its threshold and the Monte-Carlo
/// report that goes into the doc comment.
#[derive(Debug, Clone)]
pub struct Culled {
    /// Per joint, the kept terms.
    pub polys: Vec<Poly>,
    /// Per joint, the threshold used.
    pub thresholds: Vec<f64>,
    /// Per joint, (kept, total).
    pub counts: Vec<(usize, usize)>,
    /// The error of exactly these thresholds.
    pub report: MonteCarlo,
}

/// `torque_culled`, the source of the function.
pub(crate) fn torque_culled(
    arena: &mut Arena,
    dynamics: &SymbolicDynamics,
    culled: &Culled,
    style: &Style,
) -> String {
    let roots: Vec<ExprId> = culled.polys.iter().map(|p| horner(arena, &p.terms)).collect();
    let ops = crate::expr::count_ops(arena, &roots);
    let mut doc = String::from(
        "The torque of [`torque`] with the insignificant terms of its sum-of-products form\n\
         dropped (book §2.6.3) and the rest re-factored (multivariate Horner). A term is kept\n\
         when its size at the nominal state (rates at 80 %, accelerations at 20 % of their\n\
         peaks, trig factors at 1) is at least the threshold times the joint's largest.\n\n",
    );
    let _ = writeln!(
        doc,
        "Monte-Carlo error `torque − torque_culled` over {} random states (angles uniform in\nrange, rates and accelerations normal with 2σ at the peaks):\n",
        culled.report.samples
    );
    doc.push_str("| joint | threshold | terms kept | error std | error max | torque rms |\n|---|---|---|---|---|---|\n");
    for (i, t) in culled.thresholds.iter().enumerate() {
        let s = &culled.report.joints[i][0];
        let _ = writeln!(
            doc,
            "| {} | {} % | {} / {} | {:.3e} | {:.3e} | {:.3e} |",
            i + 1,
            t * 100.0,
            culled.counts[i].0,
            culled.counts[i].1,
            s.err_std,
            s.err_max,
            s.tau_rms
        );
    }
    let _ = write!(
        doc,
        "\nCost: {} multiplications, {} additions, {} sin/cos.",
        ops.mul, ops.add, ops.trig
    );
    let f = Function {
        name: "torque_culled",
        doc,
        inputs: Inputs { qd: true, qdd: true, tau: false, params: None },
        roots,
        shape: Shape::Vector,
        extra: Extra::default(),
    };
    function::emit(arena, &f, dynamics.dof(), &dynamics.offsets, style)
}

/// The velocity pairs `(j, k)`, `j <= k`, in order.
fn pairs(n: usize) -> Vec<(usize, usize)> {
    (0..n).flat_map(|j| (j..n).map(move |k| (j, k))).collect()
}

/// The coefficient of `qd_j qd_k` in a torque's Coriolis part, as a polynomial in q.
fn velocity_coefficient(coriolis: &Poly, j: usize, k: usize) -> Vec<(Monomial, f64)> {
    let (vj, vk) = (Var::Qd(j as u8), Var::Qd(k as u8));
    coriolis
        .terms
        .iter()
        .filter_map(|&(m, c)| {
            let ok = if j == k {
                m.exponent(vj) == 2
            } else {
                m.exponent(vj) == 1 && m.exponent(vk) == 1
            };
            if !ok {
                return None;
            }
            let m = m.divide(vj)?;
            Some((m.divide(vk)?, c))
        })
        .collect()
}

/// `Coefficients`, `coefficients` and `torque_from`; `None` when the torque does not split
/// (it always does for a correct expansion).
#[allow(clippy::needless_range_loop)] // triangle and matrix index arithmetic reads best as loops
pub(crate) fn split_form(
    arena: &mut Arena,
    dynamics: &SymbolicDynamics,
    expansion: &[Poly],
    style: &Style,
) -> Option<String> {
    let n = dynamics.dof();
    let pairs = pairs(n);
    let mut roots = Vec::new();
    // M's upper triangle (CRBA, armature included), G, then each joint's pair coefficients.
    for i in 0..n {
        for j in i..n {
            roots.push(dynamics.inertia[i][j]);
        }
    }
    roots.extend(&dynamics.gravity);
    let mut nonzero = vec![vec![false; pairs.len()]; n];
    for (i, torque) in expansion.iter().enumerate() {
        let parts = split(torque, n)?;
        for (p, &(j, k)) in pairs.iter().enumerate() {
            let terms = velocity_coefficient(&parts.coriolis, j, k);
            nonzero[i][p] = !terms.is_empty();
            roots.push(horner(arena, &terms));
        }
    }
    let len = roots.len();
    let flat = Function {
        name: "coefficients_flat",
        doc: "The coefficients, flat: M's upper triangle, G, then the velocity pairs per joint."
            .into(),
        inputs: Inputs { qd: false, qdd: false, tau: false, params: None },
        roots,
        shape: Shape::Flat(len),
        extra: Extra::default(),
    };
    let mut s = String::new();
    let np = pairs.len();
    let _ = writeln!(s, "/// Number of velocity pairs `(j, k)`, `j <= k`: `DOF (DOF + 1) / 2`.");
    let _ = writeln!(s, "pub const PAIRS: usize = {np};");
    let pair_list: Vec<String> =
        pairs.iter().map(|(j, k)| format!("({}, {})", j + 1, k + 1)).collect();
    let _ = writeln!(
        s,
        "/// The q-dependent factors of the torque (book §2.5): `tau_i = Σ_j inertia[i][j] qdd_j +\n\
         /// Σ_p velocity[i][p] qd_j qd_k + gravity[i]`, with the pairs `p = (j, k)` in the order\n\
         /// {} (1-based joints).\n\
         #[derive(Debug, Clone, Copy, PartialEq)]\n\
         pub struct Coefficients {{\n\
         /// `M(q)`, armature included.\n\
         pub inertia: [[f64; DOF]; DOF],\n\
         /// `G(q)`.\n\
         pub gravity: [f64; DOF],\n\
         /// The Coriolis and centripetal coefficients of each velocity pair.\n\
         pub velocity: [[f64; PAIRS]; DOF],\n\
         }}",
        pair_list.join(", ")
    );
    s.push_str(&function::emit(arena, &flat, n, &dynamics.offsets, style));
    // coefficients(q): unpack the flat list into the struct.
    let names: Vec<String> = (0..len).map(|k| format!("k{k}")).collect();
    let mut idx = 0;
    let mut upper = vec![vec![String::new(); n]; n];
    for i in 0..n {
        for j in i..n {
            upper[i][j] = names[idx].clone();
            idx += 1;
        }
    }
    let inertia: Vec<String> = (0..n)
        .map(|i| {
            let row: Vec<String> = (0..n)
                .map(|j| if j >= i { upper[i][j].clone() } else { upper[j][i].clone() })
                .collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    let gravity: Vec<String> = (0..n).map(|i| names[idx + i].clone()).collect();
    idx += n;
    let velocity: Vec<String> = (0..n)
        .map(|i| {
            format!(
                "[{}]",
                (0..np).map(|p| names[idx + i * np + p].clone()).collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    let _ = writeln!(
        s,
        "/// The q-dependent coefficients at `q`: refresh at a lower rate than [`torque_from`] runs.\n\
         #[must_use]\n#[rustfmt::skip]\n{} fn coefficients(q: &[f64; DOF]) -> Coefficients {{\n\
         let [{}] = coefficients_flat(q);\n\
         Coefficients {{ inertia: [{}], gravity: [{}], velocity: [{}] }}\n}}",
        style.vis(),
        names.join(", "),
        inertia.join(", "),
        gravity.join(", "),
        velocity.join(", ")
    );
    // torque_from(c, qd, qdd): the cheap per-cycle part.
    let mut body = String::new();
    let used: Vec<bool> = (0..np).map(|p| (0..n).any(|i| nonzero[i][p])).collect();
    let qd_used = |j: usize| pairs.iter().zip(&used).any(|(&(a, b), &u)| u && (a == j || b == j));
    let qd: Vec<String> =
        (0..n).map(|j| if qd_used(j) { format!("qd{}", j + 1) } else { "_".into() }).collect();
    let qdd: Vec<String> = (1..=n).map(|j| format!("qdd{j}")).collect();
    let _ = writeln!(body, "let [{}] = *qd;", qd.join(", "));
    let _ = writeln!(body, "let [{}] = *qdd;", qdd.join(", "));
    for (p, &(j, k)) in pairs.iter().enumerate() {
        if used[p] {
            let _ = writeln!(body, "let v{p} = qd{} * qd{};", j + 1, k + 1);
        }
    }
    let _ = writeln!(
        body,
        "let Coefficients {{ inertia: [{}], gravity: [{}], velocity: [{}] }} = *c;",
        (0..n)
            .map(|i| format!(
                "[{}]",
                (0..n).map(|j| format!("m{}_{}", i + 1, j + 1)).collect::<Vec<_>>().join(", ")
            ))
            .collect::<Vec<_>>()
            .join(", "),
        (0..n).map(|i| format!("g{}", i + 1)).collect::<Vec<_>>().join(", "),
        (0..n)
            .map(|i| format!(
                "[{}]",
                (0..np)
                    .map(|p| if nonzero[i][p] { format!("c{}_{p}", i + 1) } else { "_".into() })
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let rows: Vec<String> = (0..n)
        .map(|i| {
            let mut t: Vec<String> =
                (0..n).map(|j| format!("m{}_{} * qdd{}", i + 1, j + 1, j + 1)).collect();
            t.extend((0..np).filter(|&p| nonzero[i][p]).map(|p| format!("c{}_{p} * v{p}", i + 1)));
            t.push(format!("g{}", i + 1));
            t.join(" + ")
        })
        .collect();
    let _ = writeln!(body, "[{}]", rows.join(", "));
    let mults = n * n
        + (0..n).map(|i| nonzero[i].iter().filter(|x| **x).count()).sum::<usize>()
        + used.iter().filter(|x| **x).count();
    let _ = writeln!(
        s,
        "/// The torque from precomputed [`Coefficients`]: equals [`torque`] at the `q` they were\n\
         /// computed for (to rounding). Cost: {mults} multiplications.\n\
         #[must_use]\n#[rustfmt::skip]\n{} fn torque_from(c: &Coefficients, qd: &[f64; DOF], qdd: &[f64; DOF]) -> [f64; DOF] {{\n{body}}}",
        style.vis()
    );
    Some(s)
}
