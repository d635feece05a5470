//! Error reporting of the model front ends (`shared/spec/model-format.md`, "Errors").
//!
//! Every malformed model must be rejected with one message naming the file, the line and
//! column (where the parser knows them), the YAML path of the offending value, what was
//! expected and what was found. Each DH test starts from [`BASE`], a valid two-link model
//! written one line per array entry, and changes one line, so the line of the defect is
//! known by construction.

mod common;

use std::f64::consts::PI;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use symdyn_compiler::{
    ChainSelection, JointKind, ModelError, Robot, Span, load, load_str, load_urdf_str,
};

/// The file name every DH test document is loaded under.
const FILE: &str = "model.yaml";

/// A valid two-link model, one entry per line (line `i` of the document is `BASE[i - 1]`).
const BASE: [&str; 29] = [
    "name: twolink",                            // 1
    "convention: standard",                     // 2
    "gravity: [0, 0, -9.81]",                   // 3
    "links:",                                   // 4
    "  - name: upper",                          // 5
    "    joint: revolute",                      // 6
    "    a: 0.5",                               // 7
    "    alpha: 0",                             // 8
    "    d: 0",                                 // 9
    "    theta: 0",                             // 10
    "    mass: 2.0",                            // 11
    "    com: [0.1, 0, 0]",                     // 12
    "    inertia: [0.01, 0.02, 0.03, 0, 0, 0]", // 13
    "    motor: {Jm: 200e-6, G: 50}",           // 14
    "    friction: {viscous: {pos: 1.0e-3, neg: 1.2e-3}, coulomb: {pos: 0.1, neg: -0.1}}", // 15
    "    limits: {q: [\"-90 deg\", \"90 deg\"], qd: 2, qdd: 10, torque: 20}", // 16
    "  - name: lower",                          // 17
    "    joint: revolute",                      // 18
    "    a: 0.4",                               // 19
    "    alpha: 0",                             // 20
    "    d: 0",                                 // 21
    "    theta: 0",                             // 22
    "    mass: 1.0",                            // 23
    "    com: [0.2, 0, 0]",                     // 24
    "    inertia: [0.01, 0.01, 0.01, 0, 0, 0]", // 25
    "    motor: {Jm: 100e-6, G: 30}",           // 26
    "    friction: {B: 1.0e-3, Tc: [0.1, -0.1]}", // 27
    "    limits: {q: [-1.5, 1.5], qd: 3}",      // 28
    "cull: {default: 0.05, joints: {2: 0.01}}", // 29
];

// Line numbers of BASE, by what they hold.
const NAME: usize = 1;
const CONVENTION: usize = 2;
const GRAVITY: usize = 3;
const A0: usize = 7;
const ALPHA0: usize = 8;
const THETA0: usize = 10;
const MASS0: usize = 11;
const COM0: usize = 12;
const INERTIA0: usize = 13;
const MOTOR0: usize = 14;
const FRICTION0: usize = 15;
const LIMITS0: usize = 16;
const LINK1: usize = 17;
const JOINT1: usize = 18;
const CULL: usize = 29;

/// The lines of `BASE` after `edit`, joined into a document.
fn edited(edit: impl FnOnce(&mut Vec<String>)) -> String {
    let mut lines: Vec<String> = BASE.iter().map(|l| l.to_string()).collect();
    edit(&mut lines);
    let mut text = lines.join("\n");
    text.push('\n');
    text
}

/// `BASE` with line `line` (1-based) replaced by `text` (one line).
fn with_line(line: usize, text: &str) -> String {
    assert!(!text.contains('\n'), "one line only");
    edited(|l| l[line - 1] = text.to_string())
}

/// `BASE` without line `line`.
fn without_line(line: usize) -> String {
    edited(|l| {
        l.remove(line - 1);
    })
}

/// `BASE` with `text` (one line) inserted so that it becomes line `line`.
fn inserted(line: usize, text: &str) -> String {
    assert!(!text.contains('\n'), "one line only");
    edited(|l| l.insert(line - 1, text.to_string()))
}

/// The 1-based column at which `needle` first occurs on line `line` of `text`.
fn col(text: &str, line: usize, needle: &str) -> usize {
    let l = text.lines().nth(line - 1).expect("line exists");
    l.find(needle).unwrap_or_else(|| panic!("`{needle}` not on line {line}: {l:?}")) + 1
}

/// Loads DH text that must be rejected.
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

/// Loads DH text that must be accepted.
#[track_caller]
fn parses(text: &str) -> Robot {
    load_str(text, FILE).unwrap_or_else(|e| panic!("rejected a valid model: {e}\n{text}"))
}

/// Asserts the path, the position (`col` 0 = do not check the column), and that `expected`
/// and `found` mention every listed word. Also checks the `file:line:col: path:` display.
#[track_caller]
fn check(e: &ModelError, path: &str, line: usize, col: usize, expected: &[&str], found: &[&str]) {
    assert_eq!(e.path, path, "path of: {e}");
    let span = e.span.unwrap_or_else(|| panic!("no position in: {e}"));
    assert_eq!(span.line, line, "line of: {e}");
    if col != 0 {
        assert_eq!(span.col, col, "column of: {e}");
    }
    words(e, expected, found);
    let shown = e.to_string();
    let prefix = if path.is_empty() {
        format!("{FILE}:{}:{}: expected ", span.line, span.col)
    } else {
        format!("{FILE}:{}:{}: {path}: expected ", span.line, span.col)
    };
    assert!(shown.starts_with(&prefix), "{shown:?} should start with {prefix:?}");
}

/// Asserts that `expected` and `found` mention every listed word.
#[track_caller]
fn words(e: &ModelError, expected: &[&str], found: &[&str]) {
    for w in expected {
        assert!(e.expected.contains(w), "expected {:?} should mention {w:?} ({e})", e.expected);
    }
    for w in found {
        assert!(e.found.contains(w), "found {:?} should mention {w:?} ({e})", e.found);
    }
}
#[test]
fn base_document_is_valid() {
    let r = parses(&edited(|_| {}));
    assert_eq!(r.name, "twolink");
    assert_eq!(r.joints.len(), 2);
    assert_eq!(r.joints[1].name, "lower");
    assert_eq!(r.cull.as_ref().map(|c| c.threshold(2)), Some(0.01));
}

// ---------------------------------------------------------------- missing required fields

#[test]
fn missing_name() {
    let text = without_line(NAME);
    let e = fails(&text);
    // Reported at the top-level mapping, which now starts on line 1. (The column is checked
    // in `missing_field_column_is_where_the_mapping_starts`.)
    check(&e, "name", 1, 0, &["required"], &["no such key"]);
}

#[test]
fn null_name_is_missing() {
    let text = with_line(NAME, "name: ~");
    let e = fails(&text);
    check(&e, "name", 1, 0, &["required"], &["null"]);
}

#[test]
fn missing_convention() {
    let text = without_line(CONVENTION);
    let e = fails(&text);
    check(&e, "convention", 1, 0, &["required"], &["no such key"]);
}

#[test]
fn missing_links() {
    let text = "name: twolink\nconvention: standard\ngravity: [0, 0, -9.81]\n";
    let e = fails(text);
    check(&e, "links", 1, 0, &["required"], &["no such key"]);
}

#[test]
fn missing_joint_of_a_link() {
    let text = without_line(JOINT1);
    let e = fails(&text);
    // Reported at the link's mapping: `- name: lower` on line 17.
    check(&e, "links[1].joint", LINK1, 0, &["required"], &["no such key"]);
}

#[test]
fn missing_field_column_is_where_the_mapping_starts() {
    let e = fails(&without_line(NAME));
    check(&e, "name", 1, 1, &["required"], &["no such key"]);
    let e = fails(&without_line(JOINT1));
    check(&e, "links[1].joint", LINK1, 5, &["required"], &["no such key"]);
    let text = with_line(MOTOR0, "    motor:");
    let text = text.replacen("    motor:\n", "    motor:\n      Jm: 200e-6\n", 1);
    let e = fails(&text);
    check(&e, "links[0].motor.G", MOTOR0 + 1, 7, &["required"], &["no such key"]);
}

#[test]
fn missing_motor_gear_ratio() {
    let text = with_line(MOTOR0, "    motor: {Jm: 200e-6}");
    let e = fails(&text);
    check(&e, "links[0].motor.G", MOTOR0, col(&text, MOTOR0, "{"), &["required"], &["no such key"]);
}

// ---------------------------------------------------------------- unknown enumerations

#[test]
fn unknown_joint_kind() {
    let text = with_line(JOINT1, "    joint: spherical");
    let e = fails(&text);
    check(
        &e,
        "links[1].joint",
        JOINT1,
        col(&text, JOINT1, "spherical"),
        &["revolute", "prismatic"],
        &["spherical"],
    );
}

