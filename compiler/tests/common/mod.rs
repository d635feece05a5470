//! Robots and random states shared by the compiler's integration tests.
#![allow(dead_code)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use nalgebra::{Rotation3, Translation3, Unit, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, JointKind, Pose, Robot, load};

/// The workspace root (this crate's parent directory).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("the workspace root").to_path_buf()
}

pub fn robots_dir() -> PathBuf {
    workspace().join("robots")
}

/// `robots/<file>`, loaded.
pub fn robot(file: &str) -> Robot {
    load_file(&robots_dir().join(file))
}

pub fn robot_files() -> Vec<PathBuf> {
    let dir = robots_dir();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("yaml") || e.eq_ignore_ascii_case("urdf"))
        })
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no robot files in {}", dir.display());
    files
}

pub fn load_file(path: &Path) -> Robot {
    // The Puma's published link-3 inertia is no rigid body's (see errors.rs): accepted here.
    // arm7.urdf is a tree (a finger slides on link 5): these suites take its arm, the chain
    // to `tool0`, as they did when a URDF's default was its deepest leaf.
    let tips = match path.file_name().and_then(|n| n.to_str()) {
        Some("arm7.urdf") => vec!["tool0".to_string()],
        _ => Vec::new(),
    };
    let sel = ChainSelection { tips, allow_nonphysical: true, ..Default::default() };
    let robot =
        load(path, &sel).unwrap_or_else(|e| panic!("{} does not load: {e}", path.display()));
    assert!(robot.dof() > 0, "{} has no joints", path.display());
    robot
}

/// Every robot file, loaded, then the [`trees`]: (name, robot).
pub fn robots() -> Vec<(String, Robot)> {
    let mut all: Vec<(String, Robot)> = robot_files()
        .into_iter()
        .map(|path| {
            let name =
                path.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            (name, load_file(&path))
        })
        .collect();
    all.extend(trees());
    all
}

/// Every robot of `robots/`, the trees, and the floating bases.
pub fn every_robot() -> Vec<(String, Robot)> {
    let mut all = robots();
    all.extend(floating());
    all
}

/// Kinematic trees made from committed chains by hanging some of their joints from other
/// parents (each joint keeps its origin, now relative to the new parent's body): revolute
/// and prismatic joints, standard and modified DH, URDF, and mimic joints whose leaders sit
/// on another branch. Any parent array with parents before their children is a valid tree.
pub fn trees() -> Vec<(String, Robot)> {
    let tree = |file: &str, parents: &[Option<usize>]| {
        let mut robot = robot(file);
        assert_eq!(robot.joints.len(), parents.len(), "{file}");
        for (j, p) in robot.joints.iter_mut().zip(parents) {
            j.parent = *p;
        }
        robot.name = format!("{}_tree", robot.name);
        (format!("{file} as a tree {parents:?}"), robot)
    };
    vec![
        // Two branches from the upper arm: the forearm alone, and the wrist.
        tree("puma560.yaml", &[None, Some(0), Some(1), Some(1), Some(3), Some(4)]),
        // Modified DH, three branches from the base and the upper arm.
        tree("puma560_mdh.yaml", &[None, Some(0), None, Some(2), Some(1), Some(4)]),
        // A prismatic joint with two wrist joints hanging from it side by side.
        tree("stanford.yaml", &[None, Some(0), Some(1), Some(2), Some(2), Some(4)]),
        // The level joint (a mimic of the elbow) on the shoulder's other branch, and the
        // finger (a mimic of the screw) on the elbow's.
        tree("gripper_mimic.urdf", &[None, Some(0), Some(0), Some(2), Some(1)]),
        own_angle(),
    ]
}

/// The gripper with its revolute follower at multiplier 0.7 (`sin(0.7 q + c)`: an angle of
/// its own, not one of its leader's by the angle-sum identities), as a chain.
pub fn own_angle() -> (String, Robot) {
    let mut robot = robot("gripper_mimic.urdf");
    let level = robot.joints.iter_mut().find(|j| j.name == "level_joint").expect("level_joint");
    level.mimic.as_mut().expect("a follower").multiplier = 0.7;
    robot.name = "gripper_own_angle".into();
    ("gripper_mimic.urdf with the level joint at 0.7 times the elbow".into(), robot)
}

