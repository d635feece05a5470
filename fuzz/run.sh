#!/usr/bin/env bash
# The long fuzzing campaign: every target (or those named), RUNS inputs each (default 10^6),
# one libFuzzer worker at a time, then a table of executions, wall time, coverage and
# findings. See fuzz/README.md.
#
#   fuzz/run.sh                  # yaml urdf states csv data pipeline, 10^6 inputs each
#   RUNS=100000 fuzz/run.sh urdf # one target, fewer inputs
#
# Environment: RUNS (inputs per target), SANITIZER (cargo fuzz -s: none (default, the code
# is safe Rust) or address), MAX_RESTARTS (after a finding libFuzzer stops; the script
# restarts it with the runs left, at most this many times, default 20),
# SYMDYN_FUZZ_SKIP_OPEN (default 1: panics of the open findings listed in
# corpus/regressions/OPEN do not stop the run).
set -euo pipefail
cd "$(dirname "$0")"

RUNS=${RUNS:-1000000}
SANITIZER=${SANITIZER:-none}
MAX_RESTARTS=${MAX_RESTARTS:-20}
export SYMDYN_FUZZ_SKIP_OPEN=${SYMDYN_FUZZ_SKIP_OPEN:-1}
[ "$SYMDYN_FUZZ_SKIP_OPEN" = 0 ] && unset SYMDYN_FUZZ_SKIP_OPEN
# cargo-fuzz passes -Z flags to rustc; this lets the stable toolchain take them.
export RUSTC_BOOTSTRAP=${RUSTC_BOOTSTRAP:-1}
# Two cores, shared: one build job and one fuzzing process.
export CARGO_BUILD_JOBS=${CARGO_BUILD_JOBS:-1}
if [ $# -gt 0 ]; then TARGETS=("$@"); else TARGETS=(yaml urdf states csv data pipeline); fi

cargo fuzz build -s "$SANITIZER" --debug-assertions

mkdir -p logs
summary=()
for t in "${TARGETS[@]}"; do
    work=corpus/work/$t         # what libFuzzer adds (not committed)
    seeds=corpus/work/seeds-$t  # robots/*.<ext> and corpus/seeds/<t>, copied
    artifacts=artifacts/$t/
    mkdir -p "$work" "$seeds" "$artifacts"
    rm -f "$seeds"/*
    case $t in
        yaml) cp ../robots/*.yaml "$seeds"/ ;;
        urdf) cp ../robots/*.urdf "$seeds"/ ;;
        pipeline) cp ../robots/*.yaml ../robots/*.urdf "$seeds"/ ;;
    esac
    [ -d corpus/seeds/"$t" ] && cp corpus/seeds/"$t"/* "$seeds"/
    # The regressions too, but not the open hangs: libFuzzer would stop on them at once.
    for f in corpus/regressions/"$t"/*; do
        [ -f "$f" ] || continue
        grep -qP "^$t/$(basename "$f")\thang\t" corpus/regressions/OPEN 2>/dev/null || cp "$f" "$seeds"/
    done
    # The whole pipeline on a general six-joint chain takes about three seconds; its inputs
    # are models of either format, so it takes both dictionaries.
    timeout=1 dict=dict/$t.dict
    if [ "$t" = pipeline ]; then
        timeout=10 dict=corpus/work/pipeline.dict
        cat dict/yaml.dict dict/urdf.dict > "$dict"
    fi
    log=logs/$t.log
    : > "$log"
    done_runs=0 restarts=0 findings=0
    start=$(date +%s)
    while :; do
        left=$((RUNS - done_runs))
        [ "$left" -gt 0 ] || break
        offset=$(stat -c %s "$log")
        set +e
        cargo fuzz run -s "$SANITIZER" --debug-assertions "$t" "$work" "$seeds" -- \
            -runs="$left" -timeout="$timeout" -max_len=8192 -rss_limit_mb=2048 -dict="$dict" \
            -print_final_stats=1 -artifact_prefix="$artifacts" \
            >> "$log" 2>&1
        status=$?
        set -e
        # Inputs run by this pass (the final stats, or the last status line if it crashed).
        ran=$(tail -c +$((offset + 1)) "$log" | grep -oE 'stat::number_of_executed_units: [0-9]+|^#[0-9]+' \
            | tail -n 1 | grep -oE '[0-9]+$' || true)
        [ "${ran:-0}" -gt 0 ] || ran=1
        done_runs=$((done_runs + ran))
        [ "$status" -eq 0 ] && break
        findings=$((findings + 1))
        restarts=$((restarts + 1))
        echo "== $t: finding $findings (libFuzzer exit $status) after $done_runs inputs; see $log and $artifacts" >&2
        [ "$restarts" -le "$MAX_RESTARTS" ] || break
    done
    wall=$(( $(date +%s) - start ))
    cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
    corp=$(grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' "$log" | tail -1 | cut -d' ' -f2 || true)
    summary+=("$(printf '%-7s %10s %7ss %8s  %-22s %-12s %s' "$t" "$done_runs" "$wall" \
        "$((done_runs / (wall > 0 ? wall : 1)))" "${cov:-cov: ? ft: ?}" "${corp:-?}" "$findings")")
done

echo
printf '%-7s %10s %8s %8s  %-22s %-12s %s\n' target inputs wall inputs/s "coverage (edges, features)" corpus findings
printf '%s\n' "${summary[@]}"
