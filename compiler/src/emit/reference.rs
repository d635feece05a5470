//! The generated crate's reference tests: `tests/reference.rs`, the tests themselves from
//! the templates in `compiler/templates/reference/` (real Rust, compiled, linted and run in
//! the workspace by `compiler/tests/reference_templates.rs` against the committed Puma
//! crate), and `tests/reference/data.rs`, the only generated part: the states and what
//! symdyn's numeric reference engine computes there.

use proc_macro2::TokenStream;
use quote::quote;

use super::Culled;
use super::item::{float, inner_doc_attrs};
use super::package::PackageOptions;
use crate::expr::Var;
use crate::model::Robot;
use crate::numeric::NumericEngine;
use crate::pipeline::Compiled;

/// The reference states.
pub(crate) const STATES: usize = 8;

/// The seed of the reference states (`regressor::random_states`).
const SEED: u64 = 0x5eed;

/// The templates, in the order they are written; the optional ones only for a crate with
/// the functions they test.
const CORE: &str = include_str!("../../templates/reference/core.rs");
const FORWARD: &str = include_str!("../../templates/reference/forward.rs");
const IDENTIFICATION: &str = include_str!("../../templates/reference/identification.rs");
const FLOATING: &str = include_str!("../../templates/reference/floating.rs");
const CULLED: &str = include_str!("../../templates/reference/culled.rs");
const SPLIT: &str = include_str!("../../templates/reference/split.rs");
const NALGEBRA: &str = include_str!("../../templates/reference/nalgebra.rs");

/// An argument of a reference check: a data constant at the state, or a number.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Given {
    Data(&'static str),
    Number(&'static str),
}

/// What one output of a reference check is compared with: a data constant, or two added.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Want {
    Data(&'static str),
    Sum(&'static str, &'static str),
}

/// One check of a crate's function against the reference data: `function(args…)`, each
/// output against its `want`, within `tol` relative to max(1, |want|).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Check {
    pub function: &'static str,
    pub args: &'static [Given],
    pub want: &'static [Want],
    pub tol: &'static str,
}

const Q: Given = Given::Data("Q");
const QD: Given = Given::Data("QD");
const QDD: Given = Given::Data("QDD");

/// The checks of the data the C program and the Python script render (the Rust templates
/// check these and more); a crate without the function skips its check.
pub(crate) const CHECKS: [Check; 16] = [
    Check { function: "torque", args: &[Q, QD, QDD], want: &[Want::Data("TORQUE")], tol: "1e-9" },
    Check { function: "gravity", args: &[Q], want: &[Want::Data("GRAVITY")], tol: "1e-9" },
    Check { function: "coriolis", args: &[Q, QD], want: &[Want::Data("CORIOLIS")], tol: "1e-9" },
    Check {
        function: "bias",
        args: &[Q, QD],
        want: &[Want::Sum("CORIOLIS", "GRAVITY")],
        tol: "1e-9",
    },
    Check { function: "inertia", args: &[Q], want: &[Want::Data("INERTIA")], tol: "1e-9" },
    Check { function: "jacobian0", args: &[Q], want: &[Want::Data("JACOBIAN0")], tol: "1e-9" },
    Check { function: "fkine", args: &[Q], want: &[Want::Data("FKINE")], tol: "1e-9" },
    Check { function: "com", args: &[Q], want: &[Want::Data("COM")], tol: "1e-9" },
    Check {
        function: "kinetic_energy",
        args: &[Q, QD],
        want: &[Want::Data("KINETIC_ENERGY")],
        tol: "1e-9",
    },
    Check {
        function: "potential_energy",
        args: &[Q],
        want: &[Want::Data("POTENTIAL_ENERGY")],
        tol: "1e-9",
    },
    Check {
        function: "centroidal_map",
        args: &[Q],
        want: &[Want::Data("CENTROIDAL_MAP")],
        tol: "1e-9",
    },
    Check {
        function: "centroidal_bias",
        args: &[Q, QD],
        want: &[Want::Data("CENTROIDAL_BIAS")],
        tol: "1e-9",
    },
    Check {
        function: "centroidal_inertia",
        args: &[Q],
        want: &[Want::Data("CENTROIDAL_INERTIA")],
        tol: "1e-9",
    },
    Check {
        function: "integrate",
        args: &[Q, QD, Given::Number("0.1")],
        want: &[Want::Data("INTEGRATED")],
        tol: "1e-9",
    },
    // The reference's derivatives are central differences.
    Check {
        function: "torque_derivatives",
        args: &[Q, QD, QDD],
        want: &[Want::Data("TORQUE_DQ"), Want::Data("TORQUE_DQD")],
        tol: "1e-6",
    },
    Check {
        function: "forward_dynamics",
        args: &[Q, QD, Given::Data("TORQUE")],
        want: &[Want::Data("QDD")],
        tol: "1e-9",
    },
];

