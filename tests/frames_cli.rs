//! The frames at the command line: `symdyn eval --frame F --reference R` and `symdyn build
//! --frames`, and their mistakes (an unknown frame is a clear error naming the model's
//! frames, never a panic); a kinematics-only model's `eval` (a warning, `null` forward
//! dynamics).

mod common;

use common::{close, floats, json, symdyn};

const Q: &str = "0.1,0.2,0.3,0.4,0.5,0.6";

fn rows(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().flat_map(floats).collect()
}

#[test]
fn eval_prints_a_frame_in_each_reference() {
    let state = ["eval", "robots/puma560.yaml", "--q", Q, "--qd", "1,-1,0.5,0.2,0.3,-0.4"];
    let frame = |reference: &str| {
        let mut args = state.to_vec();
        args.extend(["--json", "--frame", "tool", "--reference", reference]);
        json(&args)[0].clone()
    };
    let lwa = frame("local-world-aligned");
    assert_eq!(lwa["frame"], "tool");
    assert_eq!(lwa["reference"], "local_world_aligned");
    // The tool frame world-aligned is fkine and jacobian0 of the same output.
    close("pose", &rows(&lwa["pose"]), &rows(&lwa["fkine"]), 1e-12);
    close("jacobian", &rows(&lwa["jacobian"]), &rows(&lwa["jacobian0"]), 1e-12);
    // Local: the world-aligned twist turned by the pose's rotation, Rᵀ v and Rᵀ ω.
    let local = frame("local");
    let pose = rows(&lwa["pose"]);
    let (v, l) = (floats(&lwa["velocity"]), floats(&local["velocity"]));
    for part in [0, 3] {
        let turned: Vec<f64> =
            (0..3).map(|c| (0..3).map(|r| pose[4 * r + c] * v[part + r]).sum()).collect();
        close("local velocity", &l[part..part + 3], &turned, 1e-12);
    }
    // The table prints the frame too.
    let mut args = state.to_vec();
    args.extend(["--frame", "tool"]);
    let out = symdyn(&args);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("frame `tool`"));
}

#[test]
fn an_unknown_frame_is_a_clear_error() {
    let out = symdyn(&["eval", "robots/puma560.yaml", "--q", Q, "--frame", "hand"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--frame \"hand\"") && err.contains("base, waist"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let dir = std::env::temp_dir().join(format!("symdyn-frames-{}", std::process::id()));
    let out = symdyn(&[
        "build",
        "robots/planar2.yaml",
        "--out",
        dir.to_str().unwrap(),
        "--frames",
        "hand",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no frame \"hand\"") && err.contains("tool"), "{err}");
    assert!(!dir.exists(), "nothing written");
}

#[test]
fn build_writes_the_frames_asked_for() {
    let dir = std::env::temp_dir().join(format!("symdyn-frames-build-{}", std::process::id()));
    let out = symdyn(&[
        "build",
        "robots/puma560.yaml",
        "--out",
        dir.to_str().unwrap(),
        "--frames",
        "elbow,tool",
        "--force",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lib = std::fs::read_to_string(dir.join("src/lib.rs")).unwrap();
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(lib.contains(r#"pub const FRAMES: [&str; 2] = ["elbow", "tool"];"#));
    for f in ["pose_elbow(", "jacobian_elbow(", "jdot_qd_tool(", "operational_inertia_elbow("] {
        assert!(lib.contains(&format!("pub fn {f}")), "{f} missing");
    }
    assert!(!lib.contains("pub fn pose_waist("), "a frame not asked for");
    assert!(readme.contains("`classical_acceleration_elbow` (fn)"), "README lists it");
}

#[test]
fn a_kinematics_only_model_evaluates_with_a_warning_and_null_forward_dynamics() {
    let out = symdyn(&[
        "eval",
        "compiler/tests/models/puma560_kinematic.urdf",
        "--q",
        Q,
        "--tau",
        "1,1,1,1,1,1",
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("warning:") && err.contains("kinematics-only"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v[0]["forward"].as_array().unwrap().iter().all(|x| x.is_null()), "{}", v[0]["forward"]);
    assert_eq!(floats(&v[0]["torque"]), vec![0.0; 6]);
}
