//! The reproduce table called as a library: the rows that must sit near the book.

use symdyn_experiments::reproduce::{ReproduceSetup, reproduce};

#[test]
fn the_rows_are_close_to_the_book() {
    let all = reproduce(&ReproduceSetup::default()).unwrap();
    let get = |id: &str| all.iter().find(|r| r.id == id).unwrap_or_else(|| panic!("row {id}")).ours;
    let within = |id: &str, want: f64, rel: f64| {
        let got = get(id);
        assert!((got - want).abs() <= rel * want.abs(), "{id}: {got} vs {want}");
    };
    within("gravity-qn-j2", 31.6399, 1e-5);
    within("j6-velocity-loop-dc-gain", 12.8, 0.02);
    within("j6-velocity-loop-pole", 137.0, 0.08);
    within("dac-usable-range", 0.88, 0.01);
    for (j, v) in [120.0, 163.0, 129.0, 406.0, 366.0, 440.0].iter().enumerate() {
        within(&format!("j{}-vsat-speed", j + 1), *v, 0.01);
    }
    // §8.1.3, Fig. 8.3: the swing bottoms out at the velocity loop's limit (Table 2.20's
    // 1.42 rad/s; the book measured 1.6) and starts to decelerate at about 0.45 s.
    within("j1-unimate-swing-vsat", -1.6, 0.15);
    within("j1-unimate-decel-time", 0.45, 0.05);
    within("j6-dvl-pole-real", 0.384, 1e-6);
    within("j6-dvl-pole-complex-abs", 0.564, 0.01);
    within("fix-poleplace-pkpk-px", 28.0, 0.15);
    within("fix-pid-pkpk-px", 90.0, 0.1);
    // Table 7.1's shape: proportional to the target's speed while the axis keeps up, then a
    // collapse once the actuator saturates (the book: "very large error").
    let (a, b, c) = (get("fix-table7.1-v0.25"), get("fix-table7.1-v0.5"), get("fix-table7.1-v1"));
    assert!((b / a - 2.0).abs() < 0.2 && (c / b - 2.0).abs() < 0.3, "{a} {b} {c}");
    assert!(get("fix-table7.1-v2") > 10.0 * c);
    // A lost book value is NaN, and its note says so.
    assert!(all.iter().all(|r| r.book.is_finite() || r.note.contains("lost")));
    let some = reproduce(&ReproduceSetup { only: Some("j6-dvl".into()), ..Default::default() });
    assert_eq!(some.unwrap().len(), 2);
}
