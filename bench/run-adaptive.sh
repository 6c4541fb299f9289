#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Adaptive anti-aliasing (bench/README.md, "Adaptive anti-aliasing"): adaptive_bench's table of
# RMSE (8-bit sRGB, against 16x16 samples) and render time at 1 spp, uniform 4 and 16 spp and
# adaptive, for S1, the refraction example and the OBJ example; then S1 adaptive against Mesa
# llvmpipe's 4x MSAA (llvmpipe_s1 --samples 4), in interleaved rounds.
#   bench/run-adaptive.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
rounds=${2:-5}
bench=$build/bench/adaptive_bench
llvmpipe=$build/bench/llvmpipe_s1
export LP_NUM_THREADS=2
for tool in "$bench" "$llvmpipe"; do
    [ -x "$tool" ] || { echo "run-adaptive: $tool is missing (scripts/setup.sh bench builds it)" >&2; exit 1; }
done
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f\n", m}'; }
now() { date +%s%N; }

"$bench" "$root" "$rounds"
# S1: adaptive (10 frames in one process, after one to warm up) against llvmpipe at 4x MSAA.
illum=() llvm=()
for round in $(seq "$rounds"); do
    echo "round $round/$rounds" >&2
    "$bench" "$root" --profile 1 S1 3
    t=$(now); "$bench" "$root" --profile 10 S1 3; t1=$(now)
    illum+=("$(awk -v a="$t" -v b="$t1" 'BEGIN {printf "%.1f", (b - a) / 1e7}')")
    llvm+=("$("$llvmpipe" --samples 4 --frames 3 | sed 's/render_ms=//')")
done
i=$(printf '%s\n' "${illum[@]}" | median)
l=$(printf '%s\n' "${llvm[@]}" | median)
echo
echo "S1 1920x1080, 2 threads, median of $rounds rounds ($(nproc) CPUs):"
echo "  illum adaptive: $i ms a frame (10 frames in one process, scene build included once)"
echo "  llvmpipe 4x MSAA: $l ms a frame"
awk -v a="$l" -v b="$i" 'BEGIN {printf "  ratio (llvmpipe / illum): %.2fx\n", a / b}'
