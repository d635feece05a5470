//! The compiler itself: model file → every factored DAG, and → the full sum-of-products
//! expansion of the torques, for each robot in `robots/`.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_compiler::{ChainSelection, SymbolicDynamics, expand, load};

fn models() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "urdf")));
    v.sort();
    v
}

fn compile(c: &mut Criterion) {
    let mut group = c.benchmark_group("compile");
    for path in models() {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        group.bench_function(format!("{name}/dags"), |b| {
            b.iter(|| {
                let sel = ChainSelection { allow_nonphysical: true, ..Default::default() };
                let robot = load(&path, &sel).expect("model loads");
                SymbolicDynamics::new(&robot).expect("fits the node limit")
            })
        });
        group.bench_function(format!("{name}/dags+expansion"), |b| {
            b.iter(|| {
                let sel = ChainSelection { allow_nonphysical: true, ..Default::default() };
                let robot = load(&path, &sel).expect("model loads");
                let d = SymbolicDynamics::new(&robot).expect("fits the node limit");
                expand(&d.arena, &d.torque, robot.dof()).expect("expands")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, compile);
criterion_main!(benches);
