//! The standard parameters of a chain, their names and their values in a model.
//!
//! Per moving link `j` (chain order, 1-based in names), about the link's own frame origin
//! and along its axes — the frame the model gives the body in, after joint `j`'s motion:
//! for modified DH that is Khalil's and Craig's frame `j`, for standard DH frame `j−1`
//! turned by `θ_j` (origin on joint axis `j`, not Paul's frame `j` at the link's far end),
//! for a URDF the child link's frame — the ten `XXj XYj XZj YYj YZj ZZj MXj MYj MZj Mj`
//! (inertia about the origin, first moments `m·c`, mass), as Khalil and SymPyBotics write
//! them. Then per independent joint `k` the armature `Iak` and, when asked, friction.
//! A floating base's own body comes first, as link 0: `XX0 … M0` in the base frame
//! (Pinocchio's `computeJointTorqueRegressor` has it first too, as its root joint's body).
//!
//! Motors are reflected through the gear matrix `G` (motor angles = `G q`). With `r_k` its
//! row `k` divided by `G_kk` (so `r_kk = 1`; `e_k` without a motor) and `u_k = r_k · qd` the
//! link-equivalent velocity of motor `k`:
//! - `Iak` multiplies `r_k (r_k · qdd)`; its value is `G_kk² Jm_k` (without coupling the
//!   familiar `Ia_k qdd_k`; with it, exactly the `Gᵀ diag(Jm) G` of book eq. 2.41);
//! - `FVk` multiplies `r_k u_k` (value `G_kk² B_k`) and `FCk` multiplies `r_k sign(u_k)`
//!   (value `|G_kk| Tc_k`): motor friction `B w + Tc sign(w)` seen by the links;
//! - a model whose friction differs by direction (the Puma's Table 2.12) gets four per
//!   joint instead: `FVpk`, `FVnk` multiply `r_k u_k` while `u_k > 0`, `< 0`, and `FCpk`,
//!   `FCnk` multiply `r_k` while `u_k > 0`, `< 0` (`FCnk` is negative).

use nalgebra::Matrix3;

use crate::model::{Directional, Inertial, Robot};

/// One of the ten inertial parameters of a link.
pub const INERTIAL: [&str; 10] = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"];

/// What a friction parameter multiplies (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// `u` (symmetric viscous).
    Viscous,
    /// `sign(u)` (symmetric Coulomb).
    Coulomb,
    /// `u` while `u > 0`.
    ViscousPos,
    /// `u` while `u < 0`.
    ViscousNeg,
    /// `1` while `u > 0`.
    CoulombPos,
    /// `1` while `u < 0`.
    CoulombNeg,
}

/// A factor's value on one side of zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Term {
    /// `u` itself.
    U,
    /// A constant.
    One,
    MinusOne,
    Zero,
}

impl Term {
    /// Its value at `u`.
    fn eval(self, u: f64) -> f64 {
        match self {
            Term::U => u,
            Term::One => 1.0,
            Term::MinusOne => -1.0,
            Term::Zero => 0.0,
        }
    }
}

/// `positive` while `u > 0`, `negative` while `u < 0`, `zero` otherwise (at rest, or NaN).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Piecewise {
    pub positive: Term,
    pub negative: Term,
    pub zero: Term,
}

impl Piecewise {
    /// The factor at `u`.
    pub(crate) fn eval(self, u: f64) -> f64 {
        if u > 0.0 {
            self.positive.eval(u)
        } else if u < 0.0 {
            self.negative.eval(u)
        } else {
            self.zero.eval(u)
        }
    }
}

impl Law {
    /// The factor at link-equivalent motor velocity `u` (0 at rest; NaN stays NaN only for
    /// the symmetric viscous law, whose factor is `u` itself).
    pub fn factor(self, u: f64) -> f64 {
        self.piecewise().eval(u)
    }

    /// The law's definition: its value by the sign of `u`, which evaluates ([`Law::factor`])
    /// and is emitted (`emit/friction.rs`).
    pub(crate) fn piecewise(self) -> Piecewise {
        use Term::{MinusOne, One, U, Zero};
        let law = |positive, negative, zero| Piecewise { positive, negative, zero };
        match self {
            Law::Viscous => law(U, U, U),
            Law::Coulomb => law(One, MinusOne, Zero),
            Law::ViscousPos => law(U, Zero, Zero),
            Law::ViscousNeg => law(Zero, U, Zero),
            Law::CoulombPos => law(One, Zero, Zero),
            Law::CoulombNeg => law(Zero, One, Zero),
        }
    }
}

/// What a standard parameter is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Inertial parameter `which` (an index into [`INERTIAL`]) of chain link `link`.
    Inertial {
        /// 0-based chain index.
        link: usize,
        /// Index into [`INERTIAL`].
        which: usize,
    },
    /// Inertial parameter `which` (an index into [`INERTIAL`]) of a floating base's own
    /// body, in the base frame.
    Base {
        /// Index into [`INERTIAL`].
        which: usize,
    },
    /// The armature of independent joint `joint`'s motor.
    Armature {
        /// 0-based independent joint.
        joint: usize,
    },
    /// A friction coefficient of independent joint `joint`'s motor.
    Friction {
        /// 0-based independent joint.
        joint: usize,
        /// What it multiplies.
        law: Law,
    },
}

