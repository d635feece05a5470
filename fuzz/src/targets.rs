//! The bodies of the fuzz targets: one function per input symdyn reads. The libFuzzer
//! binaries in `fuzz/fuzz_targets/` and the stable smoke test
//! (`compiler/tests/fuzz_smoke.rs`, which includes this file by path) call the same
//! functions, so a finding of either replays in the other.
//!
//! Each function panics when a property fails; these are the properties:
//! - no panic, whatever the bytes (invalid UTF-8 is read lossily);
//! - a rejection is an `Err` whose message starts with the name of what was read
//!   ([`YAML_FILE`], [`URDF_FILE`], [`STATES_FILE`], [`CSV_FLAG`]);
//! - a syntax error is positioned: for YAML (what `yaml-rust2` itself rejects) the error
//!   has a line and column, and so for URDF (what `roxmltree` rejects); for the states
//!   file, the message starts `file:line:col:`;
//! - a model that loads has at least one joint and evaluates, numerically, at the zero
//!   state (and builds its symbolic DAGs when it has at most [`SYMBOLIC_MAX_JOINTS`]);
//! - a list that parses has one finite number per comma-separated item;
//! - (the `pipeline` target) a model that loads, with at most [`PIPELINE_MAX_JOINTS`]
//!   joints, goes through everything `symdyn eval`, `ops` and `build` do — the numeric and
//!   symbolic engines with their derivative families, the operation counts, the regressor
//!   and its grouping, the derivative DAGs, the emitted crate — without a panic, and, its
//!   values being within the front ends' bounds, every value it evaluates at states within
//!   its limits is finite, and neither the regressor nor the emitter refuses it (only a node
//!   limit may).
//!
//! Time is not checked here: libFuzzer's `-timeout=1` and the smoke test do that.

use std::path::Path;

use symdyn_compiler::regressor::random_states;
use symdyn_compiler::{
    ChainSelection, CompileError, CompileOptions, Compiled, Dags, ModelError, NumericEngine,
    PackageOptions, Peaks, Robot, SymbolicDynamics, SymbolicEngine, function_counts, load_str,
    load_urdf_str, package, parse_csv, parse_states, thresholds,
};

/// The file name the YAML target gives the loader.
pub const YAML_FILE: &str = "fuzz.yaml";
/// The file name the URDF target gives the loader.
pub const URDF_FILE: &str = "fuzz.urdf";
/// The file name the states target gives the parser.
pub const STATES_FILE: &str = "fuzz.json";
/// The flag the list target gives the parser.
pub const CSV_FLAG: &str = "--q";
/// Models with at most this many joints also get their symbolic DAGs built.
pub const SYMBOLIC_MAX_JOINTS: usize = 7;
/// Models with at most this many joints (chain joints, mimic followers included) go
/// through the whole pipeline in the `pipeline` target: a general six-joint chain takes
/// about three seconds (`symdyn ops` and `build` each expand it), the Puma half a second.
pub const PIPELINE_MAX_JOINTS: usize = 6;

/// What an input did, for the smoke test's tally.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// Accepted: a model with this many joints, or this many states or values.
    Accepted(usize),
    /// Rejected, and the error had a position.
    Positioned,
    /// Rejected without a position (allowed for errors that are not syntax errors), with
    /// the error's message.
    Unpositioned(String),
}

/// (a) A DH model in YAML: `load_str(text, "fuzz.yaml")`, then the loaded model's evaluation.
pub fn yaml(data: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(data);
    match load_str(&text, YAML_FILE) {
        Ok(robot) => Outcome::Accepted(exercise(&robot)),
        Err(e) => {
            names_the_file(&e, YAML_FILE);
            // yaml-rust2's loader copies aliases too: ask it only about inputs it can hold.
            let syntax = (yaml_expanded_nodes(&text) <= YAML_EXPANSION_LIMIT)
                .then(|| yaml_rust2::YamlLoader::load_from_str(&text).err())
                .flatten();
            if let Some(s) = syntax {
                assert!(
                    e.span.is_some(),
                    "a YAML syntax error without a position: {e} (yaml-rust2: {s})"
                );
            }
            if e.span.is_some() {
                Outcome::Positioned
            } else {
                Outcome::Unpositioned(e.to_string())
            }
        }
    }
}

