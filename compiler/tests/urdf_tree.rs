//! URDF chains against an energy formulation over the raw URDF tree: every link kept
//! separate (no fixed-joint merging; joints off the chain held at zero), poses composed
//! here from `urdf-rs` data with nalgebra's own Euler angles, Jacobians by central
//! differences.

mod common;

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, NumericEngine, SymbolicEngine, load, load_urdf_str};

/// One joint on the way from the root: its origin, and for a chain joint (axis, index, prismatic).
type Step = (Isometry3<f64>, Option<(Vector3<f64>, usize, bool)>);

struct Body {
    mass: f64,
    /// COM and inertia (about the COM) in the link frame.
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

/// The links of the chain (and what hangs off it by fixed joints), each with the joints
/// from the root to it: (origin, Some((axis, chain index, prismatic)) for moving joints).
struct Tree {
    links: Vec<(Body, Vec<Step>)>,
    tip_path: Vec<Step>,
    dof: usize,
}

fn iso(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
}

fn tree(file: &str, chain: &[&str], tip: &str) -> Tree {
    let path = common::robots_dir().join(file);
    // urdf-rs refuses a `<texture/>` without a file name, which the dynamics never read.
    let text = std::fs::read_to_string(path).unwrap().replace("<texture/>", "");
    let r = urdf_rs::read_from_string(&text).unwrap();
    let parent_of: HashMap<&str, &urdf_rs::Joint> =
        r.joints.iter().map(|j| (j.child.link.as_str(), j)).collect();
    let mut links = Vec::new();
    let mut tip_path = Vec::new();
    for l in &r.links {
        // Walk up to the root, collecting joints; moving joints off the chain stay at zero.
        let mut joints = Vec::new();
        let mut at = l.name.as_str();
        while let Some(j) = parent_of.get(at) {
            let motion = match j.joint_type {
                urdf_rs::JointType::Fixed => None,
                _ => match chain.iter().position(|c| *c == j.name) {
                    Some(k) => {
                        let a =
                            Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]).normalize();
                        Some((a, k, j.joint_type == urdf_rs::JointType::Prismatic))
                    }
                    None => None,
                },
            };
            joints.push((iso(&j.origin), motion));
            at = j.parent.link.as_str();
        }
        joints.reverse();
        if l.name == tip {
            tip_path = joints.clone();
        }
        {
            let i = &l.inertial.inertia;
            let rot = iso(&l.inertial.origin);
            let local = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
            let rm = rot.rotation.to_rotation_matrix().into_inner();
            links.push((
                Body {
                    mass: l.inertial.mass.value,
                    com: rot.translation.vector,
                    inertia: rm * local * rm.transpose(),
                },
                joints,
            ));
        }
    }
    Tree { links, tip_path, dof: chain.len() }
}

fn pose(path: &[Step], q: &[f64]) -> Isometry3<f64> {
    let mut t = Isometry3::identity();
    for (origin, motion) in path {
        t *= origin;
        if let Some((axis, k, prismatic)) = motion {
            t *= if *prismatic {
                Isometry3::from_parts(Translation3::from(axis * q[*k]), UnitQuaternion::identity())
            } else {
                Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(&Unit::new_unchecked(*axis), q[*k]),
                )
            };
        }
    }
    t
}

/// M(q) and G(q) from energy: Σ m Jvᵀ Jv + Jwᵀ I Jw, and −Σ m Jvᵀ g, by central differences.
fn energy_m_g(t: &Tree, q: &[f64], g: Vector3<f64>) -> (DMatrix<f64>, DVector<f64>) {
    let n = t.dof;
    let h = 1e-6;
    let mut m = DMatrix::zeros(n, n);
    let mut grav = DVector::zeros(n);
    for (body, path) in &t.links {
        let x0 = pose(path, q);
        let mut jv = DMatrix::zeros(3, n);
        let mut jw = DMatrix::zeros(3, n);
        for k in 0..n {
            let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
            qp[k] += h;
            qm[k] -= h;
            let (xp, xm) = (pose(path, &qp), pose(path, &qm));
            let v = (xp * nalgebra::Point3::from(body.com) - xm * nalgebra::Point3::from(body.com))
                / (2.0 * h);
            let dr = (xp.rotation.to_rotation_matrix().into_inner()
                - xm.rotation.to_rotation_matrix().into_inner())
                / (2.0 * h);
            let w = dr * x0.rotation.to_rotation_matrix().into_inner().transpose();
            jv.set_column(k, &v);
            jw.set_column(k, &Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]));
        }
        let r = x0.rotation.to_rotation_matrix().into_inner();
        m += jv.transpose() * &jv * body.mass
            + jw.transpose() * (r * body.inertia * r.transpose()) * &jw;
        grav -= jv.transpose() * g * body.mass;
    }
    (m, grav)
}

