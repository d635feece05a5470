/// `regressor · BASE_VALUES` and `torque_with(&BASE_VALUES, ..)` are the torque (plus the
/// motors' friction when built with `--friction`).
#[test]
fn the_regressor_and_torque_with_give_the_torque() {
    for k in 0..Q.len() {
        let want: [f64; DOF] = core::array::from_fn(|i| TORQUE[k][i] + FRICTION[k][i]);
        let y = regressor(&Q[k], &QD[k], &QDD[k]);
        let yp: [f64; DOF] =
            core::array::from_fn(|i| y[i].iter().zip(&BASE_VALUES).map(|(a, b)| a * b).sum());
        assert_close("regressor · BASE_VALUES", k, &yp, &want);
        assert_close("torque_with", k, &torque_with(&BASE_VALUES, &Q[k], &QD[k], &QDD[k]), &want);
    }
}

/// `torque_with_derivatives` at `BASE_VALUES` is `torque_derivatives` (the friction terms
/// are left out of both).
#[test]
fn torque_with_derivatives_at_the_base_values_are_the_torque_derivatives() {
    for k in 0..Q.len() {
        let (dq, dqd) = torque_derivatives(&Q[k], &QD[k], &QDD[k]);
        let (wq, wqd) = torque_with_derivatives(&BASE_VALUES, &Q[k], &QD[k], &QDD[k]);
        assert_close("torque_with_derivatives.0", k, wq.as_flattened(), dq.as_flattened());
        assert_close("torque_with_derivatives.1", k, wqd.as_flattened(), dqd.as_flattened());
    }
}

/// The standard → base map gives the base values of the model's standard parameters.
#[test]
fn base_parameters_of_the_standard_values_are_the_parameters() {
    assert_close("base_parameters", 0, &base_parameters(&STANDARD_VALUES), &BASE_VALUES);
}
