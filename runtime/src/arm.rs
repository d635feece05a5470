//! The rigid-body arm as a plant: forward dynamics from the generated model,
//! `M(q) qdd = tau − C(q, qd) qd − G(q) − tau_f`, integrated by fixed-step RK4.

use crate::Dynamics;
use crate::friction::Friction;

/// Solves `m x = b` for a symmetric positive-definite `m` (Cholesky); `None` if `m` is not
/// positive definite (or not finite).
#[allow(clippy::needless_range_loop)] // triangular index arithmetic reads best as loops
pub fn solve_spd<const N: usize>(m: &[[f64; N]; N], b: &[f64; N]) -> Option<[f64; N]> {
    let mut l = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..=i {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s.is_nan() || s <= 0.0 || !s.is_finite() {
                    return None;
                }
                l[i][i] = libm::sqrt(s);
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    let mut y = [0.0; N];
    for i in 0..N {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let mut s = y[i];
        for k in i + 1..N {
            s -= l[k][i] * x[k];
        }
        x[i] = s / l[i][i];
    }
    Some(x)
}

/// The arm's joint state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState<const N: usize> {
    /// Joint coordinates.
    pub q: [f64; N],
    /// Joint rates.
    pub qd: [f64; N],
}

/// A rigid-body arm driven by joint torques, with link-referenced friction from each
/// motor's (`G_i · tau_f(G_i qd_i)`, book Table 2.8).
#[derive(Debug, Clone, Copy)]
pub struct Arm<const N: usize, D> {
    /// The state.
    pub state: ArmState<N>,
    /// Per joint: gear ratio and motor friction (use [`Friction::NONE`] for none).
    pub friction: [(f64, Friction); N],
    /// Set when a step produced a non-positive-definite `M` or a non-finite value; the
    /// state is then left as it was.
    pub fault: bool,
    _model: core::marker::PhantomData<D>,
}

impl<const N: usize, D: Dynamics<N>> Arm<N, D> {
    /// An arm at `q`, at rest.
    pub fn new(q: [f64; N], friction: [(f64, Friction); N]) -> Arm<N, D> {
        Arm {
            state: ArmState { q, qd: [0.0; N] },
            friction,
            fault: false,
            _model: core::marker::PhantomData,
        }
    }

    /// Joint accelerations for joint torques `tau` at a state.
    pub fn acceleration(&self, s: &ArmState<N>, tau: &[f64; N]) -> Option<[f64; N]> {
        let m = D::inertia(&s.q);
        let h = D::torque(&s.q, &s.qd, &[0.0; N]); // C qd + G
        let mut b = [0.0; N];
        for i in 0..N {
            let (g, f) = self.friction[i];
            b[i] = tau[i] - h[i] - g * f.moving(g * s.qd[i]);
        }
        solve_spd(&m, &b)
    }

    /// One RK4 step of `dt` with joint torques held.
    pub fn step(&mut self, dt: f64, tau: &[f64; N]) {
        let s0 = self.state;
        let deriv = |s: &ArmState<N>| self.acceleration(s, tau).map(|a| (s.qd, a));
        let shift = |s: &ArmState<N>, k: &([f64; N], [f64; N]), h: f64| {
            let mut out = *s;
            for i in 0..N {
                out.q[i] += h * k.0[i];
                out.qd[i] += h * k.1[i];
            }
            out
        };
        let result = (|| {
            let k1 = deriv(&s0)?;
            let k2 = deriv(&shift(&s0, &k1, dt / 2.0))?;
            let k3 = deriv(&shift(&s0, &k2, dt / 2.0))?;
            let k4 = deriv(&shift(&s0, &k3, dt))?;
            let mut s = s0;
            for i in 0..N {
                s.q[i] += dt / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
                s.qd[i] += dt / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]);
            }
            s.q.iter().chain(&s.qd).all(|v| v.is_finite()).then_some(s)
        })();
        match result {
            Some(s) => self.state = s,
            None => self.fault = true,
        }
    }

    /// Kinetic energy `½ qdᵀ M qd`.
    pub fn kinetic_energy(&self) -> f64 {
        D::kinetic_energy(&self.state.q, &self.state.qd)
    }
}

impl<const N: usize, D: Dynamics<N>> crate::sim::Plant for Arm<N, D> {
    type Input = [f64; N];

    fn step(&mut self, dt: f64, input: &[f64; N]) {
        Arm::step(self, dt, input);
    }

    fn fault(&self) -> bool {
        self.fault
    }
}
