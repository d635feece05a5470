//! The compiler itself: model file → every factored DAG, and → the full sum-of-products
//! expansion of the torques, for each robot in `robots/`; and the whole of `symdyn build`
//! (load, `Compiled::new`, `package`) on the Puma 560 and the seven-joint `arm7`.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_compiler::{
    ChainSelection, CompileOptions, Compiled, Dags, PackageOptions, Peaks, SymbolicDynamics,
    expand, load, thresholds,
};

fn models() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "urdf")));
    v.sort();
    v
}

/// The default selection, but arm7.urdf (a tree: a finger slides on link 5) as its arm, the
/// chain to `tool0`, as these benchmarks have always measured it.
fn selection(path: &std::path::Path) -> ChainSelection {
    let arm7 = path.file_name().is_some_and(|n| n == "arm7.urdf");
    let tips = if arm7 { vec!["tool0".to_string()] } else { Vec::new() };
    ChainSelection { tips, allow_nonphysical: true, ..Default::default() }
}

fn compile(c: &mut Criterion) {
    let mut group = c.benchmark_group("compile");
    for path in models() {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        group.bench_function(format!("{name}/dags"), |b| {
            b.iter(|| {
                let sel = selection(&path);
                let robot = load(&path, &sel).expect("model loads");
                SymbolicDynamics::new(&robot).expect("fits the node limit")
            })
        });
        group.bench_function(format!("{name}/dags+expansion"), |b| {
            b.iter(|| {
                let sel = selection(&path);
                let robot = load(&path, &sel).expect("model loads");
                let d = SymbolicDynamics::new(&robot).expect("fits the node limit");
                expand(&d.arena, &d.torque, robot.dof()).expect("expands")
            })
        });
    }
    group.finish();
}

/// Model file in, every file of the crate out, as `symdyn build` does it (minus the writing).
fn package(c: &mut Criterion) {
    let mut group = c.benchmark_group("package");
    group.sample_size(10);
    for file in ["puma560.yaml", "arm7.urdf"] {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robots").join(file);
        group.bench_function(file, |b| {
            b.iter(|| {
                let robot = load(&path, &selection(&path)).expect("model loads");
                let culling = Peaks::from_limits(&robot)
                    .ok()
                    .and_then(|peaks| Some((peaks, thresholds(&robot, None, &[]).ok()?)));
                let options =
                    CompileOptions { dags: Dags::Grouped, friction: false, ..Default::default() };
                let compiled = Compiled::new(&robot, &options).expect("fits the node limit");
                let opts = PackageOptions {
                    source: file.into(),
                    name: robot.name.clone(),
                    command: format!("symdyn build {file}"),
                    culling,
                    friction: false,
                    c: false,
                    python: false,
                };
                symdyn_compiler::package(&compiled, &opts).expect("emits")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, compile, package);
criterion_main!(benches);
