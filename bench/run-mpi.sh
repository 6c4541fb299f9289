#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Scene S1 at 3840x2160, 16 spp: `mpirun -np 2 illum-mpi render --threads 1` against one
# `illum render --threads 2`, in interleaved rounds; prints the medians of the render phase
# (each program's own closing line: the busiest rank's for illum-mpi) and of the whole
# process, and their ratios, with illum-mpi's load balance and scheduling cost.
#   bench/run-mpi.sh BUILD_DIR [ROUNDS]    (ILLUM_MPIRUN_ARGS: more arguments for mpirun)
set -euo pipefail
build=${1:-build/release}
rounds=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
size=(--width 3840 --height 2160 --samples 16)
now() { date +%s%N; }
median() { sort -g | awk '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f\n", m}'; }
declare -A s
for r in $(seq "$rounds"); do
    echo "round $r/$rounds" >&2
    t=$(now)
    line=$("$build/illum" render "${size[@]}" --threads 2 -o "$out/one.pfm" 2>&1)
    s[oneP]+="$(( ($(now) - t) / 1000000 ))"$'\n'
    s[oneR]+="$(sed -n 's/.*rendered in \([0-9.]*\) ms.*/\1/p' <<<"$line")"$'\n'
    t=$(now)
    # shellcheck disable=SC2086
    line=$(mpirun -np 2 ${ILLUM_MPIRUN_ARGS:-} "$build/illum-mpi" render "${size[@]}" --threads 1 -o "$out/mpi.pfm" 2>&1)
    s[mpiP]+="$(( ($(now) - t) / 1000000 ))"$'\n'
    s[mpiR]+="$(sed -n 's/.*rendering \([0-9.]*\) ms.*/\1/p' <<<"$line")"$'\n'
    last=$line
    cmp -s "$out/one.pfm" "$out/mpi.pfm" || { echo "run-mpi: the images differ" >&2; exit 1; }
done
oneR=$(median <<<"${s[oneR]}"); mpiR=$(median <<<"${s[mpiR]}")
oneP=$(median <<<"${s[oneP]}"); mpiP=$(median <<<"${s[mpiP]}")
echo "S1 3840x2160 16 spp, medians of $rounds rounds on $(nproc) cores"
printf '%-40s %8s ms\n' "illum render --threads 2, render" "$oneR" "illum-mpi -np 2 --threads 1, render" "$mpiR"
printf '%-40s %8s ms\n' "illum render, whole process" "$oneP" "mpirun -np 2 illum-mpi, whole process" "$mpiP"
awk -v a="$oneR" -v b="$mpiR" -v c="$oneP" -v d="$mpiP" \
    'BEGIN {printf "speed of -np 2 against one process: render %.2f, whole process %.2f\n", a / b, c / d}'
echo "last illum-mpi line: ${last##*illum-mpi: }"
