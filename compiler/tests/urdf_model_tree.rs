//! The URDF front end's tree, against the URDF read independently: urdf-rs parses it, the
//! joints a selection keeps, their depth-first order and parents, every body's frame and
//! the mass merged into the bodies are all worked out here from that parse (poses composed
//! with nalgebra's own Euler angles). And one `--tip` is the chain it always was, bit for
//! bit: `golden/urdf_one_tip.txt` holds a hash of every number of every single-tip model of
//! the committed URDFs, recorded by the front end before it loaded trees.

mod common;

use std::collections::{HashMap, HashSet};

use nalgebra::{Isometry3, Matrix3, Matrix4, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, ModelError, Pose, Robot, Span, load, load_urdf_str};

// ------------------------------------------------------------------ the URDF, read here

/// A URDF as urdf-rs reads it, with its tree.
struct Urdf {
    r: urdf_rs::Robot,
    /// For each link, the index of the joint whose child it is.
    parent: HashMap<String, usize>,
}

impl Urdf {
    fn text(text: &str) -> Urdf {
        // urdf-rs refuses a `<texture/>` without a file name, which the dynamics never read.
        let r = urdf_rs::read_from_string(&text.replace("<texture/>", "")).unwrap();
        let parent = r.joints.iter().enumerate().map(|(i, j)| (j.child.link.clone(), i)).collect();
        Urdf { r, parent }
    }

    fn file(file: &str) -> Urdf {
        Urdf::text(&std::fs::read_to_string(common::robots_dir().join(file)).unwrap())
    }

    fn root(&self) -> &str {
        let l = self.r.links.iter().find(|l| !self.parent.contains_key(&l.name)).unwrap();
        &l.name
    }

    fn moving(&self, j: &urdf_rs::Joint) -> bool {
        j.joint_type != urdf_rs::JointType::Fixed
    }

    /// The joints from the root down to `link`.
    fn path(&self, link: &str) -> Vec<&urdf_rs::Joint> {
        let mut out = Vec::new();
        let mut at = link;
        while let Some(&j) = self.parent.get(at) {
            out.push(&self.r.joints[j]);
            at = &self.r.joints[j].parent.link;
        }
        out.reverse();
        out
    }

    /// The moving joints below `link`, depth first, children in file order (recursively, as
    /// the front end does not).
    fn preorder(&self, link: &str, out: &mut Vec<String>) {
        for j in self.r.joints.iter().filter(|j| j.parent.link == link) {
            if self.moving(j) {
                out.push(j.name.clone());
            }
            self.preorder(&j.child.link, out);
        }
    }

    /// The pose of `link` in the root's frame, each moving joint at its coordinate in `q`
    /// (a joint `q` does not name is at zero).
    fn pose(&self, link: &str, q: &HashMap<String, f64>) -> Isometry3<f64> {
        let mut t = Isometry3::identity();
        for j in self.path(link) {
            let (o, a) = (&j.origin, &j.axis.xyz);
            t *= Isometry3::from_parts(
                Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
                UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
            );
            let x = q.get(&j.name).copied().unwrap_or(0.0);
            let axis = Unit::new_normalize(Vector3::new(a[0], a[1], a[2]));
            t *= match j.joint_type {
                urdf_rs::JointType::Prismatic => Isometry3::from_parts(
                    Translation3::from(axis.into_inner() * x),
                    UnitQuaternion::identity(),
                ),
                urdf_rs::JointType::Fixed => Isometry3::identity(),
                _ => Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(&axis, x),
                ),
            };
        }
        t
    }

    /// The coordinates of the URDF's joints for the model's independent `q`: each model joint
    /// by its name, a follower from its own `<mimic>` (the others stay at zero).
    fn coordinates(&self, robot: &Robot, q: &[f64]) -> HashMap<String, f64> {
        let mut it = q.iter();
        let mut out = HashMap::new();
        for j in robot.joints.iter().filter(|j| j.mimic.is_none()) {
            out.insert(j.name.clone(), *it.next().unwrap());
        }
        for j in &robot.joints {
            let uj = self.r.joints.iter().find(|u| u.name == j.name).unwrap();
            if let Some(m) = &uj.mimic {
                let leader = out[&m.joint];
                let x = m.multiplier.unwrap_or(1.0) * leader + m.offset.unwrap_or(0.0);
                out.insert(j.name.clone(), x);
            }
        }
        out
    }
}

