//! Trees, `gamma`/`b` and `flip` in the DH YAML format (`shared/spec/model-format.md`,
//! "Trees, flipped joints and floating bases").
//!
//! Every link frame of a loaded tree, composed along its parent path from the model's joint
//! transforms, is compared with the notation's own formula composed here by hand:
//! Khalil–Kleinfinger's `Rz(γ) Tz(b) Rx(α) Tx(a) Rz(θ + q) Tz(d)` for modified DH and
//! `Rz(θ + q) Tz(d) Tx(a) Rx(α)` for standard DH (whose model body frame is the DH frame
//! before `Tx(a) Rx(α)`), with `θ = −q + offset` for a flipped joint. The errors of the new
//! fields are positioned as every other (file, line, column, YAML path).

mod common;

use std::path::Path;

use nalgebra::{Matrix3, Point3, Rotation3, Translation3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use symdyn_compiler::{ChainSelection, JointKind, ModelError, Pose, Robot, load_str};

const FILE: &str = "tree.yaml";

// ---------------------------------------------------------------- hand-made transforms

fn rx(a: f64) -> Pose {
    Pose::from_parts(Translation3::identity(), Rotation3::from_axis_angle(&Vector3::x_axis(), a))
}

fn rz(a: f64) -> Pose {
    Pose::from_parts(Translation3::identity(), Rotation3::from_axis_angle(&Vector3::z_axis(), a))
}

fn tx(a: f64) -> Pose {
    Pose::translation(a, 0.0, 0.0)
}

fn tz(d: f64) -> Pose {
    Pose::translation(0.0, 0.0, d)
}

/// `xyz`, then roll, pitch, yaw about fixed x, y, z.
fn xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Pose {
    Pose::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

#[track_caller]
fn close(what: &str, a: &Pose, b: &Pose, tol: f64) {
    let d = (a.to_homogeneous() - b.to_homogeneous()).abs().max();
    assert!(d <= tol, "{what}: differ by {d:e}\n{a}\n{b}");
}

// ---------------------------------------------------------------- a tree as written

/// One link as the test writes it into a file.
#[derive(Clone)]
struct Row {
    parent: usize, // 1-based link number, 0 = the base
    prismatic: bool,
    a: f64,
    alpha: f64,
    d: f64,
    theta: f64,
    gamma: f64,
    b: f64,
    flip: bool,
    mass: f64,
    com: [f64; 3],
}

/// The document for `rows`; `gamma`/`b` written only when non-zero (so a standard file
/// can be written from rows whose `gamma`, `b` are zero), `parent` always.
fn document(modified: bool, rows: &[Row], tool: Option<([f64; 3], [f64; 3])>) -> String {
    let mut s =
        format!("name: tree\nconvention: {}\n", if modified { "modified" } else { "standard" });
    if let Some((xyz, rpy)) = tool {
        s += &format!("tool: {{xyz: {xyz:?}, rpy: {rpy:?}}}\n");
    }
    s += "links:\n";
    for (i, r) in rows.iter().enumerate() {
        s += &format!(
            "  - {{name: l{}, parent: {}, joint: {}, a: {:?}, alpha: {:?}, d: {:?}, theta: {:?}",
            i + 1,
            r.parent,
            if r.prismatic { "prismatic" } else { "revolute" },
            r.a,
            r.alpha,
            r.d,
            r.theta
        );
        if r.gamma != 0.0 {
            s += &format!(", gamma: {:?}", r.gamma);
        }
        if r.b != 0.0 {
            s += &format!(", b: {:?}", r.b);
        }
        if r.flip {
            s += ", flip: true";
        }
        s += &format!(
            ", mass: {:?}, com: {:?}, inertia: [0.02, 0.03, 0.04, 0.001, -0.002, 0.003]}}\n",
            r.mass, r.com
        );
    }
    s
}

/// The DH variables of `r` at `q`: `(θ, d)`, with `θ = ±q + theta` for a revolute joint
/// (minus when flipped), `d = ±q + d` for a prismatic one.
fn variables(r: &Row, q: f64) -> (f64, f64) {
    let s = if r.flip { -q } else { q };
    if r.prismatic { (r.theta, s + r.d) } else { (s + r.theta, r.d) }
}

/// Every link's frame in frame 0 by the notation's formula, along the parent path.
fn frames_by_hand(modified: bool, rows: &[Row], q: &[f64]) -> Vec<Pose> {
    let mut frames: Vec<Pose> = Vec::new();
    for (r, &qi) in rows.iter().zip(q) {
        let from = if r.parent == 0 { Pose::identity() } else { frames[r.parent - 1] };
        let (theta, d) = variables(r, qi);
        let step = if modified {
            rz(r.gamma) * tz(r.b) * rx(r.alpha) * tx(r.a) * rz(theta) * tz(d)
        } else {
            rz(theta) * tz(d) * tx(r.a) * rx(r.alpha)
        };
        frames.push(from * step);
    }
    frames
}

/// Every body's frame in frame 0 from the loaded model: each joint's `transform` composed
/// along its parents.
fn frames_of_model(robot: &Robot, q: &[f64]) -> Vec<Pose> {
    let mut frames: Vec<Pose> = Vec::new();
    for (j, &qi) in robot.joints.iter().zip(q) {
        let from = j.parent.map_or_else(Pose::identity, |p| frames[p]);
        frames.push(from * j.transform(qi));
    }
    frames
}

/// The DH frames of the model: the body frames, and for standard DH each moved on through
/// its link's `Tx(a) Rx(α)` (the model's body frame is the DH frame before it).
fn dh_frames_of_model(modified: bool, robot: &Robot, rows: &[Row], q: &[f64]) -> Vec<Pose> {
    let body = frames_of_model(robot, q);
    if modified {
        return body;
    }
    body.iter().zip(rows).map(|(f, r)| f * tx(r.a) * rx(r.alpha)).collect()
}

fn random_rows(rng: &mut ChaCha8Rng, n: usize, modified: bool) -> Vec<Row> {
    (0..n)
        .map(|i| {
            let mut v = |lo: f64, hi: f64| rng.random_range(lo..hi);
            let row = Row {
                parent: 0,
                prismatic: false,
                a: v(-0.5, 0.5),
                alpha: v(-3.0, 3.0),
                d: v(-0.5, 0.5),
                theta: v(-3.0, 3.0),
                gamma: if modified { v(-3.0, 3.0) } else { 0.0 },
                b: if modified { v(-0.5, 0.5) } else { 0.0 },
                flip: false,
                mass: v(0.5, 3.0),
                com: [v(-0.2, 0.2), v(-0.2, 0.2), v(-0.2, 0.2)],
            };
            Row {
                parent: rng.random_range(0..=i),
                prismatic: rng.random_bool(0.3),
                flip: rng.random_bool(0.4),
                ..row
            }
        })
        .collect()
}

fn random_q(rng: &mut ChaCha8Rng, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-3.0..3.0)).collect()
}