/// The sines and cosines a tape reads at `q`: of every angle of `Robot::angles` (the joints'
/// `q + offset`, then the mimic joints' own), zero for a prismatic joint's.
pub fn trig(robot: &Robot, q: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let independent = robot.independent();
    robot
        .angles()
        .iter()
        .enumerate()
        .map(|(k, a)| match independent.get(k).map(|j| j.kind) {
            Some(JointKind::Prismatic) => (0.0, 0.0),
            _ => a.at(q).sin_cos(),
        })
        .unzip()
}

/// The joint range (or ±π rad, ±0.5 m without one).
pub fn range(robot: &Robot, i: usize) -> (f64, f64) {
    let j = robot.independent()[i];
    let default = match j.kind {
        JointKind::Revolute => (-PI, PI),
        JointKind::Prismatic => (-0.5, 0.5),
    };
    match j.limits.q {
        Some((lo, hi)) if lo.is_finite() && hi.is_finite() && hi > lo => (lo, hi),
        _ => default,
    }
}

/// Joint coordinates uniform in the joint range.
pub fn random_q(robot: &Robot, rng: &mut ChaCha8Rng) -> Vec<f64> {
    (0..robot.dof())
        .map(|i| {
            let (lo, hi) = range(robot, i);
            lo + (hi - lo) * rng.random::<f64>()
        })
        .collect()
}

/// A standard normal deviate (Box–Muller), clamped to ±2.
pub fn normalish(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = 1.0 - rng.random::<f64>();
    let u2 = rng.random::<f64>();
    ((-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()).clamp(-2.0, 2.0)
}

pub fn random_rates(robot: &Robot, rng: &mut ChaCha8Rng) -> Vec<f64> {
    (0..robot.dof()).map(|_| normalish(rng)).collect()
}

/// A random state `(q, qd, qdd)`: `random_q`, then `random_rates` twice. A floating base's
/// coordinates come first: its origin uniform within ±1 m, a unit quaternion (four
/// normal deviates normalised), its six rates and accelerations `normalish`.
pub fn random_state(robot: &Robot, rng: &mut ChaCha8Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    if robot.floating.is_none() {
        let q = random_q(robot, rng);
        let qd = random_rates(robot, rng);
        return (q, qd, random_rates(robot, rng));
    }
    let mut q: Vec<f64> = (0..3).map(|_| rng.random_range(-1.0..1.0)).collect();
    let quaternion: Vec<f64> = (0..4).map(|_| normalish(rng)).collect();
    let norm = quaternion.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-3);
    q.extend(quaternion.iter().map(|x| x / norm));
    q.extend(random_q(robot, rng));
    let mut rates = || -> Vec<f64> {
        let mut v: Vec<f64> = (0..6).map(|_| normalish(rng)).collect();
        v.extend(random_rates(robot, rng));
        v
    };
    let qd = rates();
    (q, qd, rates())
}

/// Floating-base robots: HyQ and the three-fingered hand on a free-flyer (URDF trees), and
/// the Puma's DH table on a floating base with a body of its own, and link 1 given a mass
/// (the table's is zero: its first moments would be no rigid body's when a test moves them).
pub fn floating() -> Vec<(String, Robot)> {
    let urdf = |file: &str| {
        let selection = symdyn_compiler::ChainSelection {
            floating: true,
            allow_nonphysical: true,
            ..Default::default()
        };
        let robot = symdyn_compiler::load(&robots_dir().join(file), &selection)
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        (format!("{file} on a floating base"), robot)
    };
    let mut puma = robot("puma560.yaml");
    puma.base = Pose::identity();
    puma.floating = Some(symdyn_compiler::Inertial {
        mass: 7.5,
        com: nalgebra::Vector3::new(0.05, -0.02, 0.3),
        inertia: nalgebra::Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.3),
    });
    puma.joints[0].body.mass = 2.0;
    puma.joints[0].body.com = nalgebra::Vector3::new(0.0, 0.03, -0.05);
    puma.name = "puma560_floating".into();
    vec![
        urdf("external/hyq.urdf"),
        urdf("hand3.urdf"),
        ("puma560.yaml on a floating base with a body".into(), puma),
    ]
}

