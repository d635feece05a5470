//! The URDF front end: a serial chain between a base and a tip link, via `urdf-rs`.
//!
//! Fixed joints are merged away: a body reached through fixed joints becomes part of the
//! moving body before it (or of the ground, before the first moving joint), and its
//! transform joins the next joint's origin (or the tool transform, after the last).
//! Everything else hanging off the chain (a gripper finger, the links past a chosen tip) is
//! locked at its joints' zero position and merged into the chain body it hangs from, as
//! Pinocchio's reduced models lock joints at the reference configuration: no mass is lost.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use nalgebra::{Matrix3, Unit, Vector3};

use super::pose::xyz_rpy;
use crate::error::ModelError;
use crate::model::{Convention, Inertial, Joint, JointKind, Limits, Pose, Robot};

struct Tree<'a> {
    robot: &'a urdf_rs::Robot,
    link: HashMap<&'a str, usize>,
    /// For each link, the joint whose child it is.
    parent_joint: Vec<Option<usize>>,
    /// For each link, the joints of which it is the parent, in file order.
    child_joints: Vec<Vec<usize>>,
}

pub(crate) fn load(
    text: &str,
    file: &Path,
    sel: &super::ChainSelection,
) -> Result<Robot, ModelError> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| {
        ModelError::new(file, "", "a valid URDF document", format!("an error: {e}"))
    })?;
    let err =
        |path: String, expected: &str, found: String| ModelError::new(file, path, expected, found);
    let tree = Tree::new(&robot, file)?;

    let base = match &sel.base {
        Some(b) => tree.find(b, file, "--base")?,
        None => {
            let roots: Vec<usize> =
                (0..robot.links.len()).filter(|&l| tree.parent_joint[l].is_none()).collect();
            match roots.as_slice() {
                [r] => *r,
                [] => {
                    return Err(err(
                        String::new(),
                        "a tree of links",
                        "a closed loop (every link is a child)".into(),
                    ));
                }
                _ => {
                    return Err(err(
                        String::new(),
                        "one root link (or --base)",
                        format!("several roots: {}", tree.names(&roots)),
                    ));
                }
            }
        }
    };
    let tip = match &sel.tip {
        Some(t) => tree.find(t, file, "--tip")?,
        None => tree.deepest_leaf(base, file)?,
    };

    // The joints from base to tip.
    let mut path = Vec::new();
    let mut at = tip;
    while at != base {
        let Some(j) = tree.parent_joint[at] else {
            return Err(err(
                String::new(),
                &format!("--tip below --base `{}`", robot.links[base].name),
                format!("link `{}` is not below it", robot.links[tip].name),
            ));
        };
        path.push(j);
        at = tree.link[robot.joints[j].parent.link.as_str()];
    }
    path.reverse();

    let mut joints: Vec<Joint> = Vec::new();
    let mut acc = Pose::identity(); // from the current body's frame to the next joint's frame
    for &j in &path {
        let uj = &robot.joints[j];
        let jpath = format!("joint {:?}", uj.name);
        let child = tree.link[uj.child.link.as_str()];
        let origin = xyz_rpy(Vector3::from(uj.origin.xyz.0), Vector3::from(uj.origin.rpy.0));
        if uj.mimic.is_some() {
            return Err(err(jpath, "an independent joint", "a mimic joint (not supported)".into()));
        }
        let kind = match uj.joint_type {
            urdf_rs::JointType::Fixed => {
                acc *= origin;
                let merged = tree.subtree_inertial(child, &path, file)?.transformed(&acc);
                if let Some(last) = joints.last_mut() {
                    last.body = last.body.combined(&merged);
                }
                continue;
            }
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            ref other => {
                return Err(err(
                    jpath,
                    "a revolute, continuous, prismatic or fixed joint",
                    format!("a {other:?} joint").to_lowercase(),
                ));
            }
        };
        let axis = Vector3::from(uj.axis.xyz.0);
        if !axis.iter().all(|v| v.is_finite()) || axis.norm() < 1e-12 {
            return Err(err(jpath, "a non-zero joint axis", format!("{axis:?}")));
        }
        let limits = limits(uj, kind, file)?;
        joints.push(Joint {
            name: uj.name.clone(),
            kind,
            origin: acc * origin,
            axis: Unit::new_normalize(axis),
            offset: 0.0,
            body: tree.subtree_inertial(child, &path, file)?,
            motor: None,
            friction: None,
            limits,
        });
        acc = Pose::identity();
    }
    if joints.is_empty() {
        return Err(err(
            String::new(),
            "at least one revolute, continuous or prismatic joint between base and tip",
            format!("none between `{}` and `{}`", robot.links[base].name, robot.links[tip].name),
        ));
    }
    if joints.len() > super::dh::MAX_LINKS {
        return Err(err(
            String::new(),
            &format!("at most {} moving joints", super::dh::MAX_LINKS),
            format!("{}", joints.len()),
        ));
    }
    let robot = Robot {
        name: crate_name(&robot.name),
        description: None,
        convention: Convention::Urdf,
        gravity: Vector3::new(0.0, 0.0, -9.81),
        base: Pose::identity(),
        tool: acc,
        joints,
        coupling: None,
        cull: None,
    };
    super::check_finite(&robot, file)?;
    Ok(robot)
}

