//! Helpers shared by the experiments' integration tests.
#![allow(dead_code)]

/// The compiled-in Puma 560 (robots/puma560.yaml).
pub fn puma() -> symdyn_compiler::Robot {
    symdyn_experiments::puma().unwrap()
}

/// `robots/<file>` of the workspace, loaded, with `tip` chosen for a URDF.
pub fn model(file: &str, tip: Option<&str>) -> symdyn_compiler::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
    let selection = symdyn_compiler::ChainSelection {
        tips: tip.into_iter().map(str::to_string).collect(),
        ..Default::default()
    };
    symdyn_compiler::load(&path, &selection).unwrap()
}
