#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Under any address-space limit (ulimit -v), `illum render` of a model either succeeds or
# fails cleanly: a message, an exit code below 128 (no abort, no signal) and no output file.
# The limits sweep from the program's start-up to above what the render needs, so that each
# stage in turn meets the refusal (the file's read, its statements, the mesh, Embree's build,
# the threads, the image). The start is the lowest limit (in 1 MB steps) at which `illum
# --help` runs: below it the dynamic loader cannot map the libraries (exit 127), and within a
# megabyte of it a library's own static constructor, before main, may be refused its memory
# (assimp's aborts at one such limit): code that runs before the program's, out of its reach.
#   tests/resource_limits.sh ILLUM_CLI
set -euo pipefail
illum=${1:?usage: tests/resource_limits.sh ILLUM_CLI}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A grid of 300 x 300 quads (180,000 triangles, about 9 MB of text).
awk 'BEGIN {
    n = 300
    for (j = 0; j <= n; ++j) for (i = 0; i <= n; ++i) printf "v %.4f %.4f %.4f\n", i / n, j / n, ((i * j) % 7) / 70
    for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) {
        a = j * (n + 1) + i + 1
        printf "f %d %d %d %d\n", a, a + 1, a + n + 2, a + n + 1
    }
}' >"$work/grid.obj"
start=40
while [ "$start" -lt 600 ] &&
    ! bash -c 'ulimit -v "$1"; "$0" --help; exit $?' "$illum" $((start * 1024)) >/dev/null 2>&1; do
    start=$((start + 1))
done
echo "resource_limits: illum starts from $start MB; sweeping $start to 600 MB"
failed=0 succeeded=0
for limit in $(seq "$start" 15 600); do
    out=$work/out-$limit.png
    set +e
    msg=$( (ulimit -v $((limit * 1024)); "$illum" render "$work/grid.obj" -o "$out" -q --width 64 \
        --height 48) 2>&1)
    code=$?
    set -e
    if [ "$code" -eq 0 ]; then
        [ -s "$out" ] || { echo "resource_limits: $limit MB: exit 0 but no image" >&2; exit 1; }
        succeeded=$((succeeded + 1))
        continue
    fi
    if [ "$code" -ge 128 ]; then
        echo "resource_limits: $limit MB: exit $code (a crash or a signal): $msg" >&2
        exit 1
    fi
    case "$msg" in
        *error*) ;;
        *) echo "resource_limits: $limit MB: exit $code without an error message: $msg" >&2; exit 1 ;;
    esac
    for left in "$work/out-$limit"* "$work/.out-$limit"*; do  # the image or its temporary
        [ -e "$left" ] || continue
        echo "resource_limits: $limit MB: exit $code but $left was left" >&2
        exit 1
    done
    failed=$((failed + 1))
done
echo "resource_limits: $failed limits refused cleanly, $succeeded rendered"
[ "$failed" -gt 0 ] || { echo "resource_limits: no limit was low enough to refuse" >&2; exit 1; }
[ "$succeeded" -gt 0 ] || { echo "resource_limits: no limit was high enough to render" >&2; exit 1; }
