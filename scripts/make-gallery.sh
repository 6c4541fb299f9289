#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Renders every lecture scene (and the variants the lecture compares) into
# examples/lecture/gallery/, for the gallery in examples/lecture/README.md; the animated scenes
# as small animated WebPs (each under 1 MB).
#   scripts/make-gallery.sh [PATH_TO_ILLUM]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
illum=${1:-$root/build/release/illum}
scenes=$root/examples/lecture
out=$scenes/gallery
mkdir -p "$out"
render() {  # NAME SCENE [flags]
    local name=$1 scene=$2
    shift 2
    "$illum" render "$scenes/$scene.yaml" -q -o "$out/$name.png" "$@"
    echo "$out/$name.png"
}
animate() {  # NAME SCENE [flags]: an animated WebP, lossless
    local name=$1 scene=$2
    shift 2
    "$illum" render "$scenes/$scene.yaml" -q -o "$out/$name.webp" "$@"
    echo "$out/$name.webp"
}
render phong-grid phong-grid --width 960 --height 540 --samples 4
render ambient-only ambient-only --width 320 --height 240 --samples 4
render diffuse-only diffuse-only --width 320 --height 240 --samples 4
render ambient-diffuse ambient-diffuse --width 320 --height 240 --samples 4
for mode in none linear quadratic polynomial; do
    render "attenuation-$mode" attenuation --width 480 --height 240 --samples 4 \
        --set "lights.0.attenuation=$mode"
done
render attenuation-faces attenuation-faces --width 320 --height 240 --samples 4
render attenuation-faces-none attenuation-faces --width 320 --height 240 --samples 4 \
    --set lights.0.attenuation=none
render phong-vs-blinn-phong phong-vs-blinn --width 480 --height 192 --samples 4
render phong-vs-blinn-blinn phong-vs-blinn --width 480 --height 192 --samples 4 \
    --set model.specular=blinn
render rgb rgb --width 640 --height 360 --samples 4
render depth-cue depth-cue --width 640 --height 360 --samples 4
render refraction refraction --width 800 --height 450 --samples 4
"$illum" render "$root/examples/mirror.yaml" -q -o "$out/mirror.png" --samples 4 && echo "$out/mirror.png"
"$illum" render "$root/examples/meshes.yaml" -q -o "$out/meshes.png" && echo "$out/meshes.png"
"$illum" render "$root/examples/obj/illum-models.yaml" -q -o "$out/obj-illum-models.png" &&
    echo "$out/obj-illum-models.png"
# Lossless: libwebp's lossy animation (--quality) keeps blocks of earlier frames where a slow
# change stays under its threshold from frame to frame, and on these smooth gradients the error
# grows into visible blocks. The orbit, whose every frame differs, at every other frame (12 fps,
# the same 4 s loop) to stay under 1 MB.
animate highlight-orbit highlight-orbit --width 320 --height 240 --frames 0:95:2
animate shininess-sweep shininess-sweep --width 320 --height 240
# 16:9 as the scene is framed, so that the near markers stay in view.
animate exercise-motion exercise-motion --width 320 --height 180