#[track_caller]
fn parses(text: &str) -> Robot {
    load_str(text, FILE).unwrap_or_else(|e| panic!("rejected a valid model: {e}\n{text}"))
}

/// Random trees in one convention: frames, tool and (standard DH) inertials by hand.
fn random_trees_match_the_formula(modified: bool) {
    let mut rng = ChaCha8Rng::seed_from_u64(if modified { 11 } else { 12 });
    let mut flipped = [false; 2]; // a flipped revolute and a flipped prismatic were met
    for trial in 0..40 {
        let n = rng.random_range(1..=9);
        let rows = random_rows(&mut rng, n, modified);
        let tool = (
            [rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3)],
            [rng.random_range(-3.0..3.0), rng.random_range(-1.5..1.5), rng.random_range(-3.0..3.0)],
        );
        let text = document(modified, &rows, Some(tool));
        let robot = parses(&text);
        let parents: Vec<Option<usize>> = rows.iter().map(|r| r.parent.checked_sub(1)).collect();
        assert_eq!(robot.joints.iter().map(|j| j.parent).collect::<Vec<_>>(), parents, "{text}");
        for (j, r) in robot.joints.iter().zip(&rows) {
            let kind = if r.prismatic { JointKind::Prismatic } else { JointKind::Revolute };
            assert_eq!(j.kind, kind);
            flipped[usize::from(r.prismatic)] |= r.flip;
        }
        for _ in 0..5 {
            let q = random_q(&mut rng, n);
            let hand = frames_by_hand(modified, &rows, &q);
            let model = dh_frames_of_model(modified, &robot, &rows, &q);
            for i in 0..n {
                close(
                    &format!("trial {trial}, link {}\n{text}", i + 1),
                    &model[i],
                    &hand[i],
                    1e-12,
                );
            }
            // The tool hangs from the tip, the last link.
            let body = frames_of_model(&robot, &q);
            close(
                &format!("trial {trial}, tool\n{text}"),
                &(body[n - 1] * robot.tool),
                &(hand[n - 1] * xyz_rpy(tool.0, tool.1)),
                1e-12,
            );
        }
        // The inertials: in the MDH frame as written; for standard DH written in the DH
        // frame, so moved back through Tx(a) Rx(α) into the body frame.
        for (j, r) in robot.joints.iter().zip(&rows) {
            let c = if modified { Pose::identity() } else { tx(r.a) * rx(r.alpha) };
            let com = c * Point3::from(Vector3::from(r.com));
            assert!((j.body.com - com.coords).norm() < 1e-14, "{text}");
            assert_eq!(j.body.mass, r.mass);
            let i0 = Matrix3::new(0.02, 0.001, 0.003, 0.001, 0.03, -0.002, 0.003, -0.002, 0.04);
            let rot = c.rotation.into_inner();
            assert!((j.body.inertia - rot * i0 * rot.transpose()).norm() < 1e-14, "{text}");
        }
    }
    assert_eq!(flipped, [true, true], "the random trees should have met both flipped kinds");
}