// ------------------------------------------------------------------ the model's side

fn homogeneous(p: &Pose) -> Matrix4<f64> {
    p.to_homogeneous()
}

/// Every body's frame in the world, composed along the parents with `Joint::transform`.
fn body_frames(r: &Robot, q: &[f64]) -> Vec<Pose> {
    let full = r.chain_coordinates(q);
    let mut w: Vec<Pose> = Vec::new();
    for (i, j) in r.joints.iter().enumerate() {
        let parent = match j.parent {
            Some(p) => {
                assert!(p < i, "{}: parent {p} not before {i}", j.name);
                w[p]
            }
            None => r.base,
        };
        w.push(parent * j.transform(full[i]));
    }
    w
}

fn random_q(r: &Robot, rng: &mut ChaCha8Rng) -> Vec<f64> {
    (0..r.dof()).map(|_| rng.random_range(-2.5..2.5)).collect()
}

fn selection(base: Option<&str>, tips: &[&str]) -> ChainSelection {
    ChainSelection {
        base: base.map(str::to_string),
        tips: tips.iter().map(|t| t.to_string()).collect(),
        allow_nonphysical: true,
        floating: false,
    }
}

fn names(r: &Robot) -> Vec<&str> {
    r.joints.iter().map(|j| j.name.as_str()).collect()
}

fn parents(r: &Robot) -> Vec<Option<usize>> {
    r.joints.iter().map(|j| j.parent).collect()
}

/// Every body's frame, and the tool's, against the URDF's own links at the same state.
#[track_caller]
fn frames_match(u: &Urdf, r: &Robot, tool_link: Option<&str>, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..20 {
        let q = random_q(r, &mut rng);
        let coords = u.coordinates(r, &q);
        let w = body_frames(r, &q);
        for (i, j) in r.joints.iter().enumerate() {
            let link = &u.r.joints.iter().find(|uj| uj.name == j.name).unwrap().child.link;
            let want = u.pose(link, &coords).to_homogeneous();
            let err = (homogeneous(&w[i]) - want).abs().max();
            assert!(err < 1e-12, "body of {} ({link}) at {q:?}: {err:e}", j.name);
        }
        let tip = r.tip().unwrap();
        let tool = homogeneous(&(w[tip] * r.tool));
        let want = match tool_link {
            Some(l) => u.pose(l, &coords).to_homogeneous(),
            None => homogeneous(&w[tip]),
        };
        assert!((tool - want).abs().max() < 1e-12, "tool {tool_link:?} at {q:?}");
    }
}

