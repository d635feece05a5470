//! The URDF front end: the kinematic tree below a base link, or the part of it that
//! supports chosen tip links.
//!
//! `xml.rs` reads the dynamics' subset of the document (with positions); this file turns
//! the link tree into the model's tree of moving joints:
//! - The world frame is the **root link's** frame, gravity `[0, 0, −9.81]` in it (the URDF,
//!   ROS and Pinocchio convention). A `--base` below the root must hang from it by fixed
//!   joints only; their transform becomes the model's `base` pose.
//! - **Which joints.** Without `--tip`, every moving joint below the base (as Pinocchio's
//!   `buildModelFromUrdf` loads the tree). With `--tip LINK` (repeatable), the joints that
//!   support those links: the ones on the way from the base to each tip. Every other joint
//!   below the base is locked at its zero position and its subtree merged into the body it
//!   hangs from, as Pinocchio's `buildReducedModel` locks joints at the reference
//!   configuration. One `--tip` is a serial chain.
//! - **Numbering.** Depth-first from the base, a parent before its children; the children of
//!   a link in the order their joints appear in the file (a joint reached through fixed
//!   joints takes the place of the first fixed joint on the way to it), so every subtree is
//!   a contiguous run. `Joint::parent` is the nearest moving ancestor (`None`: the base).
//! - Fixed joints are merged away, on each branch: a body reached through fixed joints
//!   becomes part of the moving body before it (or of the ground, before the first moving
//!   joint of its branch, where its inertial data never reaches the torques and is not read),
//!   and its transform joins the origin of each moving joint below it (or the tool
//!   transform). A fixed branch that leads to no moving joint (and is not the tool's) is
//!   merged whole, as a locked branch is.
//! - **The tool** (`Robot::tool`, from the last joint's body, [`Robot::tip`]): with `--tip`,
//!   the fixed transform to the tip link in that body (the body of the last joint always
//!   holds one; when it holds several, the one given last). Without `--tip`, the fixed
//!   transform to the body's deepest link (in fixed joints from the body's own link) when
//!   one is deepest, else the identity: a chain ending in `tool0` keeps its tool; a body
//!   with two fixed branches of the same depth names none.
//! - A `<mimic>` joint follows its leader, `q = m·q_leader + offset`, on its own branch or
//!   another (before or after it in the numbering). The leader is a moving joint of the
//!   model that is itself no follower, of the follower's kind (a revolute follower with
//!   `m = ±1`); a follower whose leader is locked, or a locked joint merged into a moving
//!   body whose leader moves, is an error at its `<mimic>`.
//! - At most `MAX_LINKS` (32) moving joints, followers included, counted before building.
//! - Inertial data that enters the dynamics is checked: mass ≥ 0, inertia positive
//!   semi-definite and (unless `allow_nonphysical`) its principal moments obeying the
//!   triangle inequality, as no rigid body can break it.

mod xml;

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Unit, Vector3};

use super::pose::xyz_rpy;
use crate::error::ModelError;
use crate::model::{Convention, Frame, Inertial, Joint, JointKind, Limits, Mimic, Pose, Robot};
use xml::{Document, JointType, Origin};

struct Tree<'a> {
    doc: &'a Document,
    file: &'a Path,
    allow_nonphysical: bool,
    link: HashMap<&'a str, usize>,
    /// For each link, the joint whose child it is.
    parent_joint: Vec<Option<usize>>,
    /// For each link, the joints of which it is the parent, in file order.
    child_joints: Vec<Vec<usize>>,
}

/// Which URDF joints the model is built along (the rest below the base are locked and
/// merged), and the link that names the tool, when one is known before building.
struct Selected {
    kept: Vec<bool>,
    tool: Option<usize>,
}

/// A link of the model's tree: the body it is part of (a model joint, `None` for the
/// ground) and its pose in that body's frame.
struct Placed {
    link: usize,
    body: Option<usize>,
    pose: Pose,
}

/// The model's joints, each with its URDF `<mimic>`, where every kept link went, and the
/// base link's body (with everything fixed or locked to it; read for a floating base only).
struct Built<'a> {
    joints: Vec<Joint>,
    leaders: Vec<Option<&'a xml::MimicElement>>,
    placed: Vec<Placed>,
    ground: Inertial,
}

fn pose(o: &Origin) -> Pose {
    xyz_rpy(o.xyz, o.rpy)
}

