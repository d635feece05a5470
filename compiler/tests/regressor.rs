//! The regressor and the base parameters, against the numeric engine (an independent
//! recursion on bodies rebuilt from standard parameters) on every robot in `robots/`.

mod common;

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::regressor::{Grouping, Kind, Regressor};
use symdyn_compiler::{Inertial, JointKind, Motor, NumericEngine, Robot, SymbolicEngine};

/// The robot whose bodies and motors have the given standard parameters (link params about
/// the frame origin back to COM form; `Ia = G² Jm` back to `Jm`). Written from the
/// definitions, not from the compiler's conversion.
fn with_standard(robot: &Robot, reg: &Regressor, values: &[f64]) -> Robot {
    let mut r = robot.clone();
    let mut link = vec![[0.0; 10]; r.joints.len()];
    let mut ia = vec![None; r.dof()];
    let mut base = [0.0; 10];
    for (p, &v) in reg.standard.iter().zip(values) {
        match p.kind {
            Kind::Base { which } => base[which] = v,
            Kind::Inertial { link: l, which } => link[l][which] = v,
            Kind::Armature { joint } => ia[joint] = Some(v),
            Kind::Friction { .. } => {}
        }
    }
    let body = |p: &[f64; 10]| {
        let m = p[9];
        let c = if m != 0.0 { Vector3::new(p[6], p[7], p[8]) / m } else { Vector3::zeros() };
        let io = Matrix3::new(p[0], p[1], p[2], p[1], p[3], p[4], p[2], p[4], p[5]);
        let inertia = io - (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * m;
        Inertial { mass: m, com: c, inertia }
    };
    for (j, p) in r.joints.iter_mut().zip(&link) {
        j.body = body(p);
    }
    if r.floating.is_some() {
        r.floating = Some(body(&base));
    }
    let mut k = 0;
    for j in r.joints.iter_mut() {
        if j.mimic.is_some() {
            continue;
        }
        match (j.motor.as_mut(), ia[k]) {
            (Some(m), Some(v)) if m.gear != 0.0 => m.jm = v / (m.gear * m.gear),
            // No motor: a unit gear carries the armature (the regressor's e_k qdd_k).
            (None, Some(v)) if v != 0.0 => {
                j.motor = Some(Motor {
                    jm: v,
                    gear: 1.0,
                    km: None,
                    rm: None,
                    lm: None,
                    ki: None,
                    imax: None,
                    vmax: None,
                    encoder: None,
                })
            }
            _ => {}
        }
        k += 1;
    }
    r
}
/// Motor friction seen by the links, `Gᵀ τ_f(G qd)`, from the model's motor-side values
/// (a floating base's six coordinates feel none).
fn friction_torque(robot: &Robot, qd: &[f64]) -> DVector<f64> {
    let first = robot.velocity_offset();
    let joints = joint_friction(robot, &qd[first..]);
    let mut out = DVector::zeros(qd.len());
    out.rows_mut(first, joints.len()).copy_from(&joints);
    out
}

/// [`friction_torque`] of the joints' rates.
fn joint_friction(robot: &Robot, qd: &[f64]) -> DVector<f64> {
    let g = robot.gear_matrix();
    let w = &g * DVector::from_column_slice(qd);
    let joints = robot.independent();
    let tm = DVector::from_iterator(
        joints.len(),
        joints.iter().enumerate().map(|(k, j)| {
            let Some(f) = j.friction else { return 0.0 };
            let w = if g[(k, k)] != 0.0 { w[k] } else { qd[k] };
            if w > 0.0 {
                f.viscous.pos * w + f.coulomb.pos
            } else if w < 0.0 {
                f.viscous.neg * w + f.coulomb.neg
            } else {
                0.0
            }
        }),
    );
    let gt = if g.iter().all(|x| *x == 0.0) {
        DMatrix::identity(qd.len(), qd.len())
    } else {
        g.transpose()
    };
    // A joint without a motor has its friction at the joint (gear 1).
    let mut gt = gt;
    for k in 0..qd.len() {
        if g[(k, k)] == 0.0 {
            gt[(k, k)] = 1.0;
        }
    }
    gt * tm
}

/// Every robot of `robots/`, the trees made of them, and the floating bases.
fn robots() -> Vec<(String, Robot)> {
    let mut all = common::robots();
    all.extend(common::floating());
    all
}

#[test]
fn the_base_regressor_times_the_parameters_is_the_torque_on_every_robot() {
    for (name, robot) in robots() {
        let reg = Regressor::new(&robot, false).unwrap();
        let engine = NumericEngine::new(&robot);
        let symbolic = SymbolicEngine::new(&robot).unwrap();
        let p = DVector::from_vec(reg.values());
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let states = 10_000;
        let mut worst = 0.0f64;
        for _ in 0..states {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let tau = engine.torque(&q, &qd, &qdd).unwrap();
            let scale = tau.amax().max(1.0);
            let y = reg.matrix(&q, &qd, &qdd);
            let with = reg.torque_with(p.as_slice(), &q, &qd, &qdd);
            let sym = symbolic.evaluate(&q, &qd, &qdd).unwrap().torque;
            worst = worst
                .max((&y * &p - &tau).amax() / scale)
                .max((&with - &tau).amax() / scale)
                .max((&with - &sym).amax() / scale);
        }
        assert!(worst < 1e-12, "{name}: Y·π vs numeric torque: {worst:e}");
    }
}

#[test]
fn friction_columns_give_the_models_motor_friction() {
    let floating = common::floating().into_iter().find(|(n, _)| n.starts_with("puma560"));
    let robots = [("puma560.yaml".to_string(), common::robot("puma560.yaml"))]
        .into_iter()
        .chain([("stanford.yaml".to_string(), common::robot("stanford.yaml"))])
        .chain(floating);
    for (file, robot) in robots {
        let reg = Regressor::new(&robot, true).unwrap();
        let engine = NumericEngine::new(&robot);
        let p = DVector::from_vec(reg.values());
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let want = engine.torque(&q, &qd, &qdd).unwrap() + friction_torque(&robot, &qd);
            let got = reg.matrix(&q, &qd, &qdd) * &p;
            let with = reg.torque_with(p.as_slice(), &q, &qd, &qdd);
            let scale = want.amax().max(1.0);
            assert!((&got - &want).amax() < 1e-12 * scale, "{file}: {got} vs {want}");
            assert!((&with - &want).amax() < 1e-12 * scale, "{file}: {with} vs {want}");
        }
    }
}

