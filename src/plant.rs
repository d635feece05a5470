//! What the CLI's simulation commands share: the generated Puma as a runtime type, the
//! Puma model compiled in, and a model joint's drive in the runtime's terms.

use symdyn_compiler::Robot;
use symdyn_runtime::{Drive, Friction};

use crate::Error;

/// The committed generated Puma 560 crate as a `Dynamics<6>` type.
pub(crate) struct Puma;
symdyn_runtime::impl_dynamics!(Puma, puma560);

/// `robots/puma560.yaml`, compiled in so the commands run from anywhere.
pub(crate) const PUMA_MODEL: &str = include_str!("../robots/puma560.yaml");

/// Joint `j`'s motor, amplifier and friction from the model.
pub(crate) fn drive(robot: &Robot, j: usize) -> Result<Drive, Error> {
    let joint = &robot.joints[j];
    let m = joint
        .motor
        .ok_or_else(|| Error::msg(format!("joint {} has no motor in the model", j + 1)))?;
    let need = |v: Option<f64>, what: &str| {
        v.ok_or_else(|| {
            Error::msg(format!(
                "joint {}'s motor gives no {what}, which the servo models need",
                j + 1
            ))
        })
    };
    let friction = joint.friction.map_or(Friction::NONE, |f| Friction {
        b_pos: f.viscous.pos,
        b_neg: f.viscous.neg,
        tc_pos: f.coulomb.pos,
        tc_neg: f.coulomb.neg,
        ts_pos: f.stiction.pos,
        ts_neg: f.stiction.neg,
    });
    Ok(Drive {
        jm: m.jm,
        gear: m.gear,
        km: need(m.km, "Km")?,
        rm: need(m.rm, "Rm")?,
        ki: need(m.ki, "Ki")?,
        imax: need(m.imax, "imax")?,
        vmax: need(m.vmax, "vmax")?,
        encoder: m.encoder.unwrap_or(0) as f64,
        friction,
    })
}
