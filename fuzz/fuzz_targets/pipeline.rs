//! libFuzzer target `pipeline`: see `symdyn_fuzz::targets::pipeline` for what it checks.
#![no_main]

use libfuzzer_sys::{fuzz_mutator, fuzz_target};
use symdyn_fuzz::mutate::{Rng, Syntax, mutate};

fuzz_target!(|data: &[u8]| {
    symdyn_fuzz::fuzz("pipeline", symdyn_fuzz::targets::pipeline, data);
});

fuzz_mutator!(|data: &mut [u8], size: usize, max_size: usize, seed: u32| {
    let mut rng = Rng::new(u64::from(seed));
    // One mutation in five is libFuzzer's own (bytes, dictionary, comparisons).
    if rng.one_in(5) {
        return libfuzzer_sys::fuzzer_mutate(data, size, max_size);
    }
    let out = mutate(&data[..size], Syntax::of_model(&data[..size]), &mut rng, max_size);
    data[..out.len()].copy_from_slice(&out);
    out.len()
});
