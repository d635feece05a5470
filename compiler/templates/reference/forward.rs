/// Forward dynamics inverts the torque; the inverse inertia inverts the inertia; the
/// Coriolis matrix times the rates is the Coriolis torque.
#[test]
fn forward_dynamics_inverse_inertia_and_the_coriolis_matrix_agree_with_the_reference() {
    for k in 0..Q.len() {
        assert_close("forward_dynamics", k, &forward_dynamics(&Q[k], &QD[k], &TORQUE[k]), &QDD[k]);
        let minv = inverse_inertia(&Q[k]);
        for i in 0..DOF {
            let row: [f64; DOF] =
                core::array::from_fn(|j| (0..DOF).map(|l| minv[i][l] * INERTIA[k][l][j]).sum());
            let unit: [f64; DOF] = core::array::from_fn(|j| if i == j { 1.0 } else { 0.0 });
            assert_close("inverse_inertia · inertia", k, &row, &unit);
        }
        let c = coriolis_matrix(&Q[k], &QD[k]);
        let cqd: [f64; DOF] = core::array::from_fn(|i| (0..DOF).map(|j| c[i][j] * QD[k][j]).sum());
        assert_close("coriolis_matrix · qd", k, &cqd, &CORIOLIS[k]);
    }
}

/// `forward_derivatives` against central differences of `forward_dynamics` itself (in `q`
/// along `integrate`, the tangent space of a floating base).
#[test]
fn forward_derivatives_match_differences_of_forward_dynamics() {
    for k in 0..Q.len() {
        let tau = TORQUE[k];
        let (dq, dqd, dtau) = forward_derivatives(&Q[k], &QD[k], &tau);
        let minv = inverse_inertia(&Q[k]);
        for j in 0..DOF {
            let h = 1e-6;
            let diff = |f: &dyn Fn(f64) -> [f64; DOF]| -> [f64; DOF] {
                let (a, b) = (f(h), f(-h));
                core::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h))
            };
            let by_q = diff(&|e| {
                let step: [f64; DOF] = core::array::from_fn(|i| if i == j { e } else { 0.0 });
                forward_dynamics(&integrate(&Q[k], &step, 1.0), &QD[k], &tau)
            });
            let by_qd = diff(&|e| {
                let mut qd = QD[k];
                qd[j] += e;
                forward_dynamics(&Q[k], &qd, &tau)
            });
            for i in 0..DOF {
                let (a, w) = (dq[i][j], by_q[i]);
                assert!(
                    (a - w).abs() <= 1e-5 * w.abs().max(1.0),
                    "state {k}: dqdd{i}/dq{j}: {a} vs {w}"
                );
                let (b, v) = (dqd[i][j], by_qd[i]);
                assert!(
                    (b - v).abs() <= 1e-5 * v.abs().max(1.0),
                    "state {k}: dqdd{i}/dqd{j}: {b} vs {v}"
                );
                assert!((dtau[i][j] - minv[i][j]).abs() <= 1e-12 * minv[i][j].abs().max(1.0));
            }
        }
    }
}
