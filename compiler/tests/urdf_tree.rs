//! URDF chains against an energy formulation over the raw URDF tree: every link kept
//! separate (no fixed-joint merging; joints off the chain held at zero), poses composed
//! here from `urdf-rs` data with nalgebra's own Euler angles, Jacobians by central
//! differences.

use std::collections::HashMap;
use std::path::PathBuf;

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, NumericEngine, load};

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
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
    let r = urdf_rs::read_file(path).unwrap();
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
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots").join(file);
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
    }
}

#[test]
fn arm7_matches_the_unmerged_tree() {
    let chain = ["a1", "a2", "a3", "a4", "a5", "a6", "a7"];
    check("arm7.urdf", &chain, "tool0", ChainSelection::default());
}

#[test]
fn arm7_to_the_camera_matches_the_unmerged_tree() {
    let chain = ["a1", "a2", "a3", "a4", "a5"];
    let sel = ChainSelection { base: None, tip: Some("camera".into()), ..Default::default() };
    // With the tip at the camera, link6 onwards hangs off the chain: locked at zero, kept.
    check("arm7.urdf", &chain, "camera", sel);
}

#[test]
fn puma_urdf_matches_the_unmerged_tree() {
    check(
        "puma560.urdf",
        &["j1", "j2", "j3", "j4", "j5", "j6"],
        "tool0",
        ChainSelection::default(),
    );
}

#[test]
fn a_chain_from_a_middle_base_starts_there() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots/arm7.urdf");
    let sel = ChainSelection {
        base: Some("link3".into()),
        tip: Some("link6".into()),
        ..Default::default()
    };
    let r = load(&path, &sel).unwrap();
    let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["a4", "a5", "a6"]);
}
