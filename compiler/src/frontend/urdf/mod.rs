//! The URDF front end: a serial chain between a base and a tip link.
//!
//! `xml.rs` reads the dynamics' subset of the document (with positions); this file turns
//! the link tree into one chain:
//! - The world frame is the **root link's** frame, gravity `[0, 0, −9.81]` in it (the URDF,
//!   ROS and Pinocchio convention). A `--base` below the root must hang from it by fixed
//!   joints only; their transform becomes the model's `base` pose.
//! - Fixed joints are merged away: a body reached through fixed joints becomes part of the
//!   moving body before it (or of the ground, before the first moving joint, where its
//!   inertial data never reaches the torques and is not read), and its transform joins the
//!   next joint's origin (or the tool transform, after the last).
//! - Everything else hanging off the chain (a gripper finger, the links past a chosen tip)
//!   is locked at its joints' zero position and merged into the chain body it hangs from,
//!   as Pinocchio's reduced models lock joints at the reference configuration.
//! - A `<mimic>` joint on the chain follows its leader, `q = m·q_leader + offset`.
//! - Inertial data that enters the dynamics is checked: mass ≥ 0, inertia positive
//!   semi-definite and (unless `allow_nonphysical`) its principal moments obeying the
//!   triangle inequality, as no rigid body can break it.

mod xml;

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use nalgebra::{Unit, Vector3};

use super::pose::xyz_rpy;
use crate::error::ModelError;
use crate::model::{Convention, Inertial, Joint, JointKind, Limits, Mimic, Pose, Robot};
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

fn pose(o: &Origin) -> Pose {
    xyz_rpy(o.xyz, o.rpy)
}

