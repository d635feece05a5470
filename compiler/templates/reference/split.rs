/// The split form gives the full torque back.
#[test]
fn torque_from_coefficients_is_the_torque() {
    for k in 0..Q.len() {
        let c = coefficients(&Q[k]);
        assert_close("torque_from", k, &torque_from(&c, &QD[k], &QDD[k]), &TORQUE[k]);
        assert_close(
            "coefficients.inertia",
            k,
            c.inertia.as_flattened(),
            INERTIA[k].as_flattened(),
        );
        assert_close("coefficients.gravity", k, &c.gravity, &GRAVITY[k]);
    }
}