#[test]
fn unknown_convention() {
    let text = with_line(CONVENTION, "convention: craig");
    let e = fails(&text);
    check(
        &e,
        "convention",
        CONVENTION,
        col(&text, CONVENTION, "craig"),
        &["standard", "modified"],
        &["craig"],
    );
}

// ---------------------------------------------------------------- bad numbers

#[test]
fn negative_mass() {
    let text = with_line(MASS0, "    mass: -2.5");
    let e = fails(&text);
    check(&e, "links[0].mass", MASS0, col(&text, MASS0, "-2.5"), &[">= 0"], &["-2.5"]);
}

#[test]
fn non_psd_inertia_six_numbers() {
    // [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has the eigenvalue -1.
    let text = with_line(INERTIA0, "    inertia: [1, 1, 1, 2, 0, 0]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia",
        INERTIA0,
        col(&text, INERTIA0, "["),
        &["positive semi-definite"],
        &["principal moment", "-1"],
    );
}

#[test]
fn negative_principal_moment_six_numbers() {
    let text = with_line(INERTIA0, "    inertia: [0.01, -0.02, 0.03, 0, 0, 0]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia",
        INERTIA0,
        col(&text, INERTIA0, "["),
        &["positive semi-definite"],
        &["principal moment", "-2e-2"],
    );
}

#[test]
fn non_symmetric_inertia_matrix() {
    let text = with_line(INERTIA0, "    inertia: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia",
        INERTIA0,
        col(&text, INERTIA0, "["),
        &["symmetric"],
        &["non-symmetric"],
    );
}

#[test]
fn symmetric_but_indefinite_inertia_matrix() {
    let text = with_line(INERTIA0, "    inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia",
        INERTIA0,
        col(&text, INERTIA0, "["),
        &["positive semi-definite"],
        &["principal moment"],
    );
}

#[test]
fn symmetric_psd_inertia_matrix_is_accepted() {
    let text =
        with_line(INERTIA0, "    inertia: [[0.01, 0, 0], [0, 0.02, 0.001], [0, 0.001, 0.03]]");
    let r = parses(&text);
    common::close("inertia trace", &[r.joints[0].body.inertia.trace()], &[0.06], 1e-12);
}

#[test]
fn inertia_with_wrong_number_of_items() {
    let text = with_line(INERTIA0, "    inertia: [0.01, 0.02, 0.03]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia",
        INERTIA0,
        col(&text, INERTIA0, "["),
        &["six numbers", "3x3"],
        &["3 items"],
    );
}

#[test]
fn nan_number() {
    let text = with_line(A0, "    a: .nan");
    let e = fails(&text);
    check(&e, "links[0].a", A0, col(&text, A0, ".nan"), &["finite"], &[".nan"]);
}

#[test]
fn infinite_number() {
    let text = with_line(MASS0, "    mass: .inf");
    let e = fails(&text);
    check(&e, "links[0].mass", MASS0, col(&text, MASS0, ".inf"), &["finite"], &[".inf"]);
}

#[test]
fn negative_infinity_inside_a_vector() {
    let text = with_line(COM0, "    com: [0.1, -.inf, 0]");
    let e = fails(&text);
    check(&e, "links[0].com[1]", COM0, col(&text, COM0, "-.inf"), &["finite"], &["-.inf"]);
}

#[test]
fn infinite_angle() {
    let text = with_line(ALPHA0, "    alpha: -.inf");
    let e = fails(&text);
    check(&e, "links[0].alpha", ALPHA0, col(&text, ALPHA0, "-.inf"), &["finite"], &["-.inf"]);
}

#[test]
fn nan_inside_inertia() {
    let text = with_line(INERTIA0, "    inertia: [0.01, 0.02, .NaN, 0, 0, 0]");
    let e = fails(&text);
    check(
        &e,
        "links[0].inertia[2]",
        INERTIA0,
        col(&text, INERTIA0, ".NaN"),
        &["finite"],
        &[".NaN"],
    );
}

#[test]
fn quoted_string_where_a_number_is_required() {
    let text = with_line(A0, "    a: \"0.5\"");
    let e = fails(&text);
    check(&e, "links[0].a", A0, col(&text, A0, "\""), &["number"], &["string", "0.5"]);
}

#[test]
fn word_where_a_number_is_required() {
    let text = with_line(MASS0, "    mass: heavy");
    let e = fails(&text);
    check(&e, "links[0].mass", MASS0, col(&text, MASS0, "heavy"), &["number"], &["heavy"]);
}

#[test]
fn bad_angle_string() {
    let text = with_line(ALPHA0, "    alpha: \"90 degrees\"");
    let e = fails(&text);
    check(
        &e,
        "links[0].alpha",
        ALPHA0,
        col(&text, ALPHA0, "\""),
        &["angle", "deg", "pi"],
        &["90 degrees"],
    );
}

#[test]
fn angle_expression_overflowing_to_infinity() {
    for bad in ["\"1e308*pi\"", "\"-1e308*pi\"", "\"pi/1e-310\""] {
        let text = with_line(ALPHA0, &format!("    alpha: {bad}"));
        let e = fails(&text);
        check(&e, "links[0].alpha", ALPHA0, col(&text, ALPHA0, "\""), &["angle"], &["pi"]);
        let text = with_line(THETA0, &format!("    theta: {bad}"));
        let e = fails(&text);
        check(&e, "links[0].theta", THETA0, col(&text, THETA0, "\""), &["angle"], &["pi"]);
    }
}

#[test]
fn bad_angle_string_in_limits() {
    let text = with_line(LIMITS0, "    limits: {q: [\"-90 grad\", \"90 deg\"]}");
    let e = fails(&text);
    check(
        &e,
        "links[0].limits.q[0]",
        LIMITS0,
        col(&text, LIMITS0, "\"-90 grad\""),
        &["angle"],
        &["-90 grad"],
    );
}

#[test]
fn joint_limit_min_greater_than_max() {
    let text = with_line(LIMITS0, "    limits: {q: [\"90 deg\", \"-90 deg\"], qd: 2}");
    let e = fails(&text);
    check(
        &e,
        "links[0].limits.q",
        LIMITS0,
        col(&text, LIMITS0, "["),
        &["min <= max"],
        &["1.57", "-1.57"],
    );
}

#[test]
fn joint_limit_equal_min_and_max_is_accepted() {
    let text = with_line(LIMITS0, "    limits: {q: [0.5, 0.5]}");
    let r = parses(&text);
    assert_eq!(r.joints[0].limits.q, Some((0.5, 0.5)));
}

#[test]
fn non_positive_speed_limit() {
    let text = with_line(LIMITS0, "    limits: {qd: 0}");
    let e = fails(&text);
    check(&e, "links[0].limits.qd", LIMITS0, col(&text, LIMITS0, "0}"), &["> 0"], &["0"]);
}

#[test]
fn wrong_length_com() {
    let text = with_line(COM0, "    com: [0.1, 0]");
    let e = fails(&text);
    check(&e, "links[0].com", COM0, col(&text, COM0, "["), &["3 items"], &["2 items"]);
}

#[test]
fn wrong_length_gravity() {
    let text = with_line(GRAVITY, "gravity: [0, 0, -9.81, 0]");
    let e = fails(&text);
    check(&e, "gravity", GRAVITY, col(&text, GRAVITY, "["), &["3 items"], &["4 items"]);
}

#[test]
fn scalar_where_a_vector_is_required() {
    let text = with_line(COM0, "    com: 0.1");
    let e = fails(&text);
    check(&e, "links[0].com", COM0, col(&text, COM0, "0.1"), &["list"], &["0.1"]);
}

// ---------------------------------------------------------------- link count

#[test]
fn zero_links() {
    let text = "name: twolink\nconvention: standard\nlinks: []\n";
    let e = fails(text);
    check(&e, "links", 3, col(text, 3, "["), &["between 1 and 32"], &["0 links"]);
}

fn chain(n: usize) -> String {
    let mut text = String::from("name: long\nconvention: modified\nlinks:\n");
    for _ in 0..n {
        text.push_str("  - {joint: revolute, a: 0.1, mass: 1, com: [0.05, 0, 0]}\n");
    }
    text
}

#[test]
fn thirty_three_links() {
    let text = chain(33);
    let e = fails(&text);
    // The list starts on line 4, at the first `-`.
    check(&e, "links", 4, 0, &["between 1 and 32"], &["33 links"]);
}

#[test]
fn thirty_two_links_are_accepted() {
    assert_eq!(parses(&chain(32)).joints.len(), 32);
    assert_eq!(parses(&chain(1)).joints.len(), 1);
}

#[test]
fn links_not_a_list() {
    let text = "name: twolink\nconvention: standard\nlinks: {joint: revolute}\n";
    let e = fails(text);
    check(&e, "links", 3, col(text, 3, "{"), &["a list"], &["a mapping"]);
}

// ---------------------------------------------------------------- unknown keys