pub(crate) fn load(
    text: &str,
    file: &Path,
    sel: &super::ChainSelection,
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
    let tip = match &sel.tip {
        Some(t) => tree.find(t, "--tip")?,
        None => tree.deepest_leaf(base)?,
    };

    // The joints from base to tip.
    let mut path = Vec::new();
    let mut at = tip;
    while at != base {
        let Some(j) = tree.parent_joint[at] else {
            return Err(err(
                "--tip".into(),
                &format!("--tip below --base `{}`", doc.links[base].name),
                format!("link `{}` is not below it", doc.links[tip].name),
            ));
        };
        path.push(j);
        at = tree.link[doc.joints[j].parent.as_str()];
    }
    path.reverse();

    let mut joints: Vec<Joint> = Vec::new();
    let mut leaders: Vec<Option<&xml::MimicElement>> = Vec::new();
    let mut acc = Pose::identity(); // from the current body's frame to the next joint's frame
    for &j in &path {
        let uj = &doc.joints[j];
        let child = tree.link[uj.child.as_str()];
        let origin = pose(&uj.origin);
        let kind = match uj.kind {
            JointType::Fixed => {
                acc *= origin;
                // Before the first moving joint the body is part of the ground.
                if let Some(last) = joints.last_mut() {
                    let merged = tree.subtree_inertial(child, &path)?.transformed(&acc);
                    last.body = last.body.combined(&merged);
                }
                continue;
            }
            JointType::Revolute | JointType::Continuous => JointKind::Revolute,
            JointType::Prismatic => JointKind::Prismatic,
            other => {
                return Err(uj.at.error(
                    file,
                    "a revolute, continuous, prismatic or fixed joint on the chain",
                    format!("a {other:?} joint").to_lowercase(),
                ));
            }
        };
        let axis = uj.axis;
        if axis.norm() < 1e-12 {
            return Err(uj.axis_at.error(file, "a non-zero joint axis", format!("{axis:?}")));
        }
        let limits = limits(uj, file)?;
        joints.push(Joint {
            name: uj.name.clone(),
            kind,
            parent: joints.len().checked_sub(1),
            origin: acc * origin,
            axis: Unit::new_normalize(axis),
            offset: 0.0,
            body: tree.subtree_inertial(child, &path)?,
            motor: None,
            friction: None,
            limits,
            mimic: None,
        });
        leaders.push(uj.mimic.as_ref());
        acc = Pose::identity();
    }
    if joints.is_empty() {
        return Err(err(
            String::new(),
            "at least one revolute, continuous or prismatic joint between base and tip",
            format!("none between `{}` and `{}`", doc.links[base].name, doc.links[tip].name),
        ));
    }
    tree.mimics(&path, &mut joints, &leaders)?;
    if joints.len() > super::dh::MAX_LINKS {
        return Err(err(
            String::new(),
            &format!("at most {} moving joints", super::dh::MAX_LINKS),
            format!("{}", joints.len()),
        ));
    }
    let robot = Robot {
        name: crate_name(&doc.name),
        description: None,
        convention: Convention::Urdf,
        world: format!("the frame of the URDF's root link `{}`", doc.links[root].name),
        gravity: Vector3::new(0.0, 0.0, -9.81),
        base: base_pose,
        tool: acc,
        joints,
        coupling: None,
        cull: None,
    };
    if let Some(i) = super::unmoved_joint(&robot) {
        let uj = doc.joints.iter().find(|j| j.name == robot.joints[i].name).map(|j| &j.at);
        let e = err(
            format!("robot/joint[@name={:?}]", robot.joints[i].name),
            "a moving joint that carries mass or inertia (else the inertia matrix is singular)",
            "no mass and no inertia anywhere beyond it".into(),
        );
        return Err(match uj {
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

    /// The leaf farthest (in joints) from `base`; an error when several tie.
    fn deepest_leaf(&self, base: usize) -> Result<usize, ModelError> {
        let mut depth: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        let mut leaves = Vec::new();
        let mut stack = vec![(base, 0usize)];
        while let Some((l, d)) = stack.pop() {
            let children = &self.child_joints[l];
            if children.is_empty() {
                depth.entry(d).or_default().push(l);
                leaves.push(l);
            }
            for &j in children.iter().rev() {
                stack.push((self.link[self.doc.joints[j].child.as_str()], d + 1));
            }
        }
        let Some((_, deepest)) = depth.iter().next_back() else {
            return Ok(base);
        };
        if deepest.len() > 1 {
            leaves.sort_unstable();
            return Err(ModelError::new(
                self.file,
                "--tip",
                format!(
                    "one deepest leaf link, or a choice with --tip (deepest: {})",
                    self.names(deepest)
                ),
                format!("several leaves: {}", self.names(&leaves)),
            ));
        }
        Ok(deepest[0])
    }

    /// The inertial of `link` with everything attached to it off `path` (moving joints locked
    /// at zero), in `link`'s frame.
    fn subtree_inertial(&self, link: usize, path: &[usize]) -> Result<Inertial, ModelError> {
        let mut total = self.link_inertial(link)?;
        for &j in &self.child_joints[link] {
            if path.contains(&j) {
                continue;
            }
            let uj = &self.doc.joints[j];
            // A `<mimic>` left on a fixed joint means nothing (urdfdom and Pinocchio skip it).
            if uj.kind != JointType::Fixed
                && let Some(m) = &uj.mimic
                && let Some(leader) = path.iter().find(|&&p| self.doc.joints[p].name == m.joint)
                && self.doc.joints[*leader].kind != JointType::Fixed
            {
                return Err(m.at.error(
                    self.file,
                    "no joint off the chain that mimics a joint on it (a serial chain cannot carry both branches)",
                    format!("joint {:?} off the chain mimics chain joint {:?}", uj.name, m.joint),
                ));
            }
            let child = self.link[uj.child.as_str()];
            let body = self.subtree_inertial(child, path)?.transformed(&pose(&uj.origin));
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

    /// Resolves the chain's `<mimic>` tags: a follower names an independent joint on the
    /// chain.
    fn mimics(
        &self,
        path: &[usize],
        joints: &mut [Joint],
        leaders: &[Option<&xml::MimicElement>],
    ) -> Result<(), ModelError> {
        let index: HashMap<String, usize> =
            joints.iter().enumerate().map(|(i, j)| (j.name.clone(), i)).collect();
        for (i, m) in leaders.iter().enumerate() {
            let Some(m) = m else { continue };
            let follower = joints[i].name.clone();
            let Some(&l) = index.get(m.joint.as_str()) else {
                let found = if self.doc.joints.iter().any(|j| j.name == m.joint) {
                    let fixed = path.iter().any(|&p| self.doc.joints[p].name == m.joint);
                    if fixed {
                        format!("{:?}, a fixed joint", m.joint)
                    } else {
                        format!("{:?}, a joint off the chain", m.joint)
                    }
                } else {
                    format!("{:?}, which is not a joint of this robot", m.joint)
                };
                return Err(m.at.error(
                    self.file,
                    format!("joint {follower:?} to mimic a moving joint on the chain"),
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
            if kind != leader || (kind == JointKind::Revolute && m.multiplier.abs() != 1.0) {
                return Err(m.at.error(
                    self.file,
                    "a revolute follower of a revolute joint with multiplier 1 or -1, or a prismatic follower of a prismatic joint",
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
