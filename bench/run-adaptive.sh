#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Adaptive anti-aliasing (reported in bench/README.md): adaptive_bench's table of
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
# S1: adaptive against llvmpipe at 4x MSAA, in interleaved rounds, two ways: frame against frame
# (each program's median over 3 frames after a warm-up, in one process: llvmpipe's OSMesa
# context and shaders, illum's scene build and start left out alike) and, for illum, a process
# rendering 10 frames (its start and scene build in it, spread over the frames).
illum=() frame=() llvm=()
for round in $(seq "$rounds"); do
    echo "round $round/$rounds" >&2
    "$bench" "$root" --profile 1 S1 3
    t=$(now); "$bench" "$root" --profile 10 S1 3; t1=$(now)
    illum+=("$(awk -v a="$t" -v b="$t1" 'BEGIN {printf "%.1f", (b - a) / 1e7}')")
    frame+=("$("$bench" "$root" --frames 3 S1 3 | sed 's/render_ms=//')")
    llvm+=("$("$llvmpipe" --samples 4 --frames 3 | sed 's/render_ms=//')")
done
i=$(printf '%s\n' "${illum[@]}" | median)
f=$(printf '%s\n' "${frame[@]}" | median)
l=$(printf '%s\n' "${llvm[@]}" | median)
echo
echo "S1 1920x1080, 2 threads, median of $rounds rounds ($(nproc) CPUs):"
echo "  llvmpipe 4x MSAA: $l ms a frame (its median frame in one process)"
echo "  illum adaptive:   $f ms a frame (its median frame in one process)"
awk -v a="$l" -v b="$f" 'BEGIN {printf "  ratio, frame against frame (llvmpipe / illum): %.2fx\n", a / b}'
echo "  illum adaptive:   $i ms a frame (a process rendering 10 frames, scene build and start included)"
awk -v a="$l" -v b="$i" 'BEGIN {printf "  ratio, llvmpipe frame / illum process frame: %.2fx\n", a / b}'
