//! `WithParameters`: a hand-written planar two-link arm, once written directly from its
//! physical parameters and once linearly in its seven base parameters (five rigid-body, two
//! viscous friction), gives the same rigid-body functions, keeps friction out of them, and
//! steps the same `Arm`.

use symdyn_runtime::{
    Arm, ComputedTorque, Derivatives, Dynamics, FiniteDifferences, Friction, Kinematics,
    Parameterised, Quintic, TorqueDerivatives, WithParameters, run,
};

mod common;
use common::close;

/// A planar 2R arm in a vertical plane (gravity along −y): link masses, the first link's
/// length, the centres of mass along the links, the moments about them, and each joint's
/// viscous friction (which the rigid-body functions leave out).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Planar2R {
    m1: f64,
    m2: f64,
    l1: f64,
    l2: f64,
    lc1: f64,
    lc2: f64,
    i1: f64,
    i2: f64,
    g: f64,
    b1: f64,
    b2: f64,
}

impl Planar2R {
    const NOMINAL: Planar2R = Planar2R {
        m1: 2.0,
        m2: 1.3,
        l1: 0.6,
        l2: 0.45,
        lc1: 0.28,
        lc2: 0.2,
        i1: 0.07,
        i2: 0.03,
        g: 9.81,
        b1: 0.0,
        b2: 0.0,
    };

    /// The base parameters `[a1 .. a5, b1, b2]`.
    const fn base(&self) -> [f64; 7] {
        let Planar2R { m1, m2, l1, lc1, lc2, i1, i2, g, b1, b2, .. } = *self;
        [
            i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2),
            i2 + m2 * lc2 * lc2,
            m2 * l1 * lc2,
            (m1 * lc1 + m2 * l1) * g,
            m2 * lc2 * g,
            b1,
            b2,
        ]
    }
}

/// The direct form, from the physical parameters.
impl Dynamics<2> for Planar2R {
    fn torque(&self, q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [f64; 2] {
        let m = self.inertia(q);
        let c = self.coriolis(q, qd);
        let g = self.gravity(q);
        core::array::from_fn(|i| m[i][0] * qdd[0] + m[i][1] * qdd[1] + c[i] + g[i])
    }

    fn gravity(&self, q: &[f64; 2]) -> [f64; 2] {
        let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
        let g2 = self.m2 * self.lc2 * self.g * c12;
        [(self.m1 * self.lc1 + self.m2 * self.l1) * self.g * c1 + g2, g2]
    }

    fn inertia(&self, q: &[f64; 2]) -> [[f64; 2]; 2] {
        let Planar2R { m1, m2, l1, lc1, lc2, i1, i2, .. } = *self;
        let c2 = q[1].cos();
        let m22 = i2 + m2 * lc2 * lc2;
        let m12 = m22 + m2 * l1 * lc2 * c2;
        let m11 = i1 + m1 * lc1 * lc1 + i2 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
        [[m11, m12], [m12, m22]]
    }

    fn coriolis(&self, q: &[f64; 2], qd: &[f64; 2]) -> [f64; 2] {
        let h = self.m2 * self.l1 * self.lc2 * q[1].sin();
        [-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]]
    }
}

