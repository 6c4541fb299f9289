#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Scene S1 of bench/README.md (the lecture's sphere grid, 1920×1080) rendered by illum, Mesa's
# llvmpipe and POV-Ray 3.7 side by side, in interleaved rounds on this machine; prints the
# medians and the ratios. Run through `scripts/setup.sh bench`, which installs the peers and
# builds; or directly: bench/run-s1.sh BUILD_DIR [ROUNDS].
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
rounds=${2:-7}
illum=$build/illum
bench=$build/bench/illum_bench
llvmpipe=$build/bench/llvmpipe_s1
pov=$root/bench/s1.pov
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export LP_NUM_THREADS=2

for tool in "$illum" "$bench" "$llvmpipe"; do
    [ -x "$tool" ] || { echo "run-s1: $tool is missing (scripts/setup.sh bench builds it)" >&2; exit 1; }
done
command -v povray >/dev/null || { echo "run-s1: povray is missing (apt-get install povray)" >&2; exit 1; }

now() { date +%s%N; }
ms_since() { echo $(( ($(now) - $1) / 1000 )) | awk '{printf "%.1f", $1 / 1000}'; }
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f\n", m}'; }
gbench_ms() {  # in-process median of Google Benchmark's repetitions, in ms
    "$bench" --benchmark_filter="$1" --benchmark_repetitions=5 --benchmark_min_time=0.2 \
        --benchmark_format=csv 2>/dev/null | grep '_median"' | cut -d, -f3
}
pov_ms() {  # POV-Ray's own trace time, in ms
    povray "+I$pov" "+O$out/pov.png" +W1920 +H1080 +WT2 -A "$@" -D +FN File_Gamma=1.0 2>&1 |
        tr '\r' '\n' | sed -n 's/.*Trace Time.*(\([0-9.]*\) seconds).*/\1/p' | awk '{print $1 * 1000}'
}

declare -A samples
add() { samples[$1]+="$2"$'\n'; }
for round in $(seq "$rounds"); do
    echo "round $round/$rounds" >&2
    add illum1 "$(gbench_ms 'BM_RenderS1/spp:1/threads:2/')"
    add llvm1 "$("$llvmpipe" --frames 5 | sed 's/render_ms=//')"
    add pov1 "$(pov_ms +Q3)"
    add illum4 "$(gbench_ms 'BM_RenderS1/spp:4/threads:2/')"
    add llvm4 "$("$llvmpipe" --samples 4 --frames 3 | sed 's/render_ms=//')"
    add pov4 "$(pov_ms +Q3 +A0.0 +AM1 +R2 -J)"
    t=$(now); "$illum" render -q -o "$out/illum.png"; add illumP "$(ms_since "$t")"
    t=$(now); "$llvmpipe" --frames 0 -o "$out/llvm.png" >/dev/null; add llvmP "$(ms_since "$t")"
    t=$(now); povray "+I$pov" "+O$out/pov.png" +W1920 +H1080 +WT2 -A +Q3 -D +FN File_Gamma=1.0 \
        >/dev/null 2>&1; add povP "$(ms_since "$t")"
done

m() { printf '%s' "${samples[$1]}" | grep -v '^$' | median; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
i1=$(m illum1) l1=$(m llvm1) p1=$(m pov1) i4=$(m illum4) l4=$(m llvm4) p4=$(m pov4)
iP=$(m illumP) lP=$(m llvmP) pP=$(m povP)
cat <<TABLE
S1 "phong-grid", 1920x1080, 2 threads, median of $rounds interleaved rounds ($(nproc) CPUs)

| system | render, 1 spp (ms) | render, 4 spp (ms) | whole process, PNG written (ms) |
|---|---|---|---|
| illum | $i1 | $i4 | $iP |
| Mesa llvmpipe (OSMesa, 64x32 UV spheres; 4 spp: 4x MSAA shading every sample) | $l1 | $l4 | $lP |
| POV-Ray 3.7 (+Q3; 4 spp: +A0.0 +AM1 +R2 -J) | $p1 | $p4 | $pP |

ratios (peer time / illum time, higher is better for illum):
  render 1 spp:  llvmpipe $(ratio "$l1" "$i1")x  POV-Ray $(ratio "$p1" "$i1")x
  render 4 spp:  llvmpipe $(ratio "$l4" "$i4")x  POV-Ray $(ratio "$p4" "$i4")x
  whole process: llvmpipe $(ratio "$lP" "$iP")x  POV-Ray $(ratio "$pP" "$iP")x
TABLE