fn limits(uj: &urdf_rs::Joint, kind: JointKind, file: &Path) -> Result<Limits, ModelError> {
    let l = &uj.limit;
    let finite_pos = |v: f64| (v.is_finite() && v > 0.0).then_some(v);
    let mut q = None;
    if uj.joint_type != urdf_rs::JointType::Continuous && l.lower.is_finite() && l.upper.is_finite()
    {
        if l.lower > l.upper {
            return Err(ModelError::new(
                file,
                format!("joint {:?}.limit", uj.name),
                "lower <= upper",
                format!("lower = {}, upper = {}", l.lower, l.upper),
            ));
        }
        if l.lower < l.upper {
            q = Some((l.lower, l.upper));
        }
    }
    let _ = kind;
    Ok(Limits { q, qd: finite_pos(l.velocity), qdd: None, torque: finite_pos(l.effort) })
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
    fn new(robot: &'a urdf_rs::Robot, file: &Path) -> Result<Tree<'a>, ModelError> {
        let mut link = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if link.insert(l.name.as_str(), i).is_some() {
                return Err(ModelError::new(
                    file,
                    format!("link {:?}", l.name),
                    "unique link names",
                    "a duplicate",
                ));
            }
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut child_joints = vec![Vec::new(); robot.links.len()];
        for (j, uj) in robot.joints.iter().enumerate() {
            let find = |name: &str, role: &str| {
                link.get(name).copied().ok_or_else(|| {
                    ModelError::new(
                        file,
                        format!("joint {:?}.{role}", uj.name),
                        "the name of a link of this robot",
                        format!("{name:?}"),
                    )
                })
            };
            let p = find(&uj.parent.link, "parent")?;
            let c = find(&uj.child.link, "child")?;
            if let Some(other) = parent_joint[c] {
                return Err(ModelError::new(
                    file,
                    format!("joint {:?}", uj.name),
                    "a tree (each link the child of one joint)",
                    format!(
                        "a closed loop: link {:?} is also the child of joint {:?}",
                        uj.child.link, robot.joints[other].name
                    ),
                ));
            }
            parent_joint[c] = Some(j);
            child_joints[p].push(j);
        }
        let tree = Tree { robot, link, parent_joint, child_joints };
        // A cycle with a way in would have been caught above (a link with two parents);
        // a detached cycle has no root: find it by walking up from every link.
        for start in 0..robot.links.len() {
            let mut at = start;
            for _ in 0..=robot.links.len() {
                match tree.parent_joint[at] {
                    Some(j) => at = tree.link[robot.joints[j].parent.link.as_str()],
                    None => break,
                }
            }
            if tree.parent_joint[at].is_some() {
                return Err(ModelError::new(
                    file,
                    format!("link {:?}", robot.links[start].name),
                    "a tree of links",
                    "a closed loop of joints",
                ));
            }
        }
        Ok(tree)
    }

    fn find(&self, name: &str, file: &Path, option: &str) -> Result<usize, ModelError> {
        self.link.get(name).copied().ok_or_else(|| {
            let all: Vec<usize> = (0..self.robot.links.len()).collect();
            ModelError::new(
                file,
                option,
                format!("one of the links {}", self.names(&all)),
                format!("{name:?}"),
            )
        })
    }

    fn names(&self, links: &[usize]) -> String {
        links
            .iter()
            .map(|&l| format!("`{}`", self.robot.links[l].name))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The leaf farthest (in joints) from `base`; an error when several tie.
    fn deepest_leaf(&self, base: usize, file: &Path) -> Result<usize, ModelError> {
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
                stack.push((self.link[self.robot.joints[j].child.link.as_str()], d + 1));
            }
        }
        let Some((_, deepest)) = depth.iter().next_back() else {
            return Ok(base);
        };
        if deepest.len() > 1 {
            leaves.sort_unstable();
            return Err(ModelError::new(
                file,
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
    fn subtree_inertial(
        &self,
        link: usize,
        path: &[usize],
        file: &Path,
    ) -> Result<Inertial, ModelError> {
        let mut total = self.link_inertial(link, file)?;
        for &j in &self.child_joints[link] {
            let uj = &self.robot.joints[j];
            if path.contains(&j) {
                continue;
            }
            let origin = xyz_rpy(Vector3::from(uj.origin.xyz.0), Vector3::from(uj.origin.rpy.0));
            let child = self.link[uj.child.link.as_str()];
            total = total.combined(&self.subtree_inertial(child, path, file)?.transformed(&origin));
        }
        Ok(total)
    }

    fn link_inertial(&self, link: usize, file: &Path) -> Result<Inertial, ModelError> {
        let l = &self.robot.links[link];
        let ui = &l.inertial;
        let path = format!("link {:?}.inertial", l.name);
        let i = &ui.inertia;
        let values = [ui.mass.value, i.ixx, i.iyy, i.izz, i.ixy, i.iyz, i.ixz];
        if values.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::new(file, path, "finite numbers", "a NaN or infinite value"));
        }
        if ui.mass.value < 0.0 {
            return Err(ModelError::new(file, path, "a mass >= 0", format!("{}", ui.mass.value)));
        }
        let m = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
        let min = Inertial::min_eigenvalue(&m);
        if min < -1e-12 * m.trace().abs().max(1e-300) {
            return Err(ModelError::new(
                file,
                path,
                "a positive semi-definite inertia",
                format!("a principal moment of {min:e} kg·m²"),
            ));
        }
        let origin = xyz_rpy(Vector3::from(ui.origin.xyz.0), Vector3::from(ui.origin.rpy.0));
        let local = Inertial { mass: ui.mass.value, com: Vector3::zeros(), inertia: m };
        Ok(local.transformed(&origin))
    }
}