/// A frame's motion functions in the order of `MOTION_<F>`'s entries, with their state
/// arguments (then the reference): what `data` writes and both renderers read.
pub(crate) const FRAME_MOTIONS: [(&str, &[Given]); 4] = [
    ("velocity", &[Q, QD]),
    ("acceleration", &[Q, QD, QDD]),
    ("classical_acceleration", &[Q, QD, QDD]),
    ("jdot_qd", &[Q, QD]),
];

/// Every data constant `CHECKS` reads, in order, each once.
pub(crate) fn checked_data() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for c in &CHECKS {
        let args = c.args.iter().filter_map(|g| match g {
            Given::Data(d) => Some(*d),
            Given::Number(_) => None,
        });
        let wants = c.want.iter().flat_map(|w| match w {
            Want::Data(d) => vec![*d],
            Want::Sum(a, b) => vec![*a, *b],
        });
        for d in args.chain(wants) {
            if !out.contains(&d) {
                out.push(d);
            }
        }
    }
    out
}

/// `tests/reference.rs` and `tests/reference/data.rs`, formatted. `na_tests`: the `nalgebra`
/// wrappers' tests (one per wrapper, from the crate's table).
pub(crate) fn files(
    compiled: &Compiled,
    opts: &PackageOptions,
    header: &str,
    culled: Option<&Culled>,
    split: bool,
    na_tests: TokenStream,
) -> Result<(String, String), String> {
    let doc = inner_doc_attrs(&format!(
        "{header}\n\nEach function against values computed by symdyn's numeric reference engine (a plain\nrecursive Newton–Euler in `f64`) at {STATES} states when this crate was generated (the\ndata in `reference/data.rs`; the tests are symdyn's templates).\n(Generated code is kept as emitted: `#[rustfmt::skip]` on every item.)"
    ));
    let robot = &compiled.robot;
    let krate = super::item::ident(&opts.name);
    let mut templates = vec![CORE];
    if compiled.has_inverse_inertia() {
        templates.push(FORWARD);
    }
    if compiled.regressor.is_some() {
        templates.push(IDENTIFICATION);
    }
    if compiled.floating_torque.is_some() {
        templates.push(FLOATING);
    }
    if culled.is_some() {
        templates.push(CULLED);
    }
    if split {
        templates.push(SPLIT);
    }
    let mut tests = TokenStream::new();
    for t in templates {
        tests.extend(template(t)?);
    }
    tests.extend(frame_tests(compiled));
    let helpers = template(NALGEBRA)?;
    let reference = quote! {
        #doc
        #![allow(clippy::needless_range_loop)]
        use #krate::*;
        #[path = "reference/data.rs"]
        mod data;
        use data::*;
        #tests
        /// The `nalgebra` wrappers against the array functions, entry by entry.
        #[cfg(feature = "nalgebra")]
        #[rustfmt::skip]
        mod nalgebra_wrappers {
            use super::*;
            #helpers
            #na_tests
        }
    };
    let frames: Vec<usize> = compiled.dynamics.frames.iter().map(|f| f.frame).collect();
    let data = data(
        robot,
        opts,
        header,
        culled,
        compiled.regressor.is_some(),
        &frames,
        compiled.has_inverse_inertia(),
    );
    let format = |t| Ok::<_, String>(super::format_file(&super::item::file(t)?));
    Ok((format(reference)?, format(data)?))
}

