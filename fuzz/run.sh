#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs each libFuzzer target for SECONDS on its seed corpus (fuzz/README.md): CI's short bounded
# run (scripts/setup.sh test) or a long local one. Seeds: the examples, the bad-input corpus and
# fuzz/seeds/<target>. A finding is copied to BUILD_DIR/fuzz-findings and fails the run.
#
#   fuzz/run.sh BUILD_DIR [SECONDS] [TARGET...]    (BUILD_DIR from `cmake --preset asan`)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS] [TARGET...]}" && pwd)
seconds=${2:-30}
shift $(($# < 2 ? $# : 2))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_obj fuzz_mtl fuzz_scene fuzz_set fuzz_probe fuzz_model)
# fuzz_model's formats, in the order of its first byte (fuzz/fuzz_model.cpp).
formats=(gltf glb ply stl dae fbx 3ds off)
# Leaks inside Debian's libassimp (not ours to fix) are suppressed: fuzz/lsan.supp.
export LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

seed() {  # seed TARGET: the files its corpus starts from
    case "$1" in
        fuzz_obj) ls "$root"/examples/obj/*.obj "$root"/tests/bad-inputs/*.obj ;;
        fuzz_mtl) ls "$root"/examples/obj/*.mtl "$root"/tests/bad-inputs/*.mtl ;;
        fuzz_scene) ls "$root"/examples/*.yaml "$root"/examples/lecture/*.yaml \
            "$root"/examples/obj/*.yaml "$root"/tests/bad-inputs/*.yaml | grep -v '/probe-' |
            grep -v exercise.yaml ;;
        fuzz_set) ;;
        fuzz_probe) ls "$root"/examples/lecture/exercise.yaml "$root"/tests/bad-inputs/probe-*.yaml ;;
        fuzz_model) ;;  # written by model_seeds
    esac
    if [ -d "$root/fuzz/seeds/${1#fuzz_}" ]; then ls "$root/fuzz/seeds/${1#fuzz_}"/*; fi
}

# model_seeds DIR: fuzz/seeds/models/* and the bad inputs of those formats into DIR, each
# behind the byte that picks its format; with ILLUM_FUZZ_FORMAT set, only that format's files,
# as they are.
model_seeds() {
    local f ext i
    for f in "$root"/fuzz/seeds/models/* "$root"/tests/bad-inputs/*; do
        ext=${f##*.}
        ext=${ext,,}
        for i in "${!formats[@]}"; do
            [ "${formats[$i]}" = "$ext" ] || continue
            if [ -n "${ILLUM_FUZZ_FORMAT:-}" ]; then
                [ "$ext" = "$ILLUM_FUZZ_FORMAT" ] && cp "$f" "$1/"
            else
                { printf "\\$(printf %03o "$i")"; cat "$f"; } >"$1/$(basename "$f")"
            fi
        done
    done
}

run() {  # run TARGET: SECONDS of fuzzing; prints one line, the log on a finding
    local t=$1 dir=$work/$1
    mkdir -p "$dir/seed" "$dir/corpus"
    seed "$t" | while read -r f; do cp "$f" "$dir/seed/"; done
    if [ "$t" = fuzz_model ]; then model_seeds "$dir/seed"; fi
    local rc=0
    # The examples' texture paths resolve from the working folder's copies.
    (cd "$dir" && "$build/fuzz/$t" -max_total_time="$seconds" -max_len=8192 -timeout=20 \
        -rss_limit_mb=2560 -print_final_stats=1 corpus seed >log 2>&1) || rc=$?
    local execs
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log")
    if [ $rc -ne 0 ]; then
        mkdir -p "$build/fuzz-findings"
        cp "$dir"/crash-* "$dir"/timeout-* "$dir"/leak-* "$dir"/oom-* "$build/fuzz-findings/" \
            2>/dev/null || true
        echo "fuzz: $t FAILED (exit $rc) after ${execs:-?} executions; inputs in $build/fuzz-findings" >&2
        tail -n 40 "$dir/log" >&2
        return 1
    fi
    echo "fuzz: $t ${seconds}s, ${execs:-?} executions, no finding"
}

jobs=${ILLUM_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}  # targets at once
pids=() failed=0
for t in "${targets[@]}"; do
    run "$t" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$jobs" ]; then
        wait "${pids[0]}" || failed=1
        pids=("${pids[@]:1}")
    fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
