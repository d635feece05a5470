//! A general twelve-joint chain, the largest the dispatch and the monomial key take: the
//! crate is written in seconds, without the functions the torque's sum of products would
//! feed (3.6 M terms), and says so.

mod common;

use symdyn_compiler::{CompileOptions, Compiled, Dags, PackageOptions, package};

#[test]
fn a_twelve_joint_chain_is_written_without_its_sum_of_products_functions() {
    let robot = common::chain(12);
    let options = CompileOptions { dags: Dags::Grouped, friction: false, ..Default::default() };
    let compiled = Compiled::new(&robot, &options).unwrap();
    let opts = PackageOptions {
        source: "chain.yaml".into(),
        name: "chain12".into(),
        command: "symdyn build chain.yaml".into(),
        culling: None,
        friction: false,
        c: false,
        python: false,
    };
    let krate = package(&compiled, &opts).unwrap();
    let file = |name: &str| {
        krate.files.iter().find(|(p, _)| p == name).map(|(_, s)| s.as_str()).unwrap_or("")
    };
    let lib = file("src/lib.rs");
    for f in ["torque", "inertia", "torque_derivatives", "forward_dynamics", "regressor"] {
        assert!(lib.contains(&format!("pub fn {f}(")), "{f} missing");
    }
    for f in ["torque_culled", "coefficients", "torque_from"] {
        assert!(!lib.contains(&format!("pub fn {f}(")), "{f} written");
    }
    // Bounded: every family unrolled (the forward derivatives 2n³ products, the derivatives of
    // `torque_with` too) is about 2 MB at twelve joints; the sum of products would add 13 MB.
    assert!(lib.len() < 3_000_000, "{} bytes", lib.len());
    assert!(
        file("README.md").contains("No `torque_culled`, `coefficients` or `torque_from`"),
        "the README does not say what is left out"
    );
}
