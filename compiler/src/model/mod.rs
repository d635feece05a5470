//! The one internal representation of a robot that every front end lowers into: a
//! kinematic tree of joints over a parent array (a serial chain being the tree in which each
//! joint's parent is the joint before it).
//!
//! A joint is "a constant transform from its parent's body frame, then a motion about
//! (revolute) or along (prismatic) a unit axis". The body that moves with joint `i` is
//! described in the frame reached after that motion. Standard DH, modified DH and URDF all
//! become this; see `ARCHITECTURE.md` for how each lowers.
//!
//! **Invariant:** a joint's parent comes before it (`parent(i) < i`), so one pass in index
//! order meets every parent before its children and one pass backwards every child before
//! its parent — what every recursion over the tree relies on.

mod configuration;
pub(crate) use configuration::pose as floating_pose;
mod drive;
mod frame;
mod inertial;

use nalgebra::{DMatrix, IsometryMatrix3, Rotation3, Translation3, Unit, Vector3};

pub use drive::{Coupling, Cull, Directional, Friction, Limits, Motor};
pub use frame::{Frame, FrameSelection, Reference, UnknownFrame};
pub use inertial::Inertial;

/// A rigid transform (rotation matrix + translation): `a_T_b` maps frame-`b` coordinates to `a`.
pub type Pose = IsometryMatrix3<f64>;

/// How a joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the joint axis by `q + offset` radians.
    Revolute,
    /// Translation along the joint axis by `q + offset` metres.
    Prismatic,
}

/// The notation a model was written in (kept for messages and generated docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// Standard Denavit–Hartenberg (Paul; Corke's Robotics Toolbox `RevoluteDH`).
    Standard,
    /// Modified Denavit–Hartenberg (Craig; Khalil), the Toolbox's `RevoluteMDH`.
    Modified,
    /// A chain extracted from a URDF file.
    Urdf,
}

/// One joint of the chain and the rigid body it carries.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's (or link's) name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The joint this one's body hangs from: an index into [`Robot::joints`] smaller than
    /// this joint's own, or `None` for a joint on the base (frame 0).
    pub parent: Option<usize>,
    /// The constant transform from the parent body's frame (frame 0 for a joint on the
    /// base) to the joint frame, in which `axis` is given.
    pub origin: Pose,
    /// Unit axis of the motion, in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Added to the joint coordinate before the motion (DH `theta` or `d` offsets).
    pub offset: f64,
    /// The moving body, in the frame after the joint motion.
    pub body: Inertial,
    /// The joint's motor, if the model has one (motor-referenced values).
    pub motor: Option<Motor>,
    /// Friction (motor-referenced), if given.
    pub friction: Option<Friction>,
    /// Joint limits (link-referenced).
    pub limits: Limits,
    /// For a joint that follows another (URDF `<mimic>`): which, and how. Such a joint has
    /// no coordinate of its own, and [`Robot::dof`] does not count it.
    pub mimic: Option<Mimic>,
}

/// A follower joint: `q = multiplier · q_leader + offset` (and `qd`, `qdd` scaled alike).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mimic {
    /// The leader's index in [`Robot::joints`]: an independent joint.
    pub leader: usize,
    /// `m` of `q = m · q_leader + offset`.
    pub multiplier: f64,
    /// `offset` of `q = m · q_leader + offset` (rad or m).
    pub offset: f64,
}

/// One angle whose sine and cosine the dynamics read: `multiplier · q[coordinate] + offset`
/// (`coordinate` indexes the whole configuration: past a floating base's seven).
/// [`Robot::angles`] lists them: first one per independent joint (`q_k + offset_k`: a
/// prismatic joint's is never read), then one per revolute mimic joint whose multiplier is
/// not ±1 (`m q_leader + c`, which the angle-sum identities cannot make from its leader's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Angle {
    /// The independent coordinate it moves with.
    pub coordinate: usize,
    /// `m` of `m · q + offset`.
    pub multiplier: f64,
    /// The constant part (rad).
    pub offset: f64,
}

