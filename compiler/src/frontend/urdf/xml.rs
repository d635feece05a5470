//! The part of a URDF document the dynamics read, with the position and path of every
//! element: links (name, inertial) and joints (type, origin, parent, child, axis, limit,
//! mimic). Everything else (`visual`, `collision`, `material`, `gazebo`, `transmission`,
//! unknown tags and attributes) is skipped unread, so it can never stop a file from loading.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use roxmltree::{Node, TextPos};

use super::super::bounds::{ANGLE, Bound, INERTIA, LENGTH, MASS, RATIO, SPEED, TORQUE};
use crate::error::{ModelError, Span};

/// Where an element or attribute is: its position and its path in the document, e.g.
/// `robot/link[@name="l3"]/inertial/inertia/@ixx`.
#[derive(Debug, Clone)]
pub(super) struct Place {
    pub(super) span: Span,
    pub(super) path: String,
}

impl Place {
    pub(super) fn error(
        &self,
        file: &Path,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> ModelError {
        ModelError::new(file, self.path.clone(), expected, found).at(self.span)
    }
}

/// `<robot>`.
#[derive(Debug)]
pub(super) struct Document {
    pub(super) name: String,
    /// The `<robot>` element's place.
    pub(super) at: Place,
    pub(super) links: Vec<Link>,
    pub(super) joints: Vec<JointElement>,
}

/// `<link>`.
#[derive(Debug)]
pub(super) struct Link {
    pub(super) name: String,
    pub(super) at: Place,
    /// `None` for a link with no `<inertial>`: massless.
    pub(super) inertial: Option<InertialElement>,
}

/// `<inertial>`: the mass, and the inertia about the COM in the frame of its `<origin>`.
#[derive(Debug)]
pub(super) struct InertialElement {
    pub(super) origin: Origin,
    pub(super) mass: f64,
    pub(super) mass_at: Place,
    pub(super) inertia: Matrix3<f64>,
    pub(super) inertia_at: Place,
}

/// `<origin xyz rpy>` (zeros when absent).
#[derive(Debug, Clone, Copy)]
pub(super) struct Origin {
    pub(super) xyz: Vector3<f64>,
    pub(super) rpy: Vector3<f64>,
}

/// The `type` of a `<joint>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

/// `<joint>`.
#[derive(Debug)]
pub(super) struct JointElement {
    pub(super) name: String,
    pub(super) at: Place,
    pub(super) kind: JointType,
    pub(super) origin: Origin,
    pub(super) parent: String,
    pub(super) parent_at: Place,
    pub(super) child: String,
    pub(super) child_at: Place,
    /// The axis (default `1 0 0`) and where it was written (the joint, if it was not).
    pub(super) axis: Vector3<f64>,
    pub(super) axis_at: Place,
    pub(super) limit: Option<LimitElement>,
    pub(super) mimic: Option<MimicElement>,
}

/// `<limit>`: absent attributes are `None`.
#[derive(Debug)]
pub(super) struct LimitElement {
    pub(super) at: Place,
    pub(super) lower: Option<f64>,
    pub(super) upper: Option<f64>,
    pub(super) effort: Option<f64>,
    pub(super) velocity: Option<f64>,
}

/// `<mimic joint multiplier offset>`: `q = multiplier · q_joint + offset`.
#[derive(Debug)]
pub(super) struct MimicElement {
    pub(super) at: Place,
    pub(super) joint: String,
    pub(super) multiplier: f64,
    pub(super) offset: f64,
}

/// Reads the dynamics' subset of a URDF document.
pub(super) fn read(text: &str, file: &Path) -> Result<Document, ModelError> {
    let options =
        roxmltree::ParsingOptions { allow_dtd: true, nodes_limit: 4_000_000, ..Default::default() };
    let doc = roxmltree::Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        ModelError::new(file, "", "a well-formed XML document (URDF)", format!("an error: {e}"))
            .at(Span { line: pos.row as usize, col: pos.col as usize })
    })?;
    let r = Reader { doc: &doc, file };
    let root = doc.root_element();
    let root_at = r.place(root, "robot".into());
    if root.tag_name().name() != "robot" {
        return Err(root_at.error(
            file,
            "a <robot> root element (URDF)",
            format!("<{}>", root.tag_name().name()),
        ));
    }
    if root.children().any(|c| c.is_element() && c.tag_name().namespace().is_some_and(is_xacro)) {
        return Err(root_at.error(
            file,
            "a plain URDF (run xacro on a .xacro file first)",
            "xacro elements",
        ));
    }
    let name = root.attribute("name").unwrap_or("robot").to_string();
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for child in root.children().filter(|c| c.is_element() && c.tag_name().namespace().is_none()) {
        match child.tag_name().name() {
            "link" => links.push(r.link(child)?),
            "joint" => joints.push(r.joint(child)?),
            _ => {}
        }
    }
    Ok(Document { name, at: root_at, links, joints })
}