/// (b) A URDF: `load_urdf_str(text, "fuzz.urdf", default chain)`, then the loaded model's
/// evaluation.
pub fn urdf(data: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(data);
    match load_urdf_str(&text, URDF_FILE, &ChainSelection::default()) {
        Ok(robot) => Outcome::Accepted(exercise(&robot)),
        Err(e) => {
            names_the_file(&e, URDF_FILE);
            // The front end reads XML with roxmltree, DTDs allowed.
            let options = roxmltree::ParsingOptions { allow_dtd: true, ..Default::default() };
            if let Err(x) = roxmltree::Document::parse_with_options(&text, options) {
                assert!(
                    e.span.is_some(),
                    "an XML syntax error without a position: {e} (roxmltree: {x})"
                );
            }
            if e.span.is_some() {
                Outcome::Positioned
            } else {
                Outcome::Unpositioned(e.to_string())
            }
        }
    }
}

/// (f) A model, DH YAML or URDF (URDF when the text starts with `<`, as `symdyn` decides
/// by content), through the whole pipeline: load, then for a model of at most
/// [`PIPELINE_MAX_JOINTS`] joints every family `symdyn eval`, `ops` and `build` compute
/// and the emitted crate. A rejection is checked as in [`yaml`] and [`urdf`] (named,
/// positioned when it is a syntax error of the file's format).
pub fn pipeline(data: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(data);
    if text.trim_start().starts_with('<') {
        return match load_urdf_str(&text, URDF_FILE, &ChainSelection::default()) {
            Ok(robot) => Outcome::Accepted(whole(&robot, URDF_FILE)),
            Err(_) => urdf(data),
        };
    }
    match load_str(&text, YAML_FILE) {
        Ok(robot) => Outcome::Accepted(whole(&robot, YAML_FILE)),
        Err(_) => yaml(data),
    }
}

/// Everything after loading, for a small enough model; returns the number of independent
/// joints.
fn whole(robot: &Robot, file: &str) -> usize {
    let n = exercise(robot);
    if robot.joints.len() > PIPELINE_MAX_JOINTS {
        return n;
    }
    let finite = |what: &str, values: &mut dyn Iterator<Item = &f64>| {
        let all: Vec<f64> = values.copied().collect();
        assert!(all.iter().all(|v| v.is_finite()), "{file}: {what} not finite: {all:?}");
    };
    let states = random_states(robot, 3, 0xF022);
    // `symdyn eval --engine numeric`: every quantity and the derivative family.
    let numeric = NumericEngine::new(robot);
    for (q, qd, qdd) in &states {
        let e = numeric.evaluate(q, qd, qdd).expect("a state of the robot's length");
        finite("the numeric torque", &mut e.torque.iter().chain(&e.gravity).chain(&e.coriolis));
        finite("the numeric inertia", &mut e.inertia.iter().chain(&e.jacobian0).chain(&e.fkine));
        let tau: Vec<f64> = e.torque.iter().copied().collect();
        let f = numeric.family(q, qd, qdd, Some(&tau)).expect("the robot's length");
        finite("the numeric ∂τ/∂q", &mut f.torque_dq.iter().chain(&f.torque_dqd));
    }
    // `symdyn eval --engine symbolic`: a node limit is an answer, not a failure.
    let Ok(engine) = SymbolicEngine::new(robot) else { return n };
    for (q, qd, qdd) in &states {
        let e = engine.evaluate(q, qd, qdd).expect("a state of the robot's length");
        finite("the symbolic torque", &mut e.torque.iter().chain(&e.gravity).chain(&e.coriolis));
        finite("the symbolic inertia", &mut e.inertia.iter().chain(&e.jacobian0));
        let f = engine.family(q, qd, qdd, None).expect("the robot's length");
        finite("the symbolic ∂τ/∂q", &mut f.torque_dq.iter().chain(&f.torque_dqd));
    }
    // `symdyn ops`.
    if let Err(e) = function_counts(robot) {
        assert!(e.contains("nodes"), "{file}: symdyn ops' counts refused the model: {e}");
    }
    // The pipeline `build` runs: the regressor, its grouping, the derivative family and the
    // forward-dynamics program.
    let options = CompileOptions { dags: Dags::Grouped, friction: true, ..Default::default() };
    let compiled = match Compiled::new(robot, &options) {
        Ok(c) => c,
        Err(CompileError::NodeLimit(_)) => return n,
        Err(e) => panic!("{file}: the pipeline refused a model within the bounds: {e}"),
    };
    let Some(regressor) = &compiled.regressor else { panic!("Dags::Grouped builds the regressor") };
    finite("the base parameters", &mut regressor.values().iter());
    for (q, qd, qdd) in &states {
        finite("the base regressor", &mut regressor.matrix(q, qd, qdd).iter());
    }
    assert_eq!(compiled.derivatives.torque_dq.len(), n);
    // `symdyn build`: the crate, with the culled torque when the limits allow it.
    let culling = Peaks::from_limits(robot)
        .ok()
        .map(|p| (p, thresholds(robot, None, &[]).expect("the model's own thresholds")));
    let opts = PackageOptions {
        source: file.into(),
        name: robot.name.clone(),
        command: format!("symdyn build {file}"),
        culling,
        friction: true,
        c: true,
        python: true,
    };
    match package(&compiled, &opts) {
        Ok(krate) => {
            let lib = krate.files.iter().find(|(path, _)| path == "src/lib.rs");
            let (_, lib) = lib.expect("a src/lib.rs");
            // A constant that overflowed would be written `f64::INFINITY` or `f64::NAN` (the
            // legitimate NaNs are `recip`'s answer to a pivot that is not positive and the
            // `frame_*` functions' answer past the last frame, their match's `_` arm, and the
            // C functions' answer to an unknown reference: the module `capi` is skipped).
            let mut in_capi = false;
            for line in lib.lines().filter(|l| !l.trim_start().starts_with("//")) {
                in_capi = (in_capi && line != "}") || line == "pub mod capi {";
                if in_capi {
                    continue;
                }
                let mut tokens = line.split(|c: char| !c.is_alphanumeric() && c != '_');
                let recip = line.contains("1.0 / d") || line.trim_start().starts_with("_ => [");
                assert!(
                    !tokens.any(|t| t == "INFINITY" || (t == "NAN" && !recip)),
                    "{file}: a non-finite constant in the emitted crate: {line}"
                );
            }
        }
        Err(e) => {
            assert!(e.contains("nodes"), "{file}: symdyn build refused the model: {e}");
        }
    }
    n
}