impl Angle {
    /// Its value at the independent coordinates `q` (for a multiplier of 1 exactly
    /// `q[coordinate] + offset`).
    pub fn at(&self, q: &[f64]) -> f64 {
        let x = q.get(self.coordinate).copied().unwrap_or(f64::NAN);
        self.multiplier * x + self.offset
    }
}

/// The sines and cosines of `angles` at the independent coordinates `q` (`f64::sin_cos`),
/// zero for the angle of a joint that is not revolute (`revolute[k]` false: a prismatic
/// joint's `S`, `C` never enter the dynamics).
pub(crate) fn trig(angles: &[Angle], revolute: &[bool], q: &[f64]) -> (Vec<f64>, Vec<f64>) {
    angles
        .iter()
        .enumerate()
        .map(
            |(k, a)| {
                if revolute.get(k).copied().unwrap_or(true) {
                    a.at(q).sin_cos()
                } else {
                    (0.0, 0.0)
                }
            },
        )
        .unzip()
}

impl Joint {
    /// The joint's range for sampling states: its `limits.q`, or ±π rad (revolute) and
    /// ±0.5 m (prismatic) without one.
    pub fn range(&self) -> (f64, f64) {
        self.limits.q.unwrap_or(match self.kind {
            JointKind::Revolute => (-std::f64::consts::PI, std::f64::consts::PI),
            JointKind::Prismatic => (-0.5, 0.5),
        })
    }

    /// The transform from the parent body's frame to this body's frame at coordinate `q`.
    pub fn transform(&self, q: f64) -> Pose {
        let s = q + self.offset;
        let motion = match self.kind {
            JointKind::Revolute => Pose::from_parts(
                Translation3::identity(),
                Rotation3::from_axis_angle(&self.axis, s),
            ),
            JointKind::Prismatic => Pose::from_parts(
                Translation3::from(self.axis.into_inner() * s),
                Rotation3::identity(),
            ),
        };
        self.origin * motion
    }
}

/// A robot, a kinematic tree on a fixed base: the model every analysis and emitter works from.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// `[a-z][a-z0-9_]*`; becomes the generated crate's name.
    pub name: String,
    /// Free text, copied into generated docs.
    pub description: Option<String>,
    /// What the model was written in.
    pub convention: Convention,
    /// What the world frame is, in words: every pose, Jacobian and the gravity vector are
    /// expressed in it (for a URDF, its root link's frame).
    pub world: String,
    /// Gravitational acceleration in the world frame (m/s²).
    pub gravity: Vector3<f64>,
    /// World → frame 0 (the identity for a floating base, whose pose is in `q`).
    pub base: Pose,
    /// A floating base: a free-flyer joint between the world and frame 0 (Pinocchio's
    /// `JointModelFreeFlyer`), carrying this body (in frame 0). `None`: frame 0 is fixed
    /// where `base` puts it.
    pub floating: Option<Inertial>,
    /// The tip body's frame ([`Robot::tip`]) → tool frame.
    pub tool: Pose,
    /// The joints, each after its parent (a chain: base to tip).
    pub joints: Vec<Joint>,
    /// The named frames (every link of the model file, the DH tool), each after its parent.
    pub frames: Vec<Frame>,
    /// Wrist gear cross-coupling (book eq. 2.39), if any.
    pub coupling: Option<Coupling>,
    /// Significance thresholds for term culling, if given.
    pub cull: Option<Cull>,
}

impl Robot {
    /// Whether the tree is a serial chain: every joint's parent the joint before it.
    pub fn is_chain(&self) -> bool {
        self.joints.iter().enumerate().all(|(i, j)| j.parent == i.checked_sub(1))
    }

    /// Whether joint `a` supports joint `b`: `a` is `b` or one of its ancestors (`b`'s body
    /// moves when `a` does).
    pub fn supports(&self, a: usize, b: usize) -> bool {
        let mut at = Some(b);
        while let Some(i) = at {
            if i == a {
                return true;
            }
            if i < a {
                return false;
            }
            at = self.joints[i].parent;
        }
        false
    }

