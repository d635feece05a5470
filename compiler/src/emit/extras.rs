//! What the generated crate offers beyond the six functions: the culled torque (book §2.6.3)
//! and the split form of the book's controllers (§2.5, §8.2),
//! `tau = M(q) qdd + Σ c_jk(q) qd_j qd_k + G(q)` with the q-dependent coefficients computed
//! at a lower rate.

use std::fmt::Write;

use proc_macro2::TokenStream;
use quote::quote;

use super::function::{self, Dims, Extra, Inputs, Shape, Spec, pattern, unpack};
use super::item::{Arg, Entry, Function, Len, Ty, doc_attrs, ident};
use super::{Family, Item, Style};
use crate::derivatives::angle_seeds;
use crate::expr::{Arena, ExprId, Var};
use crate::model::JointKind;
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

/// `torque_culled`.
pub(crate) fn torque_culled(
    arena: &mut Arena,
    dynamics: &SymbolicDynamics,
    culled: &Culled,
    style: Style,
) -> Item {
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
    let f = Spec {
        name: "torque_culled".into(),
        doc,
        inputs: Inputs { qd: true, qdd: true, tau: false, params: None },
        roots,
        shape: Shape::Vector,
        extra: Extra::default(),
        family: Family::Sums,
        cost: None,
    };
    Item::Function(function::emit(arena, &f, Dims::of(dynamics), &dynamics.angles, style))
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

/// Per joint `i`, the coefficient of each velocity pair `(j, k)` from the Christoffel symbols
/// of `M` (`τ`'s velocity part is `Σ_jk Γ_ijk q̇_j q̇_k`, `Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j −
/// ∂M_jk/∂q_i)`, symmetric in `j`, `k`): `2 Γ_ijk` for `j < k`, `Γ_ijj` for `j = k`.
fn christoffel(
    arena: &mut Arena,
    dynamics: &SymbolicDynamics,
    kinds: &[JointKind],
    pairs: &[(usize, usize)],
) -> Vec<Vec<ExprId>> {
    let n = dynamics.dof();
    let m = |i: usize, j: usize| dynamics.inertia[i.min(j)][i.max(j)];
    let flat: Vec<ExprId> = (0..n).flat_map(|i| (0..n).map(move |j| m(i, j))).collect();
    // dm[k][i n + j] = ∂M_ij/∂q_k.
    let dm: Vec<Vec<ExprId>> = (0..n)
        .map(|k| {
            let seeds = angle_seeds(arena, &dynamics.angles, kinds[k], k);
            crate::expr::tangent(arena, &flat, &seeds)
        })
        .collect();
    let half = arena.constant(0.5);
    (0..n)
        .map(|i| {
            pairs
                .iter()
                .map(|&(j, k)| {
                    if j == k {
                        let h = arena.mul(half, dm[i][j * n + j]);
                        arena.sub(dm[j][i * n + j], h)
                    } else {
                        let a = arena.add(dm[k][i * n + j], dm[j][i * n + k]);
                        arena.sub(a, dm[i][j * n + k])
                    }
                })
                .collect()
        })
        .collect()
}

/// `PAIRS`, `Coefficients`, `coefficients_flat`, `coefficients` and `torque_from` (crate
/// style only); `None` when the torque does not split (it always does for a correct
/// expansion).
#[allow(clippy::needless_range_loop)] // triangle and matrix index arithmetic reads best as loops
pub(crate) fn split_form(
    arena: &mut Arena,
    dynamics: &SymbolicDynamics,
    kinds: &[JointKind],
    expansion: &[Poly],
) -> Option<Vec<Item>> {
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
    // The velocity pairs two ways: Horner on the expansion's terms, and the Christoffel
    // symbols of `M`'s DAG. The cheaper is printed: the symbols on the Puma, the Stanford
    // arm and arm7, whose expansions are long; Horner where they are short (the mimic
    // gripper, the workcell). A tie keeps Horner.
    let mut expanded = Vec::new();
    for torque in expansion {
        let parts = split(torque, n)?;
        let row: Vec<ExprId> = pairs
            .iter()
            .map(|&(j, k)| horner(arena, &velocity_coefficient(&parts.coriolis, j, k)))
            .collect();
        expanded.push(row);
    }
    let symbols = christoffel(arena, dynamics, kinds, &pairs);
    let cost = |arena: &Arena, velocity: &[Vec<ExprId>]| {
        let mut all = roots.clone();
        all.extend(velocity.iter().flatten());
        let c = crate::expr::count_ops(arena, &all);
        c.mul + c.add
    };
    let velocity = if cost(arena, &symbols) < cost(arena, &expanded) { symbols } else { expanded };
    let zero = arena.zero();
    let nonzero: Vec<Vec<bool>> =
        velocity.iter().map(|row| row.iter().map(|&c| c != zero).collect()).collect();
    roots.extend(velocity.iter().flatten());
    let len = roots.len();
    let flat = Spec {
        name: "coefficients_flat".into(),
        doc: "The coefficients, flat: M's upper triangle, G, then the velocity pairs per joint."
            .into(),
        inputs: Inputs { qd: false, qdd: false, tau: false, params: None },
        roots,
        shape: Shape::Flat(len),
        extra: Extra::default(),
        family: Family::Sums,
        cost: None,
    };
    let np = pairs.len();
    let mut items = Vec::new();
    let pairs_doc = "Number of velocity pairs `(j, k)`, `j <= k`: `DOF (DOF + 1) / 2`.";
    let count = proc_macro2::Literal::usize_unsuffixed(np);
    items.push(Item::Other {
        tokens: quote! {
            #[doc = " Number of velocity pairs `(j, k)`, `j <= k`: `DOF (DOF + 1) / 2`."]
            pub const PAIRS: usize = #count;
        },
        entry: Some(Entry {
            name: "PAIRS".into(),
            kind: "const",
            doc: pairs_doc.into(),
            family: Family::Sums,
            ty: Some("usize".into()),
        }),
    });
    let pair_list: Vec<String> =
        pairs.iter().map(|(j, k)| format!("({}, {})", j + 1, k + 1)).collect();
    let doc = format!(
        "The q-dependent factors of the torque (book §2.5): `tau_i = Σ_j inertia[i][j] qdd_j +\n\
         Σ_p velocity[i][p] qd_j qd_k + gravity[i]`, with the pairs `p = (j, k)` in the order\n\
         {} (1-based joints).",
        pair_list.join(", ")
    );
    let attrs = doc_attrs(&doc);
    items.push(Item::Other {
        tokens: quote! {
            #attrs
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct Coefficients {
                /// `M(q)`, armature included.
                pub inertia: [[f64; DOF]; DOF],
                /// `G(q)`.
                pub gravity: [f64; DOF],
                /// The Coriolis and centripetal coefficients of each velocity pair.
                pub velocity: [[f64; PAIRS]; DOF],
            }
        },
        entry: Some(Entry {
            name: "Coefficients".into(),
            kind: "struct",
            doc,
            family: Family::Sums,
            ty: None,
        }),
    });
    items.push(Item::Function(function::emit(
        arena,
        &flat,
        Dims::of(dynamics),
        &dynamics.angles,
        Style::Crate,
    )));
    // coefficients(q): unpack the flat list into the struct.
    let names: Vec<proc_macro2::Ident> = (0..len).map(|k| ident(&format!("k{k}"))).collect();
    let mut idx = 0;
    let mut upper = vec![vec![None; n]; n];
    for i in 0..n {
        for j in i..n {
            upper[i][j] = Some(names[idx].clone());
            idx += 1;
        }
    }
    let inertia = (0..n).map(|i| {
        let row = (0..n).map(|j| if j >= i { &upper[i][j] } else { &upper[j][i] });
        quote!([#(#row),*])
    });
    let gravity = &names[idx..idx + n];
    idx += n;
    let velocity = (0..n).map(|i| {
        let row = &names[idx + i * np..idx + (i + 1) * np];
        quote!([#(#row),*])
    });
    let dof = || Ty::Vector(Len::Dof);
    items.push(Item::Function(Function {
        name: "coefficients".into(),
        doc: "The q-dependent coefficients at `q`: refresh at a lower rate than [`torque_from`] runs."
            .into(),
        args: vec![Arg::new("q", dof())],
        ret: Ty::Named("Coefficients"),
        body: quote! {
            let [#(#names),*] = coefficients_flat(q);
            Coefficients { inertia: [#(#inertia),*], gravity: [#(#gravity),*], velocity: [#(#velocity),*] }
        },
        public: true,
        lanes: false,
        family: Family::Sums,
        cost: None,
    }));
    // torque_from(c, qd, qdd): the cheap per-cycle part.
    let used: Vec<bool> = (0..np).map(|p| (0..n).any(|i| nonzero[i][p])).collect();
    let qd_used = |j: usize| pairs.iter().zip(&used).any(|(&(a, b), &u)| u && (a == j || b == j));
    let mut body = unpack("qd", qd_used, "qd", n);
    body.extend(unpack("qdd", |_| true, "qdd", n));
    for (p, &(j, k)) in pairs.iter().enumerate() {
        if used[p] {
            let (v, a, b) = (
                ident(&format!("v{p}")),
                ident(&format!("qd{}", j + 1)),
                ident(&format!("qd{}", k + 1)),
            );
            body.extend(quote!(let #v = #a * #b;));
        }
    }
    let m = |i: usize, j: usize| ident(&format!("m{}_{}", i + 1, j + 1));
    let g = |i: usize| ident(&format!("g{}", i + 1));
    let c = |i: usize, p: usize| ident(&format!("c{}_{p}", i + 1));
    let m_rows = (0..n).map(|i| {
        let row = (0..n).map(|j| m(i, j));
        quote!([#(#row),*])
    });
    let g_all = (0..n).map(g);
    let c_rows = (0..n).map(|i| {
        let row = (0..np).map(|p| pattern(nonzero[i][p], &c(i, p).to_string()));
        quote!([#(#row),*])
    });
    body.extend(quote! {
        let Coefficients { inertia: [#(#m_rows),*], gravity: [#(#g_all),*], velocity: [#(#c_rows),*] } = *c;
    });
    let rows = (0..n).map(|i| {
        let mut t: Vec<TokenStream> = (0..n)
            .map(|j| {
                let (m, qdd) = (m(i, j), ident(&format!("qdd{}", j + 1)));
                quote!(#m * #qdd)
            })
            .collect();
        t.extend((0..np).filter(|&p| nonzero[i][p]).map(|p| {
            let (c, v) = (c(i, p), ident(&format!("v{p}")));
            quote!(#c * #v)
        }));
        let g = g(i);
        t.push(quote!(#g));
        quote!(#(#t)+*)
    });
    body.extend(quote!([#(#rows),*]));
    let mults = n * n
        + (0..n).map(|i| nonzero[i].iter().filter(|x| **x).count()).sum::<usize>()
        + used.iter().filter(|x| **x).count();
    items.push(Item::Function(Function {
        name: "torque_from".into(),
        doc: format!(
            "The torque from precomputed [`Coefficients`]: equals [`torque`] at the `q` they were\n\
             computed for (to rounding). Cost: {mults} multiplications."
        ),
        args: vec![
            Arg::new("c", Ty::Named("Coefficients")),
            Arg::new("qd", dof()),
            Arg::new("qdd", dof()),
        ],
        ret: dof(),
        body,
        public: true,
        lanes: false,
        family: Family::Sums,
        cost: None,
    }));
    Some(items)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Tape, TapeState};

    /// The two formulations of the velocity pairs' coefficients, independent of each other
    /// (the sum of products of the Newton–Euler torque against the Christoffel symbols of
    /// the composite-body `M`), agree at random states on revolute, prismatic, modified-DH,
    /// URDF and mimic-joint models.
    #[test]
    fn the_christoffel_symbols_are_the_expansions_velocity_coefficients() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
        for file in [
            "puma560.yaml",
            "stanford.yaml",
            "puma560_mdh.yaml",
            "cylindrical3.yaml",
            "planar2.yaml",
            "gripper_mimic.urdf",
            "arm7.urdf",
            "puma560.urdf",
            "workcell.urdf",
        ] {
            let selection = crate::ChainSelection {
                tips: if file == "arm7.urdf" { vec!["tool0".into()] } else { Vec::new() },
                allow_nonphysical: true,
                ..Default::default()
            };
            let robot = crate::frontend::load(&dir.join(file), &selection).expect("loads");
            let d = SymbolicDynamics::new(&robot).expect("fits");
            let mut ar = d.arena.clone();
            let n = d.dof();
            let expansion = crate::sop::expand(&d.arena, &d.torque, n).expect("expands");
            let kinds: Vec<JointKind> = robot.independent().iter().map(|j| j.kind).collect();
            let pairs = pairs(n);
            let symbols = christoffel(&mut ar, &d, &kinds, &pairs);
            let expanded: Vec<ExprId> = expansion
                .iter()
                .flat_map(|t| {
                    let parts = split(t, n).expect("splits");
                    pairs
                        .iter()
                        .map(|&(j, k)| velocity_coefficient(&parts.coriolis, j, k))
                        .collect::<Vec<_>>()
                })
                .map(|terms| horner(&mut ar, &terms))
                .collect();
            let (a, b) = (Tape::new(&ar, &symbols.concat()), Tape::new(&ar, &expanded));
            let mut worst = 0.0f64;
            for (q, qd, qdd) in crate::regressor::random_states(&robot, 200, 3) {
                let (sin, cos): (Vec<f64>, Vec<f64>) =
                    d.angles.iter().map(|angle| angle.at(&q).sin_cos()).unzip();
                let st = TapeState {
                    sin: &sin,
                    cos: &cos,
                    q: &q,
                    qd: &qd,
                    qdd: &qdd,
                    tau: &[],
                    params: &[],
                };
                let (mut x, mut y) = (vec![0.0; a.outputs()], vec![0.0; b.outputs()]);
                a.eval(&st, &mut Vec::new(), &mut x);
                b.eval(&st, &mut Vec::new(), &mut y);
                let scale = y.iter().fold(1e-3f64, |m, v| m.max(v.abs()));
                for (x, y) in x.iter().zip(&y) {
                    worst = worst.max((x - y).abs() / scale);
                }
            }
            let ops = |roots: &[ExprId]| {
                let c = crate::expr::count_ops(&ar, roots);
                c.mul + c.add
            };
            println!(
                "{file}: velocity pairs {} operations as Christoffel symbols, {} by Horner on the \
                 expansion; largest difference {worst:.1e}",
                ops(&symbols.concat()),
                ops(&expanded)
            );
            assert!(worst < 1e-10, "{file}: {worst:e}");
        }
    }
}