#[test]
fn modified_dh_trees_are_the_khalil_kleinfinger_formula() {
    random_trees_match_the_formula(true);
}

#[test]
fn standard_dh_trees_are_the_formula_from_the_parents_dh_frame() {
    random_trees_match_the_formula(false);
}

/// A flipped revolute (θ offset 0.3) and a flipped prismatic (d offset 0.2) joint, each on
/// the base, in both conventions.
#[test]
fn flipped_joints_move_the_other_way() {
    for modified in [true, false] {
        let conv = if modified { "modified" } else { "standard" };
        let text = format!(
            "name: flip\nconvention: {conv}\nlinks:\n\
             - {{joint: revolute, a: 0.4, alpha: 0.7, d: 0.1, theta: 0.3, flip: true, mass: 1}}\n\
             - {{joint: prismatic, parent: 0, a: 0.2, alpha: -0.4, d: 0.2, theta: 0.5, flip: true, mass: 1}}\n\
             - {{joint: revolute, parent: 1, a: 0.4, alpha: 0.7, d: 0.1, theta: 0.3, mass: 1}}\n\
             - {{joint: prismatic, parent: 2, a: 0.2, alpha: -0.4, d: 0.2, theta: 0.5, mass: 1}}\n"
        );
        let robot = parses(&text);
        assert_eq!(
            robot.joints.iter().map(|j| j.parent).collect::<Vec<_>>(),
            [None, None, Some(0), Some(1)]
        );
        // The joint's own step, by hand, with θ = −q + 0.3 and d = −q + 0.2.
        let revolute = |theta: f64| {
            if modified {
                rx(0.7) * tx(0.4) * rz(theta) * tz(0.1)
            } else {
                rz(theta) * tz(0.1) * tx(0.4) * rx(0.7)
            }
        };
        let prismatic = |d: f64| {
            if modified {
                rx(-0.4) * tx(0.2) * rz(0.5) * tz(d)
            } else {
                rz(0.5) * tz(d) * tx(0.2) * rx(-0.4)
            }
        };
        let c = |a: f64, alpha: f64| if modified { Pose::identity() } else { tx(a) * rx(alpha) };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..50 {
            let q: Vec<f64> = random_q(&mut rng, 4);
            let body = frames_of_model(&robot, &q);
            close(
                &format!("{conv} revolute"),
                &(body[0] * c(0.4, 0.7)),
                &revolute(-q[0] + 0.3),
                1e-12,
            );
            close(
                &format!("{conv} prismatic"),
                &(body[1] * c(0.2, -0.4)),
                &prismatic(-q[1] + 0.2),
                1e-12,
            );
            // Flipped at q is unflipped at −q: each child is an unflipped copy of its parent,
            // whose origin (standard DH) starts from the parent's DH frame, after its C.
            close(
                &format!("{conv} revolute: flipped(q) = unflipped(-q)"),
                &(c(0.4, 0.7) * robot.joints[0].transform(q[0])),
                &robot.joints[2].transform(-q[0]),
                1e-12,
            );
            close(
                &format!("{conv} prismatic: flipped(q) = unflipped(-q)"),
                &(c(0.2, -0.4) * robot.joints[1].transform(q[1])),
                &robot.joints[3].transform(-q[1]),
                1e-12,
            );
        }
    }
}