/// Mass, first moment and inertia about the world origin of everything the model's bodies
/// carry, against the URDF's links below a model joint (locked joints at zero).
#[track_caller]
fn mass_matches(u: &Urdf, r: &Robot, seed: u64) {
    let kept: HashSet<&str> = names(r).into_iter().collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let about_origin = |m: f64, c: Vector3<f64>, i: Matrix3<f64>| {
        i + (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * m
    };
    for _ in 0..10 {
        let q = random_q(r, &mut rng);
        let coords = u.coordinates(r, &q);
        let (mut mass, mut moment, mut inertia) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for l in &u.r.links {
            if !u.path(&l.name).iter().any(|j| kept.contains(j.name.as_str())) {
                continue; // the ground
            }
            let x = u.pose(&l.name, &coords);
            let o = &l.inertial.origin;
            let frame = x * Isometry3::from_parts(
                Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
                UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
            );
            let i = &l.inertial.inertia;
            let local = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
            let rot = frame.rotation.to_rotation_matrix().into_inner();
            let (m, c) = (l.inertial.mass.value, frame.translation.vector);
            mass += m;
            moment += c * m;
            inertia += about_origin(m, c, rot * local * rot.transpose());
        }
        let (mut got_mass, mut got_moment, mut got_inertia) =
            (0.0, Vector3::zeros(), Matrix3::zeros());
        for (j, w) in r.joints.iter().zip(body_frames(r, &q)) {
            let b = &j.body;
            let c = w.transform_point(&b.com.into()).coords;
            let rot = w.rotation.matrix();
            got_mass += b.mass;
            got_moment += c * b.mass;
            got_inertia += about_origin(b.mass, c, rot * b.inertia * rot.transpose());
        }
        assert!((got_mass - mass).abs() < 1e-12 * mass, "mass {got_mass} vs {mass}");
        assert!((got_moment - moment).norm() < 1e-12 * mass.max(1.0), "first moment at {q:?}");
        let scale = inertia.norm().max(1e-9);
        assert!((got_inertia - inertia).norm() < 1e-12 * scale.max(1.0), "inertia at {q:?}");
    }
}

// ------------------------------------------------------------------ hand3.urdf

#[test]
fn urdf_hand3_is_numbered_depth_first_with_its_parents() {
    let r = common::robot("hand3.urdf");
    assert_eq!(names(&r), ["wrist", "f1_j1", "f1_j2", "f2_j1", "f2_j2", "f3_j1", "f3_j2"]);
    assert_eq!(parents(&r), [None, Some(0), Some(1), Some(0), Some(3), Some(0), Some(5)]);
    assert!(!r.is_chain());
    assert_eq!(r.leaves(), [2, 4, 6]);
    assert_eq!((r.tip(), r.other_tips()), (Some(6), vec![2, 4]));
    // The thumb's base follows the index finger's, on another branch.
    let m = r.joints[5].mimic.expect("f3_j1 follows f1_j1");
    assert_eq!((m.leader, m.multiplier, m.offset), (1, -0.8, 0.0));
    assert_eq!(r.dof(), 6);
    // Against the order worked out here from urdf-rs's parse.
    let u = Urdf::file("hand3.urdf");
    let mut order = Vec::new();
    u.preorder(u.root(), &mut order);
    assert_eq!(names(&r), order);
}

#[test]
fn urdf_every_body_frame_is_the_urdfs_own() {
    // Trees loaded whole (the tool the last body's deepest fixed link), from a --base, and
    // the supporting joints of several tips (the tool the tip given last in the last body).
    type Case<'a> = (&'a str, Option<&'a str>, &'a [&'a str], Option<&'a str>);
    let cases: &[Case] = &[
        ("hand3.urdf", None, &[], Some("f3_tip")),
        ("hand3.urdf", None, &["f3_tip", "f1_tip"], Some("f3_tip")),
        ("hand3.urdf", None, &["f2_distal"], Some("f2_distal")),
        ("hand3.urdf", None, &["camera", "f2_tip"], Some("f2_tip")),
        ("arm7.urdf", None, &[], Some("tool0")),
        ("arm7.urdf", Some("pedestal"), &[], Some("tool0")),
        ("arm7.urdf", None, &["finger", "camera"], Some("finger")),
        ("arm7.urdf", None, &["tool0", "link7"], Some("link7")),
        ("arm7.urdf", None, &["camera"], Some("camera")),
        ("external/panda.urdf", None, &[], None),
        ("external/panda.urdf", None, &["panda_hand_tcp"], Some("panda_hand_tcp")),
        ("external/panda.urdf", None, &["panda_leftfinger", "panda_rightfinger"], None),
        ("gripper_mimic.urdf", None, &[], None),
        ("workcell.urdf", Some("arm_base"), &[], Some("tool0")),
        ("puma560.urdf", None, &[], Some("tool0")),
    ];
    for (k, &(file, base, tips, tool)) in cases.iter().enumerate() {
        let r = load(&common::robots_dir().join(file), &selection(base, tips))
            .unwrap_or_else(|e| panic!("{file} {tips:?}: {e}"));
        frames_match(&Urdf::file(file), &r, tool, k as u64);
    }
}

#[test]
fn urdf_merged_bodies_carry_every_link_below_a_joint() {
    let cases: &[(&str, &[&str])] = &[
        ("hand3.urdf", &[]),
        ("hand3.urdf", &["f2_tip"]),
        ("hand3.urdf", &["f3_tip", "f1_distal"]),
        ("arm7.urdf", &[]),
        ("arm7.urdf", &["tool0"]),
        ("arm7.urdf", &["camera"]),
        ("arm7.urdf", &["link2"]),
        ("external/panda.urdf", &[]),
        ("external/panda.urdf", &["panda_link4"]),
    ];
    for (k, &(file, tips)) in cases.iter().enumerate() {
        let r = load(&common::robots_dir().join(file), &selection(None, tips)).unwrap();
        mass_matches(&Urdf::file(file), &r, 100 + k as u64);
    }
    // The hand with only its wrist: every finger locked, and the whole hand on that body.
    let u = Urdf::file("hand3.urdf");
    let r = load(&common::robots_dir().join("hand3.urdf"), &selection(None, &["palm"])).unwrap();
    assert_eq!(names(&r), ["wrist"]);
    mass_matches(&u, &r, 99);
    let below: f64 =
        u.r.links.iter().filter(|l| l.name != "base").map(|l| l.inertial.mass.value).sum();
    assert!((r.joints[0].body.mass - below).abs() < 1e-15, "{} vs {below}", r.joints[0].body.mass);
}

#[test]
fn urdf_two_tips_keep_exactly_the_joints_that_support_them() {
    // Every pair of links of three trees: the model is the moving joints on the way to
    // either, in the URDF's depth-first order, each hanging from its nearest kept moving
    // ancestor; or an error, exactly when a tip has no moving joint above it or a mimic pair
    // is split between kept and locked.
    let mut loaded = 0u64;
    for file in ["hand3.urdf", "arm7.urdf", "external/panda.urdf"] {
        let u = Urdf::file(file);
        let mut order = Vec::new();
        u.preorder(u.root(), &mut order);
        let links: Vec<&str> = u.r.links.iter().map(|l| l.name.as_str()).collect();
        for a in &links {
            for b in &links {
                let supporting: HashSet<String> = [a, b]
                    .iter()
                    .flat_map(|t| u.path(t))
                    .filter(|j| u.moving(j))
                    .map(|j| j.name.clone())
                    .collect();
                let bare = [a, b].iter().any(|t| !u.path(t).iter().any(|j| u.moving(j)));
                let split = u.r.joints.iter().any(|f| {
                    f.mimic.as_ref().is_some_and(|m| {
                        u.moving(f) && supporting.contains(&f.name) != supporting.contains(&m.joint)
                    })
                });
                let got = load(&common::robots_dir().join(file), &selection(None, &[a, b]));
                let r = match got {
                    Err(e) => {
                        assert!(bare || split, "{file} --tip {a} --tip {b}: {e}");
                        let s = e.to_string();
                        assert!(
                            s.contains(if bare { "joint between base and tip" } else { "mimic" }),
                            "{s}"
                        );
                        continue;
                    }
                    Ok(r) => r,
                };
                assert!(!bare && !split, "{file} --tip {a} --tip {b} loads");
                loaded += 1;
                let want: Vec<&str> =
                    order.iter().filter(|n| supporting.contains(*n)).map(String::as_str).collect();
                assert_eq!(names(&r), want, "{file} --tip {a} --tip {b}");
                for (i, j) in r.joints.iter().enumerate() {
                    let link = &u.r.joints.iter().find(|x| x.name == j.name).unwrap().parent.link;
                    let above =
                        u.path(link).into_iter().rev().find(|x| supporting.contains(&x.name));
                    let want =
                        above.map(|x| r.joints.iter().position(|y| y.name == x.name).unwrap());
                    assert_eq!(j.parent, want, "{file} --tip {a} --tip {b}: parent of {}", j.name);
                    assert!(j.parent.is_none_or(|p| p < i));
                }
                // The last joint's body holds one of the tips, and the tool is the one given last.
                let last = &r.joints[r.tip().unwrap()].name;
                let in_last = |t: &str| {
                    let path = u.path(t);
                    path.iter().rev().find(|j| u.moving(j)).is_some_and(|j| &j.name == last)
                };
                let tool = [b, a].into_iter().find(|t| in_last(t));
                assert!(tool.is_some(), "{file} --tip {a} --tip {b}: no tip in the last body");
                if loaded.is_multiple_of(7) {
                    frames_match(&u, &r, tool.copied(), loaded);
                }
            }
        }
    }
    assert!(loaded > 250, "{loaded} pairs loaded");
}

/// Joints listed out of order: children before their parents, siblings in an order that is
/// neither depth-first nor by name; a follower whose leader comes later, on another branch.
fn scrambled() -> String {
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><inertial><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/><mass value="0.5"/><inertia ixx="0.002" iyy="0.003" izz="0.004" ixy="0.0001" iyz="0" ixz="0"/></inertial></link>"#
        )
    };
    let joint = |n: &str, kind: &str, p: &str, c: &str, o: &str, axis: &str, extra: &str| {
        format!(
            r#"<joint name="{n}" type="{kind}"><parent link="{p}"/><child link="{c}"/><origin {o}/><axis xyz="{axis}"/>{extra}</joint>"#
        )
    };
    let parts = [
        link("b1"),
        joint("jb1", "revolute", "b", "b1", r#"xyz="0 0.1 0" rpy="0.2 0 0""#, "1 0 0", ""),
        joint("jy2", "prismatic", "y", "y2", r#"xyz="0.05 0 0""#, "0 0 1", ""),
        link("base"),
        link("a"),
        joint("ja", "revolute", "base", "a", r#"xyz="0 0 0.1""#, "0 0 1", ""),
        joint(
            "jc",
            "revolute",
            "base",
            "c",
            r#"xyz="0.2 0 0" rpy="0 0 0.5""#,
            "0 1 0",
            r#"<mimic joint="jb1" multiplier="1" offset="0.3"/>"#,
        ),
        link("z"),
        joint("jz", "revolute", "a", "z", r#"xyz="0.1 0 0""#, "1 0 0", ""),
        joint("fixed_b", "fixed", "base", "fb", r#"xyz="-0.2 0 0.05" rpy="0 0.3 0""#, "1 0 0", ""),
        link("y"),
        link("y2"),
        joint("jy", "revolute", "a", "y", r#"xyz="0 0.1 0" rpy="0.4 -0.2 0.1""#, "0 0.6 0.8", ""),
        link("c"),
        link("fb"),
        link("b"),
        joint("jbm", "revolute", "fb", "b", r#"xyz="0 0 0.1""#, "0 0 1", ""),
    ];
    format!("<?xml version=\"1.0\"?>\n<robot name=\"scrambled\">\n{}\n</robot>\n", parts.join("\n"))
}

#[test]
fn urdf_siblings_out_of_order_in_the_file_are_numbered_depth_first() {
    let text = scrambled();
    let r = load_urdf_str(&text, "scrambled.urdf", &ChainSelection::default()).unwrap();
    // base's joints in file order: ja, jc, fixed_b (→ jbm); a's: jz, jy (not by name).
    assert_eq!(names(&r), ["ja", "jz", "jy", "jy2", "jc", "jbm", "jb1"]);
    assert_eq!(parents(&r), [None, Some(0), Some(0), Some(2), None, None, Some(5)]);
    let m = r.joints[4].mimic.expect("jc follows jb1");
    assert_eq!((m.leader, m.multiplier, m.offset), (6, 1.0, 0.3));
    let u = Urdf::text(&text);
    let mut order = Vec::new();
    u.preorder(u.root(), &mut order);
    assert_eq!(names(&r), order);
    // jb1's body has no fixed link below it: the tool is its frame.
    assert_eq!(r.tool, Pose::identity());
    frames_match(&u, &r, None, 9);
    mass_matches(&u, &r, 9);
    // Two tips on two branches: the branch of jc (and its leader) and of jz.
    let sel =
        ChainSelection { tips: vec!["c".into(), "z".into(), "b1".into()], ..Default::default() };
    let r = load_urdf_str(&text, "scrambled.urdf", &sel).unwrap();
    assert_eq!(names(&r), ["ja", "jz", "jc", "jbm", "jb1"]);
    assert_eq!(parents(&r), [None, Some(0), None, None, Some(3)]);
    frames_match(&u, &r, Some("b1"), 10);
    mass_matches(&u, &r, 10);
}

// ------------------------------------------------------------------ one tip: today's chain

/// Every number of a loaded model that the front end sets, as the bits of each `f64`, with
/// its names, kinds, parents and mimic relations: equal strings are bit-for-bit equal models.
fn canonical(r: &Robot) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let bits = |s: &mut String, xs: &[f64]| {
        for x in xs {
            write!(s, "{:016x} ", x.to_bits()).unwrap();
        }
        s.push('\n');
    };
    writeln!(s, "{} {:?} {:?} {:?}", r.name, r.world, r.convention, r.description).unwrap();
    bits(&mut s, r.gravity.as_slice());
    bits(&mut s, r.base.to_homogeneous().as_slice());
    bits(&mut s, r.tool.to_homogeneous().as_slice());
    for j in &r.joints {
        writeln!(s, "{} {:?} {:?}", j.name, j.kind, j.parent).unwrap();
        bits(&mut s, j.origin.to_homogeneous().as_slice());
        bits(&mut s, j.axis.as_slice());
        bits(&mut s, &[j.offset, j.body.mass]);
        bits(&mut s, j.body.com.as_slice());
        bits(&mut s, j.body.inertia.as_slice());
        let l = &j.limits;
        let (lo, hi) = l.q.unwrap_or((f64::NAN, f64::NAN));
        let opt = |x: Option<f64>| x.unwrap_or(f64::NAN);
        bits(&mut s, &[lo, hi, opt(l.qd), opt(l.qdd), opt(l.torque)]);
        match j.mimic {
            Some(m) => {
                write!(s, "mimic {} ", m.leader).unwrap();
                bits(&mut s, &[m.multiplier, m.offset]);
            }
            None => s.push_str("independent\n"),
        }
        writeln!(s, "{} {}", j.motor.is_some(), j.friction.is_some()).unwrap();
    }
    writeln!(s, "{} {}", r.coupling.is_some(), r.cull.is_some()).unwrap();
    s
}

fn fnv(s: &str) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in s.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

#[test]
fn urdf_one_tip_is_the_chain_it_always_was_bit_for_bit() {
    // Each line: file, base, tip ("-": none), and what the front end made of it before it
    // loaded trees: `ok <hash of canonical()> <joints>` or `err`. Trees (arm7, the Panda)
    // once defaulted to their deepest leaf: their `-` lines are checked as that leaf's tip.
    let golden =
        std::fs::read_to_string(common::workspace().join("compiler/tests/golden/urdf_one_tip.txt"))
            .unwrap();
    let deepest = HashMap::from([("arm7.urdf", "tool0")]);
    let (mut ok, mut err) = (0, 0);
    for line in golden.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split('\t').collect();
        let [file, base, tip, then] = f[..] else { panic!("{line}") };
        let base = (base != "-").then_some(base);
        let tip = match (tip, deepest.get(file)) {
            ("-", Some(leaf)) => Some(*leaf),
            ("-", None) if file == "external/panda.urdf" => continue,
            ("-", None) => None,
            (t, _) => Some(t),
        };
        let tips: Vec<&str> = tip.into_iter().collect();
        let now = load(&common::robots_dir().join(file), &selection(base, &tips));
        match (then.split(' ').collect::<Vec<_>>().as_slice(), now) {
            (["ok", hash, _], Ok(r)) => {
                assert_eq!(
                    &format!("{:016x}", fnv(&canonical(&r))),
                    hash,
                    "{line}\n{}",
                    canonical(&r)
                );
                ok += 1;
            }
            (["err"], Err(_)) => err += 1,
            (_, now) => panic!("{line}: now {:?}", now.map(|r| names(&r).join(","))),
        }
    }
    assert!(ok > 90 && err > 400, "{ok} chains, {err} errors");
}

// ------------------------------------------------------------------ the tool, by default

#[test]
fn urdf_the_default_tool_is_the_last_bodys_deepest_fixed_link() {
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><inertial><mass value="0.5"/><inertia ixx="0.002" iyy="0.002" izz="0.002" ixy="0" iyz="0" ixz="0"/></inertial></link>"#
        )
    };
    let joint = |n: &str, kind: &str, p: &str, c: &str, xyz: &str| {
        format!(
            r#"<joint name="{n}" type="{kind}"><parent link="{p}"/><child link="{c}"/><origin xyz="{xyz}" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/></joint>"#
        )
    };
    let robot = |extra: &[String]| {
        let mut parts = vec![
            link("base"),
            link("l1"),
            link("l2"),
            link("side"),
            joint("j1", "revolute", "base", "l1", "0 0 0.1"),
            joint("j2", "revolute", "l1", "l2", "0 0 0.2"),
            // A fixed link on an earlier body, deeper from the root than any on l2: the old
            // deepest-leaf default; it names no tool now.
            joint("s1", "fixed", "l1", "side", "0.1 0 0"),
        ];
        parts.extend_from_slice(extra);
        format!("<robot name=\"t\">\n{}\n</robot>\n", parts.join("\n"))
    };
    let load = |text: &str| load_urdf_str(text, "t.urdf", &ChainSelection::default()).unwrap();
    // One fixed branch on the last body: its end.
    let text = robot(&[
        link("flange"),
        link("tcp"),
        joint("f1", "fixed", "l2", "flange", "0 0 0.05"),
        joint("f2", "fixed", "flange", "tcp", "0 0.01 0.02"),
    ]);
    let (r, u) = (load(&text), Urdf::text(&text));
    frames_match(&u, &r, Some("tcp"), 1);
    mass_matches(&u, &r, 1);
    // Two branches, one deeper: the deeper one's end.
    let text = robot(&[
        link("flange"),
        link("tcp"),
        link("cam"),
        joint("f1", "fixed", "l2", "flange", "0 0 0.05"),
        joint("c1", "fixed", "l2", "cam", "0.03 0 0"),
        joint("f2", "fixed", "flange", "tcp", "0 0.01 0.02"),
    ]);
    frames_match(&Urdf::text(&text), &load(&text), Some("tcp"), 2);
    // Two of the same depth: none, the tool is the body's own frame.
    let text = robot(&[
        link("flange"),
        link("cam"),
        joint("f1", "fixed", "l2", "flange", "0 0 0.05"),
        joint("c1", "fixed", "l2", "cam", "0.03 0 0"),
    ]);
    let (r, u) = (load(&text), Urdf::text(&text));
    assert_eq!(r.tool, Pose::identity());
    frames_match(&u, &r, None, 3);
    mass_matches(&u, &r, 3);
}

// ------------------------------------------------------------------ errors, placed

#[track_caller]
fn fails(file: &str, tips: &[&str]) -> ModelError {
    match load(&common::robots_dir().join(file), &selection(None, tips)) {
        Ok(r) => panic!("{file} {tips:?} loads: {:?}", names(&r)),
        Err(e) => e,
    }
}

/// The line and column of the first occurrence of `needle` in `robots/<file>`.
fn place(file: &str, needle: &str) -> Span {
    let text = std::fs::read_to_string(common::robots_dir().join(file)).unwrap();
    let at = text.find(needle).unwrap();
    let line = text[..at].matches('\n').count() + 1;
    let col = at - text[..at].rfind('\n').map_or(0, |n| n + 1) + 1;
    Span { line, col }
}

#[test]
fn urdf_a_mimic_pair_split_between_kept_and_locked_is_an_error_at_the_mimic() {
    let mimic = place("hand3.urdf", r#"<mimic joint="f1_j1""#);
    // The thumb kept, its leader (the index finger) locked.
    let e = fails("hand3.urdf", &["f2_tip", "f3_tip"]);
    assert_eq!(e.path, r#"robot/joint[@name="f3_j1"]/mimic"#, "{e}");
    assert_eq!(e.span, Some(mimic), "{e}");
    assert!(e.expected.contains("mimic a moving joint of the model"), "{e}");
    assert!(e.found.contains("\"f1_j1\"") && e.found.contains("locked"), "{e}");
    // The index finger kept, the thumb that follows it locked.
    let e = fails("hand3.urdf", &["f1_tip", "f2_tip"]);
    assert_eq!(e.path, r#"robot/joint[@name="f3_j1"]/mimic"#, "{e}");
    assert_eq!(e.span, Some(mimic), "{e}");
    assert!(e.expected.contains("no locked joint that mimics a moving one"), "{e}");
    // Both kept, or both locked: fine.
    let both =
        load(&common::robots_dir().join("hand3.urdf"), &selection(None, &["f1_tip", "f3_tip"]));
    assert_eq!(names(&both.unwrap()), ["wrist", "f1_j1", "f1_j2", "f3_j1", "f3_j2"]);
    let neither = load(&common::robots_dir().join("hand3.urdf"), &selection(None, &["f2_tip"]));
    assert_eq!(names(&neither.unwrap()), ["wrist", "f2_j1", "f2_j2"]);
    // The Panda's fingers alike: one kept and one locked is an error, both kept are fine.
    let e = fails("external/panda.urdf", &["panda_leftfinger"]);
    assert_eq!(e.path, r#"robot/joint[@name="panda_finger_joint2"]/mimic"#, "{e}");
    assert_eq!(e.span, Some(place("external/panda.urdf", "<mimic")), "{e}");
    let r = common::load_file(&common::robots_dir().join("external/panda.urdf"));
    assert_eq!(r.dof(), 8);
    assert_eq!(r.joints[8].mimic.map(|m| m.leader), Some(7));
}

#[test]
fn urdf_cross_branch_mimics_keep_the_followers_rules() {
    let text = scrambled();
    // A revolute multiplier other than ±1, on another branch too: an angle of its own.
    let half = text.replace(r#"multiplier="1" offset="0.3""#, r#"multiplier="0.5" offset="0.3""#);
    let r = load_urdf_str(&half, "s.urdf", &ChainSelection::default()).expect("loads");
    let jc = r.joints.iter().position(|j| j.name == "jc").expect("jc");
    assert_eq!(r.joints[jc].mimic.map(|m| m.multiplier), Some(0.5));
    assert_eq!(r.angles().len(), r.dof() + 1);
    // A leader that itself follows another (jb1 made to follow jz) is refused.
    let chain = text.replacen(
        r#"<child link="b1"/><origin xyz="0 0.1 0" rpy="0.2 0 0"/><axis xyz="1 0 0"/>"#,
        r#"<child link="b1"/><origin xyz="0 0.1 0" rpy="0.2 0 0"/><axis xyz="1 0 0"/><mimic joint="jz"/>"#,
        1,
    );
    let e = load_urdf_str(&chain, "s.urdf", &ChainSelection::default()).unwrap_err();
    assert_eq!(e.path, r#"robot/joint[@name="jc"]/mimic"#, "{e}");
    assert!(e.expected.contains("not itself a mimic"), "{e}");
}

#[test]
fn urdf_two_parents_and_cycles_are_placed_errors() {
    let text = scrambled();
    // b1 also the child of a joint on another branch: two parents.
    let two = text.replace(
        "</robot>",
        r#"<joint name="extra" type="revolute"><parent link="z"/><child link="b1"/></joint>
</robot>"#,
    );
    let e = load_urdf_str(&two, "s.urdf", &ChainSelection::default()).unwrap_err();
    assert_eq!(e.path, r#"robot/joint[@name="extra"]"#, "{e}");
    let line = two.lines().position(|l| l.contains(r#"name="extra""#)).unwrap() + 1;
    assert_eq!(e.span, Some(Span { line, col: 1 }), "{e}");
    assert!(e.found.contains("closed loop") && e.found.contains("\"jb1\""), "{e}");
    // A cycle cut off from the root: y2 → q → y2 (no way in, so no link has two parents).
    let cycle = text.replace(
        "</robot>",
        r#"<link name="p"/><link name="q"/>
<joint name="pq" type="revolute"><parent link="p"/><child link="q"/></joint>
<joint name="qp" type="revolute"><parent link="q"/><child link="p"/></joint>
</robot>"#,
    );
    let e = load_urdf_str(&cycle, "s.urdf", &ChainSelection::default()).unwrap_err();
    assert_eq!(e.path, r#"robot/link[@name="p"]"#, "{e}");
    let line = cycle.lines().position(|l| l.contains(r#"<link name="p"/>"#)).unwrap() + 1;
    assert_eq!(e.span, Some(Span { line, col: 1 }), "{e}");
    assert!(e.found.contains("closed loop"), "{e}");
}

#[test]
fn urdf_at_most_32_moving_joints_in_the_tree_and_tips_can_keep_fewer() {
    // A base with 33 one-joint arms: the whole tree is too many; two tips are two joints.
    let mut parts = vec![r#"<link name="base"/>"#.to_string()];
    for k in 0..33 {
        parts.push(format!(
            r#"<link name="l{k}"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>"#
        ));
        parts.push(format!(
            r#"<joint name="j{k}" type="revolute"><parent link="base"/><child link="l{k}"/><axis xyz="0 0 1"/></joint>"#
        ));
    }
    let text = format!("<robot name=\"star\">\n{}\n</robot>\n", parts.join("\n"));
    let e = load_urdf_str(&text, "star.urdf", &ChainSelection::default()).unwrap_err();
    assert!(e.expected.contains("at most 32 moving joints") && e.found == "33", "{e}");
    let sel = ChainSelection { tips: vec!["l3".into(), "l30".into()], ..Default::default() };
    let r = load_urdf_str(&text, "star.urdf", &sel).unwrap();
    assert_eq!((names(&r), parents(&r)), (vec!["j3", "j30"], vec![None, None]));
    // The locked arms are ground (they hang from the base): the model carries only its own.
    assert_eq!(r.joints.iter().map(|j| j.body.mass).sum::<f64>(), 2.0);
}

#[test]
fn urdf_nothing_moving_below_the_base_or_above_a_tip_is_an_error() {
    // The workcell's antenna is fixed to the wall: nothing below it moves.
    let path = common::robots_dir().join("workcell.urdf");
    let e = load(&path, &selection(Some("antenna"), &[])).unwrap_err();
    assert!(e.expected.contains("joint below the base") && e.found.contains("`antenna`"), "{e}");
    // A tip fixed to the world beside a good one: each tip needs a moving joint above it.
    let e = load(&path, &selection(None, &["tool0", "antenna"])).unwrap_err();
    assert!(e.found.contains("`world` and `antenna`"), "{e}");
}
