//! The fuzz targets of symdyn's inputs and their structure-aware mutator. Both modules are
//! also compiled, by path, into the stable smoke test `compiler/tests/fuzz_smoke.rs`.

pub mod mutate;
pub mod targets;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::OnceLock;

/// The panic messages of the open findings of `target` (`corpus/regressions/OPEN`), when
/// the environment sets `SYMDYN_FUZZ_SKIP_OPEN` (as `run.sh` does); empty otherwise.
fn open_messages(target: &str) -> Vec<String> {
    if std::env::var_os("SYMDYN_FUZZ_SKIP_OPEN").is_none() {
        return Vec::new();
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/regressions/OPEN");
    let text = std::fs::read_to_string(path).unwrap_or_default();
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let mut f = l.split('\t');
            let (file, kind, message) = (f.next()?, f.next()?, f.next()?);
            (file.starts_with(&format!("{target}/")) && kind != "hang").then(|| message.to_string())
        })
        .collect()
}

/// The open hangs of `target` (their file names), under `SYMDYN_FUZZ_SKIP_OPEN`.
fn open_hangs(target: &str) -> Vec<String> {
    if std::env::var_os("SYMDYN_FUZZ_SKIP_OPEN").is_none() {
        return Vec::new();
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/corpus/regressions/OPEN");
    let text = std::fs::read_to_string(path).unwrap_or_default();
    text.lines()
        .filter_map(|l| {
            let mut f = l.split('\t');
            let (file, kind) = (f.next()?, f.next()?);
            let name = file.strip_prefix(target)?.strip_prefix('/')?;
            (kind == "hang").then(|| name.to_string())
        })
        .collect()
}

/// Runs a target's body on one input, as the libFuzzer binaries do. A panic aborts (a
/// crash for libFuzzer), except, under `SYMDYN_FUZZ_SKIP_OPEN`, a panic with the message
/// of an open finding: the campaign then goes on past findings already reported.
///
/// Under `SYMDYN_FUZZ_SKIP_OPEN`, an input that [`targets::known_hang`] says is an instance
/// of an open hang is skipped too.
pub fn fuzz(target: &'static str, f: fn(&[u8]) -> targets::Outcome, data: &[u8]) {
    static HANGS: OnceLock<Vec<String>> = OnceLock::new();
    let hangs = HANGS.get_or_init(|| open_hangs(target));
    if !hangs.is_empty()
        && targets::known_hang(target, data).is_some_and(|h| hangs.iter().any(|o| o == h))
    {
        return;
    }
    static OPEN: OnceLock<Vec<String>> = OnceLock::new();
    let open = OPEN.get_or_init(|| {
        let open = open_messages(target);
        if !open.is_empty() {
            // libfuzzer-sys's hook prints and aborts; keep it for every other panic.
            let abort = std::panic::take_hook();
            let known = open.clone();
            std::panic::set_hook(Box::new(move |info| {
                let payload = info.payload();
                let message = payload
                    .downcast_ref::<String>()
                    .map(String::as_str)
                    .or_else(|| payload.downcast_ref::<&str>().copied())
                    .unwrap_or_default();
                if !known.iter().any(|k| message.contains(k.as_str())) {
                    abort(info);
                }
            }));
        }
        open
    });
    if open.is_empty() {
        f(data);
    } else {
        // A panic that unwinds to here is a known one: the hook aborted on any other.
        let _ = catch_unwind(AssertUnwindSafe(|| f(data)));
    }
}