#[test]
fn standard_columns_are_the_torques_sensitivity_to_each_parameter() {
    // τ is linear in the standard parameters, so a difference of the numeric engine's
    // torques on rebuilt robots is a column exactly (to rounding).
    for (name, robot) in robots() {
        let reg = Regressor::new(&robot, false).unwrap();
        let values: Vec<f64> = reg.standard.iter().map(|p| p.value).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let (q, qd, qdd) = common::random_state(&robot, &mut rng);
        let y = reg.standard_matrix(&q, &qd, &qdd);
        let base = NumericEngine::new(&robot).torque(&q, &qd, &qdd).unwrap();
        for s in 0..reg.standard.len() {
            let mut v = values.clone();
            v[s] += 1.0;
            // A unit of mass with zero first moment keeps the COM at the origin.
            let moved = with_standard(&robot, &reg, &v);
            let t = NumericEngine::new(&moved).torque(&q, &qd, &qdd).unwrap();
            let column = t - &base;
            let err = (&column - y.column(s)).amax();
            assert!(
                err < 1e-9 * column.amax().max(1.0),
                "{name}: column {} differs by {err:e}: {column} vs {}",
                reg.standard[s].name,
                y.column(s)
            );
        }
    }
}

/// The numeric rank of a matrix by SVD.
fn rank(a: &DMatrix<f64>) -> usize {
    let sv = a.singular_values();
    let top = sv.max();
    sv.iter().filter(|s| **s > 1e-9 * top).count()
}

#[test]
fn the_base_parameters_are_as_many_as_the_sampled_regressors_rank_and_independent() {
    for (name, robot) in robots() {
        let reg = Regressor::new(&robot, true).unwrap();
        // A mimic joint's own angle, and a floating base's rotation (divided by the
        // quaternion's norm), are outside the sum-of-products form: sampled states.
        let own_angle = robot.angles().len() > robot.dof();
        let sampled = own_angle || robot.floating.is_some();
        let want = if sampled { Grouping::Sampled } else { Grouping::Symbolic };
        assert_eq!(reg.grouping, want, "{name}");
        independent_and_complete(&name, &robot, &reg);
    }
}

/// A random five-joint URDF (`checks/external/pinocchio_urdf.py`'s `make_urdf(5, 3)`) on
/// which nalgebra's SVD once failed to recompose its matrix (dimforge/nalgebra#1172), so an
/// exactly dependent column (`M2`, on joint 1's row only) was kept: 36 base parameters
/// against the rank's 35. Pinocchio's regressor with the drives' ten columns has rank 45.
#[test]
fn a_random_urdf_groups_to_its_rank() {
    let path = common::workspace().join("compiler/tests/models/random5.urdf");
    let robot = common::load_file(&path);
    let reg = Regressor::new(&robot, false).unwrap();
    assert_eq!(reg.grouping, Grouping::Symbolic);
    assert_eq!(reg.base.len(), 35);
    independent_and_complete("random5.urdf", &robot, &reg);
}

