#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# docs/pt/exercise.md quotes `illum eval --lang pt` as it prints now: every line of its
# output blocks (the lines starting "  ponto", "    a componente" or "em t = 0") is a line of
# the command's output, with or without the lecture's 1/d².
#   tests/docs_exercise_pt.sh ILLUM SOURCE_DIR
set -euo pipefail
illum=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
probe=$src/examples/lecture/exercise.yaml
{
    "$illum" eval "$probe" --lang pt
    "$illum" eval "$probe" --lang pt --attenuation quadratic
} > "$work/out"
grep -E '^(  ponto |    a componente |em t = 0)' "$src/docs/pt/exercise.md" > "$work/quoted"
[ "$(wc -l < "$work/quoted")" -ge 6 ] || { echo "docs/pt/exercise.md quotes too little" >&2; exit 1; }
status=0
while IFS= read -r line; do
    if ! grep -qxF -- "$line" "$work/out"; then
        echo "docs/pt/exercise.md: not what illum eval --lang pt prints: $line" >&2
        status=1
    fi
done < "$work/quoted"
exit $status