// ---------------------------------------------------------------- chains are unchanged

/// `text` with every link (a line starting with `  - `) given `extra` keys first, the link
/// number `i` (0-based) substituted for `{i}` in them.
fn with_explicit_keys(text: &str, extra: &str) -> (String, usize) {
    let mut count = 0;
    let mut out = String::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("  - ") {
            let keys = extra.replace("{i}", &count.to_string());
            if let Some(flow) = rest.strip_prefix('{') {
                out += &format!("  - {{{keys}, {flow}\n");
            } else {
                for (k, key) in keys.split(", ").enumerate() {
                    out += &format!("{}{key}\n", if k == 0 { "  - " } else { "    " });
                }
                out += &format!("    {rest}\n");
            }
            count += 1;
        } else {
            out += line;
            out.push('\n');
        }
    }
    (out, count)
}

/// Every YAML chain of `robots/`: a chain, and the same `Robot` when each link states the
/// defaults (`parent` the link before, no flip, and for modified DH `gamma`, `b` zero).
#[test]
fn chain_files_are_the_same_robot_as_with_the_defaults_written_out() {
    let mut seen = 0;
    for path in common::robot_files() {
        if path.extension().is_none_or(|e| e != "yaml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let robot = parses(&text);
        if !robot.is_chain() {
            continue; // a tree file (torso2.yaml), tested below
        }
        seen += 1;
        let modified = text.contains("convention: modified");
        let extra = if modified {
            "parent: {i}, gamma: 0, b: 0.0, flip: false"
        } else {
            "parent: {i}, flip: false"
        };
        let (explicit, links) = with_explicit_keys(&text, extra);
        assert_eq!(links, robot.joints.len(), "{}: every link rewritten", path.display());
        assert_eq!(parses(&explicit), robot, "{}\n{explicit}", path.display());
        assert!(robot.joints.iter().all(|j| j.axis == Vector3::z_axis()));
    }
    assert!(seen >= 5, "the chains of robots/");
}

/// A chain without the new keys is Craig's / Paul's chain: the hand formula with every
/// parent the link before.
#[test]
fn a_chain_is_the_tree_whose_parents_are_the_links_before() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for modified in [true, false] {
        let mut rows = random_rows(&mut rng, 6, false);
        for (i, r) in rows.iter_mut().enumerate() {
            r.parent = i;
            r.flip = false;
        }
        let mut text = document(modified, &rows, None);
        for i in 0..6 {
            text = text.replace(&format!("parent: {i}, "), "");
        }
        assert!(!text.contains("parent"), "{text}");
        let robot = parses(&text);
        assert!(robot.is_chain());
        for _ in 0..10 {
            let q = random_q(&mut rng, 6);
            let hand = frames_by_hand(modified, &rows, &q);
            let model = dh_frames_of_model(modified, &robot, &rows, &q);
            for i in 0..6 {
                close(&format!("link {}", i + 1), &model[i], &hand[i], 1e-12);
            }
        }
    }
}

// ---------------------------------------------------------------- robots/torso2.yaml