fn is_xacro(ns: &str) -> bool {
    ns.contains("xacro")
}

struct Reader<'a, 'input> {
    doc: &'a roxmltree::Document<'input>,
    file: &'a Path,
}

impl Reader<'_, '_> {
    fn span(&self, pos: usize) -> Span {
        let TextPos { row, col } = self.doc.text_pos_at(pos);
        Span { line: row as usize, col: col as usize }
    }

    fn place(&self, node: Node<'_, '_>, path: String) -> Place {
        Place { span: self.span(node.range().start), path }
    }

    /// The attribute's place: its value's position, the element's path and `/@name`.
    fn attr_place(&self, node: Node<'_, '_>, at: &Place, name: &str) -> Place {
        let span = node
            .attributes()
            .find(|a| a.name() == name && a.namespace().is_none())
            .map_or(at.span, |a| self.span(a.range_value().start));
        Place { span, path: format!("{}/@{name}", at.path) }
    }

    /// A required attribute's text.
    fn required<'n>(
        &self,
        node: Node<'n, '_>,
        at: &Place,
        name: &str,
    ) -> Result<&'n str, ModelError> {
        node.attribute(name)
            .ok_or_else(|| at.error(self.file, format!("a `{name}` attribute"), "none"))
    }

    /// An optional attribute as `N` finite numbers separated by white space, each within
    /// `bound`.
    fn numbers<const N: usize>(
        &self,
        node: Node<'_, '_>,
        at: &Place,
        name: &str,
        bound: &Bound,
    ) -> Result<Option<[f64; N]>, ModelError> {
        let Some(text) = node.attribute(name) else { return Ok(None) };
        let place = self.attr_place(node, at, name);
        let parts: Vec<&str> = text.split_whitespace().collect();
        let what =
            if N == 1 { "a finite number".to_string() } else { format!("{N} finite numbers") };
        if parts.len() != N {
            return Err(place.error(self.file, what, format!("{text:?}")));
        }
        let mut out = [0.0; N];
        for (k, (v, p)) in out.iter_mut().zip(&parts).enumerate() {
            *v = match p.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => return Err(place.error(self.file, what, format!("{text:?}"))),
            };
            if let Err((expected, found)) = bound.check(*v) {
                let found =
                    if N == 1 { found } else { format!("{found} (number {} of {text:?})", k + 1) };
                return Err(place.error(self.file, expected, found));
            }
        }
        Ok(Some(out))
    }

    fn number(
        &self,
        node: Node<'_, '_>,
        at: &Place,
        name: &str,
        bound: &Bound,
    ) -> Result<Option<f64>, ModelError> {
        Ok(self.numbers::<1>(node, at, name, bound)?.map(|[v]| v))
    }

    /// The first child element called `tag`, with its place.
    fn child<'n, 'i>(
        &self,
        node: Node<'n, 'i>,
        at: &Place,
        tag: &str,
    ) -> Option<(Node<'n, 'i>, Place)> {
        node.children()
            .find(|c| {
                c.is_element() && c.tag_name().name() == tag && c.tag_name().namespace().is_none()
            })
            .map(|c| (c, self.place(c, format!("{}/{tag}", at.path))))
    }

    fn origin(&self, node: Node<'_, '_>, at: &Place) -> Result<Origin, ModelError> {
        let Some((o, o_at)) = self.child(node, at, "origin") else {
            return Ok(Origin { xyz: Vector3::zeros(), rpy: Vector3::zeros() });
        };
        let v = |name, bound| -> Result<Vector3<f64>, ModelError> {
            let v = self.numbers::<3>(o, &o_at, name, bound)?;
            Ok(v.map_or_else(Vector3::zeros, Vector3::from))
        };
        Ok(Origin { xyz: v("xyz", &LENGTH)?, rpy: v("rpy", &ANGLE)? })
    }

    fn named(&self, node: Node<'_, '_>, kind: &str) -> Result<(String, Place), ModelError> {
        let provisional = self.place(node, format!("robot/{kind}"));
        let name = self.required(node, &provisional, "name")?.to_string();
        let at = self.place(node, format!("robot/{kind}[@name={name:?}]"));
        Ok((name, at))
    }

    fn link(&self, node: Node<'_, '_>) -> Result<Link, ModelError> {
        let (name, at) = self.named(node, "link")?;
        let inertial = match self.child(node, &at, "inertial") {
            Some((i, i_at)) => Some(self.inertial(i, &i_at)?),
            None => None,
        };
        Ok(Link { name, at, inertial })
    }

    fn inertial(&self, node: Node<'_, '_>, at: &Place) -> Result<InertialElement, ModelError> {
        let origin = self.origin(node, at)?;
        let (m, mass_at) = self
            .child(node, at, "mass")
            .ok_or_else(|| at.error(self.file, "a <mass value=\"…\"/> element", "none"))?;
        let mass = self
            .number(m, &mass_at, "value", &MASS)?
            .ok_or_else(|| mass_at.error(self.file, "a `value` attribute", "none"))?;
        let (i, inertia_at) = self
            .child(node, at, "inertia")
            .ok_or_else(|| at.error(self.file, "an <inertia ixx … izz/> element", "none"))?;
        let mut v = [0.0; 6];
        for (k, name) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].into_iter().enumerate() {
            v[k] = self.number(i, &inertia_at, name, &INERTIA)?.unwrap_or(0.0);
        }
        let [xx, xy, xz, yy, yz, zz] = v;
        let inertia = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
        Ok(InertialElement { origin, mass, mass_at, inertia, inertia_at })
    }

    fn joint(&self, node: Node<'_, '_>) -> Result<JointElement, ModelError> {
        let (name, at) = self.named(node, "joint")?;
        let type_at = self.attr_place(node, &at, "type");
        let kind = match self.required(node, &at, "type")? {
            "revolute" => JointType::Revolute,
            "continuous" => JointType::Continuous,
            "prismatic" => JointType::Prismatic,
            "fixed" => JointType::Fixed,
            "floating" => JointType::Floating,
            "planar" => JointType::Planar,
            other => {
                return Err(type_at.error(
                    self.file,
                    "revolute, continuous, prismatic, fixed, floating or planar",
                    format!("{other:?}"),
                ));
            }
        };
        let origin = self.origin(node, &at)?;
        let link_of = |role: &str| -> Result<(String, Place), ModelError> {
            let (e, e_at) = self.child(node, &at, role).ok_or_else(|| {
                at.error(self.file, format!("a <{role} link=\"…\"/> element"), "none")
            })?;
            Ok((self.required(e, &e_at, "link")?.to_string(), self.attr_place(e, &e_at, "link")))
        };
        let (parent, parent_at) = link_of("parent")?;
        let (child, child_at) = link_of("child")?;
        let (axis, axis_at) = match self.child(node, &at, "axis") {
            Some((a, a_at)) => {
                let place = self.attr_place(a, &a_at, "xyz");
                let xyz = self.numbers::<3>(a, &a_at, "xyz", &RATIO)?;
                (xyz.map_or(Vector3::x(), Vector3::from), place)
            }
            None => (Vector3::x(), at.clone()),
        };
        // A position: a length on a prismatic joint, an angle on any other.
        let position = if kind == JointType::Prismatic { &LENGTH } else { &ANGLE };
        // Read what URDF means: a fixed joint's `<limit>` is ignored, as are a continuous
        // joint's `lower` and `upper` (sdformat writes ±1e16 there for "unlimited").
        let bounded = matches!(kind, JointType::Revolute | JointType::Prismatic);
        let moving = bounded || kind == JointType::Continuous;
        let limit = match self.child(node, &at, "limit").filter(|_| moving) {
            Some((l, l_at)) => Some(LimitElement {
                lower: if bounded { self.number(l, &l_at, "lower", position)? } else { None },
                upper: if bounded { self.number(l, &l_at, "upper", position)? } else { None },
                effort: self.number(l, &l_at, "effort", &TORQUE)?,
                velocity: self.number(l, &l_at, "velocity", &SPEED)?,
                at: l_at,
            }),
            None => None,
        };
        let mimic = match self.child(node, &at, "mimic") {
            Some((m, m_at)) => Some(MimicElement {
                joint: self.required(m, &m_at, "joint")?.to_string(),
                multiplier: self.number(m, &m_at, "multiplier", &RATIO)?.unwrap_or(1.0),
                offset: self.number(m, &m_at, "offset", position)?.unwrap_or(0.0),
                at: m_at,
            }),
            None => None,
        };
        Ok(JointElement {
            name,
            at,
            kind,
            origin,
            parent,
            parent_at,
            child,
            child_at,
            axis,
            axis_at,
            limit,
            mimic,
        })
    }
}
