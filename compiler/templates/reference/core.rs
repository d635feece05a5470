/// Relative to the value's size, absolute near zero.
fn assert_close(what: &str, k: usize, got: &[f64], want: &[f64]) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= 1e-9 * w.abs().max(1.0),
            "{what}, state {k}, entry {i}: {g} vs {w}"
        );
    }
}

#[test]
fn torque_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("torque", k, &torque(&Q[k], &QD[k], &QDD[k]), &TORQUE[k]);
    }
}

#[test]
fn gravity_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("gravity", k, &gravity(&Q[k]), &GRAVITY[k]);
    }
}

#[test]
fn coriolis_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("coriolis", k, &coriolis(&Q[k], &QD[k]), &CORIOLIS[k]);
    }
}

/// The bias is the reference's Coriolis and gravity torques together.
#[test]
fn bias_matches_the_reference() {
    for k in 0..Q.len() {
        let want: [f64; DOF] = core::array::from_fn(|i| CORIOLIS[k][i] + GRAVITY[k][i]);
        assert_close("bias", k, &bias(&Q[k], &QD[k]), &want);
    }
}

#[test]
fn inertia_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("inertia", k, inertia(&Q[k]).as_flattened(), INERTIA[k].as_flattened());
    }
}

#[test]
fn jacobian0_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("jacobian0", k, jacobian0(&Q[k]).as_flattened(), JACOBIAN0[k].as_flattened());
    }
}

#[test]
fn fkine_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("fkine", k, fkine(&Q[k]).as_flattened(), FKINE[k].as_flattened());
    }
}

/// Every lane of `torque_lanes`, `gravity_lanes` is the scalar function of its state.
#[test]
fn lanes_are_the_scalar_functions_bit_for_bit() {
    // Structure of arrays: q[j][k] is joint j of state k.
    const K: usize = Q.len();
    let soa = |a: &[[f64; DOF]; K]| -> [[f64; K]; DOF] {
        core::array::from_fn(|j| core::array::from_fn(|k| a[k][j]))
    };
    let q: [[f64; K]; NQ] = core::array::from_fn(|j| core::array::from_fn(|k| Q[k][j]));
    let (qd, qdd) = (soa(&QD), soa(&QDD));
    let (t, g) = (torque_lanes(&q, &qd, &qdd), gravity_lanes(&q));
    for k in 0..K {
        let (tk, gk) = (torque(&Q[k], &QD[k], &QDD[k]), gravity(&Q[k]));
        for j in 0..DOF {
            assert_eq!(t[j][k].to_bits(), tk[j].to_bits(), "torque, state {k}, joint {j}");
            assert_eq!(g[j][k].to_bits(), gk[j].to_bits(), "gravity, state {k}, joint {j}");
        }
    }
}

/// The derivatives against the reference's central differences of its torque.
#[test]
fn torque_derivatives_match_differences_of_the_reference() {
    for k in 0..Q.len() {
        let (dq, dqd) = torque_derivatives(&Q[k], &QD[k], &QDD[k]);
        for i in 0..DOF {
            for j in 0..DOF {
                let (w, v) = (TORQUE_DQ[k][i][j], TORQUE_DQD[k][i][j]);
                let (a, b) = (dq[i][j], dqd[i][j]);
                assert!(
                    (a - w).abs() <= 1e-6 * w.abs().max(1.0),
                    "state {k}: dtau{i}/dq{j}: {a} vs {w}"
                );
                assert!(
                    (b - v).abs() <= 1e-6 * v.abs().max(1.0),
                    "state {k}: dtau{i}/dqd{j}: {b} vs {v}"
                );
            }
        }
    }
}

/// `integrate` and `difference` against the reference's own (nalgebra's exponential and
/// logarithm on a floating base), and `neutral`.
#[test]
fn the_configuration_space_matches_the_reference() {
    for k in 0..Q.len() {
        assert_close("integrate", k, &integrate(&Q[k], &QD[k], 0.1), &INTEGRATED[k]);
        let v: [f64; DOF] = core::array::from_fn(|i| 0.1 * QD[k][i]);
        assert_close("difference", k, &difference(&Q[k], &INTEGRATED[k]), &v);
    }
    assert_close("neutral", 0, &neutral(), &NEUTRAL);
}

/// The centre of mass and the energies against the reference's (the centre body by body,
/// `½ qdᵀ M qd` of its inertia); `com_jacobian` against central differences of `com` along
/// `integrate`, `com_velocity` as `J qd`, `TOTAL_MASS` the reference's.
#[test]
fn the_centre_of_mass_and_the_energies_match_the_reference() {
    assert_close("TOTAL_MASS", 0, &[TOTAL_MASS], &[MASS]);
    for k in 0..Q.len() {
        assert_close("com", k, &com(&Q[k]), &COM[k]);
        let t = kinetic_energy(&Q[k], &QD[k]);
        assert_close("kinetic_energy", k, &[t], &[KINETIC_ENERGY[k]]);
        assert_close("potential_energy", k, &[potential_energy(&Q[k])], &[POTENTIAL_ENERGY[k]]);
        let j = com_jacobian(&Q[k]);
        let v: [f64; 3] = core::array::from_fn(|r| (0..DOF).map(|c| j[r][c] * QD[k][c]).sum());
        assert_close("com_velocity", k, &com_velocity(&Q[k], &QD[k]), &v);
        for c in 0..DOF {
            let h = 1e-6;
            let at = |e: f64| {
                let step: [f64; DOF] = core::array::from_fn(|i| if i == c { e } else { 0.0 });
                com(&integrate(&Q[k], &step, 1.0))
            };
            let (a, b) = (at(h), at(-h));
            for r in 0..3 {
                let w = (a[r] - b[r]) / (2.0 * h);
                assert!((j[r][c] - w).abs() <= 1e-6 * w.abs().max(1.0), "state {k}: dcom{r}/dq{c}");
            }
        }
    }
}

/// The centroidal momentum map, its bias and the composite inertia at the centre of mass
/// against the reference's (each body's momentum about the centre, summed).
#[test]
fn the_centroidal_momentum_matches_the_reference() {
    for k in 0..Q.len() {
        let a = centroidal_map(&Q[k]);
        assert_close("centroidal_map", k, a.as_flattened(), CENTROIDAL_MAP[k].as_flattened());
        assert_close("centroidal_bias", k, &centroidal_bias(&Q[k], &QD[k]), &CENTROIDAL_BIAS[k]);
        let i = centroidal_inertia(&Q[k]);
        assert_close("centroidal_inertia", k, i.as_flattened(), CENTROIDAL_INERTIA[k].as_flattened());
    }
}
