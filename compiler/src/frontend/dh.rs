//! The DH YAML front end (`../shared/spec/model-format.md`): decode, validate, lower.
//!
//! Links are numbered in the file's order from 1; a link's `parent` (default: the link
//! before) must come before it, so joint `i` of the model is link `i + 1` and its parent
//! joint is the parent link's number − 1 (`None` for the base, 0). `flip` negates the joint
//! axis and the offset: the DH variable becomes `−q + θ` (or `−q + d`), the Robotics
//! Toolbox's `flip`, with no change to the model.
//!
//! Lowering, with `Cᵢ = Tx(aᵢ)·Rx(αᵢ)` and `p` the parent link:
//! - standard DH, `ₚAᵢ = Rz(θᵢ+q)·Tz(dᵢ)·Cᵢ` from the parent's DH frame: joint `i` has origin
//!   `Cₚ·Tz(dᵢ)` (revolute) or `Cₚ·Rz(θᵢ)` (prismatic; `Cₚ` the identity on the base),
//!   motion about/along z; the body frame is the DH frame before `Cᵢ`, so the link's
//!   inertials are moved through `Cᵢ`, and `Cₙ` of the last link (the tip) joins the tool
//!   transform — on a tree, each child of link `i` takes `Cᵢ` into its origin, and a leaf
//!   other than the tip keeps its `Cᵢ` only in its inertials;
//! - modified DH, `ₚAᵢ = Rz(γᵢ)·Tz(bᵢ)·Rx(αᵢ)·Tx(aᵢ)·Rz(θᵢ+q)·Tz(dᵢ)` (Khalil–Kleinfinger;
//!   without `gamma`/`b` Craig's step, row `i` holding `aᵢ₋₁`, `αᵢ₋₁`): origin
//!   `Rz(γ)·Tz(b)·Rx(α)·Tx(a)·Tz(d)` (revolute) or `Rz(γ)·Tz(b)·Rx(α)·Tx(a)·Rz(θ)`
//!   (prismatic), `Rz(γ)·Tz(b)` left out when both are zero; the body frame is the MDH
//!   frame, inertials unchanged.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};

use super::bounds::{
    ACCELERATION, ANGLE, Bound, ELECTRICAL, GEAR, GRAVITY, INERTIA, LENGTH, MASS, RATIO, SPEED,
    TORQUE, VISCOUS,
};
use super::pose::{rx, rz, tx, tz, xyz_rpy};
use crate::error::ModelError;
use crate::model::{
    Convention, Coupling, Cull, Directional, Frame, Friction, Inertial, Joint, JointKind, Limits,
    Motor, Pose, Robot,
};
use crate::yaml::{self, Cursor, NodeKind};

