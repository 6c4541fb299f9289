#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Scene S1-orbit of bench/README.md: the sphere grid at 1920×1080 with its light
# orbiting, 120 frames, rendered by one `illum render` process to PNG frames and to an
# animated WebP, against 120 × the single-frame render time measured in process (Google
# Benchmark's BM_RenderS1, 1 spp, 2 threads) in the same rounds; prints the medians and the
# ratios. bench/run-animation.sh BUILD_DIR [ROUNDS]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
rounds=${2:-3}
illum=$build/illum
bench=$build/bench/illum_bench
scene=$root/bench/s1-orbit.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for tool in "$illum" "$bench"; do
    [ -x "$tool" ] || { echo "run-animation: $tool is missing (build the release preset)" >&2; exit 1; }
done

now() { date +%s%N; }
ms_since() { echo $(( ($(now) - $1) / 1000 )) | awk '{printf "%.1f", $1 / 1000}'; }
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f\n", m}'; }
gbench_ms() {
    "$bench" --benchmark_filter="$1" --benchmark_repetitions=5 --benchmark_min_time=0.2 \
        --benchmark_format=csv 2>/dev/null | grep '_median"' | cut -d, -f3
}

declare -A samples
add() { samples[$1]+="$2"$'\n'; }
for round in $(seq "$rounds"); do
    echo "round $round/$rounds" >&2
    add single "$(gbench_ms 'BM_RenderS1/spp:1/threads:2/')"
    rm -f "$out"/f-*.png
    t=$(now); "$illum" render "$scene" -q --threads 2 -o "$out/f-###.png"; add png "$(ms_since "$t")"
    t=$(now); "$illum" render "$scene" -q --threads 2 -o "$out/a.webp"; add webp "$(ms_since "$t")"
    t=$(now); "$illum" render "$scene" -q --threads 2 -o "$out/f-###.pfm"; add pfm "$(ms_since "$t")"
done
frames=$(ls "$out"/f-*.png | wc -l)
single=$(median <<<"${samples[single]}")
budget=$(awk -v s="$single" -v n="$frames" 'BEGIN {printf "%.1f", s * n}')
echo "S1-orbit, $frames frames of 1920x1080, 1 spp, 2 threads; medians of $rounds rounds on $(nproc) cores"
printf '%-34s %10s ms\n' "single frame, in process" "$single" "$frames x single frame" "$budget"
for kind in png pfm webp; do
    m=$(median <<<"${samples[$kind]}")
    printf '%-34s %10s ms  %5.2fx the frames alone\n' "whole process, $kind" "$m" \
        "$(awk -v a="$m" -v b="$budget" 'BEGIN {print a / b}')"
done
printf 'PNG frames: %s MB, WebP: %s MB\n' "$(du -cm "$out"/f-*.png | tail -1 | cut -f1)" \
    "$(du -m "$out/a.webp" | cut -f1)"
