#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# illum-mpi under mpirun (docs/distributed.md): the files it writes equal illum render's byte
# for byte (S1 with AOVs, through the node's shared window and through messages, an animated
# scene as whole frames and as tiles, a video, an OBJ scene, a labelled grid as PNG and SVG;
# 2 ranks and 3 oversubscribed), and
# its faults: a rank that dies, a scene missing on one rank, a usage error; nothing written
# under the output name, no hang (every run bounded).
#   tests/mpi_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
illum=$build/illum
mpi=$build/illum-mpi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# As root (CI), Open MPI wants these; one machine needs no ssh.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm=isolated \
    OMPI_MCA_btl_vader_single_copy_mechanism=none
fail=0
run() { timeout 60 mpirun --oversubscribe "$@"; }
same() {  # same FILE_A FILE_B
    if ! cmp -s "$1" "$2"; then echo "FAIL: $2 differs from $1"; fail=1; fi
}

# S1 (the embedded grid) with AOVs, PFM and PNG, 2 ranks.
"$illum" render -q --width 320 --height 180 --aov normal,depth --aov-format pfm -o "$out/s1.pfm"
run -np 2 "$mpi" render -q --threads 1 --width 320 --height 180 --aov normal,depth \
    --aov-format pfm -o "$out/m1.pfm" || { echo "FAIL: mpirun -np 2 on S1"; fail=1; }
for x in "" .normal .depth; do same "$out/s1$x.pfm" "$out/m1$x.pfm"; done
# The same through the node's shared window instead of messages (ILLUM_MPI_SHARED=1).
ILLUM_MPI_SHARED=1 run -np 2 "$mpi" render -q --threads 1 --width 320 --height 180 \
    --aov normal,depth --aov-format pfm -o "$out/n1.pfm" || { echo "FAIL: -np 2 by the window"; fail=1; }
for x in "" .normal .depth; do same "$out/s1$x.pfm" "$out/n1$x.pfm"; done
"$illum" render -q --width 480 --height 270 --samples 4 -o "$out/s1.png"
run -np 3 "$mpi" render -q --threads 1 --width 480 --height 270 --samples 4 -o "$out/m1.png" ||
    { echo "FAIL: mpirun -np 3 on S1"; fail=1; }
same "$out/s1.png" "$out/m1.png"

# An animated scene: frames, 3 ranks.
scene=$src/examples/lecture/highlight-orbit.yaml
"$illum" render "$scene" -q --width 160 --height 120 --frames 0:95:19 -o "$out/a-##.pfm"
run -np 3 "$mpi" render "$scene" --threads 1 --width 160 --height 120 --frames 0:95:19 \
    -o "$out/b-##.pfm" 2>"$out/b.log" || { echo "FAIL: mpirun on frames"; fail=1; }
for f in "$out"/a-*.pfm; do same "$f" "$out/b-${f##*/a-}"; done
[ "$(ls "$out"/b-*.pfm | wc -l)" = 6 ] || { echo "FAIL: not 6 frames"; fail=1; }
grep -q "frames per rank" "$out/b.log" || { echo "FAIL: 6 frames on 3 ranks not as frames"; fail=1; }
# Tiles of each frame instead (--units tiles), and a video whole frames a rank, 2 ranks.
run -np 2 "$mpi" render "$scene" -q --threads 1 --width 160 --height 120 --frames 0:95:19 \
    --units tiles -o "$out/c-##.pfm" || { echo "FAIL: mpirun on frames as tiles"; fail=1; }
for f in "$out"/a-*.pfm; do same "$f" "$out/c-${f##*/a-}"; done
"$illum" render "$scene" -q --width 96 --height 72 --frames 0:95:8 -o "$out/a.webp"
run -np 2 "$mpi" render "$scene" -q --threads 1 --width 96 --height 72 --frames 0:95:8 \
    --units frames -o "$out/b.webp" || { echo "FAIL: mpirun on a video"; fail=1; }
same "$out/a.webp" "$out/b.webp"

# An OBJ scene, 2 ranks.
obj=$src/examples/obj/illum-models.obj
"$illum" render "$obj" -q --width 200 --height 150 -o "$out/o1.pfm"
run -np 2 "$mpi" render "$obj" -q --threads 1 --width 200 --height 150 -o "$out/o2.pfm" ||
    { echo "FAIL: mpirun on the OBJ"; fail=1; }
same "$out/o1.pfm" "$out/o2.pfm"

