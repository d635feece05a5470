//! The derive from a user's point of view: what compiles (under `#![deny(warnings)]`) and
//! the compile errors for bad attributes, paths and models, with golden `.stderr` files.
//! `TRYBUILD=overwrite cargo test -p symdyn-macros --test ui` rewrites the goldens.
//!
//! trybuild compiles each case in `target/tests/trybuild/symdyn-macros/`, which is that
//! case's `CARGO_MANIFEST_DIR`: model paths below climb back to the workspace from there.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass.rs");
    t.compile_fail("tests/ui/missing_attribute.rs");
    t.compile_fail("tests/ui/unknown_key.rs");
    t.compile_fail("tests/ui/missing_model.rs");
    t.compile_fail("tests/ui/bad_model.rs");
    t.compile_fail("tests/ui/bad_urdf_tip.rs");
}