#[test]
fn torso2_loads_without_warnings_as_a_two_arm_tree() {
    let path = common::robots_dir().join("torso2.yaml");
    let (robot, warnings) =
        symdyn_compiler::load_with_warnings(&path, &ChainSelection::default()).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(robot.name, "torso2");
    assert!(robot.description.is_some());
    let parents: Vec<Option<usize>> = robot.joints.iter().map(|j| j.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(1), Some(2), Some(0), Some(4), Some(5)]);
    assert!(!robot.is_chain());
    assert_eq!(robot.leaves(), [3, 6]);
    assert_eq!(robot.tip(), Some(6));
    assert_eq!(robot.other_tips(), [3]);
    assert!(robot.joints.iter().all(|j| j.limits.q.is_some() && j.body.mass > 0.0));
    let flipped: Vec<&str> = robot
        .joints
        .iter()
        .filter(|j| j.axis == -Vector3::z_axis())
        .map(|j| j.name.as_str())
        .collect();
    assert_eq!(flipped, ["l_shoulder_flex", "l_elbow"]);

    // The T-pose: the left hand (the tool) 0.2 + 0.3 + 0.25 m to the torso's -x, at the
    // shoulders' height 0.4 + 0.45 m.
    let q0 = [0.0; 7];
    let frames = frames_of_model(&robot, &q0);
    let hand = (frames[6] * robot.tool).translation.vector;
    assert!((hand - Vector3::new(-0.75, 0.0, 0.85)).norm() < 1e-15, "{hand}");
    let right = frames[3].translation.vector;
    assert!((right - Vector3::new(0.5, 0.0, 0.85)).norm() < 1e-15, "{right}");

    // The left arm mirrors the right (x of the torso frame negated) for the same angles.
    let mirror = Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, 1.0));
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..100 {
        let mut q: Vec<f64> = (0..7)
            .map(|i| {
                let (lo, hi) = robot.joints[i].range();
                rng.random_range(lo..hi)
            })
            .collect();
        q.copy_within(1..4, 4);
        let frames = frames_of_model(&robot, &q);
        let torso = frames[0].inverse();
        for (r, l) in [(1, 4), (2, 5), (3, 6)] {
            let pr = (torso * frames[r]).translation.vector;
            let pl = (torso * frames[l]).translation.vector;
            assert!((mirror * pr - pl).norm() < 1e-14, "joint {r}: {pr} mirrors to {pl}?");
            // A point on each forearm (and upper arm) mirrors too.
            let ar = (torso * frames[r]) * Point3::new(0.1, 0.0, 0.0);
            let al = (torso * frames[l]) * Point3::new(0.1, 0.0, 0.0);
            assert!((mirror * ar.coords - al.coords).norm() < 1e-14, "joint {r}");
        }
    }
}

// ---------------------------------------------------------------- errors

/// A valid modified-DH tree, one key a line: line `k` is `TREE[k - 1]`.
const TREE: [&str; 14] = [
    "name: tree",            // 1
    "convention: modified",  // 2
    "links:",                // 3
    "  - name: torso",       // 4
    "    joint: revolute",   // 5
    "  - name: right",       // 6
    "    joint: revolute",   // 7
    "    parent: 1",         // 8
    "    gamma: \"90 deg\"", // 9
    "    b: 0.1",            // 10
    "  - name: left",        // 11
    "    joint: prismatic",  // 12
    "    parent: 1",         // 13
    "    flip: true",        // 14
];

/// `TREE` with line `line` (1-based) replaced by `text`.
fn tree_with(line: usize, text: &str) -> String {
    let mut lines: Vec<String> = TREE.iter().map(|l| l.to_string()).collect();
    lines[line - 1] = text.to_string();
    lines.join("\n") + "\n"
}

#[track_caller]
fn fails(text: &str) -> ModelError {
    match load_str(text, FILE) {
        Ok(_) => panic!("accepted a malformed model:\n{text}"),
        Err(e) => {
            assert_eq!(e.file, Path::new(FILE), "the error names the file");
            e
        }
    }
}

/// Asserts the path, the position (the column where `at` starts on the line) and that
/// `expected` and `found` mention every listed word, and the `file:line:col: path:` form.
#[track_caller]
fn check(text: &str, line: usize, at: &str, path: &str, expected: &[&str], found: &[&str]) {
    let e = fails(text);
    let l = text.lines().nth(line - 1).unwrap();
    let col = l.find(at).unwrap_or_else(|| panic!("`{at}` not on line {line}: {l:?}")) + 1;
    assert_eq!(e.path, path, "path of: {e}");
    let span = e.span.unwrap_or_else(|| panic!("no position in: {e}"));
    assert_eq!((span.line, span.col), (line, col), "position of: {e}");
    for w in expected {
        assert!(e.expected.contains(w), "expected {:?} should mention {w:?} ({e})", e.expected);
    }
    for w in found {
        assert!(e.found.contains(w), "found {:?} should mention {w:?} ({e})", e.found);
    }
    let prefix = format!("{FILE}:{line}:{col}: {path}: expected ");
    assert!(e.to_string().starts_with(&prefix), "{e} should start with {prefix:?}");
}