fn check(file: &str, chain: &[&str], tip: &str, selection: ChainSelection) {
    let path = common::robots_dir().join(file);
    let robot = load(&path, &selection).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(robot.dof(), chain.len());
    let t = tree(file, chain, tip);
    let e = NumericEngine::new(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..100 {
        let q: Vec<f64> = (0..t.dof).map(|_| rng.random_range(-2.5..2.5)).collect();
        let (m, g) = energy_m_g(&t, &q, robot.gravity);
        let me = e.inertia(&q).unwrap();
        let ge = e.gravity(&q).unwrap();
        assert!((&m - &me).norm() <= 1e-7 * me.norm().max(1.0), "{file} M at {q:?}:\n{m}\n{me}");
        assert!((&g - &ge).norm() <= 1e-7 * ge.norm().max(1.0), "{file} G at {q:?}:\n{g}\n{ge}");
        let tip_pose = pose(&t.tip_path, &q).to_homogeneous();
        assert!((tip_pose - e.fkine(&q).unwrap()).norm() < 1e-12, "{file} fkine at {q:?}");
        let (jac, je) = (jacobian(&t.tip_path, &q), e.jacobian0(&q).unwrap());
        assert!((&jac - &je).norm() < 1e-7, "{file} jacobian0 at {q:?}:\n{jac}\n{je}");
    }
}

/// The world-frame Jacobian of a pose by central differences (rows vx vy vz wx wy wz).
fn jacobian(path: &[Step], q: &[f64]) -> DMatrix<f64> {
    let h = 1e-6;
    let x0 = pose(path, q);
    let mut j = DMatrix::zeros(6, q.len());
    for k in 0..q.len() {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[k] += h;
        qm[k] -= h;
        let (xp, xm) = (pose(path, &qp), pose(path, &qm));
        let v = (xp.translation.vector - xm.translation.vector) / (2.0 * h);
        let dr = (xp.rotation.to_rotation_matrix().into_inner()
            - xm.rotation.to_rotation_matrix().into_inner())
            / (2.0 * h);
        let w = dr * x0.rotation.to_rotation_matrix().into_inner().transpose();
        j.fixed_view_mut::<3, 1>(0, k).copy_from(&v);
        j.fixed_view_mut::<3, 1>(3, k).copy_from(&Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]));
    }
    j
}

#[test]
fn arm7_matches_the_unmerged_tree() {
    let chain = ["a1", "a2", "a3", "a4", "a5", "a6", "a7"];
    // arm7 is a tree (a finger slides on link 5): the arm's chain is the one to `tool0`.
    let sel = ChainSelection { tips: vec!["tool0".into()], ..Default::default() };
    check("arm7.urdf", &chain, "tool0", sel);
}

#[test]
fn arm7_to_the_camera_matches_the_unmerged_tree() {
    let chain = ["a1", "a2", "a3", "a4", "a5"];
    let sel = ChainSelection { base: None, tips: vec!["camera".into()], ..Default::default() };
    // With the tip at the camera, link6 onwards hangs off the chain: locked at zero, kept.
    check("arm7.urdf", &chain, "camera", sel);
}

#[test]
fn puma_urdf_matches_the_unmerged_tree() {
    check(
        "puma560.urdf",
        &["j1", "j2", "j3", "j4", "j5", "j6"],
        "tool0",
        ChainSelection { allow_nonphysical: true, ..Default::default() },
    );
}

#[test]
fn a_tilted_wall_mount_keeps_the_world_frame() {
    // The arm hangs below `world` by a tilted, translated fixed joint: with `--base
    // arm_base` gravity stays along the world's -z and the poses stay in world axes.
    let sel = ChainSelection { base: Some("arm_base".into()), ..Default::default() };
    check("workcell.urdf", &["shoulder", "reach", "twist"], "tool0", sel);
    // From the root itself, the same model.
    check("workcell.urdf", &["shoulder", "reach", "twist"], "tool0", ChainSelection::default());
    // The mount does not leave gravity along the base link's own -z: on this wall it pulls
    // the shoulder (whose axis is the plate's normal) as no floor-standing arm's would be.
    let path = common::robots_dir().join("workcell.urdf");
    let r = load(&path, &ChainSelection { base: Some("arm_base".into()), ..Default::default() })
        .unwrap();
    let g = NumericEngine::new(&r).gravity(&[0.0, 0.1, 0.0]).unwrap();
    assert!(g[0].abs() > 1.0, "shoulder gravity torque {g}");
}

