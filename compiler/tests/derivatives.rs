//! The derivative family's DAGs on every robot in `robots/`, against the numeric engine:
//! `∂τ/∂q`, `∂τ/∂q̇` by central differences of its torque, `C q̇ = coriolis`, and
//! `Ṁ − 2C` skew-symmetric with `Ṁ` by central differences of its inertia along `q̇`.

mod common;

use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{Derivatives, ExprId, NumericEngine, SymbolicDynamics, Tape, TapeState};

struct Evaluated {
    dq: DMatrix<f64>,
    dqd: DMatrix<f64>,
    c: DMatrix<f64>,
    bias: Vec<f64>,
}

struct Compiled {
    tape: Tape,
    robot: symdyn_compiler::Robot,
}

impl Compiled {
    fn new(robot: &symdyn_compiler::Robot) -> Compiled {
        let mut d = SymbolicDynamics::new(robot).unwrap();
        let der = Derivatives::new(&mut d, robot);
        let mut roots: Vec<ExprId> = Vec::new();
        roots.extend(der.torque_dq.iter().flatten());
        roots.extend(der.torque_dqd.iter().flatten());
        roots.extend(der.coriolis_matrix.iter().flatten());
        roots.extend(&der.bias);
        Compiled { tape: Tape::new(&d.arena, &roots), robot: robot.clone() }
    }

    fn eval(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Evaluated {
        let n = q.len();
        let (sin, cos) = common::trig(&self.robot, q);
        let st = TapeState { sin: &sin, cos: &cos, q, qd, qdd, tau: &[], params: &[] };
        let mut out = vec![0.0; self.tape.outputs()];
        self.tape.eval(&st, &mut Vec::new(), &mut out);
        let m = |k: usize| DMatrix::from_row_slice(n, n, &out[k * n * n..(k + 1) * n * n]);
        Evaluated { dq: m(0), dqd: m(1), c: m(2), bias: out[3 * n * n..].to_vec() }
    }
}
#[test]
fn derivatives_match_differences_of_the_numeric_engine_on_every_robot() {
    for (name, robot) in common::robots() {
        let engine = NumericEngine::new(&robot);
        let compiled = Compiled::new(&robot);
        let n = robot.dof();
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        let states = 10_000;
        for _ in 0..states {
            let q = common::random_q(&robot, &mut rng);
            let qd = common::random_rates(&robot, &mut rng);
            let qdd = common::random_rates(&robot, &mut rng);
            let e = compiled.eval(&q, &qd, &qdd);
            let h = 1e-6;
            let mut fq = DMatrix::zeros(n, n);
            let mut fqd = DMatrix::zeros(n, n);
            let mut mdot = DMatrix::zeros(n, n);
            for j in 0..n {
                let shift = |v: &[f64], s: f64| {
                    let mut v = v.to_vec();
                    v[j] += s;
                    v
                };
                let dq = (engine.torque(&shift(&q, h), &qd, &qdd).unwrap()
                    - engine.torque(&shift(&q, -h), &qd, &qdd).unwrap())
                    / (2.0 * h);
                let dqd = (engine.torque(&q, &shift(&qd, h), &qdd).unwrap()
                    - engine.torque(&q, &shift(&qd, -h), &qdd).unwrap())
                    / (2.0 * h);
                fq.set_column(j, &dq);
                fqd.set_column(j, &dqd);
            }
            let along =
                |s: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + s * b).collect() };
            mdot += (engine.inertia(&along(h)).unwrap() - engine.inertia(&along(-h)).unwrap())
                / (2.0 * h);
            common::close(&format!("{name}: dtau/dq"), e.dq.as_slice(), fq.as_slice(), 1e-6);
            common::close(&format!("{name}: dtau/dqd"), e.dqd.as_slice(), fqd.as_slice(), 1e-6);
            let qdv = nalgebra::DVector::from_column_slice(&qd);
            let cqd = &e.c * &qdv;
            let coriolis = engine.coriolis(&q, &qd).unwrap();
            let scale = coriolis.amax().max(1.0);
            assert!((&cqd - &coriolis).amax() <= 1e-11 * scale, "{name}: C qd vs coriolis");
            let gravity = engine.gravity(&q).unwrap();
            let bias = nalgebra::DVector::from_vec(e.bias.clone());
            assert!(
                (bias - (&coriolis + &gravity)).amax() <= 1e-11 * scale.max(gravity.amax()),
                "{name}: bias"
            );
            let skew = &mdot - 2.0 * &e.c;
            common::close(
                &format!("{name}: Ṁ − 2C + (Ṁ − 2C)ᵀ"),
                (&skew + skew.transpose()).as_slice(),
                DMatrix::zeros(n, n).as_slice(),
                1e-6 * mdot.amax().max(1.0),
            );
        }
    }
}