type Reader = fn(&Cursor<'_>) -> Result<f64, ModelError>;

/// Most links a model may have.
pub(crate) const MAX_LINKS: usize = 32;

const TOP: &[&str] = &[
    "name",
    "description",
    "convention",
    "gravity",
    "base",
    "tool",
    "links",
    "coupling",
    "cull",
    "payload",
];
const LINK: &[&str] = &[
    "name", "parent", "joint", "a", "alpha", "d", "theta", "gamma", "b", "flip", "mass", "com",
    "inertia", "motor", "friction", "limits",
];
const MOTOR: &[&str] = &["Jm", "G", "Km", "Rm", "Lm", "Ki", "imax", "vmax", "encoder"];
const FRICTION: &[&str] = &["viscous", "coulomb", "stiction", "B", "Tc"];
const LIMITS: &[&str] = &["q", "qd", "qdd", "torque"];

/// One link as written, before lowering.
struct DhLink {
    name: String,
    /// The parent joint's index (the parent link's number − 1), `None` on the base.
    parent: Option<usize>,
    kind: JointKind,
    a: f64,
    alpha: f64,
    d: f64,
    theta: f64,
    /// Khalil's `γ` and `b` (modified DH only; zero when absent).
    gamma: f64,
    b: f64,
    /// Whether the joint moves the other way (`−q + θ`, `−q + d`).
    flip: bool,
    body: Inertial,
    motor: Option<Motor>,
    friction: Option<Friction>,
    limits: Limits,
}

pub(crate) fn load(
    text: &str,
    file: &Path,
    warnings: &mut Vec<ModelError>,
) -> Result<Robot, ModelError> {
    let root = yaml::parse(text).map_err(|e| {
        ModelError::new(file, e.path, "valid YAML", format!("a syntax error: {}", e.message))
            .at(e.span)
    })?;
    let Some(root) = root else {
        return Err(ModelError::new(file, "", "a robot model (a mapping)", "an empty document"));
    };
    let top = Cursor::root(&root, file);
    let f = top.fields(TOP)?;

    let name_at = f.require("name")?;
    let name = name_at.text()?.to_string();
    if !valid_name(&name) {
        return Err(name_at.error("a name matching [a-z][a-z0-9_]*", format!("{name:?}")));
    }
    let description = f.get("description").map(|c| c.text().map(str::to_string)).transpose()?;
    let conv_at = f.require("convention")?;
    let convention = match conv_at.text()? {
        "standard" => Convention::Standard,
        "modified" => Convention::Modified,
        other => {
            return Err(conv_at.error("`standard` or `modified`", format!("{other:?}")));
        }
    };
    let gravity = match f.get("gravity") {
        Some(c) => vec3(&c, number, &GRAVITY)?,
        None => Vector3::new(0.0, 0.0, -9.81),
    };
    // `base: floating` puts a free-flyer between the world and frame 0 (massless: the
    // links carry the mass); otherwise `base` is frame 0's pose.
    let (base, floating) = match f.get("base") {
        Some(c) if c.text().is_ok() => match c.text()? {
            "floating" => (Pose::identity(), Some(crate::model::Inertial::zero())),
            other => {
                return Err(c.error("a pose {xyz, rpy}, or `floating`", format!("{other:?}")));
            }
        },
        Some(c) => (pose(&c)?, None),
        None => (Pose::identity(), None),
    };
    let tool = f.get("tool").map(|c| pose(&c)).transpose()?.unwrap_or_else(Pose::identity);

    let links_at = f.require("links")?;
    let items = links_at.items()?;
    if items.is_empty() || items.len() > MAX_LINKS {
        return Err(links_at
            .error(format!("between 1 and {MAX_LINKS} links"), format!("{} links", items.len())));
    }
    let mut links: Vec<DhLink> = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let at = links_at.item(item, i);
        let l = link(&at, i, items.len(), convention)?;
        // The joint axis in the frame the inertia is written in: z_(i-1) seen from the
        // standard DH frame i, or z_i itself for modified DH.
        let axis = match convention {
            Convention::Modified => Vector3::z(),
            _ => Vector3::new(0.0, l.alpha.sin(), l.alpha.cos()),
        };
        if let Some(c) = at.fields(LINK)?.get("inertia") {
            warnings.extend(nonphysical(&c, &l.body.inertia, Some(&axis)));
        }
        if let Some(j) = links.iter().position(|o| o.name == l.name) {
            return Err(
                at.error("a unique link name", format!("{:?}, the name of links[{j}] too", l.name))
            );
        }
        links.push(l);
    }
    let n = links.len();

    let payload = f.get("payload").map(|c| inertial_block(&c)).transpose()?;
    if let (Some(p), Some(c)) = (&payload, f.get("payload"))
        && let Some(c) = c.fields(&["mass", "com", "inertia"])?.get("inertia")
    {
        warnings.extend(nonphysical(&c, &p.inertia, None));
    }
    let coupling = f.get("coupling").map(|c| coupling(&c, &links)).transpose()?;
    let cull = f.get("cull").map(|c| cull(&c, n)).transpose()?;

    let (joints, tool, constant) = lower(convention, links, payload, tool);
    let frames = frames(&joints, &constant, &tool);
    Ok(Robot {
        name,
        description,
        convention,
        world: "the model's world frame (`base` places frame 0 in it)".into(),
        gravity,
        base,
        floating,
        tool,
        joints,
        frames,
        coupling,
        cull,
    })
}

