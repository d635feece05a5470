/// `torque_culled` is the culled sum of products, re-factored.
#[test]
fn torque_culled_matches_the_culled_sum_of_products() {
    for k in 0..Q.len() {
        assert_close("torque_culled", k, &torque_culled(&Q[k], &QD[k], &QDD[k]), &CULLED[k]);
    }
}
