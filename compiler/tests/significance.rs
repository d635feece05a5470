//! Significance ranking, culling and the Monte-Carlo report against hand computations and
//! a direct recomputation with the numeric engine.

mod common;

use common::robot;
use symdyn_compiler::{
    NumericEngine, Peaks, Robot, SymbolicDynamics, Var, culled, expand, kept, monte_carlo, rank,
    states,
};

fn expansion(r: &Robot) -> Vec<symdyn_compiler::Poly> {
    let d = SymbolicDynamics::new(r).unwrap();
    expand(&d.arena, &d.torque, r.dof()).unwrap()
}

#[test]
fn the_two_link_ranking_matches_a_hand_computation() {
    // planar2.yaml: l = 1, m2 = 1, peaks qd = 3 rad/s and qdd = 20 rad/s² on both joints, so
    // the nominal rate is 2.4 and the nominal acceleration 4. Joint 2's torque (Fu, Gonzalez &
    // Lee): (1/3 + C2/2) qdd1 + qdd2/3 + S2 qd1²/2 + (g/2)(C1 C2 − S1 S2).
    let r = robot("planar2.yaml");
    let peaks = Peaks::from_limits(&r).unwrap();
    let ranked = rank(&r, &expansion(&r)[1], &peaks);
    let g = 9.81;
    let want = [
        ("C1*C2", g / 2.0),
        ("S1*S2", g / 2.0),
        ("S2*qd1^2", 0.5 * 2.4 * 2.4),
        ("C2*qdd1", 0.5 * 4.0),
        ("qdd1", 4.0 / 3.0),
        ("qdd2", 4.0 / 3.0),
    ];
    assert_eq!(ranked.len(), want.len());
    for (k, (t, (term, size))) in ranked.iter().zip(want).enumerate() {
        // The first two and the last two tie: either order of a tie is a right ranking.
        let partner = match k {
            0 => want[1].0,
            1 => want[0].0,
            4 => want[5].0,
            5 => want[4].0,
            _ => term,
        };
        let got = t.monomial.to_string();
        assert!(got == term || got == partner, "rank {k}: {got}, expected {term}");
        assert!((t.nominal - size).abs() < 1e-12, "{term}: {} vs {size}", t.nominal);
    }
    // At 30 % of the largest (4.905 → 1.47) the two inertia terms below go.
    assert_eq!(kept(&ranked, 0.3), 4);
    assert_eq!(kept(&ranked, 0.0), 6);
}

#[test]
fn threshold_zero_keeps_the_whole_torque() {
    for file in ["puma560.yaml", "stanford.yaml", "cylindrical3.yaml"] {
        let r = robot(file);
        let peaks = Peaks::from_limits(&r).unwrap();
        for p in expansion(&r) {
            let ranked = rank(&r, &p, &peaks);
            assert_eq!(culled(&ranked, 0.0), p, "{file}");
        }
    }
}

#[test]
fn missing_limits_are_named() {
    let r = robot("arm7.urdf");
    let err = Peaks::from_limits(&r).unwrap_err().to_string();
    assert!(err.contains("links[0].limits.qdd") && err.contains("--nominal-qd"), "{err}");
}

#[test]
fn the_monte_carlo_statistics_equal_a_direct_recomputation() {
    let r = robot("puma560.yaml");
    let peaks = Peaks::from_limits(&r).unwrap();
    let exp = expansion(&r);
    let ranked: Vec<_> = exp.iter().map(|p| rank(&r, p, &peaks)).collect();
    let thresholds = [0.05, 0.01, 0.0];
    let samples = 600;
    let mc = monte_carlo(&r, &ranked, &peaks, &thresholds, samples, 11, &|_| {});
    // The same states, the full torque from the numeric RNE (an independent formulation)
    // and the culled torque from its polynomial.
    let engine = NumericEngine::new(&r);
    let xs = states(&r, &peaks, samples, 11);
    assert_eq!(xs.len(), samples);
    for (k, &t) in thresholds.iter().enumerate() {
        let cull: Vec<_> = ranked.iter().map(|rk| culled(rk, t)).collect();
        for i in 0..r.dof() {
            let (mut sum, mut sum2, mut max, mut tau2) = (0.0, 0.0, 0.0f64, 0.0);
            for (q, qd, qdd) in &xs {
                let at = |v: Var| match v {
                    Var::Sin(j) => q[j as usize].sin(),
                    Var::Cos(j) => q[j as usize].cos(),
                    Var::Q(j) => q[j as usize],
                    Var::Qd(j) => qd[j as usize],
                    Var::Qdd(j) => qdd[j as usize],
                    Var::Tau(_) | Var::Param(_) => f64::NAN,
                };
                let full = engine.torque(q, qd, qdd).unwrap()[i];
                let err = full - cull[i].eval(&at);
                sum += err;
                sum2 += err * err;
                max = max.max(err.abs());
                tau2 += full * full;
            }
            let m = samples as f64;
            let s = &mc.joints[i][k];
            let mean = sum / m;
            let std = (sum2 / m - mean * mean).max(0.0).sqrt();
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
            assert!(
                close(s.err_mean, mean),
                "joint {} t {t}: mean {} vs {mean}",
                i + 1,
                s.err_mean
            );
            assert!(
                close(s.err_std, std) || (t == 0.0 && s.err_std < 1e-9),
                "joint {} t {t}: std {} vs {std}",
                i + 1,
                s.err_std
            );
            assert!(close(s.err_max, max), "joint {} t {t}: max {} vs {max}", i + 1, s.err_max);
            assert!(close(s.tau_rms, (tau2 / m).sqrt()), "joint {} rms", i + 1);
            assert_eq!(s.kept, kept(&ranked[i], t));
        }
    }
}