/// (c) The `--states FILE` JSON of `symdyn eval`: `parse_states(text, "fuzz.json")`, then
/// every state evaluated as `symdyn eval` does (missing rates and accelerations are zeros)
/// on a two-joint arm.
pub fn states(data: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(data);
    match parse_states(&text, STATES_FILE) {
        Ok(states) => {
            let robot = planar2();
            let engine = NumericEngine::new(robot);
            let n = robot.dof();
            for s in &states {
                let zeros = vec![0.0; n];
                let qd = s.qd.as_deref().unwrap_or(&zeros);
                let qdd = s.qdd.as_deref().unwrap_or(&zeros);
                let lengths_fit = s.q.len() == n && qd.len() == n && qdd.len() == n;
                match engine.evaluate(&s.q, qd, qdd) {
                    Ok(e) => {
                        assert!(lengths_fit);
                        assert_eq!(e.torque.len(), n);
                    }
                    Err(err) => assert!(!lengths_fit, "{err} for a state of the right length"),
                }
            }
            Outcome::Accepted(states.len())
        }
        Err(e) => {
            let message = e.to_string();
            let rest = message.strip_prefix(STATES_FILE).unwrap_or_else(|| {
                panic!("a states error that does not start with {STATES_FILE}: {message}")
            });
            let mut parts = rest.splitn(4, ':');
            let positioned = parts.next() == Some("")
                && parts.next().is_some_and(|l| l.parse::<usize>().is_ok())
                && parts.next().is_some_and(|c| c.parse::<usize>().is_ok());
            assert!(positioned, "a states error without `file:line:col:`: {message}");
            Outcome::Positioned
        }
    }
}

/// (d) The comma-separated numbers of `--q`/`--qd`/`--qdd`: `parse_csv("--q", text)`.
pub fn csv(data: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(data);
    match parse_csv(CSV_FLAG, &text) {
        Ok(values) => {
            assert_eq!(values.len(), text.split(',').count(), "one value per item of {text:?}");
            assert!(values.iter().all(|v| v.is_finite()), "{values:?} from {text:?}");
            Outcome::Accepted(values.len())
        }
        Err(e) => {
            let message = e.to_string();
            assert!(
                message.starts_with(&format!("{CSV_FLAG}: expected comma-separated")),
                "a list error that does not start with {CSV_FLAG}: {message}"
            );
            Outcome::Unpositioned(message)
        }
    }
}

/// The file name the identification-log target gives the parser.
pub const DATA_FILE: &str = "fuzz.csv";

/// (e) The measured log of `symdyn identify --data` (two joints):
/// `identify::parse_data(text, "fuzz.csv", 2)`, then the samples it yields (derived rates
/// included). Every rejection names the file first; accepted samples are finite.
pub fn data(bytes: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(bytes);
    let named = |message: &str| {
        assert!(
            message.starts_with(&format!("{DATA_FILE}:")) || message.starts_with("--cutoff:"),
            "a data error that does not name the file: {message}"
        );
    };
    match symdyn_compiler::identify::parse_data(&text, DATA_FILE, 2) {
        Ok(parsed) => match parsed.samples(10.0) {
            Ok(samples) => {
                for s in &samples.states {
                    let all = s.q.iter().chain(&s.qd).chain(&s.qdd);
                    assert!(
                        all.copied().all(f64::is_finite),
                        "non-finite derived state from {text:?}"
                    );
                }
                Outcome::Accepted(samples.states.len())
            }
            Err(e) => {
                named(&e.message);
                Outcome::Unpositioned(e.message)
            }
        },
        Err(e) => {
            named(&e.message);
            let mut parts = e.message.splitn(3, ':');
            let _ = parts.next();
            let line = parts.next().is_some_and(|l| l.parse::<usize>().is_ok());
            if line { Outcome::Positioned } else { Outcome::Unpositioned(e.message) }
        }
    }
}

