#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Scene S2 of bench/README.md (a 1,000,000-triangle mesh, 1920×1080, 1 spp, Blinn-Phong per pixel)
# rendered by illum, Mesa's llvmpipe and POV-Ray 3.7 side by side, in interleaved rounds on
# this machine; prints the medians, the ratios and illum's peak memory. make_s2 writes the
# mesh first, also as binary PLY and glTF, whose whole `illum render` (read through assimp) is
# timed beside the OBJ's. Run through `scripts/setup.sh bench`, or directly:
# bench/run-s2.sh BUILD [ROUNDS]; ILLUM_S2_NO_POVRAY=1 leaves POV-Ray out.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
rounds=${2:-5}
illum=$build/illum
bench=$build/bench/illum_bench
llvmpipe=$build/bench/llvmpipe_s2
make_s2=$build/bench/make_s2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export LP_NUM_THREADS=2 ILLUM_S2_DIR=$out

for tool in "$illum" "$bench" "$llvmpipe" "$make_s2"; do
    [ -x "$tool" ] || { echo "run-s2: $tool is missing (scripts/setup.sh bench builds it)" >&2; exit 1; }
done
povray=1
[ -z "${ILLUM_S2_NO_POVRAY:-}" ] || povray=
[ -z "$povray" ] || command -v povray >/dev/null ||
    { echo "run-s2: povray is missing (apt-get install povray)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "run-s2: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }

echo "generating S2 in $out" >&2
"$make_s2" "$out"

now() { date +%s%N; }
ms_since() { echo $(( ($(now) - $1) / 1000 )) | awk '{printf "%.1f", $1 / 1000}'; }
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f\n", m}'; }
gbench() {  # NAME FIELD: the median of Google Benchmark's repetitions (ms, or a counter)
    "$bench" --benchmark_filter="$1" --benchmark_repetitions=3 --benchmark_min_time=0.2 \
        --benchmark_format=csv 2>/dev/null | grep '_median"' | cut -d, -f"$2"
}

declare -A samples
add() { samples[$1]+="$2"$'\n'; }
for round in $(seq "$rounds"); do
    echo "round $round/$rounds" >&2
    # Rendered frame after frame: the scene built for many frames (Embree's MEDIUM BVH), as the
    # viewer's; and built for one, as `illum render`'s still (LOW), whose build is faster.
    add illumR "$(gbench 'BM_RenderS2/threads:2/many:1/' 3)"
    add illumR1 "$(gbench 'BM_RenderS2/threads:2/many:0/' 3)"
    # Embree's own time for the frame's primary rays through the same BVH, nothing shaded.
    add embreeR "$(gbench 'BM_EmbreeTraceS2/quality:1/threads:2/' 3)"
    add llvmR "$("$llvmpipe" "$out/s2.obj" --frames 9 | sed 's/render_ms=//')"
    t=$(now)
    /usr/bin/time -f '%M' -o "$out/rss" "$illum" render "$out/s2.obj" --scene "$out/s2.yaml" -q \
        -o "$out/illum.png"
    add illumP "$(ms_since "$t")"
    add illumM "$(awk '{printf "%.1f", $1 / 1024}' "$out/rss")"
    for format in ply gltf; do  # the same mesh through assimp
        t=$(now)
        "$illum" render "$out/s2.$format" --scene "$out/s2.yaml" -q -o "$out/$format.png"
        add "${format}P" "$(ms_since "$t")"
    done
    t=$(now); "$llvmpipe" "$out/s2.obj" --frames 0 -o "$out/llvm.png" >/dev/null; add llvmP "$(ms_since "$t")"
    if [ -n "$povray" ] && [ "$round" -le 3 ]; then  # POV-Ray takes seconds a round: three are enough
        t=$(now)
        pov=$(cd "$out" && povray +Is2.pov +Opov.png +W1920 +H1080 +WT2 -A +Q3 -D +FN \
            File_Gamma=1.0 2>&1 | tr '\r' '\n')
        add povP "$(ms_since "$t")"
        add povR "$(sed -n 's/.*Trace Time.*(\([0-9.]*\) seconds).*/\1/p' <<<"$pov" | awk '{print $1 * 1000}')"
        add povParse "$(sed -n 's/.*Parse Time.*(\([0-9.]*\) seconds).*/\1/p' <<<"$pov" | awk '{print $1 * 1000}')"
    fi