impl Kinematics<2> for Planar2R {
    fn jacobian0(&self, q: &[f64; 2]) -> [[f64; 2]; 6] {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let (l1, l2) = (self.l1, self.l2);
        [
            [-l1 * s1 - l2 * s12, -l2 * s12],
            [l1 * c1 + l2 * c12, l2 * c12],
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, 0.0],
            [1.0, 1.0],
        ]
    }

    fn fkine(&self, q: &[f64; 2]) -> [[f64; 4]; 4] {
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        [
            [c12, -s12, 0.0, self.l1 * c1 + self.l2 * c12],
            [s12, c12, 0.0, self.l1 * s1 + self.l2 * s12],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

/// The linear form: from the base parameters alone (`self`'s physical values unused).
impl Parameterised<2, 7> for Planar2R {
    const BASE_VALUES: [f64; 7] = Planar2R::NOMINAL.base();
    const BASE_IS_FRICTION: [bool; 7] = [false, false, false, false, false, true, true];

    fn torque_with(&self, p: &[f64; 7], q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [f64; 2] {
        let y = self.regressor(q, qd, qdd);
        core::array::from_fn(|i| y[i].iter().zip(p).map(|(a, b)| a * b).sum())
    }

    /// `∂(Y p)/∂q` and `∂(Y p)/∂qd` of the rigid-body columns (the first five), by hand.
    fn torque_with_derivatives(
        &self,
        p: &[f64; 7],
        q: &[f64; 2],
        qd: &[f64; 2],
        qdd: &[f64; 2],
    ) -> TorqueDerivatives<2> {
        let (s1, s2, c2) = (q[0].sin(), q[1].sin(), q[1].cos());
        let s12 = (q[0] + q[1]).sin();
        let ([v1, v2], [a1, a2]) = (*qd, *qdd);
        // Column 3's entries and their derivatives in q2, qd1, qd2.
        let y3_q2 =
            [-s2 * (2.0 * a1 + a2) - c2 * (2.0 * v1 * v2 + v2 * v2), -s2 * a1 + c2 * v1 * v1];
        let y3_v1 = [-2.0 * s2 * v2, 2.0 * s2 * v1];
        let y3_v2 = [-s2 * (2.0 * v1 + 2.0 * v2), 0.0];
        TorqueDerivatives {
            dq: [
                [-s1 * p[3] - s12 * p[4], y3_q2[0] * p[2] - s12 * p[4]],
                [-s12 * p[4], y3_q2[1] * p[2] - s12 * p[4]],
            ],
            dqd: [[y3_v1[0] * p[2], y3_v2[0] * p[2]], [y3_v1[1] * p[2], y3_v2[1] * p[2]]],
        }
    }

    fn regressor(&self, q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [[f64; 7]; 2] {
        let (s2, c2) = q[1].sin_cos();
        let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
        let ([v1, v2], [a1, a2]) = (*qd, *qdd);
        [
            [a1, a2, c2 * (2.0 * a1 + a2) - s2 * (2.0 * v1 * v2 + v2 * v2), c1, c12, v1, 0.0],
            [0.0, a1 + a2, c2 * a1 + s2 * v1 * v1, 0.0, c12, 0.0, v2],
        ]
    }
}

/// A pendulum linear in `[m l², m l g]`: no friction columns.
#[derive(Debug, Clone, Copy)]
struct Pendulum;

impl Dynamics<1> for Pendulum {
    fn torque(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
        [qdd[0] + 9.81 * q[0].sin()]
    }
    fn gravity(&self, q: &[f64; 1]) -> [f64; 1] {
        [9.81 * q[0].sin()]
    }
    fn inertia(&self, _q: &[f64; 1]) -> [[f64; 1]; 1] {
        [[1.0]]
    }
    fn coriolis(&self, _q: &[f64; 1], _qd: &[f64; 1]) -> [f64; 1] {
        [0.0]
    }
}

impl Parameterised<1, 2> for Pendulum {
    const BASE_VALUES: [f64; 2] = [1.0, 9.81];
    const BASE_IS_FRICTION: [bool; 2] = [false, false];
    fn torque_with(&self, p: &[f64; 2], q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [f64; 1] {
        [p[0] * qdd[0] + p[1] * q[0].sin()]
    }
    fn torque_with_derivatives(
        &self,
        p: &[f64; 2],
        q: &[f64; 1],
        _qd: &[f64; 1],
        _qdd: &[f64; 1],
    ) -> TorqueDerivatives<1> {
        TorqueDerivatives { dq: [[p[1] * q[0].cos()]], dqd: [[0.0]] }
    }
    fn regressor(&self, q: &[f64; 1], _qd: &[f64; 1], qdd: &[f64; 1]) -> [[f64; 2]; 1] {
        [[qdd[0], q[0].sin()]]
    }
}

/// SplitMix64 in [-1, 1): states without a dependency.
fn states(seed: u64, count: usize) -> Vec<([f64; 2], [f64; 2], [f64; 2])> {
    let mut s = seed;
    let mut next = move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    (0..count)
        .map(|_| {
            let q = [3.0 * next(), 3.0 * next()];
            let qd = [3.0 * next(), 3.0 * next()];
            let qdd = [10.0 * next(), 10.0 * next()];
            (q, qd, qdd)
        })
        .collect()
}

/// Every rigid-body function of `with` against the direct model `direct`.
fn same_dynamics<M>(with: &WithParameters<M, 7>, direct: &Planar2R, seed: u64)
where
    M: Parameterised<2, 7>,
{
    for (q, qd, qdd) in states(seed, 500) {
        close("torque", &with.torque(&q, &qd, &qdd), &direct.torque(&q, &qd, &qdd), 1e-12);
        close("gravity", &with.gravity(&q), &direct.gravity(&q), 1e-12);
        close("coriolis", &with.coriolis(&q, &qd), &direct.coriolis(&q, &qd), 1e-12);
        close("inertia", with.inertia(&q).as_flattened(), direct.inertia(&q).as_flattened(), 1e-12);
        close(
            "inverse_dynamics",
            &with.inverse_dynamics(&q, &qd, &qdd),
            &direct.inverse_dynamics(&q, &qd, &qdd),
            1e-12,
        );
        let (ke_w, ke_d) = (with.kinetic_energy(&q, &qd), direct.kinetic_energy(&q, &qd));
        close("kinetic energy", &[ke_w], &[ke_d], 1e-12);
    }
}

#[test]
fn the_hand_written_model_is_linear_in_its_base_parameters() {
    let arm = Planar2R { b1: 0.4, b2: 0.25, ..Planar2R::NOMINAL };
    let p = arm.base();
    for (q, qd, qdd) in states(1, 200) {
        // The linear form with the friction entries gives the direct torque plus friction.
        let want = arm.torque(&q, &qd, &qdd);
        let want = [want[0] + 0.4 * qd[0], want[1] + 0.25 * qd[1]];
        close("torque_with", &arm.torque_with(&p, &q, &qd, &qdd), &want, 1e-12);
    }
}

#[test]
fn with_the_nominal_parameters_it_reproduces_the_direct_model() {
    let direct = Planar2R::NOMINAL;
    let with = WithParameters::new(Planar2R::NOMINAL, Planar2R::BASE_VALUES);
    same_dynamics(&with, &direct, 2);
    for (q, _, _) in states(3, 50) {
        assert_eq!(with.jacobian0(&q), direct.jacobian0(&q));
        assert_eq!(with.fkine(&q), direct.fkine(&q));
    }
}

#[test]
fn other_parameters_give_the_other_arm() {
    // The wrapped model's own physical values are not used: the parameters of a heavier,
    // differently balanced arm (same lengths, so the same kinematics) give that arm.
    let other = Planar2R {
        m1: 3.1,
        m2: 0.7,
        lc1: 0.35,
        lc2: 0.12,
        i1: 0.11,
        i2: 0.018,
        ..Planar2R::NOMINAL
    };
    let with = WithParameters::new(Planar2R::NOMINAL, other.base());
    same_dynamics(&with, &other, 4);
}

#[test]
fn friction_entries_are_ignored_by_the_rigid_body_functions() {
    let rigid = WithParameters::new(Planar2R::NOMINAL, Planar2R::BASE_VALUES);
    let with_friction = Planar2R { b1: 0.4, b2: 0.25, ..Planar2R::NOMINAL };
    let with = WithParameters::new(Planar2R::NOMINAL, with_friction.base());
    same_dynamics(&with, &Planar2R::NOMINAL, 5);
    for (q, qd, qdd) in states(6, 200) {
        // Bit for bit: the friction entries are zeroed before anything is computed.
        assert_eq!(with.torque(&q, &qd, &qdd), rigid.torque(&q, &qd, &qdd));
        assert_eq!(with.gravity(&q), rigid.gravity(&q));
        assert_eq!(with.coriolis(&q, &qd), rigid.coriolis(&q, &qd));
        assert_eq!(with.inertia(&q), rigid.inertia(&q));
        // ... and appear in friction_torque, zero without them.
        close("friction", &with.friction_torque(&q, &qd), &[0.4 * qd[0], 0.25 * qd[1]], 1e-12);
        assert_eq!(rigid.friction_torque(&q, &qd), [0.0; 2]);
    }
    // Changing `params` takes effect at once (nothing is cached).
    let mut changed = with;
    changed.params[6] = 1.0;
    close("friction", &changed.friction_torque(&[0.0; 2], &[1.0, 2.0]), &[0.4, 2.0], 1e-12);
}

#[test]
fn a_model_without_friction_columns_has_zero_friction_torque() {
    let with = WithParameters::new(Pendulum, [2.0, 2.0 * 9.81]);
    assert_eq!(with.friction_torque(&[0.3], &[5.0]), [0.0]);
    assert_eq!(with.inertia(&[0.3]), [[2.0]]);
    close("gravity", &with.gravity(&[0.3]), &[2.0 * 9.81 * 0.3f64.sin()], 1e-12);
    assert_eq!(with.coriolis(&[0.3], &[5.0]), [0.0]);
}

#[test]
fn an_arm_over_with_parameters_steps_like_the_arm_over_the_direct_model() {
    let friction = [(1.0, Friction::viscous(0.3)), (1.0, Friction::viscous(0.1))];
    let q0 = [0.3, -0.7];
    let with = WithParameters::new(Planar2R::NOMINAL, Planar2R::BASE_VALUES);
    let mut direct = Arm::new(Planar2R::NOMINAL, q0, friction);
    let mut identified = Arm::new(with, q0, friction);
    identified.state.qd = [0.5, -1.0];
    direct.state.qd = [0.5, -1.0];
    // Open loop: a torque that varies with time.
    for k in 0..2000 {
        let t = k as f64 * 5e-4;
        let tau = [3.0 * (4.0 * t).sin(), -1.0 + 0.5 * t];
        direct.step(5e-4, &tau);
        identified.step(5e-4, &tau);
        close("q", &identified.state.q, &direct.state.q, 1e-12);
        close("qd", &identified.state.qd, &direct.state.qd, 1e-12);
    }
    assert!(!direct.fault && !identified.fault);
    assert!(direct.state.q[0] != q0[0], "it moved");
    close("kinetic energy", &[identified.kinetic_energy()], &[direct.kinetic_energy()], 1e-12);
}

#[test]
fn computed_torque_over_with_parameters_matches_the_direct_model() {
    let friction = [(1.0, Friction::viscous(0.3)), (1.0, Friction::viscous(0.1))];
    let q0 = [0.3, -0.7];
    let trajectory = [
        Quintic { start: q0[0], end: q0[0] + 0.5, duration: 0.5 },
        Quintic { start: q0[1], end: q0[1] - 0.3, duration: 0.5 },
    ];
    let ct = ComputedTorque::new(trajectory, friction, [0.0; 2], [50.0; 2]);
    fn simulate<D: Dynamics<2>>(
        model: D,
        ct: ComputedTorque<2>,
        q0: [f64; 2],
        friction: [(f64, Friction); 2],
    ) -> Vec<[f64; 4]> {
        let mut arm = Arm::new(model, q0, friction);
        let mut ct = ct;
        let (mut tau, mut trace) = ([0.0; 2], Vec::new());
        let r = run(&mut arm, &mut [&mut ct], &mut tau, 2e-4, 0.8, &mut |_, p, _| {
            trace.push([p.state.q[0], p.state.q[1], p.state.qd[0], p.state.qd[1]]);
        });
        assert!(!r.fault);
        trace
    }
    let direct = simulate(Planar2R::NOMINAL, ct, q0, friction);
    let with = WithParameters::new(Planar2R::NOMINAL, Planar2R::BASE_VALUES);
    let identified = simulate(with, ct, q0, friction);
    assert_eq!(direct.len(), identified.len());
    for (a, b) in identified.iter().zip(&direct) {
        close("state", a, b, 1e-12);
    }
    let end = direct.last().unwrap();
    assert!((end[0] - trajectory[0].end).abs() < 1e-2, "tracked: {end:?}");
    // The controller on its own, through `control` with the model passed in.
    let (mut a, mut b) = (ct, ct);
    for k in 0..20 {
        let t = k as f64 * 0.002;
        let measured = [q0[0] + 0.01 * t, q0[1]];
        close(
            "control",
            &a.control(&with, t, &measured),
            &b.control(&Planar2R::NOMINAL, t, &measured),
            1e-12,
        );
    }
}

#[test]
fn non_finite_parameters_fault_the_arm_without_panicking() {
    let mut p = Planar2R::BASE_VALUES;
    p[0] = f64::NAN;
    let mut arm = Arm::new(
        WithParameters::new(Planar2R::NOMINAL, p),
        [0.3, -0.7],
        [(1.0, Friction::NONE); 2],
    );
    let before = arm.state;
    arm.step(1e-3, &[0.0; 2]);
    assert!(arm.fault);
    assert_eq!(arm.state, before);
    let inf = WithParameters::new(Planar2R::NOMINAL, [f64::INFINITY; 7]);
    assert!(inf.inertia(&[0.0; 2]).as_flattened().iter().any(|v| !v.is_finite()));
    let _ = inf.friction_torque(&[0.0; 2], &[1.0; 2]);
}

/// `Planar2R`'s two required functions only: everything else is the trait's.
struct Required(Planar2R);

impl Dynamics<2> for Required {
    fn torque(&self, q: &[f64; 2], qd: &[f64; 2], qdd: &[f64; 2]) -> [f64; 2] {
        self.0.torque(q, qd, qdd)
    }
    fn inertia(&self, q: &[f64; 2]) -> [[f64; 2]; 2] {
        self.0.inertia(q)
    }
}

#[test]
fn the_provided_functions_are_exact() {
    let direct = Planar2R::NOMINAL;
    let model = Required(direct);
    for (q, qd, tau) in states(7, 300) {
        close("gravity", &model.gravity(&q), &direct.gravity(&q), 1e-12);
        close("coriolis", &model.coriolis(&q, &qd), &direct.coriolis(&q, &qd), 1e-12);
        let g = direct.gravity(&q);
        let c = direct.coriolis(&q, &qd);
        close("bias", &model.bias(&q, &qd), &[c[0] + g[0], c[1] + g[1]], 1e-12);
        // The forward dynamics inverts the direct torque; M⁻¹ inverts M.
        let qdd = model.forward_dynamics(&q, &qd, &tau);
        close("forward dynamics", &direct.torque(&q, &qd, &qdd), &tau, 1e-12);
        let (m, minv) = (direct.inertia(&q), model.inverse_inertia(&q));
        let product: Vec<f64> = (0..4)
            .map(|ij| m[ij / 2][0] * minv[0][ij % 2] + m[ij / 2][1] * minv[1][ij % 2])
            .collect();
        close("M M⁻¹", &product, &[1.0, 0.0, 0.0, 1.0], 1e-12);
    }
}

/// `a` within `tol` (relative to the larger of 1 and the entry) of `b`.
fn near(what: &str, a: &[f64], b: &[f64], tol: f64) {
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= tol * y.abs().max(1.0), "{what}: {x} vs {y}");
    }
}

#[test]
fn with_parameters_has_exact_derivatives() {
    // Another arm's parameters, with friction entries (which the derivatives ignore).
    let other = Planar2R { m2: 0.7, lc2: 0.12, i2: 0.018, b1: 0.4, b2: 0.25, ..Planar2R::NOMINAL };
    let rigid = Planar2R { b1: 0.0, b2: 0.0, ..other };
    let with = WithParameters::new(Planar2R::NOMINAL, other.base());
    let approx = FiniteDifferences::new(rigid);
    for (q, qd, qdd) in states(8, 300) {
        let (exact, fd) =
            (with.torque_derivatives(&q, &qd, &qdd), approx.torque_derivatives(&q, &qd, &qdd));
        near("∂τ/∂q", exact.dq.as_flattened(), fd.dq.as_flattened(), 1e-7);
        near("∂τ/∂qd", exact.dqd.as_flattened(), fd.dqd.as_flattened(), 1e-7);
        // C qd is the Coriolis torque, and Ṁ = C + Cᵀ (Ṁ by central differences along qd).
        let c = with.coriolis_matrix(&q, &qd);
        let cqd: Vec<f64> = c.iter().map(|row| row[0] * qd[0] + row[1] * qd[1]).collect();
        close("C qd", &cqd, &rigid.coriolis(&q, &qd), 1e-12);
        near("C", c.as_flattened(), approx.coriolis_matrix(&q, &qd).as_flattened(), 1e-7);
        let h = 1e-6;
        let (mp, mm) = (
            rigid.inertia(&[q[0] + h * qd[0], q[1] + h * qd[1]]),
            rigid.inertia(&[q[0] - h * qd[0], q[1] - h * qd[1]]),
        );
        let sum: Vec<f64> = (0..4).map(|ij| c[ij / 2][ij % 2] + c[ij % 2][ij / 2]).collect();
        let mdot: Vec<f64> =
            (0..4).map(|ij| (mp[ij / 2][ij % 2] - mm[ij / 2][ij % 2]) / (2.0 * h)).collect();
        near("Ṁ = C + Cᵀ", &sum, &mdot, 1e-7);
        let (f, g) =
            (with.forward_derivatives(&q, &qd, &qdd), approx.forward_derivatives(&q, &qd, &qdd));
        near("∂qdd/∂q", f.dq.as_flattened(), g.dq.as_flattened(), 1e-6);
        near("∂qdd/∂qd", f.dqd.as_flattened(), g.dqd.as_flattened(), 1e-6);
        close("M⁻¹", f.inverse_inertia.as_flattened(), g.inverse_inertia.as_flattened(), 1e-12);
    }
}