#[test]
fn unknown_top_level_key() {
    let text = with_line(GRAVITY, "gravty: [0, 0, -9.81]");
    let e = fails(&text);
    // The path is the mapping holding the unknown key: the top level.
    check(&e, "", GRAVITY, 1, &["`gravity`", "`links`"], &["unknown key `gravty`"]);
}

#[test]
fn unknown_key_in_a_link() {
    let text = with_line(THETA0, "    thetta: 0");
    let e = fails(&text);
    check(&e, "links[0]", THETA0, 5, &["`theta`"], &["unknown key `thetta`"]);
}

#[test]
fn unknown_key_inside_motor() {
    let text = with_line(MOTOR0, "    motor: {Jm: 200e-6, G: 50, Kt: 0.22}");
    let e = fails(&text);
    check(
        &e,
        "links[0].motor",
        MOTOR0,
        col(&text, MOTOR0, "Kt"),
        &["`Km`", "`Jm`"],
        &["unknown key `Kt`"],
    );
}

#[test]
fn unknown_key_inside_friction() {
    let text =
        with_line(FRICTION0, "    friction: {viscous: {pos: 1.0e-3, neg: 1.2e-3}, dry: 0.1}");
    let e = fails(&text);
    check(
        &e,
        "links[0].friction",
        FRICTION0,
        col(&text, FRICTION0, "dry"),
        &["`coulomb`", "`B`"],
        &["unknown key `dry`"],
    );
}

#[test]
fn unknown_key_inside_friction_direction() {
    let text = with_line(FRICTION0, "    friction: {coulomb: {pos: 0.1, negative: -0.1}}");
    let e = fails(&text);
    check(
        &e,
        "links[0].friction.coulomb",
        FRICTION0,
        col(&text, FRICTION0, "negative"),
        &["`neg`"],
        &["unknown key `negative`"],
    );
}

#[test]
fn mixed_friction_forms() {
    let text = with_line(
        FRICTION0,
        "    friction: {viscous: {pos: 1.0e-3, neg: 1.2e-3}, Tc: [0.1, -0.1]}",
    );
    let e = fails(&text);
    check(
        &e,
        "links[0].friction",
        FRICTION0,
        col(&text, FRICTION0, "{"),
        &["long form", "short form"],
        &["both"],
    );
}

#[test]
fn coulomb_friction_signed_wrongly() {
    let text = with_line(FRICTION0, "    friction: {coulomb: {pos: 0.1, neg: 0.1}}");
    let e = fails(&text);
    check(
        &e,
        "links[0].friction.coulomb",
        FRICTION0,
        col(&text, FRICTION0, "{pos"),
        &["neg <= 0"],
        &["neg = 0.1"],
    );
}

// ---------------------------------------------------------------- names, coupling, cull

#[test]
fn invalid_name_uppercase() {
    let text = with_line(NAME, "name: TwoLink");
    let e = fails(&text);
    check(&e, "name", NAME, col(&text, NAME, "TwoLink"), &["[a-z][a-z0-9_]*"], &["TwoLink"]);
}

#[test]
fn invalid_name_leading_digit_and_dash() {
    for bad in ["2link", "two-link", "two link"] {
        let text = with_line(NAME, &format!("name: {bad}"));
        let e = fails(&text);
        check(&e, "name", NAME, 7, &["[a-z][a-z0-9_]*"], &[bad]);
    }
}

#[test]
fn coupling_on_fewer_than_six_joints() {
    let text = inserted(CULL, "coupling: {G45: 0.0, G46: -0.01, G56: -0.18}");
    let e = fails(&text);
    check(&e, "coupling", CULL, col(&text, CULL, "{"), &["at least 6 joints"], &["2 joints"]);
}

#[test]
fn cull_joint_number_out_of_range() {
    let text = with_line(CULL, "cull: {default: 0.05, joints: {3: 0.01}}");
    let e = fails(&text);
    check(&e, "cull.joints", CULL, col(&text, CULL, "3:"), &["1 to 2"], &["3"]);
}

#[test]
fn cull_joint_number_zero() {
    // Joints are 1-based in `cull`.
    let text = with_line(CULL, "cull: {joints: {0: 0.01}}");
    let e = fails(&text);
    check(&e, "cull.joints", CULL, col(&text, CULL, "0:"), &["1 to 2"], &["0"]);
}

#[test]
fn cull_default_threshold_above_one() {
    let text = with_line(CULL, "cull: {default: 1.5}");
    let e = fails(&text);
    check(&e, "cull.default", CULL, col(&text, CULL, "1.5"), &["between 0 and 1"], &["1.5"]);
}

#[test]
fn cull_joint_threshold_above_one() {
    let text = with_line(CULL, "cull: {joints: {2: 1.01}}");
    let e = fails(&text);
    check(&e, "cull.joints.2", CULL, col(&text, CULL, "1.01"), &["between 0 and 1"], &["1.01"]);
}

// ---------------------------------------------------------------- YAML-level errors

#[test]
fn duplicate_key() {
    let text = inserted(MASS0 + 1, "    mass: 3.0");
    let e = fails(&text);
    let span = e.span.expect("a position");
    assert_eq!((span.line, span.col), (MASS0 + 1, 5), "{e}");
    words(&e, &[], &["duplicate key `mass`", "line 11"]);
}

#[test]
fn duplicate_key_names_its_path() {
    let text = inserted(MASS0 + 1, "    mass: 3.0");
    let e = fails(&text);
    check(&e, "links[0].mass", MASS0 + 1, 5, &[], &["duplicate key `mass`"]);
    let text = inserted(GRAVITY + 1, "name: other");
    let e = fails(&text);
    check(&e, "name", GRAVITY + 1, 1, &[], &["duplicate key `name`"]);
}

#[test]
fn duplicate_top_level_key() {
    let text = inserted(GRAVITY + 1, "name: other");
    let e = fails(&text);
    let span = e.span.expect("a position");
    assert_eq!((span.line, span.col), (GRAVITY + 1, 1), "{e}");
    words(&e, &[], &["duplicate key `name`", "line 1"]);
}

#[test]
fn duplicate_cull_joint_number() {
    let text = with_line(CULL, "cull: {joints: {1: 0.1, 01: 0.2}}");
    let e = fails(&text);
    check(&e, "cull.joints", CULL, col(&text, CULL, "01"), &[], &["1"]);
}

#[test]
fn yaml_syntax_error_has_a_line() {
    let text = with_line(A0, "    a: 0.5: 1");
    let e = fails(&text);
    check(&e, "", A0, 0, &["valid YAML"], &["syntax error"]);
}

#[test]
fn unclosed_flow_sequence_has_a_line() {
    let text =
        "name: twolink\nconvention: standard\nlinks:\n  - {joint: revolute, com: [0, 0, 0}\n";
    let e = fails(text);
    check(&e, "", 4, 0, &["valid YAML"], &["syntax error"]);
}

#[test]
fn empty_document() {
    for text in ["", "\n\n", "# nothing but a comment\n"] {
        let e = fails(text);
        assert_eq!(e.path, "", "{e}");
        assert_eq!(e.span, None, "{e}");
        words(&e, &["mapping"], &["empty document"]);
        assert_eq!(e.to_string(), format!("{FILE}: expected {}, found {}", e.expected, e.found));
    }
    // A document marker and nothing else is a document holding null.
    let e = fails("---\n");
    check(&e, "", 2, 1, &["mapping"], &["null"]);
}

#[test]
fn document_that_is_not_a_mapping() {
    let e = fails("- name: twolink\n");
    check(&e, "", 1, 1, &["a mapping"], &["a list"]);
    let e = fails("twolink\n");
    check(&e, "", 1, 1, &["a mapping"], &["twolink"]);
}

#[test]
fn file_that_does_not_exist() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/no-such-robot.yaml");
    assert!(!path.exists());
    let e = load(&path, &ChainSelection::default()).expect_err("no such file");
    assert_eq!(e.file, path);
    assert_eq!(e.path, "");
    assert_eq!(e.span, None);
    words(&e, &["readable"], &["error"]);
    assert!(e.to_string().starts_with(&path.display().to_string()), "{e}");
}

#[test]
fn tip_selection_on_a_dh_file() {
    let path = common::robots_dir().join("puma560.yaml");
    let sel = ChainSelection { base: None, tips: vec!["wrist_yaw".into()], ..Default::default() };
    let e = load(&path, &sel).expect_err("--tip needs URDF");
    assert_eq!(e.path, "");
    words(&e, &["URDF"], &["DH"]);
    assert!(load(&path, &ChainSelection::default()).is_ok());
}

// ---------------------------------------------------------------- values that must parse

