//! The rigid-body arm as a plant: forward dynamics from the generated model,
//! `M(q) qdd = tau − C(q, qd) qd − G(q) − tau_f`, integrated by fixed-step RK4 (on a
//! floating base's configuration space: the pose's rate from its body twist).

use crate::linalg::solve_spd;
use crate::model::Dynamics;
use crate::plant::Friction;

/// The arm's joint state (`NQ` configuration coordinates, `N` on a fixed base).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState<const N: usize, const NQ: usize = N> {
    /// Joint coordinates (a floating base's pose first).
    pub q: [f64; NQ],
    /// Joint rates.
    pub qd: [f64; N],
}

/// A rigid-body arm driven by joint torques, with motor friction reflected through the gear
/// matrix `G` (motor angles = `G` · link angles, book eq. 2.39): at motor velocities
/// `w = G qd` the motors need `tau_f(w)`, which the links feel as `Gᵀ tau_f` (power balance).
///
/// Stick–slip per joint (Hill's method): a joint at rest stays at rest while the torque
/// needed to hold it, reflected to its motor, is inside the stiction band; the others move
/// with it held. A moving joint whose velocity would change sign within a step stops.
///
/// A floating base (`NQ = N + 1`, the model's [`configuration`](crate::configuration)) has
/// no motors (`new` gives its six velocity coordinates no ratio and no friction, whatever
/// it is passed for them, so they never stick). RK4
/// then runs on the configuration's coordinates, the base's pose moving at the rate its body
/// twist gives it (`ṗ = R v`, `q̇ = ½ q ⊗ ω`), its quaternion normalised after each step.
#[derive(Debug, Clone, Copy)]
pub struct Arm<const N: usize, D, const NQ: usize = N> {
    /// The state.
    pub state: ArmState<N, NQ>,
    /// The gear matrix `G` (diagonal ratios, plus any wrist coupling).
    pub gear: [[f64; N]; N],
    /// Each motor's friction (use [`Friction::NONE`] for none).
    pub motors: [Friction; N],
    /// Which joints are held by stiction.
    pub stuck: [bool; N],
    /// Set when a step produced a non-positive-definite `M` or a non-finite value; the
    /// state is then left as it was.
    pub fault: bool,
    /// The rigid-body model (a zero-sized type for generated code, or a
    /// [`WithParameters`](crate::WithParameters) with identified parameters).
    pub model: D,
}

#[allow(clippy::needless_range_loop)] // matrix index arithmetic reads best as loops
impl<const N: usize, const NQ: usize, D: Dynamics<N, NQ>> Arm<N, D, NQ> {
    /// An arm of `model` at `q`, at rest, each joint with its gear ratio and motor friction
    /// (no coupling).
    pub fn new(model: D, q: [f64; NQ], friction: [(f64, Friction); N]) -> Arm<N, D, NQ> {
        // A floating base's six coordinates have no motor, whatever `friction` says.
        let base = if NQ == N { 0 } else { 6 };
        let friction: [(f64, Friction); N] =
            core::array::from_fn(|i| if i < base { (0.0, Friction::NONE) } else { friction[i] });
        let mut gear = [[0.0; N]; N];
        for (i, row) in gear.iter_mut().enumerate() {
            row[i] = friction[i].0;
        }
        Arm {
            state: ArmState { q, qd: [0.0; N] },
            gear,
            motors: core::array::from_fn(|i| friction[i].1),
            // At rest, every joint whose motor has stiction starts held.
            stuck: core::array::from_fn(|i| friction[i].1.sticks()),
            fault: false,
            model,
        }
    }

    /// Joint-side friction torques `Gᵀ tau_f(G qd)` of the moving motors.
    pub fn friction_torque(&self, qd: &[f64; N]) -> [f64; N] {
        let mut tf = [0.0; N];
        for m in 0..N {
            let w: f64 = (0..N).map(|j| self.gear[m][j] * qd[j]).sum();
            tf[m] = self.motors[m].moving(w);
        }
        core::array::from_fn(|j| (0..N).map(|m| self.gear[m][j] * tf[m]).sum())
    }