#[test]
fn the_book_findings_reappear_for_the_puma() {
    // §2.6.3: at 5 % only a few percent of the terms remain; the 5 % error is small except
    // for joint 2; 1 % on joint 2 cuts its error several-fold.
    let r = robot("puma560.yaml");
    let peaks = Peaks::from_limits(&r).unwrap();
    let ranked: Vec<_> = expansion(&r).iter().map(|p| rank(&r, p, &peaks)).collect();
    let mc = monte_carlo(&r, &ranked, &peaks, &[0.05, 0.01], 2000, 3, &|_| {});
    let total: usize = ranked.iter().map(Vec::len).sum();
    let kept5: usize = mc.joints.iter().map(|j| j[0].kept).sum();
    assert!((kept5 as f64) < 0.08 * total as f64, "{kept5} of {total} kept at 5 %");
    let worst = (0..6)
        .max_by(|&a, &b| mc.joints[a][0].err_std.total_cmp(&mc.joints[b][0].err_std))
        .unwrap();
    assert_eq!(worst, 1, "joint 2 has the largest 5 % error");
    assert!(
        mc.joints[1][0].err_std > 3.0 * mc.joints[1][1].err_std,
        "1 % cuts joint 2's error several-fold"
    );
}

#[test]
fn the_report_is_the_same_for_the_same_seed() {
    let r = robot("stanford.yaml");
    let peaks = Peaks::from_limits(&r).unwrap();
    let ranked: Vec<_> = expansion(&r).iter().map(|p| rank(&r, p, &peaks)).collect();
    let a = monte_carlo(&r, &ranked, &peaks, &[0.05], 1234, 5, &|_| {});
    let b = monte_carlo(&r, &ranked, &peaks, &[0.05], 1234, 5, &|_| {});
    assert_eq!(a, b);
    let c = monte_carlo(&r, &ranked, &peaks, &[0.05], 1234, 6, &|_| {});
    assert_ne!(a, c);
}

#[test]
fn thresholds_and_nominal_peaks_come_from_the_flags_else_the_model() {
    use symdyn_compiler::{report_thresholds, thresholds};
    let puma = robot("puma560.yaml");
    // The model's cull: 5 % except joint 2's 1 %; --cull replaces every joint's, and
    // --cull-joint one joint's after that.
    assert_eq!(thresholds(&puma, None, &[]).unwrap(), [0.05, 0.01, 0.05, 0.05, 0.05, 0.05]);
    assert_eq!(thresholds(&puma, Some(0.1), &[(6, 0.2)]).unwrap(), [0.1, 0.1, 0.1, 0.1, 0.1, 0.2]);
    let err = |r: Result<Vec<f64>, symdyn_compiler::InputError>| r.unwrap_err().message;
    assert!(err(thresholds(&puma, Some(1.5), &[])).starts_with("--cull:"));
    assert!(
        err(thresholds(&puma, None, &[(7, 0.1)]))
            .starts_with("--cull-joint: expected a joint from 1 to 6")
    );
    // The report lists 5 %, 1 %, the extra and the chosen ones, largest first, once each.
    assert_eq!(report_thresholds(&[0.2, 0.01], &[0.05, 0.02]).unwrap(), [0.2, 0.05, 0.02, 0.01]);
    assert!(err(report_thresholds(&[-0.1], &[])).starts_with("--thresholds:"));
    // Nominal values are 80 % and 20 % of the peaks; none given leaves the limits to apply.
    assert_eq!(Peaks::nominal(&puma, &[], &[]).unwrap(), None);
    let qd = [0.8, 1.6, 0.8, 0.8, 0.8, 0.8];
    let p = Peaks::nominal(&puma, &qd, &[0.2; 6]).unwrap().unwrap();
    assert_eq!((p.qd[1], p.qdd[0]), (2.0, 1.0));
    let nominal_err = |qd: &[f64], qdd: &[f64]| Peaks::nominal(&puma, qd, qdd).unwrap_err().message;
    assert!(nominal_err(&qd[..5], &[0.2; 6]).starts_with("--nominal-qd: expected 6 values"));
    assert!(nominal_err(&qd, &[-1.0; 6]).starts_with("--nominal-qdd: expected finite"));
    assert!(nominal_err(&qd, &[]).contains("both"));
}