    /// The independent joints whose subtree (itself and every joint it supports, its
    /// followers included) carries no mass, no rotational inertia and no motor armature:
    /// their rows of the inertia matrix are zero, so `M` is singular. Empty for a model with
    /// dynamics; a kinematics-only model (a URDF without `<inertial>`) lists them.
    pub fn massless_joints(&self) -> Vec<usize> {
        let robot = self;
        let carries = |j: &Joint| {
            j.body.mass > 0.0
                || j.body.inertia.iter().any(|v| *v != 0.0)
                || j.motor.as_ref().is_some_and(|m| m.jm != 0.0 && m.gear != 0.0)
        };
        // Whether anything in each joint's subtree carries: children come after their parents,
        // so one backward pass folds every subtree into its root.
        let mut loaded: Vec<bool> = robot.joints.iter().map(carries).collect();
        let fold = |loaded: &mut Vec<bool>| {
            for i in (0..robot.joints.len()).rev() {
                if let Some(p) = robot.joints[i].parent {
                    loaded[p] |= loaded[i];
                }
            }
        };
        fold(&mut loaded);
        // A leader moves its followers' loads too, wherever they hang (then up its own parents).
        for (i, j) in robot.joints.iter().enumerate() {
            if let Some(m) = j.mimic {
                loaded[m.leader] |= loaded[i];
            }
        }
        fold(&mut loaded);
        (0..robot.joints.len()).filter(|&i| robot.joints[i].mimic.is_none() && !loaded[i]).collect()
    }

    /// The joints whose parent is none of the joints: the tree's leaves, in index order.
    pub fn leaves(&self) -> Vec<usize> {
        let mut has_child = vec![false; self.joints.len()];
        for j in &self.joints {
            if let Some(p) = j.parent {
                has_child[p] = true;
            }
        }
        (0..self.joints.len()).filter(|&i| !has_child[i]).collect()
    }

    /// The joint whose body carries the tool: the last joint (a leaf), whose pose and
    /// Jacobian `fkine` and `jacobian0` give. On a tree with several leaves the others are
    /// [`Robot::other_tips`].
    pub fn tip(&self) -> Option<usize> {
        self.joints.len().checked_sub(1)
    }

    /// The leaves other than [`Robot::tip`]: bodies whose kinematics no function reports.
    pub fn other_tips(&self) -> Vec<usize> {
        let tip = self.tip();
        self.leaves().into_iter().filter(|&l| Some(l) != tip).collect()
    }

    /// The length of the configuration `q`: seven for a floating base (`x y z`, then the
    /// quaternion `qx qy qz qw`) and one per independent joint.
    pub fn nq(&self) -> usize {
        self.dof() + if self.floating.is_some() { 7 } else { 0 }
    }

    /// The length of the velocity, acceleration and force vectors: six for a floating base
    /// (linear, then angular, in the base frame) and one per independent joint.
    pub fn nv(&self) -> usize {
        self.dof() + if self.floating.is_some() { 6 } else { 0 }
    }

    /// Where the joints' coordinates start in `q`: after a floating base's seven.
    pub fn configuration_offset(&self) -> usize {
        self.nq() - self.dof()
    }

    /// Where the joints' rates start in `qd` (and accelerations, torques): after a floating
    /// base's six.
    pub fn velocity_offset(&self) -> usize {
        self.nv() - self.dof()
    }

    /// Number of independent joints (mimic joints follow their leaders): the length of `q`
    /// on a fixed base.
    pub fn dof(&self) -> usize {
        self.joints.iter().filter(|j| j.mimic.is_none()).count()
    }

    /// The independent joints, in chain order: joint `i` of `q`, `qd`, `qdd` and the outputs.
    pub fn independent(&self) -> Vec<&Joint> {
        self.joints.iter().filter(|j| j.mimic.is_none()).collect()
    }

    /// `S`, chain joints × independent joints: the chain's rates are `S qd` (a follower's
    /// row holds its multiplier in its leader's column).
    pub fn selection(&self) -> DMatrix<f64> {
        let mut column = vec![0; self.joints.len()];
        let mut k = 0;
        for (i, j) in self.joints.iter().enumerate() {
            if j.mimic.is_none() {
                column[i] = k;
                k += 1;
            }
        }
        let mut s = DMatrix::zeros(self.joints.len(), k);
        for (i, j) in self.joints.iter().enumerate() {
            match j.mimic {
                None => s[(i, column[i])] = 1.0,
                Some(m) => s[(i, column[m.leader])] = m.multiplier,
            }
        }
        s
    }