/// `base`, each link's DH frame (its body's frame then `C_i`, the constant part of standard
/// DH), and `tool` on the last link; a name a link already has gets `_frame` after it.
fn frames(joints: &[Joint], constant: &[Pose], tool: &Pose) -> Vec<Frame> {
    let taken = |name: &str| joints.iter().any(|j| j.name == name);
    let name = |n: &str| if taken(n) { format!("{n}_frame") } else { n.to_string() };
    let mut frames =
        vec![Frame { name: name("base"), body: None, placement: Pose::identity(), parent: None }];
    for (i, (j, c)) in joints.iter().zip(constant).enumerate() {
        frames.push(Frame {
            name: j.name.clone(),
            body: Some(i),
            placement: *c,
            parent: Some(j.parent.map_or(0, |p| p + 1)),
        });
    }
    if let Some(last) = joints.len().checked_sub(1) {
        frames.push(Frame {
            name: name("tool"),
            body: Some(last),
            placement: *tool,
            parent: Some(last + 1),
        });
    }
    frames
}

fn lower(
    convention: Convention,
    links: Vec<DhLink>,
    payload: Option<Inertial>,
    tool: Pose,
) -> (Vec<Joint>, Pose, Vec<Pose>) {
    let n = links.len();
    let mut joints = Vec::with_capacity(n);
    // C_i of every link so far, for standard DH (the identity for modified DH): the constant
    // part from each link's body frame to its DH frame, which its children start from.
    let mut constant: Vec<Pose> = Vec::with_capacity(n);
    for (i, l) in links.into_iter().enumerate() {
        let mut body = l.body;
        if i + 1 == n
            && let Some(p) = &payload
        {
            body = body.combined(p);
        }
        let (origin, body, c) = match convention {
            Convention::Standard => {
                let c = tx(l.a) * rx(l.alpha);
                let from = l.parent.map_or_else(Pose::identity, |p| constant[p]);
                let origin = match l.kind {
                    JointKind::Revolute => from * tz(l.d),
                    JointKind::Prismatic => from * rz(l.theta),
                };
                (origin, body.transformed(&c), c)
            }
            _ => {
                let origin = match l.kind {
                    JointKind::Revolute => rx(l.alpha) * tx(l.a) * tz(l.d),
                    JointKind::Prismatic => rx(l.alpha) * tx(l.a) * rz(l.theta),
                };
                let origin = if l.gamma != 0.0 || l.b != 0.0 {
                    rz(l.gamma) * tz(l.b) * origin
                } else {
                    origin
                };
                (origin, body, Pose::identity())
            }
        };
        constant.push(c);
        // Flipped: Rot(−z, q − θ) = Rot(z, θ − q), and Tz along −z likewise.
        let (axis, offset) = if l.flip {
            (-Vector3::z_axis(), -offset(&l))
        } else {
            (Vector3::z_axis(), offset(&l))
        };
        joints.push(Joint {
            name: l.name,
            kind: l.kind,
            parent: l.parent,
            origin,
            axis,
            offset,
            body,
            motor: l.motor,
            friction: l.friction,
            limits: l.limits,
            mimic: None,
        });
    }
    // The tip is the last link: its C_n joins the tool.
    let last = constant.last().copied().unwrap_or_else(Pose::identity);
    (joints, last * tool, constant)
}

fn offset(l: &DhLink) -> f64 {
    match l.kind {
        JointKind::Revolute => l.theta,
        JointKind::Prismatic => l.d,
    }
}

