//! The inertial parameters the recursions take, as expressions: per chain link (and for a
//! floating base's own body) its ten (`XX XY XZ YY YZ ZZ MX MY MZ M`, inertia about the
//! body frame's origin and first moment `m c`, the standard parameters of
//! `regressor::params`), per independent joint its armature `Ia_k` along the motor row `r_k`.
//!
//! The same recursion (`rne.rs`, `crba.rs`) runs on numbers (the model's values: the
//! general dynamics), on [`Var::Param`] (the regressor's columns and `torque_with`) and on
//! the model's base-parameter values (the customised Newton–Euler the pipeline emits); only
//! what the expressions are differs.
//!
//! **Invariant:** the armature enters here and nowhere else: `Σ_k Ia_k r_k (r_k · q̈)` in
//! the torque, `Σ_k Ia_k r_k r_kᵀ` in the inertia (book eq. 2.41's `Gᵀ diag(Jm) G`).

use super::vector::{M3, V3};
use crate::expr::{Arena, ExprId, Var};
use nalgebra::{Unit, Vector3};

use crate::model::{JointKind, Robot};
use crate::regressor::{Kind, Parameter, motor_rows, standard};

/// One body's inertial parameters in its frame: mass, first moment `h = m c`, inertia
/// about the frame's origin.
#[derive(Debug, Clone)]
pub(crate) struct Body {
    pub(crate) mass: ExprId,
    pub(crate) h: V3,
    pub(crate) io: M3,
}

impl Body {
    /// From the ten in [`crate::regressor::INERTIAL`] order.
    fn of(p: &[ExprId; 10]) -> Body {
        Body {
            mass: p[9],
            h: [p[6], p[7], p[8]],
            io: [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]],
        }
    }
}

/// True when the ten parameters `p` (all known) are unchanged by rotations about `axis`,
/// a coordinate axis: exact zeros and equal numbers, no tolerance.
fn symmetric_about(axis: &Unit<Vector3<f64>>, p: &[Option<f64>; 10]) -> bool {
    let Some(p) = p.iter().copied().collect::<Option<Vec<f64>>>() else { return false };
    let Some(along) = (0..3).find(|&a| axis[a].abs() == 1.0) else { return false };
    if (0..3).any(|a| a != along && axis[a] != 0.0) {
        return false;
    }
    // XX XY XZ YY YZ ZZ MX MY MZ M
    let io = [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]];
    let across: Vec<usize> = (0..3).filter(|&a| a != along).collect();
    let products_zero = (0..3).all(|r| (0..3).all(|c| r == c || io[r][c] == 0.0));
    products_zero
        && io[across[0]][across[0]] == io[across[1]][across[1]]
        && across.iter().all(|&a| p[6 + a] == 0.0)
}

/// Every body and motor of a chain, as expressions.
#[derive(Debug, Clone)]
pub(crate) struct Inertials {
    /// A floating base's own body, in its frame (`None` on a fixed base).
    pub(crate) base: Option<Body>,
    /// Per chain link.
    pub(crate) bodies: Vec<Body>,
    /// Per chain link: the joint is revolute about a coordinate axis and the body's
    /// parameters, at the values they take, are unchanged by any rotation about it (no
    /// products of inertia, equal moments across the axis, the centre of mass on it), so
    /// its wrench is the same in the joint frame as in its own, exactly.
    pub(crate) symmetric: Vec<bool>,
    /// Per independent joint, `Ia_k`.
    armature: Vec<ExprId>,
    /// Per independent joint, `r_k` (`regressor::motor_rows`).
    rows: Vec<Vec<f64>>,
    /// Where the joints' accelerations start among the velocity coordinates (after a
    /// floating base's six).
    first_v: usize,
}