pub(crate) fn load(
    text: &str,
    file: &Path,
    sel: &super::ChainSelection,
    warnings: &mut Vec<ModelError>,
) -> Result<Robot, ModelError> {
    let doc = xml::read(text, file)?;
    let err =
        |path: String, expected: &str, found: String| ModelError::new(file, path, expected, found);
    let tree = Tree::new(&doc, file, sel.allow_nonphysical)?;
    let root = tree.root()?;

    let base = match &sel.base {
        Some(b) => tree.find(b, "--base")?,
        None => root,
    };
    let base_pose = tree.mount(base)?;
    let mut tips = Vec::new();
    for t in &sel.tips {
        let l = tree.find(t, "--tip")?;
        if !tips.contains(&l) {
            tips.push(l);
        }
    }
    let selected = if tips.is_empty() { tree.whole(base)? } else { tree.supporting(base, &tips)? };
    // Counted before building: a file of a million joints is refused as quickly as any.
    let moving = (doc.joints.iter().zip(&selected.kept))
        .filter(|(j, kept)| **kept && j.kind != JointType::Fixed)
        .count();
    if moving > super::dh::MAX_LINKS {
        return Err(err(
            String::new(),
            &format!("at most {} moving joints", super::dh::MAX_LINKS),
            format!("{moving}"),
        ));
    }
    let Built { mut joints, leaders, placed, ground } =
        tree.build(base, &selected.kept, sel.floating)?;
    let Some(last) = joints.len().checked_sub(1) else {
        unreachable!("the selection holds a moving joint")
    };
    let in_last = |l: usize| placed.iter().find(|p| p.link == l && p.body == Some(last));
    let tool_link = match selected.tool {
        Some(l) => in_last(l),
        None => tips.iter().rev().find_map(|&t| in_last(t)),
    };
    let tool = tool_link.map_or_else(Pose::identity, |p| p.pose);
    tree.mimics(&mut joints, &leaders)?;
    let frames = tree.frames(base, &placed);
    let robot = Robot {
        name: crate_name(&doc.name),
        description: None,
        convention: Convention::Urdf,
        world: format!("the frame of the URDF's root link `{}`", doc.links[root].name),
        gravity: Vector3::new(0.0, 0.0, -9.81),
        // A floating base's pose is the configuration's: frame 0 is the base link's.
        base: if sel.floating { Pose::identity() } else { base_pose },
        floating: sel.floating.then_some(ground),
        tool,
        joints,
        frames,
        coupling: None,
        cull: None,
    };
    // A kinematics-only model (no `<inertial>` beyond some joints) loads: its kinematics
    // are whole, its torques well defined; what needs `M⁻¹` is left out where it is emitted.
    let massless = robot.massless_joints();
    if let Some(&i) = massless.first() {
        let names: Vec<String> =
            massless.iter().map(|&k| format!("{:?}", robot.joints[k].name)).collect();
        let uj = doc.joints.iter().find(|j| j.name == robot.joints[i].name).map(|j| &j.at);
        let e = err(
            format!("robot/joint[@name={:?}]", robot.joints[i].name),
            "a moving joint that carries mass or inertia (else the inertia matrix is singular)",
            format!(
                "no mass and no inertia anywhere beyond joint{} {}: a kinematics-only model (forward dynamics, inverse_inertia, forward_derivatives and the operational inertia are left out)",
                if names.len() > 1 { "s" } else { "" },
                names.join(", ")
            ),
        );
        warnings.push(match uj {
            Some(at) => e.at(at.span),
            None => e,
        });
    }
    Ok(robot)
}

fn limits(uj: &xml::JointElement, file: &Path) -> Result<Limits, ModelError> {
    let Some(l) = &uj.limit else { return Ok(Limits::default()) };
    let positive = |v: Option<f64>| v.filter(|v| *v > 0.0);
    let mut q = None;
    if uj.kind != JointType::Continuous {
        let (lower, upper) = (l.lower.unwrap_or(0.0), l.upper.unwrap_or(0.0));
        if lower > upper {
            return Err(l.at.error(
                file,
                "lower <= upper",
                format!("lower = {lower}, upper = {upper}"),
            ));
        }
        if lower < upper {
            q = Some((lower, upper));
        }
    }
    Ok(Limits { q, qd: positive(l.velocity), qdd: None, torque: positive(l.effort) })
}

