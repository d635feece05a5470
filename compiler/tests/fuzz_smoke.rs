//! The stable part of the fuzzing campaign (issue 11 §4), run by `cargo test`: every fuzz
//! target's body (`fuzz/src/targets.rs`, the same functions the libFuzzer binaries call)
//! over its seeds (`robots/`, `fuzz/corpus/seeds/<target>/`), the committed crash corpus
//! (`fuzz/corpus/regressions/<target>/`) and a fixed-seed run of structure-aware mutations
//! (`fuzz/src/mutate.rs`, libFuzzer's custom mutator). An input that panics or takes more
//! than a second (release; ten for the whole pipeline) fails the test and is written to
//! `tmp/fuzz-smoke/<target>/` in the target directory (cargo's `CARGO_TARGET_TMPDIR`,
//! wherever that directory is), for `cargo fuzz run <target> FILE` and for the regressions
//! directory; a runaway input
//! (4 GiB resident, or two minutes) aborts the test process after writing itself there as
//! `runaway`. The long campaign is `fuzz/run.sh`; see `fuzz/README.md`.
//!
//! `fuzz/corpus/regressions/OPEN` lists regressions whose fix belongs to code this test
//! does not own (a front end). An open panic must still fail with the message given there,
//! and a mutation failing with that message counts as that finding, not a new one. An open
//! hang is not replayed, and mutations that `targets::known_hang` recognises as instances
//! of it are skipped (and counted). Once fixed, delete the line: the input then guards the
//! fix like every other regression.

mod common;
#[path = "../../fuzz/src/mutate.rs"]
mod mutate;
#[path = "../../fuzz/src/targets.rs"]
mod targets;

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use mutate::{Rng, Syntax};
use targets::Outcome;

/// A debug build runs a tenth of the mutations.
const SCALE: usize = if cfg!(debug_assertions) { 10 } else { 1 };
/// Longer than this for one input is a hang (libFuzzer's `-timeout=1`).
const HANG: Duration =
    if cfg!(debug_assertions) { Duration::from_secs(20) } else { Duration::from_secs(1) };
/// The same for the whole pipeline (`run.sh` gives it `-timeout=10`): a general six-joint
/// chain takes about three seconds.
const PIPELINE_HANG: Duration =
    if cfg!(debug_assertions) { Duration::from_secs(200) } else { Duration::from_secs(10) };
/// libFuzzer's `-max_len`.
const MAX_LEN: usize = 8192;
/// The CLI's main thread has 8 MiB of stack; the targets get the same.
const STACK: usize = 8 << 20;

/// The files of a directory, sorted by name (none if it does not exist).
fn files(dir: &Path, ext: Option<&str>) -> Vec<(String, Vec<u8>)> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut out: Vec<(String, Vec<u8>)> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .filter(|p| ext.is_none_or(|x| p.extension().is_some_and(|e| e == x)))
        .filter(|p| p.file_name().is_some_and(|n| !n.to_string_lossy().starts_with('.')))
        .map(|p| {
            (
                p.file_name().unwrap_or_default().to_string_lossy().into_owned(),
                std::fs::read(&p).expect("readable"),
            )
        })
        .collect();
    out.sort();
    out
}

/// An entry of `fuzz/corpus/regressions/OPEN`.
#[derive(Debug, Clone)]
struct Open {
    file: String,
    hang: bool,
    message: String,
}

fn open_findings(target: &str) -> Vec<Open> {
    let text = std::fs::read_to_string(common::workspace().join("fuzz/corpus/regressions/OPEN"))
        .unwrap_or_default();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let mut f = l.split('\t');
            let (path, kind, message) = (f.next()?, f.next()?, f.next()?);
            let (t, file) = path.split_once('/')?;
            (t == target).then(|| Open {
                file: file.to_string(),
                hang: kind == "hang",
                message: message.to_string(),
            })
        })
        .collect()
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<String>()
        .cloned()
        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_default()
}