# A labelled grid (illum grid), cells shared over 2 and 3 ranks: PNG and SVG the same bytes.
grid=(grid "$src/examples/lecture/phong-grid/sphere.yaml" --rows "materials.sphere.ks=0.1,0.5"
      --cols "materials.sphere.n=3,27,200" --width 96 --height 72 --title "n and Ks")
"$illum" "${grid[@]}" -q -o "$out/g1.png" && "$illum" "${grid[@]}" -q -o "$out/g1.svg" ||
    { echo "FAIL: illum grid"; fail=1; }
run -np 2 "$mpi" "${grid[@]}" -q --threads 1 -o "$out/g2.png" || { echo "FAIL: mpi grid"; fail=1; }
run -np 3 "$mpi" "${grid[@]}" -q --threads 1 -o "$out/g2.svg" || { echo "FAIL: mpi grid svg"; fail=1; }
same "$out/g1.png" "$out/g2.png"
same "$out/g1.svg" "$out/g2.svg"
# A grid's error is said once, with exit 2.
run -np 2 "$mpi" grid "$src/examples/lecture/phong-grid/sphere.yaml" --rows "materials.sphere.nope=1,2" \
    -q -o "$out/g3.png" >"$out/grid-usage.log" 2>&1
code=$?
[ "$code" = 2 ] || { echo "FAIL: a grid's usage error gave exit $code"; fail=1; }
[ "$(grep -c 'error' "$out/grid-usage.log")" = 1 ] ||
    { echo "FAIL: the grid's error is not said once:"; cat "$out/grid-usage.log"; fail=1; }
[ -e "$out/g3.png" ] && { echo "FAIL: grid output written"; fail=1; }

# A rank that dies in the middle of the render: the job fails, nothing is written.
ILLUM_MPI_TEST_EXIT_RANK=1 run -np 2 "$mpi" render -q --threads 1 --width 960 --height 540 \
    --samples 16 -o "$out/killed.png" >"$out/killed.log" 2>&1
code=$?
if [ "$code" = 0 ] || [ "$code" = 124 ]; then
    echo "FAIL: a killed rank gave exit $code"; cat "$out/killed.log"; fail=1
fi
if ls "$out" | grep -q killed.png; then echo "FAIL: output left by the killed run"; fail=1; fi
# The same with whole frames a rank: the video is not written.
ILLUM_MPI_TEST_EXIT_RANK=1 run -np 2 "$mpi" render "$scene" -q --threads 1 --width 96 \
    --height 72 --units frames -o "$out/killed.webp" >"$out/killed2.log" 2>&1
code=$?
if [ "$code" = 0 ] || [ "$code" = 124 ]; then
    echo "FAIL: a killed rank (frames) gave exit $code"; cat "$out/killed2.log"; fail=1
fi
if ls "$out" | grep -q killed.webp; then echo "FAIL: video left by the killed run"; fail=1; fi

# A scene missing on rank 1 only: every rank exits 1, the message names rank 1.
cat >"$out/one-missing.sh" <<EOS
#!/bin/sh
if [ "\$OMPI_COMM_WORLD_RANK" = 1 ]; then s=$out/nowhere.yaml; else s=$src/examples/lecture/rgb.yaml; fi
exec "$mpi" render "\$s" -q --threads 1 -o "$out/missing.png"
EOS
chmod +x "$out/one-missing.sh"
run -np 2 "$out/one-missing.sh" >"$out/missing.log" 2>&1
code=$?
[ "$code" = 1 ] || { echo "FAIL: a scene missing on one rank gave exit $code"; fail=1; }
grep -q "illum-mpi: rank 1: .*nowhere.yaml: error: cannot open the scene file" "$out/missing.log" ||
    { echo "FAIL: the message does not name rank 1:"; cat "$out/missing.log"; fail=1; }
[ -e "$out/missing.png" ] && { echo "FAIL: output written"; fail=1; }

# A usage error: exit 2, said once.
run -np 2 "$mpi" render "$src/examples/lecture/shininess-sweep.yaml" -q -o "$out/x.png" \
    >"$out/usage.log" 2>&1
code=$?
[ "$code" = 2 ] || { echo "FAIL: a usage error gave exit $code"; fail=1; }
[ "$(grep -c 'is one image, and the scene is animated' "$out/usage.log")" = 1 ] ||
    { echo "FAIL: the usage error is not said once:"; cat "$out/usage.log"; fail=1; }

[ "$fail" = 0 ] && echo "mpi: every output equal to one process's; the faults as documented"
exit "$fail"