/// Too large to expand within its budget, a ten-joint chain's grouping is found on sampled
/// states: as many base parameters as the rank, and `torque_with` at their values is the
/// numeric engine's torque.
#[test]
fn a_chain_too_large_to_expand_groups_on_samples() {
    let robot = common::chain(10);
    let reg = Regressor::new(&robot, false).unwrap();
    assert_eq!(reg.grouping, Grouping::Sampled);
    assert!(reg.base.len() < reg.standard.len() - 20, "{} base", reg.base.len());
    independent_and_complete("chain10", &robot, &reg);
    let engine = NumericEngine::new(&robot);
    let p = reg.values();
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    for _ in 0..500 {
        let (q, qd, qdd) = common::random_state(&robot, &mut rng);
        let tau = engine.torque(&q, &qd, &qdd).unwrap();
        let with = reg.torque_with(&p, &q, &qd, &qdd);
        let err = (&with - &tau).amax() / tau.amax().max(1.0);
        assert!(err < 1e-10, "torque_with vs numeric torque: {err:e}");
    }
}

/// The standard regressor sampled at fresh states has the rank of the base parameters, and
/// the base regressor full column rank.
fn independent_and_complete(name: &str, robot: &Robot, reg: &Regressor) {
    let n = robot.nv();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let states = 3 * reg.standard.len() / n + 20;
    let mut ys = DMatrix::zeros(states * n, reg.standard.len());
    let mut yb = DMatrix::zeros(states * n, reg.base.len());
    for s in 0..states {
        let (q, qd, qdd) = common::random_state(robot, &mut rng);
        ys.view_mut((s * n, 0), (n, reg.standard.len()))
            .copy_from(&reg.standard_matrix(&q, &qd, &qdd));
        yb.view_mut((s * n, 0), (n, reg.base.len())).copy_from(&reg.matrix(&q, &qd, &qdd));
    }
    // Columns scaled to unit norm so that units do not decide the rank; a column 1e-12
    // below the largest is rounding (cos(π/2) in a URDF rpy) and dropped.
    let unit = |m: &DMatrix<f64>| {
        let mut m = m.clone();
        let largest = m.column_iter().map(|c| c.norm()).fold(0.0, f64::max);
        for mut c in m.column_iter_mut() {
            let norm = c.norm();
            if norm > 1e-12 * largest {
                c /= norm;
            } else {
                c.fill(0.0);
            }
        }
        m
    };
    assert_eq!(rank(&unit(&ys)), reg.base.len(), "{name}: rank of the sampled standard regressor");
    assert_eq!(rank(&unit(&yb)), reg.base.len(), "{name}: the base regressor has full column rank");
}

#[test]
fn changes_that_keep_the_base_parameters_keep_the_torque() {
    for (name, robot) in robots() {
        let reg = Regressor::new(&robot, false).unwrap();
        let values: Vec<f64> = reg.standard.iter().map(|p| p.value).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        // A random change of every folded-in parameter, compensated on the kept ones.
        let mut delta = vec![0.0; values.len()];
        for b in &reg.base {
            for &(k, _) in &b.terms[1..] {
                delta[k] = 0.1 * rng.random_range(-1.0..1.0) * values[k].abs().max(0.1);
            }
        }
        for &k in &reg.unidentifiable {
            delta[k] = rng.random_range(-1.0..1.0);
        }
        for b in &reg.base {
            let kept = b.terms[0].0;
            delta[kept] = -b.terms[1..].iter().map(|&(k, c)| c * delta[k]).sum::<f64>();
        }
        let moved: Vec<f64> = values.iter().zip(&delta).map(|(v, d)| v + d).collect();
        let before = reg.base_values(&values);
        let after = reg.base_values(&moved);
        for (a, b) in before.iter().zip(&after) {
            assert!((a - b).abs() < 1e-12 * a.abs().max(1.0), "{name}: base values moved");
        }
        assert!(
            delta.iter().any(|d| *d != 0.0) || reg.base.iter().all(|b| b.terms.len() == 1),
            "{name}"
        );
        let (e0, r1) = (NumericEngine::new(&robot), with_standard(&robot, &reg, &moved));
        let e1 = NumericEngine::new(&r1);
        for _ in 0..200 {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let (t0, t1) = (e0.torque(&q, &qd, &qdd).unwrap(), e1.torque(&q, &qd, &qdd).unwrap());
            assert!(
                (&t0 - &t1).amax() < 1e-10 * t0.amax().max(1.0),
                "{name}: torque changed along the null space: {t0} vs {t1}"
            );
        }
        // And a change of a kept parameter alone does change it (the test can fail).
        let mut bumped = values.clone();
        bumped[reg.base[0].terms[0].0] += 0.5;
        let r2 = with_standard(&robot, &reg, &bumped);
        let e2 = NumericEngine::new(&r2);
        let (q, qd, qdd) = common::random_state(&robot, &mut rng);
        let (t0, t2) = (e0.torque(&q, &qd, &qdd).unwrap(), e2.torque(&q, &qd, &qdd).unwrap());
        assert!((&t0 - &t2).amax() > 1e-6, "{name}: {} has no effect", reg.base[0].name);
    }
}

