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
grid() {  # NAME SCENE [illum grid flags]: a labelled figure (docs/cli.md, "illum grid")
    local name=$1 scene=$2
    shift 2
    "$illum" grid "$scenes/$scene.yaml" -q -o "$out/$name.png" "$@"
    echo "$out/$name.png"
}
animate() {  # NAME SCENE [flags]: an animated WebP, lossless
    local name=$1 scene=$2
    shift 2
    "$illum" render "$scenes/$scene.yaml" -q -o "$out/$name.webp" "$@"
    echo "$out/$name.webp"
}
render phong-grid phong-grid --width 960 --height 540 --samples 4
"$scenes/phong-grid/make.sh" "$illum" "$out/phong-grid-labelled.png" && echo "$out/phong-grid-labelled.png"
# The lecture's remaining slides as figures (docs/tour.md has the same with their text).
grid diffuse-specular phong-grid/sphere --cols materials.sphere.ks=0,0.5 --width 200 --height 200 \
    --caption "Left: diffuse reflection alone (Ks = 0). Right: specular + diffuse (Ks = 0.5, n = 27)."
grid attenuations attenuation --width 360 --height 180 \
    --cols lights.0.attenuation=none,linear,quadratic,polynomial \
    --cols lights.0.intensity=1,5.16,26.7,1.03 \
    --caption "Ip = 1/f_att(5.16): the nearest sphere's lit point gets f_att·Ip = 1 in each panel."
"$illum" eval --point 0,0,0 --normal 0,1,0 --viewer 0,1,1 --light 0,1,0 --attenuation polynomial --kc 0.25 --kl 0.1 --kq 0.01 \
    --attenuation-plot "$out/attenuation-plot.svg" --distances 1:20 >/dev/null &&
    echo "$out/attenuation-plot.svg"
grid near-far-light near-far-light --width 360 --height 180 \
    --rows 'lights.0.position=[-2, 2, 2],[-40, 2, 2]' --rows lights.0.intensity=6.07,1529
grid atmosphere-vs-light atmosphere --width 360 --height 203 \
    --cols lights.0.attenuation=polynomial,none --cols depth_cue.sb=1,0 --cols 'depth_cue.color=[0, 0, 0],[0.6, 0.6, 0.7]'
grid specular-weight specular-weight --width 320 --height 200 \
    --cols materials.floor.specular_weight=constant,schlick
grid flat-faces flat-faces --width 320 --height 240 --caption "" \
    --cols 'lights.0={type: point, position: [-2, 4, 3]},{type: directional, direction: [0.4, -0.8, -0.6]}' \
    --cols model.viewer=local,infinite \
    --cols model.shading=phong,flat
grid phong-blinn-4n phong-grid/sphere --width 200 --height 200 \
    --cols model.specular=phong,blinn,blinn --cols materials.sphere.n=27,27,108
# The exercise drawn, for the gallery and docs/exercise.md.
for fig in "$out/exercise-figure.png" "$root/docs/images/exercise-figure.png"; do
    "$illum" eval "$scenes/exercise.yaml" --figure "$fig" >/dev/null && echo "$fig"
done
"$illum" eval "$scenes/exercise.yaml" --figure "$root/docs/images/exercise-figure-half.svg" \
    --figure-t 0.5 >/dev/null && echo "$root/docs/images/exercise-figure-half.svg"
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
