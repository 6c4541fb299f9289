#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Writes what the command line prints and renders for the examples, the bad-input corpus and
# a few flag-only runs into OUT_DIR, so that two builds can be compared byte for byte after a
# change that must not change behaviour (a restructuring, a speed-up):
#   scripts/cli-snapshot.sh OLD/illum /tmp/before
#   scripts/cli-snapshot.sh build/release/illum /tmp/after
#   diff -r /tmp/before /tmp/after   # only the "Usage:" lines of the help texts differ
# Renders are small (PFM at 320x180, PNG with every AOV at 160x90, 4 spp) to keep it quick.
set -uo pipefail
bin=$(realpath "$1")
out=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
cd "$root"
aovs=ambient,diffuse,specular,reflected,transmitted,normal,depth,s0,n_dot_l
for s in examples/lecture/*.yaml examples/*.yaml examples/obj/illum-models.yaml; do
    n=$(tr / _ <<<"$s")
    # Animated scenes at one instant (their frames: docs/animation.md).
    at=()
    grep -q '^animation:' "$s" && at=(--time 1)
    case $s in
        */exercise.yaml)
            "$bin" eval "$s" >"$out/$n.eval.txt" 2>&1
            "$bin" eval "$s" --json >"$out/$n.eval.json" 2>&1
            continue
            ;;
    esac
    "$bin" render "$s" "${at[@]}" -q -o "$out/$n.pfm" --width 320 --height 180 >/dev/null 2>&1 ||
        echo "render failed: $s" >>"$out/failures"
    "$bin" render "$s" "${at[@]}" -q -o "$out/$n.png" --width 160 --height 90 --samples 4 \
        --aov "$aovs" >/dev/null 2>&1 || echo "render with AOVs failed: $s" >>"$out/failures"
    "$bin" explain "$s" "${at[@]}" --pixel 100,50 --width 320 --height 180 \
        >"$out/$n.explain.txt" 2>&1
    "$bin" explain "$s" "${at[@]}" --pixel 160,90 --width 320 --height 180 --json \
        >"$out/$n.explain.json" 2>&1
done
"$bin" render examples/obj/illum-models.obj -q -o "$out/obj.pfm" --width 200 --height 150 \
    >/dev/null 2>&1
"$bin" explain examples/obj/illum-models.obj --pixel 100,75 --width 200 --height 150 \
    >"$out/obj.explain.txt" 2>&1
"$bin" eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --ka 0.1 --kd 0.45 \
    --ks 0.5 --n 27 --ia 1 --ip 1 >"$out/eval-phong.txt" 2>&1
"$bin" eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --ka 0.1 --kd 0.45 \
    --ks 0.5 --n 27 --specular blinn --attenuation polynomial --kq 0.1 --json \
    >"$out/eval-blinn.json" 2>&1
"$bin" render -q -o "$out/default.pfm" --width 480 --height 270 >/dev/null 2>&1
"$bin" --help >"$out/help.txt" 2>&1
for c in render eval explain serve; do "$bin" "$c" --help >"$out/help-$c.txt" 2>&1; done
cd tests/bad-inputs || exit 1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for f in *; do
    [ "$f" = EXPECTED ] && continue
    case $f in
        probe-json-*) args=(eval "$f" --json) ;;
        probe-*) args=(eval "$f") ;;
        *) args=(render "$f" -q -o "$scratch/out.png") ;;
    esac
    timeout -k 5 20 "$bin" "${args[@]}" >"$out/bad-$f.txt" 2>&1
    echo "exit $?" >>"$out/bad-$f.txt"
done