/// `q` with entry `k` moved by `s`.
pub fn shifted(q: &[f64], k: usize, s: f64) -> Vec<f64> {
    let mut v = q.to_vec();
    v[k] += s;
    v
}

/// Every robot as loaded (`states` states) and moved (`moved_states` states, none if 0),
/// each with its own seeded generator.
pub fn cases(
    seed: u64,
    states: usize,
    moved_states: usize,
) -> Vec<(String, Robot, usize, ChaCha8Rng)> {
    let mut out = Vec::new();
    for (k, (name, robot)) in robots().into_iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(1000 * k as u64));
        let m = moved(&robot, &mut rng);
        out.push((name.clone(), robot, states, rng.clone()));
        if moved_states > 0 {
            out.push((format!("{name} (moved base/tool/gravity)"), m, moved_states, rng));
        }
    }
    out
}

/// The largest difference of `got` and `want` relative to the larger of 1 and `want`'s
/// largest entry (NaN if a difference is).
pub fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    let (mut err, mut scale) = (0.0_f64, 1.0_f64);
    for (g, w) in got.iter().zip(want) {
        let d = (g - w).abs();
        if d.is_nan() {
            return f64::NAN;
        }
        err = err.max(d);
        scale = scale.max(w.abs());
    }
    err / scale
}

/// Every entry of `got` is `want`'s to `tol` relative to the larger of 1 and `want`'s
/// largest entry.
pub fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    let err = rel_err(got, want);
    assert!(err <= tol, "{what}: relative error {err:e} (tolerance {tol:e})\n{got:?}\n{want:?}");
}

pub fn random_pose(rng: &mut ChaCha8Rng) -> Pose {
    let axis = Unit::new_normalize(Vector3::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(0.1..1.0),
    ));
    let angle = rng.random_range(-PI..PI);
    let t = Vector3::from_fn(|_, _| rng.random_range(-0.5..0.5));
    Pose::from_parts(Translation3::from(t), Rotation3::from_axis_angle(&axis, angle))
}

/// The same robot on a random base, with a random tool and a random gravity vector.
pub fn moved(robot: &Robot, rng: &mut ChaCha8Rng) -> Robot {
    let mut r = robot.clone();
    r.base = random_pose(rng) * robot.base;
    r.tool = robot.tool * random_pose(rng);
    let g = Vector3::from_fn(|_, _| normalish(rng));
    r.gravity = g * (9.81 / g.norm().max(1e-3));
    r
}

/// Every chain joint's coordinate, with the independent column it moves with and the
/// factor (a mimic joint's multiplier), written out here from the `mimic` fields alone:
/// `q_f = m · q_leader + offset`.
pub fn chain_state(robot: &Robot, q: &[f64]) -> Vec<(f64, usize, f64)> {
    let mut column = Vec::new();
    let mut k = 0;
    for j in &robot.joints {
        column.push(k);
        if j.mimic.is_none() {
            k += 1;
        }
    }
    assert_eq!(q.len(), k, "one value per independent joint");
    robot
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| match j.mimic {
            None => (q[column[i]], column[i], 1.0),
            Some(m) => {
                (m.multiplier * q[column[m.leader]] + m.offset, column[m.leader], m.multiplier)
            }
        })
        .collect()
}

/// A general chain of `joints` revolute joints (α alternating 90° and 0), 1 kg each.
#[allow(dead_code)]
pub fn chain(joints: usize) -> Robot {
    let mut yaml = format!("name: chain{joints}\nconvention: standard\nlinks:\n");
    for i in 0..joints {
        let alpha = if i % 2 == 0 { "\"90 deg\"" } else { "0" };
        yaml.push_str(&format!(
            "  - {{joint: revolute, a: 0.1, alpha: {alpha}, mass: 1.0, com: [-0.05, 0, 0]}}\n"
        ));
    }
    symdyn_compiler::load_str(&yaml, "chain.yaml").unwrap()
}