/// A standard parameter: its name, its value in the model file, what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// `XX1`, `MZ3`, `Ia2`, `FV1`, `FCn4`…
    pub name: String,
    /// Its value for the model.
    pub value: f64,
    /// What it is.
    pub kind: Kind,
}

/// The ten of a body, in [`INERTIAL`] order: inertia about its frame's origin
/// (`I_c + m (|c|² 1 − c cᵀ)`), first moment `m c`, mass.
fn ten(b: &Inertial) -> [f64; 10] {
    let c = b.com;
    let io = b.inertia + (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * b.mass;
    [
        io[(0, 0)],
        io[(0, 1)],
        io[(0, 2)],
        io[(1, 1)],
        io[(1, 2)],
        io[(2, 2)],
        b.mass * c.x,
        b.mass * c.y,
        b.mass * c.z,
        b.mass,
    ]
}

/// The standard parameters of `robot`, in order: a floating base's ten, then per chain
/// link its ten and (for an independent joint) `Ia` and, with `friction`, the friction
/// coefficients.
pub fn standard(robot: &Robot, friction: bool) -> Vec<Parameter> {
    let asymmetric = friction && asymmetric(robot);
    let laws: &[Law] = match (friction, asymmetric) {
        (false, _) => &[],
        (true, false) => &[Law::Viscous, Law::Coulomb],
        (true, true) => &[Law::ViscousPos, Law::ViscousNeg, Law::CoulombPos, Law::CoulombNeg],
    };
    let mut out = Vec::new();
    if let Some(b) = &robot.floating {
        for (which, (name, value)) in INERTIAL.iter().zip(ten(b)).enumerate() {
            out.push(Parameter { name: format!("{name}0"), value, kind: Kind::Base { which } });
        }
    }
    let mut k = 0;
    for (i, j) in robot.joints.iter().enumerate() {
        for (which, (name, value)) in INERTIAL.iter().zip(ten(&j.body)).enumerate() {
            out.push(Parameter {
                name: format!("{name}{}", i + 1),
                value,
                kind: Kind::Inertial { link: i, which },
            });
        }
        if j.mimic.is_some() {
            continue;
        }
        let (gear, jm) = j.motor.as_ref().map_or((0.0, 0.0), |m| (m.gear, m.jm));
        out.push(Parameter {
            name: format!("Ia{}", k + 1),
            value: gear * gear * jm,
            kind: Kind::Armature { joint: k },
        });
        for &law in laws {
            let g = if gear != 0.0 { gear } else { 1.0 };
            out.push(Parameter {
                name: format!("{}{}", law_name(law), k + 1),
                value: j.friction.map_or(0.0, |f| friction_value(law, g, f.viscous, f.coulomb)),
                kind: Kind::Friction { joint: k, law },
            });
        }
        k += 1;
    }
    out
}

fn law_name(law: Law) -> &'static str {
    match law {
        Law::Viscous => "FV",
        Law::Coulomb => "FC",
        Law::ViscousPos => "FVp",
        Law::ViscousNeg => "FVn",
        Law::CoulombPos => "FCp",
        Law::CoulombNeg => "FCn",
    }
}

/// True when some joint's friction differs by direction.
fn asymmetric(robot: &Robot) -> bool {
    robot
        .joints
        .iter()
        .filter_map(|j| j.friction)
        .any(|f| f.viscous.pos != f.viscous.neg || f.coulomb.pos.abs() != f.coulomb.neg.abs())
}

/// The link-side coefficient of motor friction (`B w + Tc` with `Tc` by direction of `w`)
/// for gear `g`: link velocity `u > 0` turns the motor in the direction of `sign(g)`.
fn friction_value(law: Law, g: f64, viscous: Directional, coulomb: Directional) -> f64 {
    let (fwd, back) = if g > 0.0 { (true, false) } else { (false, true) };
    let side = |d: Directional, positive: bool| if positive { d.pos } else { d.neg };
    match law {
        Law::Viscous => g * g * 0.5 * (viscous.pos + viscous.neg),
        Law::Coulomb => g.abs() * 0.5 * (coulomb.pos - coulomb.neg),
        Law::ViscousPos => g * g * side(viscous, fwd),
        Law::ViscousNeg => g * g * side(viscous, back),
        Law::CoulombPos => g * side(coulomb, fwd),
        Law::CoulombNeg => g * side(coulomb, back),
    }
}

/// `r_k`: row `k` of the gear matrix over its diagonal (`e_k` without a motor).
pub fn motor_rows(robot: &Robot) -> Vec<Vec<f64>> {
    let g = robot.gear_matrix();
    let n = robot.dof();
    (0..n)
        .map(|k| {
            let d = g[(k, k)];
            (0..n)
                .map(|j| {
                    if d != 0.0 {
                        g[(k, j)] / d
                    } else if j == k {
                        1.0
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect()
}