#[test]
fn a_chain_from_a_middle_base_starts_there() {
    // `flange` splits link 4 of arm7 by a fixed joint, but the links above it move: a base
    // there is refused, naming the joint it hangs below.
    let path = common::robots_dir().join("arm7.urdf");
    let sel = ChainSelection {
        base: Some("link3".into()),
        tips: vec!["link6".into()],
        ..Default::default()
    };
    let e = load(&path, &sel).unwrap_err();
    assert!(e.to_string().contains("below the revolute joint \"a3\""), "{e}");
    // `pedestal` is fixed to the world: a chain from it to `tool0` is the whole arm.
    let sel = ChainSelection {
        base: Some("pedestal".into()),
        tips: vec!["tool0".into()],
        ..Default::default()
    };
    let r = load(&path, &sel).unwrap();
    let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["a1", "a2", "a3", "a4", "a5", "a6", "a7"]);
}

/// `gripper_mimic.urdf` with its followers, against the same file without the `<mimic>`
/// tags evaluated at the expanded state and combined with a selection written out here.
#[test]
fn mimic_joints_against_the_unconstrained_chain() {
    let path = common::robots_dir().join("gripper_mimic.urdf");
    let text = std::fs::read_to_string(&path).unwrap();
    let free_text: String =
        text.lines().filter(|l| !l.contains("<mimic")).collect::<Vec<_>>().join("\n");
    let sel = ChainSelection::default();
    let mimic = load_urdf_str(&text, "gripper_mimic.urdf", &sel).unwrap();
    let free = load_urdf_str(&free_text, "free.urdf", &sel).unwrap();
    assert_eq!((mimic.dof(), free.dof()), (3, 5));
    // Chain order: shoulder, elbow, level (= -elbow + 0.4), screw, finger (= 0.5 screw + 0.005).
    let s = DMatrix::from_row_slice(
        5,
        3,
        &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5],
    );
    let offset = DVector::from_column_slice(&[0.0, 0.0, 0.4, 0.0, 0.005]);
    let (em, ef) = (NumericEngine::new(&mimic), NumericEngine::new(&free));
    let symbolic = SymbolicEngine::new(&mimic).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..200 {
        let mut r = || rng.random_range(-1.5..1.5);
        let (q, qd, qdd) = (
            DVector::from_fn(3, |_, _| r()),
            DVector::from_fn(3, |_, _| r()),
            DVector::from_fn(3, |_, _| r()),
        );
        let qf = &s * &q + &offset;
        let (qdf, qddf) = (&s * &qd, &s * &qdd);
        let full = ef.evaluate(qf.as_slice(), qdf.as_slice(), qddf.as_slice()).unwrap();
        let want_tau = s.transpose() * &full.torque;
        let want_m = s.transpose() * &full.inertia * &s;
        let want_j = &full.jacobian0 * &s;
        for (what, got) in [
            ("numeric", em.evaluate(q.as_slice(), qd.as_slice(), qdd.as_slice()).unwrap()),
            ("symbolic", symbolic.evaluate(q.as_slice(), qd.as_slice(), qdd.as_slice()).unwrap()),
        ] {
            let close =
                |a: &DMatrix<f64>, b: &DMatrix<f64>| (a - b).norm() <= 1e-11 * b.norm().max(1.0);
            assert!(
                (&got.torque - &want_tau).norm() <= 1e-11 * want_tau.norm().max(1.0),
                "{what} torque {} vs {}",
                got.torque,
                want_tau
            );
            assert!(close(&got.inertia, &want_m), "{what} inertia {} vs {want_m}", got.inertia);
            assert!(close(&got.jacobian0, &want_j), "{what} jacobian0");
            assert!((got.fkine - full.fkine).norm() < 1e-12, "{what} fkine");
            let want_g = s.transpose() * &full.gravity;
            assert!(
                (&got.gravity - &want_g).norm() <= 1e-11 * want_g.norm().max(1.0),
                "{what} gravity"
            );
        }
    }
}