#[test]
fn the_error_document_is_valid() {
    let robot = parses(&tree_with(1, "name: tree"));
    assert_eq!(robot.joints.iter().map(|j| j.parent).collect::<Vec<_>>(), [None, Some(0), Some(0)]);
    assert_eq!(robot.joints[2].axis, -Vector3::z_axis());
}

#[test]
fn a_parent_that_is_the_link_itself() {
    let text = tree_with(13, "    parent: 3");
    check(
        &text,
        13,
        "3",
        "links[2].parent",
        &["link number from 0 to 2", "before"],
        &["3", "itself"],
    );
}

#[test]
fn the_first_link_can_only_hang_from_the_base() {
    let mut lines: Vec<String> = TREE.iter().map(|l| l.to_string()).collect();
    lines.insert(5, "    parent: 1".into()); // line 6, in the first link
    let text = lines.join("\n") + "\n";
    check(&text, 6, "1", "links[0].parent", &["0, the base"], &["`1`, this link itself"]);
    lines[5] = "    parent: 0".into();
    let robot = parses(&(lines.join("\n") + "\n"));
    assert_eq!(robot.joints[0].parent, None);
}

#[test]
fn a_parent_after_the_link() {
    let text = tree_with(8, "    parent: 3");
    check(
        &text,
        8,
        "3",
        "links[1].parent",
        &["from 0 to 1", "before its children"],
        &["3", "after"],
    );
}

#[test]
fn a_parent_that_does_not_exist() {
    let text = tree_with(13, "    parent: 9");
    check(&text, 13, "9", "links[2].parent", &["from 0 to 2"], &["9", "3 links"]);
}

#[test]
fn a_parent_that_is_not_a_link_number() {
    for (value, found) in
        [("-1", "`-1`"), ("1.5", "`1.5`"), ("\"1\"", "the string \"1\""), ("[1]", "list")]
    {
        let text = tree_with(13, &format!("    parent: {value}"));
        check(&text, 13, value, "links[2].parent", &["a link number from 0 to 2"], &[found]);
    }
}

#[test]
fn gamma_and_b_in_a_standard_file() {
    let standard = |line: usize, text: &str| {
        tree_with(line, text).replace("convention: modified", "convention: standard")
    };
    check(
        &standard(1, "name: tree"),
        9,
        "\"90 deg\"",
        "links[1].gamma",
        &["modified", "Khalil"],
        &["`gamma` in a standard-DH file"],
    );
    check(
        &standard(9, "    alpha: \"90 deg\""),
        10,
        "0.1",
        "links[1].b",
        &["`b` only in a modified-DH file"],
        &["standard"],
    );
    // Without them a standard file may be a tree.
    let text = standard(9, "    alpha: 0").replace("    b: 0.1\n", "");
    let robot = parses(&text);
    assert_eq!(robot.joints.iter().map(|j| j.parent).collect::<Vec<_>>(), [None, Some(0), Some(0)]);
}

#[test]
fn flip_that_is_not_a_boolean() {
    for value in ["yes", "1", "\"true\""] {
        let text = tree_with(14, &format!("    flip: {value}"));
        check(&text, 14, value, "links[2].flip", &["`true` or `false`"], &[]);
    }
}

#[test]
fn gamma_and_b_are_bounded_as_angles_and_lengths() {
    check(
        &tree_with(9, "    gamma: 1e5"),
        9,
        "1e5",
        "links[1].gamma",
        &["an angle of magnitude"],
        &["rad"],
    );
    check(
        &tree_with(10, "    b: -2e4"),
        10,
        "-2e4",
        "links[1].b",
        &["a length of magnitude"],
        &["m"],
    );
    check(
        &tree_with(9, "    gamma: \"ninety deg\""),
        9,
        "\"ninety",
        "links[1].gamma",
        &["an angle"],
        &[],
    );
    check(&tree_with(10, "    b: .nan"), 10, ".nan", "links[1].b", &["a finite number"], &[]);
}

#[test]
fn unknown_keys_are_still_refused_in_tree_links() {
    let text = tree_with(14, "    flipped: true");
    check(
        &text,
        14,
        "flipped",
        "links[2]",
        &["`parent`", "`gamma`", "`b`", "`flip`"],
        &["`flipped`"],
    );
}