/// A URDF robot name as a crate name: lower case, `[a-z0-9_]`, starting with a letter.
fn crate_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_lowercase()) {
        s.insert_str(0, "robot_");
    }
    s
}

impl<'a> Tree<'a> {
    fn new(
        doc: &'a Document,
        file: &'a Path,
        allow_nonphysical: bool,
    ) -> Result<Tree<'a>, ModelError> {
        let mut link = HashMap::new();
        for (i, l) in doc.links.iter().enumerate() {
            if link.insert(l.name.as_str(), i).is_some() {
                return Err(l.at.error(file, "unique link names", "a duplicate"));
            }
        }
        let mut names = HashMap::new();
        for j in &doc.joints {
            if names.insert(j.name.as_str(), ()).is_some() {
                return Err(j.at.error(file, "unique joint names", "a duplicate"));
            }
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; doc.links.len()];
        let mut child_joints = vec![Vec::new(); doc.links.len()];
        for (j, uj) in doc.joints.iter().enumerate() {
            let find = |name: &str, at: &xml::Place| {
                link.get(name).copied().ok_or_else(|| {
                    at.error(file, "the name of a link of this robot", format!("{name:?}"))
                })
            };
            let p = find(&uj.parent, &uj.parent_at)?;
            let c = find(&uj.child, &uj.child_at)?;
            if let Some(other) = parent_joint[c] {
                return Err(uj.at.error(
                    file,
                    "a tree (each link the child of one joint)",
                    format!(
                        "a closed loop: link {:?} is also the child of joint {:?}",
                        uj.child, doc.joints[other].name
                    ),
                ));
            }
            parent_joint[c] = Some(j);
            child_joints[p].push(j);
        }
        let tree = Tree { doc, file, allow_nonphysical, link, parent_joint, child_joints };
        // A cycle with a way in would have been caught above (a link with two parents);
        // a detached cycle has no root: find it by walking up from every link.
        for start in 0..doc.links.len() {
            let mut at = start;
            for _ in 0..=doc.links.len() {
                match tree.parent_joint[at] {
                    Some(j) => at = tree.link[doc.joints[j].parent.as_str()],
                    None => break,
                }
            }
            if tree.parent_joint[at].is_some() {
                return Err(doc.links[start].at.error(
                    file,
                    "a tree of links",
                    "a closed loop of joints",
                ));
            }
        }
        Ok(tree)
    }

    /// The one root link: the world frame.
    fn root(&self) -> Result<usize, ModelError> {
        let roots: Vec<usize> =
            (0..self.doc.links.len()).filter(|&l| self.parent_joint[l].is_none()).collect();
        let at = &self.doc.at;
        match roots.as_slice() {
            [r] => Ok(*r),
            [] => Err(at.error(self.file, "a robot with at least one link", "none")),
            _ => Err(at.error(
                self.file,
                "one root link (the world frame)",
                format!("several roots: {}", self.names(&roots)),
            )),
        }
    }

    /// The pose of `base` in the root link's frame, through fixed joints only.
    fn mount(&self, base: usize) -> Result<Pose, ModelError> {
        let mut mount = Pose::identity();
        let mut at = base;
        while let Some(j) = self.parent_joint[at] {
            let uj = &self.doc.joints[j];
            if uj.kind != JointType::Fixed {
                return Err(ModelError::new(
                    self.file,
                    "--base",
                    "a base link joined to the root link by fixed joints only",
                    format!(
                        "`{}` is below the {} joint {:?}",
                        self.doc.links[base].name,
                        format!("{:?}", uj.kind).to_lowercase(),
                        uj.name
                    ),
                ));
            }
            mount = pose(&uj.origin) * mount;
            at = self.link[uj.parent.as_str()];
        }
        Ok(mount)
    }

    fn find(&self, name: &str, option: &str) -> Result<usize, ModelError> {
        self.link.get(name).copied().ok_or_else(|| {
            let all: Vec<usize> = (0..self.doc.links.len()).collect();
            ModelError::new(
                self.file,
                option,
                format!("one of the links {}", self.names(&all)),
                format!("{name:?}"),
            )
        })
    }

    fn names(&self, links: &[usize]) -> String {
        links
            .iter()
            .map(|&l| format!("`{}`", self.doc.links[l].name))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The link a joint hangs from.
    fn parent_link(&self, j: usize) -> usize {
        self.link[self.doc.joints[j].parent.as_str()]
    }

    /// The link a joint moves.
    fn child_link(&self, j: usize) -> usize {
        self.link[self.doc.joints[j].child.as_str()]
    }

    /// The joints below `link`, depth first, each after its parent, children in file order.
    fn preorder(&self, link: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack: Vec<usize> = self.child_joints[link].iter().rev().copied().collect();
        while let Some(j) = stack.pop() {
            out.push(j);
            stack.extend(self.child_joints[self.child_link(j)].iter().rev());
        }
        out
    }

    /// No `--tip`: every moving joint below `base`, the fixed joints on the way to them, and
    /// those on the way to the tool link (the last moving joint's deepest link, when one is
    /// deepest). A fixed branch that leads to neither is left to be merged whole.
    fn whole(&self, base: usize) -> Result<Selected, ModelError> {
        let order = self.preorder(base);
        let mut kept = vec![false; self.doc.joints.len()];
        let mut leads = vec![false; self.doc.links.len()];
        // Children before parents: a joint is kept if it moves or leads to one that does.
        for &j in order.iter().rev() {
            kept[j] = self.doc.joints[j].kind != JointType::Fixed || leads[self.child_link(j)];
            leads[self.parent_link(j)] |= kept[j];
        }
        let Some(&last) =
            order.iter().rev().find(|&&j| self.doc.joints[j].kind != JointType::Fixed)
        else {
            return Err(ModelError::new(
                self.file,
                "",
                "at least one revolute, continuous or prismatic joint below the base",
                format!("none below `{}`", self.doc.links[base].name),
            ));
        };
        // Below the last moving joint every joint is fixed (a moving one would come later).
        let body = self.child_link(last);
        let mut deepest: Vec<usize> = vec![body];
        let mut depth = 0;
        let mut stack = vec![(body, 0usize)];
        while let Some((l, d)) = stack.pop() {
            if d > depth {
                (depth, deepest) = (d, vec![l]);
            } else if d == depth && l != body {
                deepest.push(l);
            }
            for &j in self.child_joints[l].iter().rev() {
                stack.push((self.child_link(j), d + 1));
            }
        }
        let tool = match deepest.as_slice() {
            [l] => {
                let mut at = *l;
                while at != body {
                    let Some(j) = self.parent_joint[at] else { unreachable!("below the body") };
                    kept[j] = true;
                    at = self.parent_link(j);
                }
                Some(*l)
            }
            _ => None,
        };
        Ok(Selected { kept, tool })
    }

    /// `--tip`s: the joints on the way from `base` to each tip link.
    fn supporting(&self, base: usize, tips: &[usize]) -> Result<Selected, ModelError> {
        let mut kept = vec![false; self.doc.joints.len()];
        for &tip in tips {
            let mut at = tip;
            let mut moving = false;
            while at != base {
                let Some(j) = self.parent_joint[at] else {
                    return Err(ModelError::new(
                        self.file,
                        "--tip",
                        format!("--tip below --base `{}`", self.doc.links[base].name),
                        format!("link `{}` is not below it", self.doc.links[tip].name),
                    ));
                };
                kept[j] = true;
                moving |= self.doc.joints[j].kind != JointType::Fixed;
                at = self.parent_link(j);
            }
            if !moving {
                return Err(ModelError::new(
                    self.file,
                    "",
                    "at least one revolute, continuous or prismatic joint between base and tip",
                    format!(
                        "none between `{}` and `{}`",
                        self.doc.links[base].name, self.doc.links[tip].name
                    ),
                ));
            }
        }
        Ok(Selected { kept, tool: None })
    }

    /// The model's joints along the kept joints below `base`, depth first: fixed joints
    /// merged into the body before them (their transforms composed into the origins of the
    /// moving joints below them), everything not kept locked and merged where it hangs.
    fn build(&self, base: usize, kept: &[bool], floating: bool) -> Result<Built<'a>, ModelError> {
        let doc = self.doc;
        // On a fixed base the ground's inertial data never reaches the torques and is not
        // read; a floating base is a body like the others.
        let mut ground =
            if floating { self.subtree_inertial(base, kept)? } else { Inertial::zero() };
        let mut joints: Vec<Joint> = Vec::new();
        let mut leaders = Vec::new();
        let mut placed = vec![Placed { link: base, body: None, pose: Pose::identity() }];
        // (joint, the body it hangs from, that body's frame → the joint's parent link frame)
        let mut stack: Vec<(usize, Option<usize>, Pose)> = Vec::new();
        let push = |stack: &mut Vec<_>, link: usize, body: Option<usize>, acc: Pose| {
            for &j in self.child_joints[link].iter().rev() {
                if kept[j] {
                    stack.push((j, body, acc));
                }
            }
        };
        push(&mut stack, base, None, Pose::identity());
        while let Some((j, body, acc)) = stack.pop() {
            let uj = &doc.joints[j];
            let child = self.child_link(j);
            let origin = pose(&uj.origin);
            let kind = match uj.kind {
                JointType::Fixed => {
                    let acc = acc * origin;
                    // Before the first moving joint the body is part of the ground.
                    if let Some(b) = body {
                        let merged = self.subtree_inertial(child, kept)?.transformed(&acc);
                        joints[b].body = joints[b].body.combined(&merged);
                    } else if floating {
                        let merged = self.subtree_inertial(child, kept)?.transformed(&acc);
                        ground = ground.combined(&merged);
                    }
                    placed.push(Placed { link: child, body, pose: acc });
                    push(&mut stack, child, body, acc);
                    continue;
                }
                JointType::Revolute | JointType::Continuous => JointKind::Revolute,
                JointType::Prismatic => JointKind::Prismatic,
                other => {
                    return Err(uj.at.error(
                        self.file,
                        "a revolute, continuous, prismatic or fixed joint (or --tip links that leave it locked)",
                        format!("a {other:?} joint").to_lowercase(),
                    ));
                }
            };
            let axis = uj.axis;
            if axis.norm() < 1e-12 {
                return Err(uj.axis_at.error(
                    self.file,
                    "a non-zero joint axis",
                    format!("{axis:?}"),
                ));
            }
            let limits = limits(uj, self.file)?;
            let index = joints.len();
            joints.push(Joint {
                name: uj.name.clone(),
                kind,
                parent: body,
                origin: acc * origin,
                axis: Unit::new_normalize(axis),
                offset: 0.0,
                body: self.subtree_inertial(child, kept)?,
                motor: None,
                friction: None,
                limits,
                mimic: None,
            });
            leaders.push(uj.mimic.as_ref());
            placed.push(Placed { link: child, body: Some(index), pose: Pose::identity() });
            push(&mut stack, child, Some(index), Pose::identity());
        }
        Ok(Built { joints, leaders, placed, ground })
    }

    /// One frame per link below `base`, depth first in file order: where `placed` put it,
    /// or (a link left out of the model's joints: a fixed branch merged whole, a locked
    /// subtree) on the body of the link it hangs from, its joints at zero.
    fn frames(&self, base: usize, placed: &[Placed]) -> Vec<Frame> {
        let doc = self.doc;
        let at = |l: usize| placed.iter().find(|p| p.link == l).map(|p| (p.body, p.pose));
        let mut frames = vec![Frame {
            name: doc.links[base].name.clone(),
            body: None,
            placement: Pose::identity(),
            parent: None,
        }];
        let mut stack: Vec<(usize, usize)> =
            self.child_joints[base].iter().rev().map(|&j| (j, 0)).collect();
        while let Some((j, parent)) = stack.pop() {
            let child = self.child_link(j);
            let (body, placement) = at(child).unwrap_or_else(|| {
                let up = &frames[parent];
                (up.body, up.placement * pose(&doc.joints[j].origin))
            });
            frames.push(Frame {
                name: doc.links[child].name.clone(),
                body,
                placement,
                parent: Some(parent),
            });
            let me = frames.len() - 1;
            stack.extend(self.child_joints[child].iter().rev().map(|&k| (k, me)));
        }
        frames
    }

    /// The inertial of `link` with everything attached to it by joints not kept (moving
    /// joints locked at zero), in `link`'s frame.
    fn subtree_inertial(&self, link: usize, kept: &[bool]) -> Result<Inertial, ModelError> {
        let mut total = self.link_inertial(link)?;
        for &j in &self.child_joints[link] {
            if kept[j] {
                continue;
            }
            let uj = &self.doc.joints[j];
            // A `<mimic>` left on a fixed joint means nothing (urdfdom and Pinocchio skip it).
            if uj.kind != JointType::Fixed
                && let Some(m) = &uj.mimic
                && let Some(leader) = self.doc.joints.iter().position(|l| l.name == m.joint)
                && kept[leader]
                && self.doc.joints[leader].kind != JointType::Fixed
            {
                return Err(m.at.error(
                    self.file,
                    "no locked joint that mimics a moving one (a --tip below it keeps it moving)",
                    format!(
                        "joint {:?}, off the chain and locked at zero, mimics joint {:?}, which moves",
                        uj.name, m.joint
                    ),
                ));
            }
            let child = self.child_link(j);
            let body = self.subtree_inertial(child, kept)?.transformed(&pose(&uj.origin));
            total = total.combined(&body);
        }
        Ok(total)
    }

    /// A link's own inertial in its frame, checked.
    fn link_inertial(&self, link: usize) -> Result<Inertial, ModelError> {
        let Some(ui) = &self.doc.links[link].inertial else { return Ok(Inertial::zero()) };
        if ui.mass < 0.0 {
            return Err(ui.mass_at.error(self.file, "a mass >= 0", format!("{}", ui.mass)));
        }
        let m = ui.inertia;
        let moments = m.symmetric_eigenvalues();
        if let Some(min) = super::negative_moment(&m) {
            return Err(ui.inertia_at.error(
                self.file,
                "a positive semi-definite inertia",
                format!("a principal moment of {min:e} kg·m²"),
            ));
        }
        if !self.allow_nonphysical
            && let Some((a, b, c)) = super::triangle_violation(&moments)
        {
            return Err(ui.inertia_at.error(
                self.file,
                "principal moments obeying the triangle inequality, as every rigid body's do (--allow-nonphysical accepts them)",
                format!(
                    "principal moments {}, {} and {} kg·m² ({} + {} < {})",
                    super::short(a), super::short(b), super::short(c),
                    super::short(a), super::short(b), super::short(c)
                ),
            ));
        }
        let local = Inertial { mass: ui.mass, com: Vector3::zeros(), inertia: m };
        Ok(local.transformed(&pose(&ui.origin)))
    }

    /// Resolves the model's `<mimic>` tags: a follower names an independent joint of the
    /// model, on its own branch or another.
    fn mimics(
        &self,
        joints: &mut [Joint],
        leaders: &[Option<&xml::MimicElement>],
    ) -> Result<(), ModelError> {
        let index: HashMap<String, usize> =
            joints.iter().enumerate().map(|(i, j)| (j.name.clone(), i)).collect();
        for (i, m) in leaders.iter().enumerate() {
            let Some(m) = m else { continue };
            let follower = joints[i].name.clone();
            let Some(&l) = index.get(m.joint.as_str()) else {
                let found = match self.doc.joints.iter().position(|j| j.name == m.joint) {
                    Some(l) if self.doc.joints[l].kind == JointType::Fixed => {
                        format!("{:?}, a fixed joint", m.joint)
                    }
                    Some(_) => format!(
                        "{:?}, a joint off the chain, locked at zero (a --tip below it keeps it)",
                        m.joint
                    ),
                    None => format!("{:?}, which is not a joint of this robot", m.joint),
                };
                return Err(m.at.error(
                    self.file,
                    format!("joint {follower:?} to mimic a moving joint of the model"),
                    found,
                ));
            };
            if l == i {
                return Err(m.at.error(self.file, "a joint other than itself to mimic", "a cycle"));
            }
            if leaders[l].is_some() {
                return Err(m.at.error(
                    self.file,
                    "a leader that is not itself a mimic joint",
                    format!(
                        "{:?}, which mimics {:?} (a chain or cycle of mimics)",
                        m.joint,
                        leaders[l].map_or("", |x| x.joint.as_str())
                    ),
                ));
            }
            let (kind, leader) = (joints[i].kind, joints[l].kind);
            // Any multiplier: a revolute follower whose multiplier is not ±1 has an angle of
            // its own (`Robot::angles`).
            if kind != leader {
                return Err(m.at.error(
                    self.file,
                    "a revolute follower of a revolute joint, or a prismatic follower of a prismatic joint",
                    format!(
                        "a {} follower of a {} joint with multiplier {}",
                        format!("{kind:?}").to_lowercase(),
                        format!("{leader:?}").to_lowercase(),
                        m.multiplier
                    ),
                ));
            }
            joints[i].mimic = Some(Mimic { leader: l, multiplier: m.multiplier, offset: m.offset });
        }
        Ok(())
    }
}