#[test]
fn angle_strings() {
    for (s, want) in [
        ("\"90 deg\"", PI / 2.0),
        ("\"-45deg\"", -PI / 4.0),
        ("\"pi/2\"", PI / 2.0),
        ("\"-pi/2\"", -PI / 2.0),
        ("\"3*pi/4\"", 3.0 * PI / 4.0),
        ("'3*pi/4'", 3.0 * PI / 4.0),
        ("pi/2", PI / 2.0),
        ("90 deg", PI / 2.0),
        ("0.25", 0.25),
    ] {
        let text = with_line(THETA0, &format!("    theta: {s}"));
        let r = parses(&text);
        // For a revolute joint, theta is the offset added to q.
        common::close(s, &[r.joints[0].offset], &[want], 1e-12);
    }
}

#[test]
fn angle_strings_in_limits_and_twist() {
    let text = edited(|l| {
        l[LIMITS0 - 1] = "    limits: {q: [\"-3*pi/4\", \"pi/2\"]}".into();
        l[ALPHA0 - 1] = "    alpha: \"-pi/2\"".into();
    });
    let r = parses(&text);
    let (lo, hi) = r.joints[0].limits.q.expect("limits");
    common::close("limits", &[lo, hi], &[-3.0 * PI / 4.0, PI / 2.0], 1e-12);
}

#[test]
fn scientific_notation() {
    let text = edited(|l| {
        l[MASS0 - 1] = "    mass: 1e-3".into();
        l[A0 - 1] = "    a: 5E-1".into();
        l[MOTOR0 - 1] = "    motor: {Jm: 200e-6, G: -6.26111e1, Lm: 2.83e-3}".into();
    });
    let r = parses(&text);
    let j = &r.joints[0];
    common::close("mass", &[j.body.mass], &[1e-3], 1e-12);
    let m = j.motor.expect("motor");
    common::close("Jm", &[m.jm], &[200e-6], 1e-12);
    common::close("G", &[m.gear], &[-62.6111], 1e-12);
    assert_eq!(m.lm, Some(2.83e-3));
}

#[test]
fn short_friction_form() {
    let text = with_line(FRICTION0, "    friction: {B: 1.48e-3, Tc: [0.435, -0.395]}");
    let r = parses(&text);
    let f = r.joints[0].friction.expect("friction");
    assert_eq!((f.viscous.pos, f.viscous.neg), (1.48e-3, 1.48e-3));
    assert_eq!((f.coulomb.pos, f.coulomb.neg), (0.435, -0.395));
    // With no stiction given, stiction equals Coulomb friction.
    assert_eq!((f.stiction.pos, f.stiction.neg), (0.435, -0.395));
}

#[test]
fn long_friction_form() {
    let r = parses(&edited(|_| {}));
    let f = r.joints[0].friction.expect("friction");
    assert_eq!((f.viscous.pos, f.viscous.neg), (1.0e-3, 1.2e-3));
    assert_eq!((f.coulomb.pos, f.coulomb.neg), (0.1, -0.1));
}

#[test]
fn prismatic_joint_and_defaults() {
    let text = "name: slider\nconvention: standard\nlinks:\n  - joint: prismatic\n    d: 0.25\n";
    let r = parses(text);
    assert_eq!(r.joints[0].kind, JointKind::Prismatic);
    common::close("offset", &[r.joints[0].offset], &[0.25], 1e-12);
    assert_eq!(r.joints[0].name, "link1");
    // The default gravity of the spec.
    assert_eq!((r.gravity[0], r.gravity[1], r.gravity[2]), (0.0, 0.0, -9.81));
}

// ---------------------------------------------------------------- URDF

/// A URDF link with a small positive inertial.
fn ulink(name: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" iyz="0" ixz="0"/></inertial></link>"#
    )
}

/// A URDF joint; `extra` goes inside the element.
fn ujoint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/>{extra}</joint>"#
    )
}

fn urdf(parts: &[String]) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"Test-Bot\">\n{}\n</robot>\n", parts.join("\n"))
}

/// A serial chain base → l1 → l2 → l3 with the given middle joint type.
fn three_joint_chain(middle: &str, extra: &str) -> String {
    urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("l2"),
        ulink("l3"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", middle, "l1", "l2", extra),
        ujoint("j3", "revolute", "l2", "l3", ""),
    ])
}

#[track_caller]
fn urdf_fails(text: &str, sel: &ChainSelection) -> ModelError {
    match load_urdf_str(text, "robot.urdf", sel) {
        Ok(_) => panic!("accepted a malformed URDF:\n{text}"),
        Err(e) => {
            assert_eq!(e.file, Path::new("robot.urdf"));
            e
        }
    }
}

#[test]
fn urdf_valid_chain() {
    let text = three_joint_chain("prismatic", "");
    let r = load_urdf_str(&text, "robot.urdf", &ChainSelection::default()).expect("valid");
    assert_eq!(r.joints.len(), 3);
    assert_eq!(r.joints[1].kind, JointKind::Prismatic);
    assert_eq!(r.joints[0].limits.q, Some((-1.0, 1.0)));
}