/// Per frame with functions, one test of its six against the reference's values in every
/// reference (written here, not in a template: its names are the frame's).
fn frame_tests(compiled: &Compiled) -> TokenStream {
    let ids = compiled.robot.frame_identifiers();
    let id = |s: String| super::item::ident(&s);
    compiled
        .dynamics
        .frames
        .iter()
        .map(|f| {
            let (name, up) = (&ids[f.frame], ids[f.frame].to_uppercase());
            let test = id(format!("frame_{name}_matches_the_reference"));
            let [pose, jacobian, velocity, acceleration, classical, jdot_qd] =
                ["pose", "jacobian", "velocity", "acceleration", "classical_acceleration", "jdot_qd"]
                    .map(|k| format!("{k}_{name}"));
            let [pose_s, jacobian_s, velocity_s, acceleration_s, classical_s, jdot_qd_s] =
                [&pose, &jacobian, &velocity, &acceleration, &classical, &jdot_qd]
                    .map(|s| s.clone());
            let [pose, jacobian, velocity, acceleration, classical, jdot_qd] =
                [pose, jacobian, velocity, acceleration, classical, jdot_qd].map(id);
            let [pose_data, jacobian_data, motion] =
                ["POSE", "JACOBIAN", "MOTION"].map(|k| id(format!("{k}_{up}")));
            let doc = format!(
                " `pose_{name}`, and in each reference the frame's Jacobian, velocity, accelerations,\n `J̇ qd` and task-space inertia, against the reference engine's (spatial motion vectors,\n `Λ` by Cholesky factorisations)."
            );
            let n = compiled.dof();
            let invertible = compiled.has_inverse_inertia();
            let tasks: Vec<TokenStream> = [("operational_inertia", "TASK", 6usize), ("linear_operational_inertia", "LINEAR_TASK", 3)]
                .into_iter()
                .filter(|&(_, _, k)| n >= k && invertible)
                .map(|(function, data, _)| {
                    let what = format!("{function}_{name}");
                    let (function, data) = (id(what.clone()), id(format!("{data}_{up}")));
                    quote! {
                        let want = &#data[k][r];
                        if !want[0].is_nan() {
                            let (lambda, bar) = #function(&Q[k], reference);
                            let got: Vec<f64> = lambda.as_flattened().iter().chain(bar.as_flattened()).copied().collect();
                            assert_close(#what, k, &got, want);
                        }
                    }
                })
                .collect();
            quote! {
                #[doc = #doc]
                #[test]
                #[rustfmt::skip]
                fn #test() {
                    let references =
                        [ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned];
                    for k in 0..Q.len() {
                        assert_close(#pose_s, k, #pose(&Q[k]).as_flattened(), #pose_data[k].as_flattened());
                        for (r, reference) in references.into_iter().enumerate() {
                            let j = #jacobian(&Q[k], reference);
                            assert_close(#jacobian_s, k, j.as_flattened(), #jacobian_data[k][r].as_flattened());
                            assert_close(#velocity_s, k, &#velocity(&Q[k], &QD[k], reference), &#motion[k][r][0]);
                            let a = #acceleration(&Q[k], &QD[k], &QDD[k], reference);
                            assert_close(#acceleration_s, k, &a, &#motion[k][r][1]);
                            let a = #classical(&Q[k], &QD[k], &QDD[k], reference);
                            assert_close(#classical_s, k, &a, &#motion[k][r][2]);
                            assert_close(#jdot_qd_s, k, &#jdot_qd(&Q[k], &QD[k], reference), &#motion[k][r][3]);
                            #(#tasks)*
                        }
                    }
                }
            }
        })
        .collect()
}

/// A template's items, each marked `#[rustfmt::skip]` (the generated crate keeps
/// prettyplease's layout).
fn template(text: &str) -> Result<TokenStream, String> {
    let file = syn::parse_file(text).map_err(|e| format!("a test template does not parse: {e}"))?;
    let skip: syn::Attribute = syn::parse_quote!(#[rustfmt::skip]);
    let mut out = TokenStream::new();
    for mut item in file.items {
        match &mut item {
            syn::Item::Fn(f) => f.attrs.push(skip.clone()),
            syn::Item::Const(c) => c.attrs.push(skip.clone()),
            syn::Item::Mod(m) => m.attrs.push(skip.clone()),
            _ => {}
        }
        out.extend(quote!(#item));
    }
    Ok(out)
}

/// `[a, b, …]` of floats.
fn array(v: &[f64]) -> TokenStream {
    let v = v.iter().map(|&x| float(x));
    quote!([#(#v),*])
}

/// `[[…], …]` of rows.
fn matrix(rows: impl Iterator<Item = Vec<f64>>) -> TokenStream {
    let rows = rows.map(|r| array(&r));
    quote!([#(#rows),*])
}

/// The data module: the states, the reference's values there, the friction the regressor
/// adds, the culled sum of products evaluated term by term.
fn data(
    robot: &Robot,
    opts: &PackageOptions,
    header: &str,
    culled: Option<&Culled>,
    identification: bool,
    frames: &[usize],
    invertible: bool,
) -> TokenStream {
    let n = robot.nv();
    let engine = NumericEngine::new(robot);
    let states = crate::regressor::random_states(robot, STATES, SEED);
    let evals: Vec<_> = states
        .iter()
        .map(|(q, qd, qdd)| {
            let e = engine.evaluate(q, qd, qdd).expect("generated states have the robot's length");
            let f =
                engine.family(q, qd, qdd, None).expect("generated states have the robot's length");
            (e, f)
        })
        .collect();
    let masses: Vec<_> = states
        .iter()
        .map(|(q, qd, _)| engine.mass(q, qd).expect("generated states have the robot's length"))
        .collect();
    let rows =
        |m: &nalgebra::DMatrix<f64>| matrix(m.row_iter().map(|r| r.iter().copied().collect()));
    let per_state = |name: &str, ty: TokenStream, value: &dyn Fn(usize) -> TokenStream| {
        let (id, values) = (super::item::ident(name), (0..STATES).map(value));
        let count = proc_macro2::Literal::usize_unsuffixed(STATES);
        quote! {
            #[rustfmt::skip]
            pub const #id: [#ty; #count] = [#(#values),*];
        }
    };
    let vector = quote!([f64; DOF]);
    let configuration = quote!([f64; NQ]);
    let square = quote!([[f64; DOF]; DOF]);
    let integrated: Vec<Vec<f64>> = states
        .iter()
        .map(|(q, qd, _)| {
            let v: Vec<f64> = qd.iter().map(|x| 0.1 * x).collect();
            robot.integrate(q, &v).expect("generated states have the robot's length")
        })
        .collect();
    let neutral = array(&robot.neutral());
    let mut items = vec![
        quote! {
            #[rustfmt::skip]
            pub const NEUTRAL: #configuration = #neutral;
        },
        per_state("Q", configuration.clone(), &|k| array(&states[k].0)),
        // `integrate(Q, QD, 0.1)` by the reference (nalgebra's exponential of SE(3)).
        per_state("INTEGRATED", configuration.clone(), &|k| array(&integrated[k])),
        per_state("QD", vector.clone(), &|k| array(&states[k].1)),
        per_state("QDD", vector.clone(), &|k| array(&states[k].2)),
        per_state("TORQUE", vector.clone(), &|k| array(evals[k].0.torque.as_slice())),
        per_state("GRAVITY", vector.clone(), &|k| array(evals[k].0.gravity.as_slice())),
        per_state("CORIOLIS", vector.clone(), &|k| array(evals[k].0.coriolis.as_slice())),
        per_state("INERTIA", square.clone(), &|k| rows(&evals[k].0.inertia)),
        per_state("JACOBIAN0", quote!([[f64; DOF]; 6]), &|k| rows(&evals[k].0.jacobian0)),
        per_state("FKINE", quote!([[f64; 4]; 4]), &|k| {
            matrix(evals[k].0.fkine.row_iter().map(|r| r.iter().copied().collect()))
        }),
        per_state("TORQUE_DQ", square.clone(), &|k| rows(&evals[k].1.torque_dq)),
        per_state("TORQUE_DQD", square, &|k| rows(&evals[k].1.torque_dqd)),
        per_state("COM", quote!([f64; 3]), &|k| array(masses[k].com.as_slice())),
        per_state("KINETIC_ENERGY", quote!(f64), &|k| float(masses[k].kinetic_energy)),
        per_state("POTENTIAL_ENERGY", quote!(f64), &|k| float(masses[k].potential_energy)),
        per_state("CENTROIDAL_MAP", quote!([[f64; DOF]; 6]), &|k| rows(&masses[k].centroidal.map)),
        per_state("CENTROIDAL_BIAS", quote!([f64; 6]), &|k| {
            array(masses[k].centroidal.bias.as_slice())
        }),
        per_state("CENTROIDAL_INERTIA", quote!([[f64; 6]; 6]), &|k| {
            matrix(masses[k].centroidal.inertia.row_iter().map(|r| r.iter().copied().collect()))
        }),
    ];
    let total = float(masses.first().map_or(0.0, |m| m.total_mass));
    items.push(quote! {
        pub const MASS: f64 = #total;
    });
    if identification {
        // Friction as the motors feel it (`Gᵀ τ_f(G qd)`), for the friction columns.
        items.push(per_state("FRICTION", vector.clone(), &|k| {
            array(&if opts.friction { motor_friction(robot, &states[k].1) } else { vec![0.0; n] })
        }));
    }
    if robot.floating.is_some() {
        let values: Vec<Vec<f64>> = states
            .iter()
            .map(|(q, qd, qdd)| match engine.floating_torque(q, qd, qdd) {
                Ok(Some(t)) => t.as_slice().to_vec(),
                _ => vec![f64::NAN; robot.nv()],
            })
            .collect();
        items.push(per_state("FLOATING_TORQUE", vector.clone(), &|k| array(&values[k])));
    }
    let ids = robot.frame_identifiers();
    for &f in frames {
        let up = ids[f].to_uppercase();
        let at: Vec<Vec<crate::numeric::FrameKinematics>> = states
            .iter()
            .map(|(q, qd, qdd)| {
                crate::model::Reference::ALL
                    .iter()
                    .map(|&r| engine.frame(f, r, q, qd, qdd, true).expect("generated states fit"))
                    .collect()
            })
            .collect();
        items.push(per_state(&format!("POSE_{up}"), quote!([[f64; 4]; 4]), &|k| {
            matrix(at[k][0].pose.row_iter().map(|r| r.iter().copied().collect()))
        }));
        items.push(per_state(&format!("JACOBIAN_{up}"), quote!([[[f64; DOF]; 6]; 3]), &|k| {
            let per = at[k].iter().map(|x| rows(&x.jacobian));
            quote!([#(#per),*])
        }));
        // Λ and J̄ of the 6-D and 3-D tasks where they are well conditioned, NaN (not
        // compared) elsewhere.
        let task = |x: &crate::numeric::FrameKinematics, six: bool| -> Vec<f64> {
            let Some(t) = &x.operational_inertia else { return Vec::new() };
            let (l, b) =
                if six { (&t.inertia, &t.inverse) } else { (&t.linear_inertia, &t.linear_inverse) };
            // (Finite first: nalgebra's SVD does not return on NaN.)
            let ok = l.iter().chain(b.iter()).all(|v| v.is_finite()) && {
                let s = crate::svd::svd(l).singular_values;
                s.max() < 1e8 * s.min()
            };
            let rows = |m: &nalgebra::DMatrix<f64>| -> Vec<f64> {
                m.row_iter().flat_map(|r| r.iter().copied().collect::<Vec<_>>()).collect()
            };
            let mut v = rows(l);
            v.extend(rows(b));
            if ok { v } else { vec![f64::NAN; v.len()] }
        };
        for (label, six, dim) in [("TASK", true, 6usize), ("LINEAR_TASK", false, 3)] {
            if n < dim || !invertible {
                continue;
            }
            let lit = proc_macro2::Literal::usize_unsuffixed((dim + n) * dim);
            items.push(per_state(&format!("{label}_{up}"), quote!([[f64; #lit]; 3]), &|k| {
                let per = at[k].iter().map(|x| array(&task(x, six)));
                quote!([#(#per),*])
            }));
        }
        items.push(per_state(&format!("MOTION_{up}"), quote!([[[f64; 6]; 4]; 3]), &|k| {
            let per = at[k].iter().map(|x| {
                // FRAME_MOTIONS' order.
                let v = [x.velocity, x.acceleration, x.classical_acceleration, x.jdot_qd];
                let v = v.iter().map(|v| array(v.as_slice()));
                quote!([#(#v),*])
            });
            quote!([#(#per),*])
        }));
    }
    if let Some(c) = culled {
        // The culled sum of products evaluated term by term here, independent of the
        // re-factored code it is compared with.
        let angles = robot.angles();
        let values: Vec<Vec<f64>> = states
            .iter()
            .map(|(q, qd, qdd)| {
                let at = |v: Var| match v {
                    Var::Sin(j) => angles[j as usize].at(q).sin(),
                    Var::Cos(j) => angles[j as usize].at(q).cos(),
                    Var::Q(j) => q[j as usize],
                    Var::Qd(j) => qd[j as usize],
                    Var::Qdd(j) => qdd[j as usize],
                    Var::Tau(_) | Var::Param(_) => f64::NAN,
                };
                c.polys.iter().map(|p| p.eval(&at)).collect()
            })
            .collect();
        items.push(per_state("CULLED", vector, &|k| array(&values[k])));
    }
    let doc = inner_doc_attrs(&format!(
        "{header}\n\nThe data of `tests/reference.rs`: {STATES} states within the model's limits, and at each\nwhat symdyn's numeric reference engine computes (the torque's derivatives by its central\ndifferences)."
    ));
    quote! {
        #doc
        #![allow(clippy::excessive_precision, clippy::unreadable_literal)]
        use super::{DOF, NQ};
        #(#items)*
    }
}

/// The link-side torque of the motors' friction at rates `qd`: motor velocities `w = G qd`,
/// each motor `B w + Tc` by direction (nothing at rest), back through `Gᵀ` (a joint without
/// a motor has its friction at the joint); a floating base's six feel none.
fn motor_friction(robot: &Robot, qd: &[f64]) -> Vec<f64> {
    let first = robot.velocity_offset();
    let qd = qd.get(first..).unwrap_or(&[]);
    let g = robot.gear_matrix();
    let n = qd.len();
    let ratio = |k: usize| if g[(k, k)] != 0.0 { 1.0 } else { 0.0 };
    let joints = robot.independent();
    let tm: Vec<f64> = (0..n)
        .map(|k| {
            let w: f64 =
                if ratio(k) == 1.0 { (0..n).map(|j| g[(k, j)] * qd[j]).sum() } else { qd[k] };
            match joints[k].friction {
                Some(f) if w > 0.0 => f.viscous.pos * w + f.coulomb.pos,
                Some(f) if w < 0.0 => f.viscous.neg * w + f.coulomb.neg,
                _ => 0.0,
            }
        })
        .collect();
    let joint_side = (0..n).map(|j| {
        (0..n)
            .map(|k| {
                let gk = if ratio(k) == 1.0 {
                    g[(k, j)]
                } else if k == j {
                    1.0
                } else {
                    0.0
                };
                gk * tm[k]
            })
            .sum::<f64>()
    });
    std::iter::repeat_n(0.0, first).chain(joint_side).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::Style;
    use crate::pipeline::{CompileOptions, Compiled, Dags};

    /// Every public function of a crate's table is called by a reference template: the
    /// pipeline's in `core.rs`, the sum-of-products forms in theirs.
    #[test]
    fn the_templates_test_every_function_of_the_table() {
        let robot = crate::frontend::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar2.yaml"),
            &crate::frontend::ChainSelection::default(),
        )
        .unwrap();
        let compiled = Compiled::new(
            &robot,
            &CompileOptions { dags: Dags::Grouped, friction: true, ..Default::default() },
        )
        .unwrap();
        for item in crate::emit::items(&compiled, Style::Crate) {
            // The frames' tests are written per frame (`frame_tests`).
            if let Some((name, "fn", _, family)) = item.entry()
                && family != crate::emit::Family::Frames
            {
                assert!(
                    calls(CORE, name) || calls(FORWARD, name) || calls(IDENTIFICATION, name),
                    "no template calls {name}"
                );
            }
        }
        assert!(calls(FLOATING, "floating_torque"));
        assert!(calls(CULLED, "torque_culled"));
        assert!(calls(SPLIT, "coefficients") && calls(SPLIT, "torque_from"));
        // A name inside another (`inertia` in `inverse_inertia`) is not a call of it.
        assert!(!calls("inverse_inertia(q)", "inertia") && calls("x = inertia(q)", "inertia"));
    }

    /// The checks the C program and the Python script render name functions of a crate's
    /// table and constants the data module writes (a renamed one would silently drop its
    /// check from both).
    #[test]
    fn the_rendered_checks_name_real_functions_and_data() {
        let robot = crate::frontend::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar2.yaml"),
            &crate::frontend::ChainSelection::default(),
        )
        .unwrap();
        let compiled = Compiled::new(&robot, &CompileOptions::default()).unwrap();
        let names: Vec<String> = crate::emit::items(&compiled, Style::Crate)
            .iter()
            .filter_map(|i| i.entry().map(|e| e.0.to_string()))
            .collect();
        for c in &CHECKS {
            assert!(names.iter().any(|n| n == c.function), "no function {}", c.function);
        }
        let opts = PackageOptions {
            source: "planar2.yaml".into(),
            name: "planar2".into(),
            command: String::new(),
            culling: None,
            friction: false,
            c: false,
            python: false,
        };
        let text = data(&robot, &opts, "", None, false, &[], true).to_string();
        for d in checked_data() {
            assert!(text.contains(&format!("pub const {d} :")), "no data constant {d}");
        }
    }

    /// Whether `source` calls `name(`, the name standing alone (not the end of a longer one).
    fn calls(source: &str, name: &str) -> bool {
        source
            .match_indices(&format!("{name}("))
            .any(|(at, _)| !source[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_'))
    }
}