/// `[a-z][a-z0-9_]*`: the names a model (and a generated crate) may take.
pub fn valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars.next().is_some_and(|c| c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

/// The number `read` takes from `c`, refused beyond `bound` (at `c`'s position).
fn bounded(c: &Cursor<'_>, read: Reader, bound: &Bound) -> Result<f64, ModelError> {
    let v = read(c)?;
    bound.check(v).map_err(|(expected, found)| c.error(expected, found))
}

/// The three numbers `read` takes from the list at `c`, each within `bound`.
fn vec3(c: &Cursor<'_>, read: Reader, bound: &Bound) -> Result<Vector3<f64>, ModelError> {
    let items = c.items_exact(3)?;
    let mut v = Vector3::zeros();
    for (i, item) in items.iter().enumerate() {
        v[i] = bounded(&c.item(item, i), read, bound)?;
    }
    Ok(v)
}

/// The value of `key` in `f`, read by `read` within `bound`, if present.
fn field(
    f: &yaml::Fields<'_>,
    key: &str,
    read: Reader,
    bound: &Bound,
) -> Result<Option<f64>, ModelError> {
    f.get(key).map(|c| bounded(&c, read, bound)).transpose()
}

/// The value of `key` in `f`, read by `read` within `bound`; an error if absent.
fn required(
    f: &yaml::Fields<'_>,
    key: &str,
    read: Reader,
    bound: &Bound,
) -> Result<f64, ModelError> {
    bounded(&f.require(key)?, read, bound)
}

fn number(c: &Cursor<'_>) -> Result<f64, ModelError> {
    c.number()
}

fn non_negative(c: &Cursor<'_>) -> Result<f64, ModelError> {
    c.non_negative()
}

fn positive(c: &Cursor<'_>) -> Result<f64, ModelError> {
    c.positive()
}

fn angle(c: &Cursor<'_>) -> Result<f64, ModelError> {
    c.angle()
}

fn pose(c: &Cursor<'_>) -> Result<Pose, ModelError> {
    let f = c.fields(&["xyz", "rpy"])?;
    let xyz = f.get("xyz").map(|c| vec3(&c, number, &LENGTH)).transpose()?;
    let rpy = f.get("rpy").map(|c| vec3(&c, angle, &ANGLE)).transpose()?;
    Ok(xyz_rpy(xyz.unwrap_or_else(Vector3::zeros), rpy.unwrap_or_else(Vector3::zeros)))
}

/// Link `i` (0-based) of `n`, in a file of `convention`.
fn link(c: &Cursor<'_>, i: usize, n: usize, convention: Convention) -> Result<DhLink, ModelError> {
    let f = c.fields(LINK)?;
    let name = match f.get("name") {
        Some(n) => n.text()?.to_string(),
        None => format!("link{}", i + 1),
    };
    let parent = match f.get("parent") {
        Some(p) => parent(&p, i, n)?,
        None => i.checked_sub(1),
    };
    let joint_at = f.require("joint")?;
    let kind = match joint_at.text()? {
        "revolute" => JointKind::Revolute,
        "prismatic" => JointKind::Prismatic,
        other => return Err(joint_at.error("`revolute` or `prismatic`", format!("{other:?}"))),
    };
    let length = |key: &str| field(&f, key, number, &LENGTH).map(|v| v.unwrap_or(0.0));
    let ang = |key: &str| field(&f, key, angle, &ANGLE).map(|v| v.unwrap_or(0.0));
    let a = length("a")?;
    let alpha = ang("alpha")?;
    let d = length("d")?;
    let theta = ang("theta")?;
    if convention == Convention::Standard
        && let Some(k) = ["gamma", "b"].into_iter().find(|k| f.get(k).is_some())
    {
        let at = f.get(k).expect("present");
        return Err(at.error(
            format!(
                "`{k}` only in a modified-DH file (`convention: modified`, the \
                 Khalil–Kleinfinger notation for trees)"
            ),
            format!("`{k}` in a standard-DH file"),
        ));
    }
    let gamma = ang("gamma")?;
    let b = length("b")?;
    let flip = f.get("flip").map(|c| boolean(&c)).transpose()?.unwrap_or(false);
    let body = inertial(&f)?;
    let motor = f.get("motor").map(|c| motor(&c)).transpose()?;
    let friction = f.get("friction").map(|c| friction(&c)).transpose()?;
    let limits = f.get("limits").map(|c| limits(&c, kind)).transpose()?.unwrap_or_default();
    Ok(DhLink {
        name,
        parent,
        kind,
        a,
        alpha,
        d,
        theta,
        gamma,
        b,
        flip,
        body,
        motor,
        friction,
        limits,
    })
}

/// The `parent` of link `i` (0-based) of `n`: a link number from 0 (the base) to `i` (the
/// link before), as the parent joint's index.
fn parent(c: &Cursor<'_>, i: usize, n: usize) -> Result<Option<usize>, ModelError> {
    let expected = || {
        if i == 0 {
            "0, the base (the first link has no link before it to hang from)".to_string()
        } else {
            format!(
                "a link number from 0 to {i} (0 = the base; links count from 1, and a parent \
                 comes before its children in `links`)"
            )
        }
    };
    let NodeKind::Scalar { text, quoted: false } = &c.node.kind else {
        return Err(c.error(expected(), c.describe()));
    };
    let Ok(p) = text.trim().parse::<u64>() else {
        return Err(c.error(expected(), c.describe()));
    };
    let own = i as u64 + 1;
    if p >= own {
        let found = if p == own {
            format!("`{p}`, this link itself")
        } else if p <= n as u64 {
            format!("`{p}`, a link after this one")
        } else {
            format!("`{p}`, but the file has {n} links")
        };
        return Err(c.error(expected(), found));
    }
    Ok((p as usize).checked_sub(1))
}

/// `true` or `false`.
fn boolean(c: &Cursor<'_>) -> Result<bool, ModelError> {
    match &c.node.kind {
        NodeKind::Scalar { text, quoted: false } => match text.trim() {
            "true" | "True" | "TRUE" => Ok(true),
            "false" | "False" | "FALSE" => Ok(false),
            _ => Err(c.error("`true` or `false`", c.describe())),
        },
        _ => Err(c.error("`true` or `false`", c.describe())),
    }
}

/// `mass`, `com`, `inertia` of a link or payload mapping.
fn inertial(f: &yaml::Fields<'_>) -> Result<Inertial, ModelError> {
    let mass = field(f, "mass", non_negative, &MASS)?.unwrap_or(0.0);
    let com = f.get("com").map(|c| vec3(&c, number, &LENGTH)).transpose()?;
    let com = com.unwrap_or_else(Vector3::zeros);
    let inertia = f.get("inertia").map(|c| inertia(&c)).transpose()?.unwrap_or_else(Matrix3::zeros);
    Ok(Inertial { mass, com, inertia })
}

/// A warning for an inertia no rigid body has (its principal moments break the triangle
/// inequality), except the classic partial entry whose only non-zero moment is about the
/// joint `axis`, where only that moment matters (the Puma's link 1).
fn nonphysical(
    c: &Cursor<'_>,
    inertia: &Matrix3<f64>,
    axis: Option<&Vector3<f64>>,
) -> Option<ModelError> {
    let moments = inertia.symmetric_eigenvalues();
    let (a, b, cc) = super::triangle_violation(&moments)?;
    if let Some(k) = axis {
        let about = (k.transpose() * inertia * k)[0];
        let rest = inertia - k * k.transpose() * about;
        if rest.abs().max() <= 1e-12 * about.abs() {
            return None;
        }
    }
    Some(c.error(
        "principal moments obeying the triangle inequality, as every rigid body's do",
        format!(
            "principal moments {}, {} and {} kg·m² ({} + {} < {}); the model is used as written",
            super::short(a),
            super::short(b),
            super::short(cc),
            super::short(a),
            super::short(b),
            super::short(cc)
        ),
    ))
}

fn inertial_block(c: &Cursor<'_>) -> Result<Inertial, ModelError> {
    inertial(&c.fields(&["mass", "com", "inertia"])?)
}

/// `[Ixx, Iyy, Izz, Ixy, Iyz, Ixz]` or a 3×3 matrix; symmetric positive semi-definite.
fn inertia(c: &Cursor<'_>) -> Result<Matrix3<f64>, ModelError> {
    let items = c.items()?;
    let m = match items.len() {
        6 => {
            let mut v = [0.0; 6];
            for (k, item) in items.iter().enumerate() {
                v[k] = bounded(&c.item(item, k), number, &INERTIA)?;
            }
            let [xx, yy, zz, xy, yz, xz] = v;
            Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
        }
        3 if items.iter().all(|r| matches!(r.kind, NodeKind::Seq(_))) => {
            let mut m = Matrix3::zeros();
            for (r, row) in items.iter().enumerate() {
                let row = c.item(row, r);
                for (k, item) in row.items_exact(3)?.iter().enumerate() {
                    m[(r, k)] = bounded(&row.item(item, k), number, &INERTIA)?;
                }
            }
            let scale = m.abs().max().max(f64::MIN_POSITIVE);
            if (m - m.transpose()).abs().max() > 1e-12 * scale {
                return Err(c.error("a symmetric inertia matrix", "a non-symmetric matrix"));
            }
            m
        }
        _ => {
            return Err(c.error(
                "six numbers [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] or a 3x3 matrix",
                c.describe(),
            ));
        }
    };
    if let Some(min) = super::negative_moment(&m) {
        return Err(c.error(
            "a positive semi-definite inertia (all principal moments >= 0)",
            format!("a principal moment of {min:e} kg·m²"),
        ));
    }
    Ok(m)
}

fn motor(c: &Cursor<'_>) -> Result<Motor, ModelError> {
    let f = c.fields(MOTOR)?;
    let opt = |key: &str, read: Reader| field(&f, key, read, &ELECTRICAL);
    let gear_at = f.require("G")?;
    let gear = bounded(&gear_at, number, &GEAR)?;
    if gear == 0.0 {
        return Err(gear_at.error("a non-zero gear ratio", "0"));
    }
    let encoder = match f.get("encoder") {
        Some(e) => {
            let n = e.count()?;
            if n == 0 {
                return Err(e.error("a positive count", "0"));
            }
            Some(n)
        }
        None => None,
    };
    Ok(Motor {
        jm: required(&f, "Jm", non_negative, &INERTIA)?,
        gear,
        km: opt("Km", positive)?,
        rm: opt("Rm", non_negative)?,
        lm: opt("Lm", non_negative)?,
        ki: opt("Ki", number)?,
        imax: opt("imax", positive)?,
        vmax: opt("vmax", positive)?,
        encoder,
    })
}

fn friction(c: &Cursor<'_>) -> Result<Friction, ModelError> {
    let f = c.fields(FRICTION)?;
    let long = ["viscous", "coulomb", "stiction"].iter().any(|k| f.has(k));
    let short = ["B", "Tc"].iter().any(|k| f.has(k));
    if long && short {
        return Err(c.error(
            "either the long form (viscous, coulomb, stiction) or the short form (B, Tc)",
            "keys of both forms",
        ));
    }
    let zero = Directional { pos: 0.0, neg: 0.0 };
    let (viscous, coulomb, stiction) = if short {
        let b = field(&f, "B", non_negative, &VISCOUS)?.unwrap_or(0.0);
        let tc = match f.get("Tc") {
            Some(t) => {
                let items = t.items_exact(2)?;
                let at = |k: usize| bounded(&t.item(&items[k], k), number, &TORQUE);
                signed_pair(&t, at(0)?, at(1)?)?
            }
            None => zero,
        };
        (Directional { pos: b, neg: b }, tc, None)
    } else {
        let viscous = match f.get("viscous") {
            Some(v) => {
                let vf = v.fields(&["pos", "neg"])?;
                Directional {
                    pos: required(&vf, "pos", non_negative, &VISCOUS)?,
                    neg: required(&vf, "neg", non_negative, &VISCOUS)?,
                }
            }
            None => zero,
        };
        let coulomb = f.get("coulomb").map(|c| directional(&c)).transpose()?.unwrap_or(zero);
        let stiction = f.get("stiction").map(|c| directional(&c)).transpose()?;
        (viscous, coulomb, stiction)
    };
    Ok(Friction { viscous, coulomb, stiction: stiction.unwrap_or(coulomb) })
}

/// `{pos, neg}` signed as measured: `pos >= 0`, `neg <= 0`.
fn directional(c: &Cursor<'_>) -> Result<Directional, ModelError> {
    let f = c.fields(&["pos", "neg"])?;
    signed_pair(c, required(&f, "pos", number, &TORQUE)?, required(&f, "neg", number, &TORQUE)?)
}

fn signed_pair(c: &Cursor<'_>, pos: f64, neg: f64) -> Result<Directional, ModelError> {
    if pos < 0.0 || neg > 0.0 {
        return Err(c.error(
            "friction torques signed as measured (pos >= 0, neg <= 0)",
            format!("pos = {pos}, neg = {neg}"),
        ));
    }
    Ok(Directional { pos, neg })
}

fn limits(c: &Cursor<'_>, kind: JointKind) -> Result<Limits, ModelError> {
    let f = c.fields(LIMITS)?;
    let q = match f.get("q") {
        Some(qc) => {
            let items = qc.items_exact(2)?;
            let read = |k: usize| {
                let item = qc.item(&items[k], k);
                match kind {
                    JointKind::Revolute => bounded(&item, angle, &ANGLE),
                    JointKind::Prismatic => bounded(&item, number, &LENGTH),
                }
            };
            let (lo, hi) = (read(0)?, read(1)?);
            if lo > hi {
                return Err(qc.error("limits [min, max] with min <= max", format!("[{lo}, {hi}]")));
            }
            Some((lo, hi))
        }
        None => None,
    };
    Ok(Limits {
        q,
        qd: field(&f, "qd", positive, &SPEED)?,
        qdd: field(&f, "qdd", positive, &ACCELERATION)?,
        torque: field(&f, "torque", positive, &TORQUE)?,
    })
}

fn coupling(c: &Cursor<'_>, links: &[DhLink]) -> Result<Coupling, ModelError> {
    let f = c.fields(&["G45", "G46", "G56"])?;
    if links.len() < 6 {
        return Err(c.error(
            "a robot with at least 6 joints (coupling relates joints 4, 5 and 6)",
            format!("{} joints", links.len()),
        ));
    }
    if let Some(j) = (3..6).find(|&j| links[j].motor.is_none()) {
        return Err(c.error(
            "motors on joints 4, 5 and 6 (coupling multiplies their gear ratios)",
            format!("no motor on joint {}", j + 1),
        ));
    }
    let num = |key: &str| field(&f, key, number, &RATIO).map(|v| v.unwrap_or(0.0));
    Ok(Coupling { g45: num("G45")?, g46: num("G46")?, g56: num("G56")? })
}

fn cull(c: &Cursor<'_>, n: usize) -> Result<Cull, ModelError> {
    let f = c.fields(&["default", "joints"])?;
    let fraction = |c: &Cursor<'_>| {
        let v = c.number()?;
        if !(0.0..=1.0).contains(&v) {
            return Err(c.error("a fraction between 0 and 1", format!("{v}")));
        }
        Ok(v)
    };
    let default = f.get("default").map(|c| fraction(&c)).transpose()?.unwrap_or(0.05);
    let mut joints = std::collections::BTreeMap::new();
    if let Some(jc) = f.get("joints") {
        let NodeKind::Map(entries) = &jc.node.kind else {
            return Err(jc.error("a mapping of joint number to threshold", jc.describe()));
        };
        for (key, value) in entries {
            let kc = jc.with(key, jc.path().to_string());
            let j = kc.count()?;
            if j == 0 || j as usize > n {
                return Err(kc.error(format!("a joint number from 1 to {n}"), kc.describe()));
            }
            let vc = jc.with(value, format!("{}.{j}", jc.path()));
            if joints.insert(j as usize, fraction(&vc)?).is_some() {
                return Err(kc.error("each joint number once", format!("joint {j} again")));
            }
        }
    }
    Ok(Cull { default, joints })
}