#[test]
fn urdf_floating_joint_on_the_chain() {
    let e = urdf_fails(&three_joint_chain("floating", ""), &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j2"]"#, "{e}");
    assert_eq!(e.span, Some(Span { line: 8, col: 1 }), "{e}");
    words(&e, &["revolute", "prismatic"], &["floating"]);
}

#[test]
fn urdf_planar_joint_on_the_chain() {
    let e = urdf_fails(&three_joint_chain("planar", ""), &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j2"]"#, "{e}");
    words(&e, &["revolute", "prismatic"], &["planar"]);
}

#[test]
fn urdf_mimic_joint_whose_leader_is_off_the_chain_or_a_mimic() {
    // j2 follows j1: fine.
    let text = three_joint_chain("revolute", r#"<mimic joint="j1" multiplier="-1" offset="0.2"/>"#);
    let r = load_urdf_str(&text, "robot.urdf", &ChainSelection::default())
        .expect("a mimic on the chain");
    assert_eq!(r.dof(), 2);
    // A leader that does not exist, and one off the chain.
    for (leader, what) in [("nope", "not a joint"), ("jl", "off the chain")] {
        let mut parts = vec![
            ulink("base"),
            ulink("l1"),
            ulink("l2"),
            ulink("side"),
            ujoint("j1", "revolute", "base", "l1", ""),
            ujoint("j2", "revolute", "l1", "l2", &format!(r#"<mimic joint="{leader}"/>"#)),
            ujoint("jl", "revolute", "base", "side", ""),
        ];
        parts.push(String::new());
        let sel = ChainSelection { tips: vec!["l2".into()], ..Default::default() };
        let e = urdf_fails(&urdf(&parts), &sel);
        assert_eq!(e.path, r#"robot/joint[@name="j2"]/mimic"#, "{e}");
        words(&e, &["mimic"], &[what]);
    }
    // A chain of mimics, and a joint mimicking itself.
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("l2"),
        ulink("l3"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l1", "l2", r#"<mimic joint="j1"/>"#),
        ujoint("j3", "revolute", "l2", "l3", r#"<mimic joint="j2"/>"#),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    words(&e, &["not itself a mimic"], &["chain or cycle"]);
    let e = urdf_fails(
        &three_joint_chain("revolute", r#"<mimic joint="j2"/>"#),
        &ChainSelection::default(),
    );
    words(&e, &["other than itself"], &["cycle"]);
    // A revolute follower with a multiplier the angle-sum identities cannot carry loads
    // with an angle of its own.
    let r = load_urdf_str(
        &three_joint_chain("revolute", r#"<mimic joint="j1" multiplier="0.5"/>"#),
        "m.urdf",
        &ChainSelection::default(),
    )
    .expect("any multiplier loads");
    assert_eq!(r.angles().len(), r.dof() + 1);
}

#[test]
fn urdf_closed_loop() {
    // l3 is the child of both j3 and j4.
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("l2"),
        ulink("l3"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l1", "l2", ""),
        ujoint("j3", "revolute", "l2", "l3", ""),
        ujoint("j4", "revolute", "l1", "l3", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j4"]"#, "{e}");
    assert_eq!(e.span, Some(Span { line: 10, col: 1 }), "{e}");
    words(&e, &["tree"], &["closed loop", "l3", "j3"]);
}

#[test]
fn urdf_detached_cycle() {
    // base → l1 is fine; l2 and l3 are each other's parents.
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("l2"),
        ulink("l3"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l2", "l3", ""),
        ujoint("j3", "revolute", "l3", "l2", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert!(e.path.starts_with("robot/link[@name="), "{e}");
    words(&e, &["tree"], &["closed loop"]);
}

#[test]
fn urdf_joint_naming_an_unknown_link() {
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l1", "gripper", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j2"]/child/@link"#, "{e}");
    assert_eq!(e.span, Some(Span { line: 6, col: 66 }), "{e}");
    words(&e, &["link"], &["gripper"]);

    let text = urdf(&[ulink("base"), ulink("l1"), ujoint("j1", "revolute", "bsae", "l1", "")]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j1"]/parent/@link"#, "{e}");
    words(&e, &["link"], &["bsae"]);
}

/// base → l1 → {left, right}: two leaves at the same depth.
fn forked() -> String {
    urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("left"),
        ulink("right"),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("jl", "revolute", "l1", "left", ""),
        ujoint("jr", "revolute", "l1", "right", ""),
    ])
}

#[test]
fn urdf_a_fork_loads_whole_and_a_tip_picks_a_branch() {
    // Once the default was the deepest leaf, and this fork an error naming both leaves; the
    // default is now the whole tree, siblings in file order.
    let r = load_urdf_str(&forked(), "robot.urdf", &ChainSelection::default()).expect("a tree");
    let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "jl", "jr"]);
    let parents: Vec<Option<usize>> = r.joints.iter().map(|j| j.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(0)]);

    let sel = ChainSelection { base: None, tips: vec!["right".into()], ..Default::default() };
    let r = load_urdf_str(&forked(), "robot.urdf", &sel).expect("an explicit tip resolves it");
    let names: Vec<&str> = r.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "jr"]);
    assert!(r.is_chain());
}

#[test]
fn urdf_tip_that_does_not_exist() {
    let sel = ChainSelection { base: None, tips: vec!["hand".into()], ..Default::default() };
    let e = urdf_fails(&forked(), &sel);
    assert_eq!(e.path, "--tip", "{e}");
    words(&e, &["`left`", "`base`"], &["hand"]);
}

#[test]
fn urdf_base_that_does_not_exist() {
    let sel = ChainSelection {
        base: Some("ground".into()),
        tips: vec!["left".into()],
        ..Default::default()
    };
    let e = urdf_fails(&forked(), &sel);
    assert_eq!(e.path, "--base", "{e}");
    words(&e, &["`base`"], &["ground"]);
}

#[test]
fn urdf_tip_not_below_base() {
    let text = urdf(&[
        ulink("base"),
        ulink("mount"),
        ulink("l1"),
        ulink("other"),
        ujoint("jm", "fixed", "base", "mount", ""),
        ujoint("j1", "revolute", "mount", "l1", ""),
        ujoint("j2", "revolute", "base", "other", ""),
    ]);
    let sel = ChainSelection {
        base: Some("mount".into()),
        tips: vec!["other".into()],
        ..Default::default()
    };
    let e = urdf_fails(&text, &sel);
    words(&e, &["below"], &["other"]);
}

#[test]
fn urdf_base_below_a_moving_joint() {
    let sel = ChainSelection {
        base: Some("left".into()),
        tips: vec!["left".into()],
        ..Default::default()
    };
    let e = urdf_fails(&forked(), &sel);
    assert_eq!(e.path, "--base", "{e}");
    words(&e, &["fixed joints only"], &["`left`", "revolute", "\"jl\""]);
}

#[test]
fn urdf_negative_mass() {
    let text = urdf(&[
        ulink("base"),
        r#"<link name="l1"><inertial><mass value="-1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" iyz="0" ixz="0"/></inertial></link>"#.to_string(),
        ujoint("j1", "revolute", "base", "l1", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/link[@name="l1"]/inertial/mass"#, "{e}");
    assert_eq!(e.span, Some(Span { line: 4, col: 27 }), "{e}");
    words(&e, &["mass >= 0"], &["-1.5"]);
}

#[test]
fn urdf_non_psd_inertia() {
    let text = urdf(&[
        ulink("base"),
        r#"<link name="l1"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="2" iyz="0" ixz="0"/></inertial></link>"#.to_string(),
        ujoint("j1", "revolute", "base", "l1", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/link[@name="l1"]/inertial/inertia"#, "{e}");
    assert!(e.span.is_some(), "{e}");
    words(&e, &["positive semi-definite"], &["principal moment"]);
}

#[test]
fn urdf_limit_lower_above_upper() {
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="10" velocity="2"/></joint>"#.to_string(),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j1"]/limit"#, "{e}");
    assert!(e.span.is_some(), "{e}");
    words(&e, &["lower <= upper"], &["lower = 1", "upper = -1"]);
}

#[test]
fn urdf_not_xml() {
    let e = urdf_fails("<robot name=\"x\"><link name=\"a\"></robot>", &ChainSelection::default());
    assert_eq!(e.path, "");
    words(&e, &["URDF"], &["error"]);
}

// ---------------------------------------------------------------- no panics

/// Loads `text`, returning whether it panicked.
fn panics(text: &str) -> bool {
    catch_unwind(AssertUnwindSafe(|| {
        let _ = load_str(text, "mangled.yaml");
    }))
    .is_err()
}

#[test]
fn mangled_puma_never_panics() {
    let puma = include_str!("../../robots/puma560.yaml");
    assert!(load_str(puma, "puma560.yaml").is_ok(), "the original must load");

    let mut variants: Vec<(String, String)> = Vec::new();
    // Truncations at ~250 char boundaries spread over the file.
    let bounds: Vec<usize> = puma.char_indices().map(|(i, _)| i).chain([puma.len()]).collect();
    let step = (bounds.len() / 250).max(1);
    for &b in bounds.iter().step_by(step) {
        variants.push((format!("truncated at byte {b}"), puma[..b].to_string()));
    }
    // Each single line deleted.
    let lines: Vec<&str> = puma.lines().collect();
    for i in 0..lines.len() {
        let mut kept = lines.clone();
        kept.remove(i);
        variants.push((format!("line {} deleted", i + 1), kept.join("\n")));
    }
    // Each line's indentation shifted by one space, and each line doubled.
    for i in (0..lines.len()).step_by(3) {
        let mut shifted: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        shifted[i].insert(0, ' ');
        variants.push((format!("line {} indented", i + 1), shifted.join("\n")));
        let mut doubled = lines.clone();
        doubled.insert(i, lines[i]);
        variants.push((format!("line {} doubled", i + 1), doubled.join("\n")));
    }
    assert!(variants.len() >= 300, "{} variants", variants.len());

    let panicked: Vec<&str> =
        variants.iter().filter(|(_, text)| panics(text)).map(|(what, _)| what.as_str()).collect();
    assert!(panicked.is_empty(), "load_str panicked on: {panicked:?}");
}

#[test]
fn a_second_yaml_document_is_rejected() {
    let text = format!("{}---\nname: other\n", BASE.join("\n") + "\n");
    let e = fails(&text);
    words(&e, &[], &["second document"]);
}

#[test]
fn two_links_with_the_same_name_are_rejected() {
    let text = "name: r\nconvention: standard\nlinks:\n  - {name: a, joint: revolute}\n  - {name: a, joint: revolute}\n";
    let e = fails(text);
    assert_eq!(e.path, "links[1]");
    assert!(e.expected.contains("unique link name"), "{e}");
}

// ---------------------------------------------------------------- magnitudes no robot has

/// `BASE` with `line` replaced by `text`: rejected at `path`, at the column of `value`, the
/// message naming the quantity and its bound (`expected`) and the value (`found`).
#[track_caller]
fn out_of_bounds(line: usize, text: &str, path: &str, value: &str, expected: &[&str], found: &str) {
    let doc = with_line(line, text);
    let e = fails(&doc);
    check(&e, path, line, col(&doc, line, value), expected, &[found]);
    words(&e, &["README.md", "Model files"], &[]);
}

#[test]
fn dh_magnitudes_no_robot_has_are_refused_naming_the_bound() {
    let length = ["a length", "at most 1e4 m"];
    out_of_bounds(A0, "    a: 1e308", "links[0].a", "1e308", &length, "1e308 m");
    out_of_bounds(A0 + 2, "    d: -1.5e4", "links[0].d", "-1.5e4", &length, "-1.5e4 m");
    let angle = ["an angle", "at most 1e4 rad"];
    out_of_bounds(THETA0, "    theta: 1e300", "links[0].theta", "1e300", &angle, "1e300 rad");
    out_of_bounds(ALPHA0, "    alpha: \"1e300*pi\"", "links[0].alpha", "\"", &angle, "rad");
    let gravity = ["a gravity component", "at most 1e3 m/s²"];
    out_of_bounds(GRAVITY, "gravity: [0, 0, -1e308]", "gravity[2]", "-1e308", &gravity, "-1e308");
    out_of_bounds(
        MASS0,
        "    mass: 1e308",
        "links[0].mass",
        "1e308",
        &["a mass", "1e6 kg"],
        "1e308 kg",
    );
    out_of_bounds(COM0, "    com: [0.1, 1e308, 0]", "links[0].com[1]", "1e308", &length, "1e308 m");
    let inertia = ["an inertia", "at most 1e9 kg·m²"];
    out_of_bounds(
        INERTIA0,
        "    inertia: [1e308, 0.02, 0.03, 0, 0, 0]",
        "links[0].inertia[0]",
        "1e308",
        &inertia,
        "1e308",
    );
    out_of_bounds(
        INERTIA0,
        "    inertia: [[0.01, 0, 0], [0, 0.02, 0], [0, 0, 2e9]]",
        "links[0].inertia[2][2]",
        "2e9",
        &inertia,
        "2e9",
    );
    out_of_bounds(
        MOTOR0,
        "    motor: {Jm: 1e308, G: 50}",
        "links[0].motor.Jm",
        "1e308",
        &inertia,
        "1e308",
    );
    let gear = ["a gear ratio", "from 1e-7 to 1e7"];
    out_of_bounds(
        MOTOR0,
        "    motor: {Jm: 2e-4, G: 1e-300}",
        "links[0].motor.G",
        "1e-300",
        &gear,
        "1e-300",
    );
    out_of_bounds(
        MOTOR0,
        "    motor: {Jm: 2e-4, G: -1e8}",
        "links[0].motor.G",
        "-1e8",
        &gear,
        "-1e8",
    );
    out_of_bounds(
        MOTOR0,
        "    motor: {Jm: 2e-4, G: 50, Km: 0.2, vmax: 1e308}",
        "links[0].motor.vmax",
        "1e308",
        &["a motor constant", "1e6"],
        "1e308",
    );
    out_of_bounds(
        FRICTION0,
        "    friction: {viscous: {pos: 1e308, neg: 1e-3}}",
        "links[0].friction.viscous.pos",
        "1e308",
        &["a viscous friction coefficient", "1e10"],
        "1e308",
    );
    let torque = ["a torque or force", "at most 1e10"];
    out_of_bounds(
        FRICTION0,
        "    friction: {coulomb: {pos: 0.1, neg: -1e308}, stiction: {pos: 0.2, neg: -0.2}}",
        "links[0].friction.coulomb.neg",
        "-1e308",
        &torque,
        "-1e308",
    );
    out_of_bounds(
        LINK1 + 10,
        "    friction: {B: 1.0e-3, Tc: [1e308, -0.1]}",
        "links[1].friction.Tc[0]",
        "1e308",
        &torque,
        "1e308",
    );
    out_of_bounds(
        LIMITS0,
        "    limits: {q: [-1e308, 1]}",
        "links[0].limits.q[0]",
        "-1e308",
        &angle,
        "-1e308 rad",
    );
    let speed = ["a joint speed", "1e4 rad/s or m/s"];
    out_of_bounds(
        LIMITS0,
        "    limits: {qd: 1e308}",
        "links[0].limits.qd",
        "1e308",
        &speed,
        "1e308",
    );
    let acceleration = ["a joint acceleration", "1e6"];
    out_of_bounds(
        LIMITS0,
        "    limits: {qdd: 1e7}",
        "links[0].limits.qdd",
        "1e7",
        &acceleration,
        "1e7",
    );
    out_of_bounds(
        LIMITS0,
        "    limits: {torque: 1e11}",
        "links[0].limits.torque",
        "1e11",
        &torque,
        "1e11",
    );
}

#[test]
fn dh_magnitudes_out_of_bounds_in_poses_payload_and_coupling() {
    let text = inserted(4, "base: {xyz: [1e308, 0, 0]}");
    let e = fails(&text);
    check(&e, "base.xyz[0]", 4, col(&text, 4, "1e308"), &["a length"], &["1e308 m"]);
    let text = inserted(4, "tool: {rpy: [0, -1e300, 0]}");
    let e = fails(&text);
    check(&e, "tool.rpy[1]", 4, col(&text, 4, "-1e300"), &["an angle"], &["-1e300 rad"]);
    let text = inserted(CULL, "payload: {mass: 1, com: [0, 0, 1e308]}");
    let e = fails(&text);
    check(&e, "payload.com[2]", CULL, col(&text, CULL, "1e308"), &["a length"], &["1e308 m"]);
    // The wrist coupling of the Puma (six joints, motors on 4 to 6).
    let puma = include_str!("../../robots/puma560.yaml");
    let line = puma.lines().position(|l| l.starts_with("coupling:")).expect("a coupling") + 1;
    let text = puma.replace("G46: -0.01049", "G46: -1e308");
    let e = fails(&text);
    check(&e, "coupling.G46", line, col(&text, line, "-1e308"), &["a ratio", "1e7"], &["-1e308"]);
    // A prismatic joint's limits are lengths.
    let text = edited(|l| {
        l[JOINT1 - 1] = "    joint: prismatic".into();
        l[27] = "    limits: {q: [0, 2e4]}".into();
    });
    let e = fails(&text);
    check(&e, "links[1].limits.q[1]", 28, col(&text, 28, "2e4"), &["a length"], &["2e4 m"]);
}

/// A six-joint DH model with every value at its bound (or where the bound makes the
/// largest products: the least gear ratio under the largest coupling).
fn at_the_bounds() -> String {
    let link = "  - {joint: revolute, a: 1e4, alpha: \"90 deg\", d: -1e4, theta: 1e4, mass: 1e6, com: [1e4, -1e4, 1e4], inertia: [1e9, 1e9, 1e9, 0, 0, 0], motor: {Jm: 1e9, G: 1e-7, Km: 1e6, Rm: 1e6, Lm: 1e6, Ki: -1e6, imax: 1e6, vmax: 1e6}, friction: {B: 1e10, Tc: [1e10, -1e10]}, limits: {q: [-1e4, 1e4], qd: 1e4, qdd: 1e6, torque: 1e10}}";
    let wrist = link.replace("G: 1e-7", "G: 1e7");
    let mut text = String::from("name: huge\nconvention: standard\ngravity: [1e3, -1e3, 1e3]\n");
    text.push_str("base: {xyz: [1e4, 1e4, -1e4], rpy: [1e4, 1, 2]}\ntool: {xyz: [1e4, 0, 1e4]}\n");
    text.push_str("links:\n");
    for i in 0..6 {
        text.push_str(if i < 4 { link } else { &wrist });
        text.push('\n');
    }
    text.push_str("coupling: {G45: 1e7, G46: -1e7, G56: 1e7}\n");
    text.push_str(
        "payload: {mass: 1e6, com: [1e4, 1e4, 1e4], inertia: [1e9, 1e9, 1e9, 0, 0, 0]}\n",
    );
    text
}

#[test]
fn a_model_at_every_bound_loads_and_its_regressor_stays_finite() {
    use symdyn_compiler::NumericEngine;
    use symdyn_compiler::regressor::Regressor;
    let robot = parses(&at_the_bounds());
    assert_eq!(robot.dof(), 6);
    let reg = Regressor::new(&robot, true).expect("finite products at the bounds");
    assert!(reg.values().iter().all(|v| v.is_finite()), "{:?}", reg.values());
    let engine = NumericEngine::new(&robot);
    let q = [1e4, -1e4, 1e4, -1e4, 1e4, -1e4];
    let (qd, qdd) = ([1e4; 6], [-1e6; 6]);
    let e = engine.evaluate(&q, &qd, &qdd).expect("six joints");
    let all = e.torque.iter().chain(e.inertia.iter()).chain(e.gravity.iter());
    assert!(all.copied().all(f64::is_finite), "{e:?}");
    let y = reg.matrix(&q, &qd, &qdd);
    assert!(y.iter().all(|v| v.is_finite()));
}

#[test]
fn a_robot_built_in_code_with_absurd_values_is_an_error_not_a_panic() {
    use symdyn_compiler::regressor::{Regressor, RegressorError};
    use symdyn_compiler::{Dags, Interpreted, function_counts};
    let planar = load_str(include_str!("../../robots/planar2.yaml"), "planar2.yaml").unwrap();
    let mut long = planar.clone();
    long.joints[1].origin.translation.vector.x = 1e308;
    let mut heavy = planar.clone();
    heavy.gravity.x = -1e308; // planar2 swings in the x-y plane
    let mut nan = planar.clone();
    nan.joints[0].body.mass = f64::NAN;
    for (what, robot) in
        [("a 1e308 m link", &long), ("a 1e308 m/s² gravity", &heavy), ("a NaN mass", &nan)]
    {
        let outcome = catch_unwind(AssertUnwindSafe(|| Regressor::new(robot, false)));
        let result = outcome.unwrap_or_else(|_| panic!("{what}: Regressor::new panicked"));
        match result {
            Err(e @ RegressorError::NotFinite { .. }) => {
                assert!(e.to_string().contains("not finite"), "{what}: {e}");
            }
            Err(e) => panic!("{what}: another error: {e}"),
            Ok(r) => panic!("{what}: a regressor with base values {:?}", r.values()),
        }
        let interpreted = catch_unwind(AssertUnwindSafe(|| {
            Interpreted::<2>::with_dags(robot, Dags::Grouped).map(|_| ())
        }));
        assert!(interpreted.expect("no panic").is_err(), "{what}: the grouped DAGs");
        let counts = catch_unwind(AssertUnwindSafe(|| function_counts(robot).map(|_| ())));
        assert!(counts.expect("no panic").is_err(), "{what}: symdyn ops' counts");
    }
    // A coupling of 1e308 on the Puma's wrist: the columns keep parameters that `∞ − ∞`
    // left behind, and the sampled selection met them (an index past the end, once).
    let mut puma = load_str(include_str!("../../robots/puma560.yaml"), "puma560.yaml").unwrap();
    if let Some(c) = puma.coupling.as_mut() {
        c.g46 = 1e308;
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| Regressor::new(&puma, false).map(|_| ())));
    let result = outcome.unwrap_or_else(|_| panic!("a 1e308 coupling: Regressor::new panicked"));
    assert!(matches!(result, Err(RegressorError::NotFinite { .. })), "{result:?}");
    let counts = catch_unwind(AssertUnwindSafe(|| function_counts(&puma).map(|_| ())));
    assert!(counts.expect("no panic").is_err(), "a 1e308 coupling: symdyn ops' counts");
}

/// The three-joint chain (its middle joint a revolute follower of j1) with the first
/// `from` in element `within` (`link l1`, `joint j2`) replaced by `to`: rejected at `path`
/// on the line of `to`, naming the quantity and bound and the value.
#[track_caller]
fn urdf_out_of_bounds(
    within: &str,
    [from, to]: [&str; 2],
    path: &str,
    expected: &[&str],
    found: &str,
) {
    let text = three_joint_chain("revolute", r#"<mimic joint="j1" multiplier="1" offset="0"/>"#);
    let (tag, name) = within.split_once(' ').expect("`link NAME` or `joint NAME`");
    let at = text.find(&format!(r#"<{tag} name="{name}""#)).expect("the element");
    let (head, tail) = text.split_at(at);
    assert!(tail.contains(from), "{from} not in {within}");
    let text = format!("{head}{}", tail.replacen(from, to, 1));
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, format!(r#"robot/{tag}[@name="{name}"]{path}"#), "{e}");
    let line = text.lines().position(|l| l.contains(to)).expect("the edit") + 1;
    assert_eq!(e.span.map(|s| s.line), Some(line), "{e}");
    words(&e, expected, &[found]);
    words(&e, &["README.md", "Model files"], &[]);
}

#[test]
fn urdf_magnitudes_no_robot_has_are_refused_naming_the_bound() {
    let origin = r#"<origin xyz="0 0 0.1" rpy="0 0 0"/>"#;
    urdf_out_of_bounds(
        "joint j1",
        [origin, r#"<origin xyz="0 0 1e308" rpy="0 0 0"/>"#],
        "/origin/@xyz",
        &["a length", "at most 1e4 m"],
        "1e308 m (number 3 of \"0 0 1e308\")",
    );
    urdf_out_of_bounds(
        "joint j1",
        [origin, r#"<origin xyz="0 0 0.1" rpy="-1e300 0 0"/>"#],
        "/origin/@rpy",
        &["an angle", "1e4 rad"],
        "-1e300 rad",
    );
    urdf_out_of_bounds(
        "link l1",
        [r#"<mass value="1"/>"#, r#"<mass value="1e308"/>"#],
        "/inertial/mass/@value",
        &["a mass", "1e6 kg"],
        "1e308 kg",
    );
    urdf_out_of_bounds(
        "link l1",
        [r#"ixx="0.01""#, r#"ixx="1e308""#],
        "/inertial/inertia/@ixx",
        &["an inertia", "1e9"],
        "1e308",
    );
    urdf_out_of_bounds(
        "link l1",
        [r#"<origin xyz="0 0 0""#, r#"<origin xyz="0 -2e4 0""#],
        "/inertial/origin/@xyz",
        &["a length"],
        "-2e4 m",
    );
    urdf_out_of_bounds(
        "joint j1",
        [r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 1e308 1"/>"#],
        "/axis/@xyz",
        &["a ratio", "1e7"],
        "1e308",
    );
    let limit = r#"<limit lower="-1" upper="1" effort="10" velocity="2"/>"#;
    let with = |attributes: &str| format!("<limit {attributes}/>");
    urdf_out_of_bounds(
        "joint j1",
        [limit, &with(r#"lower="-1e308" upper="1" effort="10" velocity="2""#)],
        "/limit/@lower",
        &["an angle"],
        "-1e308 rad",
    );
    urdf_out_of_bounds(
        "joint j3",
        [limit, &with(r#"lower="-1" upper="1" effort="1e308" velocity="2""#)],
        "/limit/@effort",
        &["a torque or force", "1e10"],
        "1e308",
    );
    urdf_out_of_bounds(
        "joint j1",
        [limit, &with(r#"lower="-1" upper="1" effort="10" velocity="1e308""#)],
        "/limit/@velocity",
        &["a joint speed", "1e4"],
        "1e308",
    );
    // A mimic's multiplier is a ratio, its offset a position.
    let mimic = r#"<mimic joint="j1" multiplier="1" offset="0"/>"#;
    urdf_out_of_bounds(
        "joint j2",
        [mimic, r#"<mimic joint="j1" multiplier="1" offset="1e300"/>"#],
        "/mimic/@offset",
        &["an angle"],
        "1e300 rad",
    );
    urdf_out_of_bounds(
        "joint j2",
        [mimic, r#"<mimic joint="j1" multiplier="-1e308" offset="0"/>"#],
        "/mimic/@multiplier",
        &["a ratio"],
        "-1e308",
    );
    // A prismatic joint's limits are lengths.
    let text = three_joint_chain("prismatic", "");
    let at = text.find(r#"<joint name="j2""#).expect("j2");
    let (head, tail) = text.split_at(at);
    let text = format!("{head}{}", tail.replacen(r#"upper="1""#, r#"upper="1e5""#, 1));
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j2"]/limit/@upper"#, "{e}");
    words(&e, &["a length"], &["1e5 m"]);
    // Every link is read, a link fixed to the world too (its mass never reaches the
    // torques, but a number no robot has is a mistake wherever it is).
    let text = three_joint_chain("revolute", "").replacen(r#"value="1""#, r#"value="1e308""#, 1);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/link[@name="base"]/inertial/mass/@value"#, "{e}");
}

// ---------------------------------------------------------------- physical validity

/// A link whose inertial is `inner` (the XML inside `<inertial>`).
fn ulink_with(name: &str, inner: &str) -> String {
    format!(r#"<link name="{name}"><inertial>{inner}</inertial></link>"#)
}

#[test]
fn urdf_triangle_inequality_is_an_error_unless_allowed() {
    let text = urdf(&[
        ulink("base"),
        ulink_with("l1", r#"<mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.05"/>"#),
        ujoint("j1", "revolute", "base", "l1", ""),
    ]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/link[@name="l1"]/inertial/inertia"#, "{e}");
    assert_eq!(e.span, Some(Span { line: 4, col: 44 }), "{e}");
    words(&e, &["triangle", "--allow-nonphysical"], &["0.01 + 0.01 < 0.05"]);
    let sel = ChainSelection { allow_nonphysical: true, ..Default::default() };
    let r = load_urdf_str(&text, "robot.urdf", &sel).expect("accepted when allowed");
    assert!((r.joints[0].body.inertia[(2, 2)] - 0.05).abs() < 1e-15, "used as written");
    // Rounding is not a claim: iCub's zero inertias carry products of inertia of 1e-20.
    let rounding = urdf(&[
        ulink("base"),
        ulink_with("l1", r#"<mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/>"#),
        ulink_with(
            "l2",
            r#"<mass value="0.1"/><inertia ixx="0" ixz="1.35525e-20" iyy="0" izz="0"/>"#,
        ),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l1", "l2", ""),
    ]);
    load_urdf_str(&rounding, "robot.urdf", &ChainSelection::default()).expect("rounding accepted");
    // A negative moment stays an error with the flag.
    let text = text.replace(r#"izz="0.05""#, r#"izz="-0.05""#);
    let e = load_urdf_str(&text, "robot.urdf", &sel).expect_err("not PSD");
    words(&e, &["positive semi-definite"], &[]);
}

#[test]
fn urdf_links_fixed_to_the_world_are_not_validated() {
    // Tiago's case: a 1 mg antenna with a non-PSD inertia on the fixed base.
    let bad = r#"<mass value="1e-6"/><inertia ixx="1e-9" ixy="5e-9" iyy="1e-9" izz="1e-9"/>"#;
    let text = urdf(&[
        ulink("base"),
        ulink_with("antenna", bad),
        ulink("l1"),
        ujoint("ja", "fixed", "base", "antenna", ""),
        ujoint("j1", "revolute", "base", "l1", ""),
    ]);
    let sel = ChainSelection { tips: vec!["l1".into()], ..Default::default() };
    load_urdf_str(&text, "robot.urdf", &sel).expect("the antenna never reaches the torques");
    // Hung on the moving link instead, it does.
    let text = text.replace(
        r#"parent link="base"/><child link="antenna""#,
        r#"parent link="l1"/><child link="antenna""#,
    );
    let e = urdf_fails(&text, &sel);
    assert_eq!(e.path, r#"robot/link[@name="antenna"]/inertial/inertia"#, "{e}");
}

#[test]
fn urdf_elements_the_dynamics_do_not_read_never_stop_a_file() {
    let extras = r#"<visual><geometry><mesh filename="package://x.dae"/></geometry><material name="m"><texture/></material></visual><collision><geometry><box size="1 1 1"/></geometry></collision><gazebo/><sensor name="s"/><unknown a="b"/>"#;
    let link = format!(
        r#"<link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial>{extras}</link>"#
    );
    let text = urdf(&[
        r#"<material name="grey"><texture/></material>"#.to_string(),
        ulink("base"),
        link,
        ujoint("j1", "revolute", "base", "l1", r#"<dynamics damping="1"/><calibration rising="0"/><safety_controller k_velocity="1"/>"#),
        r#"<transmission name="t"><joint name="j1"/><actuator name="a"/></transmission><gazebo reference="l1"/>"#.to_string(),
    ]);
    let r = load_urdf_str(&text, "robot.urdf", &ChainSelection::default()).expect("loads");
    assert_eq!(r.dof(), 1);
}

#[test]
fn urdf_a_joint_that_carries_nothing_loads_kinematics_only_with_a_warning_naming_it() {
    // l2 has no <inertial>: massless; j2 has a zero row in the inertia matrix, so the model
    // loads as kinematics only, with one warning placed at j2.
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        r#"<link name="l2"/>"#.to_string(),
        ujoint("j1", "revolute", "base", "l1", ""),
        ujoint("j2", "revolute", "l1", "l2", ""),
    ]);
    let path = std::env::temp_dir().join(format!("symdyn-massless-{}.urdf", std::process::id()));
    std::fs::write(&path, &text).unwrap();
    let (r, warnings) =
        symdyn_compiler::load_with_warnings(&path, &ChainSelection::default()).expect("loads");
    std::fs::remove_file(&path).ok();
    assert_eq!(r.massless_joints(), [1]);
    let [e] = warnings.as_slice() else { panic!("one warning: {warnings:?}") };
    assert_eq!(e.path, r#"robot/joint[@name="j2"]"#, "{e}");
    assert!(e.span.is_some(), "{e}");
    words(e, &["singular"], &["no mass", "\"j2\"", "kinematics-only"]);
    // A DH table may be kinematics only (every mass defaults to 0): it loads.
    let dh = "name: r\nconvention: standard\nlinks:\n  - {joint: revolute, a: 1, mass: 1}\n  - {joint: revolute, a: 1}\n";
    parses(dh);
}

#[test]
fn urdf_xacro_and_non_urdf_documents_are_refused() {
    let e = urdf_fails(
        r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:macro name="m"/></robot>"#,
        &ChainSelection::default(),
    );
    words(&e, &["xacro"], &[]);
    let e = urdf_fails("<model/>", &ChainSelection::default());
    words(&e, &["<robot>"], &["<model>"]);
    // Numbers that are not finite, placed at the attribute.
    let text = three_joint_chain("revolute", "")
        .replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 nan 1"/>"#);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert_eq!(e.path, r#"robot/joint[@name="j1"]/axis/@xyz"#, "{e}");
    words(&e, &["3 finite numbers"], &["nan"]);
}

#[test]
fn dh_nonphysical_inertia_warns_at_its_place_except_an_axis_only_entry() {
    use symdyn_compiler::load_with_warnings;
    let dir = tempfile_dir();
    let file = dir.join("warn.yaml");
    let text = "name: r\nconvention: standard\nlinks:\n  - {joint: revolute, alpha: 90 deg, mass: 0, inertia: [0, 0.35, 0, 0, 0, 0]}\n  - {joint: revolute, a: 1, mass: 1, inertia: [0.066, 0.086, 0.0125, 0, 0, 0]}\n";
    std::fs::write(&file, text).unwrap();
    let (r, warnings) = load_with_warnings(&file, &ChainSelection::default()).expect("loads");
    assert_eq!(r.dof(), 2);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let w = &warnings[0];
    assert_eq!(w.path, "links[1].inertia", "{w}");
    assert_eq!(w.span, Some(Span { line: 5, col: 47 }), "{w}");
    words(w, &["triangle"], &["0.0125 + 0.066 < 0.086"]);
    // An axis-only entry about the wrong axis (link 1's joint turns about its y) warns.
    let text = text.replace("[0, 0.35, 0, 0, 0, 0]", "[0.35, 0, 0, 0, 0, 0]");
    std::fs::write(&file, text).unwrap();
    let (_, warnings) = load_with_warnings(&file, &ChainSelection::default()).expect("loads");
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert_eq!(warnings[0].path, "links[0].inertia");
}

fn tempfile_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Found by the `yaml` fuzz target: 8 levels of 8 aliases (420 bytes) took 15 s and 3.3 GB
/// as aliases were expanded by copying.
#[test]
fn alias_bomb_8_levels_is_refused_quickly() {
    let text = include_str!("../../fuzz/corpus/regressions/yaml/alias_bomb_8_levels.yaml");
    let start = std::time::Instant::now();
    let e = fails(text);
    assert!(start.elapsed().as_secs_f64() < 1.0, "took {:?}", start.elapsed());
    assert!(e.span.is_some(), "{e}");
    words(&e, &[], &["aliases that expand to more than 100000 nodes"]);
}

#[test]
fn urdf_root_errors_are_placed_at_the_robot_element() {
    let e = urdf_fails(
        "<?xml version=\"1.0\"?>\n<robot name=\"empty\"/>\n",
        &ChainSelection::default(),
    );
    assert_eq!((e.path.as_str(), e.span), ("robot", Some(Span { line: 2, col: 1 })), "{e}");
    let e = urdf_fails(&urdf(&[ulink("a"), ulink("b")]), &ChainSelection::default());
    assert_eq!(e.span, Some(Span { line: 2, col: 1 }), "{e}");
    words(&e, &["one root link"], &["`a`", "`b`"]);
}

#[test]
fn urdf_limits_urdf_ignores_are_not_read() {
    // sdformat writes ±1e16 for "unlimited": on a fixed joint (whose <limit> URDF ignores)
    // and a continuous joint's lower/upper it must not stop the file; on a revolute joint
    // it is still a bound no robot has.
    let huge = r#"<limit lower="-1e+16" upper="1e+16" effort="0" velocity="0"/>"#;
    let joint = |name: &str, kind: &str, parent: &str, child: &str| {
        format!(
            r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>{huge}</joint>"#
        )
    };
    let text = urdf(&[
        ulink("base"),
        ulink("l1"),
        ulink("l2"),
        ulink("rotor"),
        ujoint("j1", "revolute", "base", "l1", ""),
        joint("spin", "continuous", "l1", "l2"),
        joint("rotor_mount", "fixed", "l2", "rotor"),
    ]);
    let r = load_urdf_str(&text, "robot.urdf", &ChainSelection::default()).expect("loads");
    assert_eq!(r.dof(), 2);
    assert_eq!(r.joints[1].limits.q, None, "a continuous joint has no range");
    let text = urdf(&[ulink("base"), ulink("l1"), joint("j1", "revolute", "base", "l1")]);
    let e = urdf_fails(&text, &ChainSelection::default());
    assert!(e.path.ends_with("limit/@lower"), "{e}");
}

#[test]
fn urdf_a_leader_moving_only_a_follower_on_another_branch_is_not_unmoved() {
    // j1's own link is massless, but j2 (on another branch) follows it carrying mass: j1's
    // row of M is m² M_22, not zero; without the follower the model is kinematics only.
    let massless = r#"<link name="a"/>"#.to_string();
    let parts = |mimic: &str| {
        urdf(&[
            ulink("base"),
            massless.clone(),
            ulink("b"),
            ujoint("j1", "revolute", "base", "a", ""),
            format!(
                r#"<joint name="j2" type="revolute"><parent link="base"/><child link="b"/><origin xyz="0.1 0 0"/><axis xyz="1 0 0"/>{mimic}</joint>"#
            ),
        ])
    };
    let r = load_urdf_str(
        &parts(r#"<mimic joint="j1" multiplier="2"/>"#),
        "r.urdf",
        &ChainSelection::default(),
    )
    .expect("the follower moves with j1");
    assert_eq!(r.dof(), 1);
    let m = symdyn_compiler::NumericEngine::new(&r).inertia(&[0.3]).unwrap();
    assert!(m[(0, 0)] > 0.0, "{m}");
    let r = load_urdf_str(&parts(""), "r.urdf", &ChainSelection::default()).unwrap();
    assert_eq!(r.massless_joints(), [0], "without the follower j1 moves nothing");
}
