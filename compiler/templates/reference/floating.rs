/// `floating_torque` against the reference's, and what it means: the torque at the base
/// acceleration it gives needs no force or moment on the base.
#[test]
fn floating_torque_matches_the_reference_and_leaves_the_base_unforced() {
    for k in 0..Q.len() {
        let out = floating_torque(&Q[k], &QD[k], &QDD[k]);
        assert_close("floating_torque", k, &out, &FLOATING_TORQUE[k]);
        let qdd: [f64; DOF] = core::array::from_fn(|i| if i < 6 { out[i] } else { QDD[k][i] });
        let tau = torque(&Q[k], &QD[k], &qdd);
        let want: [f64; DOF] = core::array::from_fn(|i| if i < 6 { 0.0 } else { out[i] });
        assert_close("torque at the base acceleration", k, &tau, &want);
    }
}