#[test]
fn the_puma_groups_as_khalil_and_gautier_count() {
    // PUMA 560 (standard DH, armature): 36 base inertial parameters plus the armature of
    // joints 3–6 (Ia1 folds into ZZR1 since axis 1 is vertical and first; Ia2 into ZZR2,
    // since axis 2 is perpendicular to it and link 2's z-rate is qd2 alone).
    let robot = common::robot("puma560.yaml");
    let reg = Regressor::new(&robot, false).unwrap();
    assert_eq!(reg.standard.len(), 66);
    assert_eq!(reg.base.len(), 40);
    let find = |n: &str| reg.base.iter().find(|b| b.name == n).unwrap_or_else(|| panic!("{n}"));
    let zzr1 = reg.expression(find("ZZR1"));
    assert!(zzr1.starts_with("ZZ1 + Ia1 + YY2 + YY3"), "{zzr1}");
    // a2² M3 in XXR2: a2 = 0.4318 m.
    assert!(
        reg.expression(find("XXR2")).contains("0.18645124 M3"),
        "{}",
        reg.expression(find("XXR2"))
    );
    assert_eq!(reg.expression(find("MXR2")), "MX2 + 0.4318 M3 + 0.4318 M4 + 0.4318 M5 + 0.4318 M6");
    for n in ["XX1", "XY1", "MX1", "M1", "M2", "YY2", "MZ2"] {
        assert!(
            reg.unidentifiable.iter().any(|&k| reg.standard[k].name == n)
                || !reg.base.iter().any(|b| b.name == n),
            "{n}"
        );
    }
}

/// On a floating base nothing is fixed, so the base's ten parameters are all identifiable
/// and each revolute joint regroups exactly three of its body's ten (its `YY`, `MZ`, `M`
/// into the parent's), whatever the geometry: `10 + 7 n` inertial base parameters for `n`
/// revolute joints (Ayusawa, Venture and Nakamura, IJRR 2014; a mimic follower's body
/// counts), plus each motor's armature, which moves its joint only.
#[test]
fn a_floating_base_has_ten_plus_seven_per_revolute_joint() {
    for (name, robot) in common::floating() {
        let reg = Regressor::new(&robot, false).unwrap();
        assert_eq!(reg.grouping, Grouping::Sampled, "{name}");
        // Every body on a revolute joint (a mimic follower's too), one armature per motor.
        let revolute = robot.joints.iter().filter(|j| j.kind == JointKind::Revolute).count();
        assert_eq!(revolute, robot.joints.len(), "{name}: every joint revolute");
        assert_eq!(reg.base.len(), 10 + 7 * revolute + robot.dof(), "{name}");
        // The base's own ten are kept, as themselves (the most proximal parameters).
        for (b, which) in reg.base.iter().take(10).zip(symdyn_compiler::regressor::INERTIAL) {
            // Itself, or with others folded in (`XXR0`).
            let ok = b.name == format!("{which}0") || b.name == format!("{which}R0");
            assert!(ok, "{name}: {}", b.name);
        }
    }
}

/// Identification takes a fixed base: a floating base's regressor is refused there with a
/// reason (its states have `nq` coordinates, the estimator's samples one per torque), not
/// read past the end of a configuration.
#[test]
fn identification_refuses_a_floating_base() {
    use symdyn_compiler::identify::{Samples, State, identify};
    let (_, robot) = common::floating().swap_remove(0);
    let reg = Regressor::new(&robot, false).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let (states, tau): (Vec<State>, Vec<Vec<f64>>) = (0..40)
        .map(|_| {
            let (q, qd, qdd) = common::random_state(&robot, &mut rng);
            let tau = NumericEngine::new(&robot).torque(&q, &qd, &qdd).unwrap().as_slice().to_vec();
            (State { q, qd, qdd }, tau)
        })
        .unzip();
    let samples =
        Samples { states, tau, derived_qd: false, derived_qdd: false, trimmed: 0, cutoff: None };
    let e = identify(&reg, &samples).unwrap_err();
    assert!(e.to_string().contains("fixed base"), "{e}");
}
