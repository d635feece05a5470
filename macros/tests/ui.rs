//! The derive from a user's point of view: what compiles (under `#![deny(warnings)]`) and
//! the compile errors for bad attributes, paths and models, with golden `.stderr` files.
//! `TRYBUILD=overwrite cargo test -p symdyn-macros --test ui` rewrites the goldens.
//!
//! trybuild compiles the cases as one crate in `<target dir>/tests/trybuild/symdyn-macros/`,
//! which is then their `CARGO_MANIFEST_DIR`. The derive reads a model relative to that
//! directory (a user's Cargo.toml), so before the cases build, the models they name are
//! copied there under `robots/`: the cases hold for any target directory.

use std::path::{Path, PathBuf};

/// The models the cases name, from this crate's directory, copied under `robots/`.
const MODELS: [&str; 3] =
    ["../robots/planar2.yaml", "../robots/puma560.urdf", "tests/ui/bad_model.yaml"];

/// trybuild's project directory: `tests/trybuild/<crate>` in the target directory that
/// `cargo metadata` reports (CARGO_TARGET_DIR, a config's `build.target-dir` or `target/`).
fn trybuild_project() -> PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args(["metadata", "--no-deps", "--format-version=1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let metadata: serde_json::Value =
        serde_json::from_slice(&out.stdout).expect("metadata is JSON");
    let target =
        metadata["target_directory"].as_str().expect("metadata names the target directory");
    Path::new(target).join("tests/trybuild").join(env!("CARGO_PKG_NAME"))
}

#[test]
fn ui() {
    let robots = trybuild_project().join("robots");
    std::fs::create_dir_all(&robots).expect("the target directory is writable");
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    for model in MODELS {
        let from = here.join(model);
        let to = robots.join(from.file_name().expect("a file"));
        std::fs::copy(&from, &to)
            .unwrap_or_else(|e| panic!("{} to {}: {e}", from.display(), to.display()));
    }
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass.rs");
    t.compile_fail("tests/ui/missing_attribute.rs");
    t.compile_fail("tests/ui/unknown_key.rs");
    t.compile_fail("tests/ui/missing_model.rs");
    t.compile_fail("tests/ui/bad_model.rs");
    t.compile_fail("tests/ui/bad_urdf_tip.rs");
}