/// The input each target is running, and since when: the watchdog's view.
static CURRENT: Mutex<BTreeMap<&'static str, (Instant, Vec<u8>)>> = Mutex::new(BTreeMap::new());
/// The watchdog aborts the test process past this resident size or time for one input,
/// rather than let a runaway input take the machine's memory or CI's time.
const RUNAWAY_RSS: u64 = 4 << 30;
const RUNAWAY_TIME: Duration = Duration::from_secs(120);

fn resident_bytes() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    statm.split_whitespace().nth(1).and_then(|p| p.parse::<u64>().ok()).unwrap_or(0) * 4096
}

fn watchdog() {
    static STARTED: std::sync::Once = std::sync::Once::new();
    STARTED.call_once(|| {
        std::thread::spawn(|| {
            loop {
                std::thread::sleep(Duration::from_millis(100));
                let rss = resident_bytes();
                let current = CURRENT.lock().unwrap_or_else(|e| e.into_inner());
                let runaway = rss > RUNAWAY_RSS
                    || current.values().any(|(since, _)| since.elapsed() > RUNAWAY_TIME);
                if runaway {
                    for (target, (since, data)) in current.iter() {
                        let path = save(target, "runaway", data);
                        eprintln!(
                            "{target}: runaway input ({:.1?}, {} MiB resident): {}",
                            since.elapsed(),
                            rss >> 20,
                            path.display()
                        );
                    }
                    std::process::abort();
                }
            }
        });
    });
}

/// Runs one input of `target`; `Err` with the panic message or the hang.
fn run(target: &'static str, f: fn(&[u8]) -> Outcome, data: &[u8]) -> Result<Outcome, String> {
    let start = Instant::now();
    let lock = || CURRENT.lock().unwrap_or_else(|e| e.into_inner());
    lock().insert(target, (start, data.to_vec()));
    let result = catch_unwind(AssertUnwindSafe(|| f(data))).map_err(|p| panic_message(&*p));
    lock().remove(target);
    let took = start.elapsed();
    let hang = if target == "pipeline" { PIPELINE_HANG } else { HANG };
    if took > hang {
        return Err(format!("hang: {took:?} for one input (limit {hang:?})"));
    }
    result
}

fn save(target: &str, what: &str, data: &[u8]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fuzz-smoke").join(target);
    std::fs::create_dir_all(&dir).expect("the target directory is writable");
    let path = dir.join(what);
    std::fs::write(&path, data).expect("the target directory is writable");
    path
}