/// Above this many nodes after alias expansion, a YAML input is the open finding
/// `yaml/alias_bomb_8_levels.yaml` (about a microsecond a node: 10^5 nodes are 0.1 s).
pub const YAML_EXPANSION_LIMIT: usize = 100_000;

/// Which known hang of `corpus/regressions/OPEN` an input is an instance of, if any: the
/// smoke test and `run.sh` skip such inputs while the entry is open (they could take all
/// the memory there is), and run them like any other once its line is deleted.
pub fn known_hang(target: &str, data: &[u8]) -> Option<&'static str> {
    match target {
        "yaml" | "pipeline"
            if yaml_expanded_nodes(&String::from_utf8_lossy(data)) > YAML_EXPANSION_LIMIT =>
        {
            Some("alias_bomb_8_levels.yaml")
        }
        _ => None,
    }
}

/// The number of nodes of a YAML text's tree once every alias is replaced by a copy of
/// its anchor (what the model reader builds), counted on `yaml-rust2`'s events without
/// building anything; saturates.
pub fn yaml_expanded_nodes(text: &str) -> usize {
    #[derive(Default)]
    struct Count {
        anchors: std::collections::HashMap<usize, usize>,
        open: Vec<(usize, usize)>, // (anchor, nodes so far) of each open collection
        total: usize,
    }
    impl Count {
        fn add(&mut self, anchor: usize, nodes: usize) {
            if anchor > 0 {
                self.anchors.insert(anchor, nodes);
            }
            match self.open.last_mut() {
                Some((_, n)) => *n = n.saturating_add(nodes),
                None => self.total = self.total.saturating_add(nodes),
            }
        }
    }
    impl yaml_rust2::parser::EventReceiver for Count {
        fn on_event(&mut self, ev: yaml_rust2::Event) {
            use yaml_rust2::Event;
            match ev {
                Event::Scalar(_, _, anchor, _) => self.add(anchor, 1),
                Event::Alias(id) => {
                    let nodes = self.anchors.get(&id).copied().unwrap_or(1);
                    self.add(0, nodes);
                }
                Event::SequenceStart(anchor, _) | Event::MappingStart(anchor, _) => {
                    self.open.push((anchor, 1));
                }
                Event::SequenceEnd | Event::MappingEnd => {
                    if let Some((anchor, nodes)) = self.open.pop() {
                        self.add(anchor, nodes);
                    }
                }
                _ => {}
            }
        }
    }
    let mut count = Count::default();
    let _ = yaml_rust2::parser::Parser::new_from_str(text).load(&mut count, true);
    count.open.iter().fold(count.total, |t, &(_, n)| t.saturating_add(n))
}

fn names_the_file(e: &ModelError, file: &str) {
    let message = e.to_string();
    assert!(message.starts_with(file), "an error that does not start with {file}: {message}");
    assert_eq!(e.file, Path::new(file), "{message}");
}

/// The loaded model's evaluation: the numeric engine at the zero state (every quantity),
/// and for small models the symbolic DAGs (a node-limit refusal is an answer, not a
/// failure). Returns the number of independent joints.
fn exercise(robot: &Robot) -> usize {
    let n = robot.dof();
    assert!(n >= 1, "a model without an independent joint loaded");
    assert!(robot.joints.len() >= n);
    let engine = NumericEngine::new(robot);
    let zeros = vec![0.0; n];
    let e = engine.evaluate(&zeros, &zeros, &zeros).expect("the zero state has the robot's length");
    assert_eq!((e.torque.len(), e.inertia.nrows(), e.jacobian0.ncols()), (n, n, n));
    if robot.joints.len() <= SYMBOLIC_MAX_JOINTS
        && let Ok(s) = SymbolicDynamics::new(robot)
    {
        assert_eq!(s.dof(), n);
    }
    n
}

fn planar2() -> &'static Robot {
    static ROBOT: std::sync::OnceLock<Robot> = std::sync::OnceLock::new();
    ROBOT.get_or_init(|| {
        load_str(include_str!("../../robots/planar2.yaml"), "planar2.yaml")
            .expect("robots/planar2.yaml loads")
    })
}
