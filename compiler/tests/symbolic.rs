//! The symbolic DAGs against the numeric reference engine, every robot in `robots/`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{NumericEngine, SymbolicEngine};

mod common;
use common::{close, random_state, robots};

#[test]
fn symbolic_equals_numeric_on_ten_thousand_states_per_robot() {
    for (name, robot) in robots() {
        let num = NumericEngine::new(&robot);
        let sym = SymbolicEngine::new(&robot).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        for _ in 0..10_000 {
            let (q, qd, qdd) = random_state(&robot, &mut rng);
            let a = sym.evaluate(&q, &qd, &qdd).unwrap();
            let b = num.evaluate(&q, &qd, &qdd).unwrap();
            let tag = |f: &str| format!("{name} {f} at q = {q:?}");
            close(&tag("torque"), a.torque.as_slice(), b.torque.as_slice(), 1e-12);
            close(&tag("gravity"), a.gravity.as_slice(), b.gravity.as_slice(), 1e-12);
            close(&tag("coriolis"), a.coriolis.as_slice(), b.coriolis.as_slice(), 1e-12);
            close(&tag("inertia"), a.inertia.as_slice(), b.inertia.as_slice(), 1e-12);
            close(&tag("jacobian0"), a.jacobian0.as_slice(), b.jacobian0.as_slice(), 1e-12);
            close(&tag("fkine"), a.fkine.as_slice(), b.fkine.as_slice(), 1e-12);
        }
    }
}