    /// The angles whose sines and cosines the dynamics read, [`Angle`]'s order: `Sin(k)`
    /// and `Cos(k)` of the symbolic code are those of angle `k`.
    pub fn angles(&self) -> Vec<Angle> {
        let first = self.configuration_offset();
        let mut angles: Vec<Angle> = (0..self.dof())
            .zip(self.independent())
            .map(|(k, j)| Angle { coordinate: first + k, multiplier: 1.0, offset: j.offset })
            .collect();
        let coordinate: Vec<usize> = self.coordinates().iter().map(|c| first + c).collect();
        for j in &self.joints {
            if let Some(m) = j.mimic
                && Self::own_angle(j)
            {
                angles.push(Angle {
                    coordinate: coordinate[m.leader],
                    multiplier: m.multiplier,
                    offset: m.offset + j.offset,
                });
            }
        }
        angles
    }

    /// Whether joint `j`, a mimic joint, has an angle of its own in [`Robot::angles`]: a
    /// revolute follower whose multiplier is not ±1.
    pub(crate) fn own_angle(j: &Joint) -> bool {
        j.kind == JointKind::Revolute && j.mimic.is_some_and(|m| m.multiplier.abs() != 1.0)
    }

    /// For every joint, the index of its independent coordinate (a follower: the one after
    /// the independent joints before it; use its leader's).
    fn coordinates(&self) -> Vec<usize> {
        let mut k = 0;
        self.joints
            .iter()
            .map(|j| {
                let c = k;
                if j.mimic.is_none() {
                    k += 1;
                }
                c
            })
            .collect()
    }

    /// Every chain joint's coordinate from the independent ones: `S q + offsets`.
    pub fn chain_coordinates(&self, q: &[f64]) -> Vec<f64> {
        let mut full = self.chain_rates(q);
        for (v, j) in full.iter_mut().zip(&self.joints) {
            if let Some(m) = j.mimic {
                *v += m.offset;
            }
        }
        full
    }

    /// Every chain joint's rate (or acceleration) from the independent ones: `S qd`.
    pub fn chain_rates(&self, qd: &[f64]) -> Vec<f64> {
        let mut it = qd.iter();
        let mut full: Vec<f64> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            full.push(if j.mimic.is_none() { it.next().copied().unwrap_or(0.0) } else { 0.0 });
        }
        for (i, j) in self.joints.iter().enumerate() {
            if let Some(m) = j.mimic {
                full[i] = m.multiplier * full[m.leader];
            }
        }
        full
    }

    /// The gear matrix `G` (motor angles = `G` · link angles), n×n over the independent
    /// joints: the gear ratios on the diagonal (zero for a joint without a motor) and the
    /// wrist coupling of eq. 2.39.
    pub fn gear_matrix(&self) -> DMatrix<f64> {
        let n = self.dof();
        let joints = self.independent();
        let ratio = |i: usize| joints[i].motor.as_ref().map_or(0.0, |m| m.gear);
        let mut g = DMatrix::from_fn(n, n, |i, j| if i == j { ratio(i) } else { 0.0 });
        if let Some(c) = &self.coupling
            && n >= 6
        {
            g[(4, 3)] = c.g45 * ratio(4);
            g[(5, 3)] = c.g46 * ratio(5);
            g[(5, 4)] = c.g56 * ratio(5);
        }
        g
    }

    /// The armature inertia reflected to the links, `Gᵀ diag(Jm) G` (book eq. 2.41).
    pub fn armature(&self) -> DMatrix<f64> {
        let g = self.gear_matrix();
        let jm = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            self.dof(),
            self.independent().iter().map(|j| j.motor.as_ref().map_or(0.0, |m| m.jm)),
        ));
        g.transpose() * jm * g
    }

    /// The same robot without motors (rigid-body dynamics only), as the Robotics Toolbox
    /// or Pinocchio would see a model with no armature data.
    pub fn without_motors(&self) -> Robot {
        let mut r = self.clone();
        for j in &mut r.joints {
            j.motor = None;
        }
        r.coupling = None;
        r
    }
}