done
load=$(gbench 'BM_LoadObjS2' 3)
build_ms=$(gbench 'BM_BuildS2/many:0/' 3)
build_many_ms=$(gbench 'BM_BuildS2/many:1/' 3)
# The counters by their column names.
counter() {
    "$bench" --benchmark_filter="BM_BuildS2/many:$2/" --benchmark_format=csv 2>/dev/null |
        awk -F, -v want="\"$1\"" 'NR == 1 {for (i = 1; i <= NF; ++i) if ($i == want) c = i}
                                   NR > 1 && c {v = $c} END {print v}'
}
scene_mib=$(counter scene_MiB 0)
scene_many_mib=$(counter scene_MiB 1)
mesh_mib=$(counter mesh_float_MiB 0)

m() { printf '%s' "${samples[$1]:-}" | { grep -v '^$' || true; } | median; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
iR=$(m illumR) iR1=$(m illumR1) lR=$(m llvmR) pR=$(m povR) iP=$(m illumP) lP=$(m llvmP) pP=$(m povP)
iM=$(m illumM) pParse=$(m povParse) plyP=$(m plyP) gltfP=$(m gltfP) eR=$(m embreeR)
# Without POV-Ray its cells and ratios say so.
povratio() { if [ -n "$povray" ]; then echo "$(ratio "$1" "$2")x"; else echo "(left out)"; fi; }
[ -n "$povray" ] || pR=- pP=- pParse=-
budget=$(awk -v a="$mesh_mib" -v b="$scene_mib" 'BEGIN {printf "%.1f", 2.5 * (a + b)}')
cat <<TABLE
S2 "mesh", 1,000,000 triangles, 1920x1080, 1 spp, 2 threads, median of $rounds interleaved rounds ($(nproc) CPUs)

| system | render (ms) | whole process, OBJ read to PNG written (ms) |
|---|---|---|
| illum (render: the scene built for many frames, as the viewer's) | $iR | $iP |
| illum, the scene built for one frame (\`illum render\`'s still) | $iR1 | |
| Embree alone: the primary rays through the same BVH (\`rtcIntersect16\`), nothing shaded | $eR | |
| Mesa llvmpipe (OSMesa, back-face culling, per-fragment Blinn-Phong) | $lR | $lP |
| POV-Ray 3.7 (mesh2, +Q3; parse $pParse ms) | $pR | $pP |
| illum, the mesh as binary PLY (assimp) | | $plyP |
| illum, the mesh as glTF 2.0 + .bin (assimp) | | $gltfP |

ratios (peer time / illum time, higher is better for illum):
  render:        llvmpipe $(ratio "$lR" "$iR")x  POV-Ray $(povratio "$pR" "$iR")
  render, built for one frame: llvmpipe $(ratio "$lR" "$iR1")x
  Embree's primary rays alone: llvmpipe $(ratio "$lR" "$eR")x (the most any render through
  Embree can reach); illum's render takes $(ratio "$iR" "$eR")x their time
  whole process: llvmpipe $(ratio "$lP" "$iP")x  POV-Ray $(povratio "$pP" "$iP")
  whole process of the other formats against the OBJ's: PLY $(ratio "$plyP" "$iP")x  glTF $(ratio "$gltfP" "$iP")x
  (their time / the OBJ's: above 1 is slower); llvmpipe against them: PLY $(ratio "$lP" "$plyP")x  glTF $(ratio "$lP" "$gltfP")x

illum in-process: OBJ read $load ms, scene build (Embree BVH) $build_ms ms for one frame
  (LOW, as \`illum render\` builds it), $build_many_ms ms for many (MEDIUM: $scene_many_mib MiB built)
illum peak memory (whole process, max RSS): $iM MiB; mesh floats $mesh_mib MiB + built scene
  (Embree's vertex copy and BVH) $scene_mib MiB; 2.5x their sum = $budget MiB
TABLE