    /// Joint accelerations for joint torques `tau` at a state, with the joints in `held`
    /// kept at zero acceleration (their constraint torques are what stiction must supply).
    /// With no joint held this is [`Dynamics::forward_dynamics`] of `tau` less friction;
    /// otherwise the free joints' block of `inertia` is solved here. `None` if the result
    /// is not finite (a model whose `M` is not positive definite).
    pub fn acceleration(
        &self,
        s: &ArmState<N, NQ>,
        tau: &[f64; N],
        held: &[bool; N],
    ) -> Option<([f64; N], [f64; N])> {
        let tf = self.friction_torque(&s.qd);
        if !held.iter().any(|h| *h) {
            // Every joint free: the model's own forward dynamics (generated models give
            // straight-line LDLᵀ code) of the torque left after friction.
            let drive: [f64; N] = core::array::from_fn(|i| tau[i] - tf[i]);
            let qdd = self.model.forward_dynamics(&s.q, &s.qd, &drive);
            return qdd.iter().all(|a| a.is_finite()).then_some((qdd, [0.0; N]));
        }
        let m = self.model.inertia(&s.q);
        let h = self.model.torque(&s.q, &s.qd, &[0.0; N]); // C qd + G
        let b: [f64; N] = core::array::from_fn(|i| tau[i] - h[i] - tf[i]);
        // Free joints: M_ff qdd_f = b_f (held joints' accelerations are zero).
        let mut mf = [[0.0; N]; N];
        let mut bf = [0.0; N];
        for i in 0..N {
            for j in 0..N {
                mf[i][j] =
                    if held[i] || held[j] { if i == j { 1.0 } else { 0.0 } } else { m[i][j] };
            }
            bf[i] = if held[i] { 0.0 } else { b[i] };
        }
        let qdd = solve_spd(&mf, &bf)?;
        // The torque each held joint needs: b − M qdd on its row.
        let hold: [f64; N] = core::array::from_fn(|i| {
            if held[i] { b[i] - (0..N).map(|j| m[i][j] * qdd[j]).sum::<f64>() } else { 0.0 }
        });
        Some((qdd, hold))
    }

    /// One RK4 step of `dt` with joint torques held.
    pub fn step(&mut self, dt: f64, tau: &[f64; N]) {
        if !(tau.iter().all(|t| t.is_finite()) && dt.is_finite() && dt > 0.0) {
            self.fault = true;
            return;
        }
        // Release the held joints whose holding torque, on their motors, exceeds stiction
        // (one more evaluation of the model, only while some joint is held).
        let s0 = self.state;
        if self.stuck.iter().any(|s| *s) {
            let Some((_, hold)) = self.acceleration(&s0, tau, &self.stuck) else {
                self.fault = true;
                return;
            };
            for i in 0..N {
                if self.stuck[i] {
                    let g = self.gear[i][i];
                    let motor = if g != 0.0 { hold[i] / g } else { hold[i] };
                    if !self.motors[i].holds(motor) {
                        self.stuck[i] = false;
                    }
                }
            }
        }
        let held = self.stuck;
        let deriv = |s: &ArmState<N, NQ>| {
            let rate = crate::configuration::rate(&s.q, &s.qd);
            self.acceleration(s, tau, &held).map(|(a, _)| (rate, a))
        };
        let shift = |s: &ArmState<N, NQ>, k: &([f64; NQ], [f64; N]), h: f64| {
            let mut out = *s;
            for i in 0..NQ {
                out.q[i] += h * k.0[i];
            }
            for i in 0..N {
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
            for i in 0..NQ {
                s.q[i] += dt / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
            }
            for i in 0..N {
                s.qd[i] += dt / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]);
            }
            s.q = crate::configuration::normalised::<NQ, N>(&s.q);
            s.q.iter().chain(&s.qd).all(|v| v.is_finite()).then_some(s)
        })();
        match result {
            Some(mut s) => {
                for i in 0..N {
                    let has_stiction = self.motors[i].sticks();
                    if held[i] {
                        // (A floating base's coordinates have no motor, so never stick.)
                        let c = i + NQ.saturating_sub(N);
                        s.qd[i] = 0.0;
                        if let (Some(x), Some(x0)) = (s.q.get_mut(c), s0.q.get(c)) {
                            *x = *x0;
                        }
                    } else if has_stiction && s0.qd[i] * s.qd[i] < 0.0 {
                        // Velocity crossed zero within the step: stop there and stick.
                        s.qd[i] = 0.0;
                        self.stuck[i] = true;
                    } else if has_stiction && s0.qd[i] == 0.0 && s.qd[i] == 0.0 {
                        self.stuck[i] = true;
                    }
                }
                self.state = s;
            }
            None => self.fault = true,
        }
    }

    /// Kinetic energy `½ qdᵀ M qd`.
    pub fn kinetic_energy(&self) -> f64 {
        self.model.kinetic_energy(&self.state.q, &self.state.qd)
    }
}

impl<const N: usize, const NQ: usize, D: Dynamics<N, NQ>> crate::sim::Plant for Arm<N, D, NQ> {
    type Input = [f64; N];

    fn step(&mut self, dt: f64, input: &[f64; N]) {
        Arm::step(self, dt, input);
    }

    fn fault(&self) -> bool {
        self.fault
    }
}