impl Inertials {
    /// The expressions `value(s)` of the standard parameters `standard` (of `robot`) placed
    /// where the recursions take them; a parameter the list lacks is zero. `known(s)` is
    /// the number parameter `s` will be (a constant, or a symbol the DAGs are later folded
    /// at), `None` where it stays free.
    pub(crate) fn of(
        ar: &mut Arena,
        robot: &Robot,
        standard: &[Parameter],
        value: &mut dyn FnMut(&mut Arena, usize) -> ExprId,
        known: &dyn Fn(usize) -> Option<f64>,
    ) -> Inertials {
        let links = robot.joints.len();
        let mut ten = vec![[ar.zero(); 10]; links];
        let mut numbers = vec![[Some(0.0); 10]; links];
        let mut armature = vec![ar.zero(); robot.dof()];
        let mut base = [ar.zero(); 10];
        for (s, p) in standard.iter().enumerate() {
            match p.kind {
                Kind::Base { which } => base[which] = value(ar, s),
                Kind::Inertial { link, which } => {
                    ten[link][which] = value(ar, s);
                    numbers[link][which] = known(s);
                }
                Kind::Armature { joint } => armature[joint] = value(ar, s),
                Kind::Friction { .. } => {}
            }
        }
        let symmetric = robot
            .joints
            .iter()
            .zip(&numbers)
            .map(|(j, p)| j.kind == JointKind::Revolute && symmetric_about(&j.axis, p))
            .collect();
        Inertials {
            base: robot.floating.as_ref().map(|_| Body::of(&base)),
            bodies: ten.iter().map(Body::of).collect(),
            symmetric,
            armature,
            rows: motor_rows(robot),
            first_v: robot.velocity_offset(),
        }
    }

    /// The model's own values, as constants.
    pub(crate) fn model(ar: &mut Arena, robot: &Robot) -> Inertials {
        let standard = standard(robot, false);
        let value = |s: usize| standard[s].value;
        let known = |s: usize| Some(value(s));
        Inertials::of(ar, robot, &standard, &mut |ar, s| ar.constant(value(s)), &known)
    }

    /// The base parameters as [`Var::Param`]`(b)`: each standard parameter kept as base
    /// parameter `b` (`kept_as[s]`, `regressor::Regressor::kept_as`) that symbol, the
    /// others zero. `values`, when given, are the numbers the symbols will be folded at.
    pub(crate) fn base(
        ar: &mut Arena,
        robot: &Robot,
        standard: &[Parameter],
        kept_as: &[Option<usize>],
        values: Option<&[f64]>,
    ) -> Inertials {
        let known = |s: usize| match (kept_as[s], values) {
            (Some(b), Some(v)) => v.get(b).copied(),
            (None, Some(_)) => Some(0.0),
            (_, None) => None,
        };
        Inertials::of(
            ar,
            robot,
            standard,
            &mut |ar, s| match kept_as[s] {
                Some(b) => ar.var(Var::Param(b as u16)),
                None => ar.zero(),
            },
            &known,
        )
    }

    /// The standard parameters as [`Var::Param`]`(s)`, free.
    pub(crate) fn symbols(ar: &mut Arena, robot: &Robot, standard: &[Parameter]) -> Inertials {
        let free = |_| None;
        Inertials::of(ar, robot, standard, &mut |ar, s| ar.var(Var::Param(s as u16)), &free)
    }

    /// Adds the motors' `Σ_k Ia_k r_k (r_k · q̈)` to the torque of the independent joints.
    pub(crate) fn add_armature_torque(&self, ar: &mut Arena, tau: &mut [ExprId]) {
        for (&ia, r) in self.armature.iter().zip(&self.rows) {
            let mut dot = ar.zero();
            for (j, &rj) in r.iter().enumerate() {
                let c = ar.constant(rj);
                let qdd = ar.var(Var::Qdd((self.first_v + j) as u8));
                let t = ar.mul(c, qdd);
                dot = ar.add(dot, t);
            }
            let scaled = ar.mul(ia, dot);
            for (i, &ri) in r.iter().enumerate() {
                let c = ar.constant(ri);
                let t = ar.mul(c, scaled);
                tau[i] = ar.add(tau[i], t);
            }
        }
    }

    /// Adds the motors' `Σ_k Ia_k r_k r_kᵀ` to the inertia of the independent joints, each
    /// entry's sum formed first (for numbers one constant, one addition per entry).
    pub(crate) fn add_armature_inertia(&self, ar: &mut Arena, m: &mut [Vec<ExprId>]) {
        for (i, row) in m.iter_mut().enumerate() {
            for (j, entry) in row.iter_mut().enumerate() {
                let mut sum = ar.zero();
                for (&ia, r) in self.armature.iter().zip(&self.rows) {
                    let c = ar.constant(r[i] * r[j]);
                    let t = ar.mul(c, ia);
                    sum = ar.add(sum, t);
                }
                *entry = ar.add(*entry, sum);
            }
        }
    }
}