fn campaign(
    target: &'static str,
    f: fn(&[u8]) -> Outcome,
    syntax: fn(&[u8]) -> Syntax,
    robots: &'static [&'static str],
    mutations: usize,
) {
    let mutations = mutations / SCALE;
    watchdog();
    let worker = move || {
        let start = Instant::now();
        let open = open_findings(target);
        let mut seeds: Vec<(String, Vec<u8>)> = robots
            .iter()
            .flat_map(|ext| files(&common::workspace().join("robots"), Some(ext)))
            .collect();
        seeds.extend(files(&common::workspace().join("fuzz/corpus/seeds").join(target), None));
        assert!(!seeds.is_empty(), "{target}: no seeds");
        let regressions =
            files(&common::workspace().join("fuzz/corpus/regressions").join(target), None);
        let mut failures = Vec::new();
        let mut tally: BTreeMap<&str, usize> = BTreeMap::new();
        // Rejections without a position, by what they expected (the text after "expected").
        let mut unplaced: BTreeMap<String, usize> = BTreeMap::new();
        let mut count = |o: &Outcome| {
            let kind = match o {
                Outcome::Accepted(_) => "accepted",
                Outcome::Positioned => "rejected with a position",
                Outcome::Unpositioned(message) => {
                    let what = message.split_once("expected ").map_or(message.as_str(), |(_, w)| w);
                    let what: String =
                        what.split(", found").next().unwrap_or(what).chars().take(80).collect();
                    *unplaced.entry(what).or_default() += 1;
                    "rejected without a position"
                }
            };
            *tally.entry(kind).or_default() += 1;
        };

        for (name, data) in &seeds {
            match run(target, f, data) {
                Ok(o) => count(&o),
                Err(e) => failures.push(format!("seed {name}: {e}")),
            }
        }
        for (name, data) in &regressions {
            let known = open.iter().find(|o| &o.file == name);
            match (known, known.is_some_and(|o| o.hang)) {
                (Some(o), true) => {
                    if targets::known_hang(target, data) != Some(o.file.as_str()) {
                        failures.push(format!("open hang {name} is not what known_hang recognises"));
                    }
                    continue;
                }
                (Some(o), false) => match run(target, f, data) {
                    Err(e) if e.contains(&o.message) => {
                        eprintln!("{target}: open finding {name} still fails: {e}");
                    }
                    Err(e) => failures.push(format!("open finding {name} fails differently: {e}")),
                    Ok(_) => failures.push(format!(
                        "open finding {name} passes now: delete its line from fuzz/corpus/regressions/OPEN"
                    )),
                },
                (None, _) => match run(target, f, data) {
                    Ok(o) => count(&o),
                    Err(e) => failures.push(format!("regression {name}: {e}")),
                },
            }
        }
        for o in &open {
            if !regressions.iter().any(|(n, _)| n == &o.file) {
                failures
                    .push(format!("OPEN names {target}/{}, which is not in the corpus", o.file));
            }
        }

        // Structure-aware mutations, a fixed seed per target; inputs that load join the pool
        // (bounded), so edits accumulate as they do under libFuzzer.
        let mut rng = Rng::new(
            0x5EED_0000
                ^ target.bytes().fold(0u64, |h, b| h.wrapping_mul(31).wrapping_add(u64::from(b))),
        );
        let mut pool: Vec<Vec<u8>> =
            seeds.iter().chain(&regressions).map(|(_, d)| d.clone()).collect();
        let mut known = 0;
        for i in 0..mutations {
            let parent = &pool[rng.below(pool.len())];
            let child = mutate::mutate(parent, syntax(parent), &mut rng, MAX_LEN);
            if let Some(file) = targets::known_hang(target, &child)
                && open.iter().any(|o| o.hang && o.file == file)
            {
                known += 1;
                continue;
            }
            match run(target, f, &child) {
                Ok(o) => {
                    count(&o);
                    if matches!(o, Outcome::Accepted(_)) && pool.len() < 512 && rng.one_in(3) {
                        pool.push(child);
                    }
                }
                Err(e) if open.iter().any(|o| !o.hang && e.contains(&o.message)) => known += 1,
                Err(e) => {
                    let path = save(target, &format!("mutation-{i}"), &child);
                    failures.push(format!("mutation {i} ({}): {e}", path.display()));
                }
            }
        }
        eprintln!(
            "{target}: {} seeds, {} regressions, {mutations} mutations in {:.1?}: {tally:?}; open findings hit: {known}",
            seeds.len(),
            regressions.len(),
            start.elapsed()
        );
        if target != "csv" {
            for (what, n) in &unplaced {
                eprintln!("{target}:   {n} without a position: expected {what}");
            }
        }
        assert!(
            failures.is_empty(),
            "{target}: {} failures:\n{}",
            failures.len(),
            failures.join("\n")
        );
    };
    let handle = std::thread::Builder::new()
        .name(target.into())
        .stack_size(STACK)
        .spawn(worker)
        .expect("a thread");
    if let Err(p) = handle.join() {
        std::panic::resume_unwind(p);
    }
}

#[test]
fn yaml_models() {
    campaign("yaml", targets::yaml, |_| Syntax::Yaml, &["yaml"], 8_000);
}

#[test]
fn urdf_models() {
    campaign("urdf", targets::urdf, |_| Syntax::Urdf, &["urdf"], 6_000);
}

#[test]
fn states_files() {
    campaign("states", targets::states, |_| Syntax::Json, &[], 30_000);
}

#[test]
fn state_lists() {
    campaign("csv", targets::csv, |_| Syntax::Csv, &[], 100_000);
}

#[test]
fn identification_logs() {
    campaign("data", targets::data, |_| Syntax::Csv, &[], 20_000);
}

/// Load → every family → emit, on both formats (the regressions hold the ±1e308 lengths,
/// offsets, origins and gravities that once panicked in the regressor's grouping).
#[test]
fn whole_pipeline() {
    campaign("pipeline", targets::pipeline, Syntax::of_model, &["yaml", "urdf"], 800);
}
