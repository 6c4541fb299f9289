#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy over the project's own sources, using the compile database of build dir $1.
# Exits non-zero on any finding (.clang-tidy sets WarningsAsErrors).
#
# A record of clean results, .ci/tidy-clean (one fingerprint a line), spares CI the files
# whose every input is that of a clean run: scripts/tidy_fingerprints.py fingerprints a file
# by clang-tidy's version, .clang-tidy, its compile command and the contents of every file it
# includes (system headers too), so a file is skipped only where linting it again must give
# the same, clean, result. Every other file is linted. Each run writes the record anew: the
# fingerprints of the files now clean (commit it with the change; without it CI lints every
# file, about six minutes on 2 cores). ILLUM_TIDY_ALL=1 lints every file whatever the record.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:?usage: scripts/tidy.sh BUILD_DIR}
cd "$root"
# The library, the command line, the viewer and the bindings; the tests (*_test.cpp and the
# helpers in src/illum/testing/) build with the same -Werror but are not linted, to keep CI
# within its time.
mapfile -t files < <( (git ls-files 'src/*.cpp' 'python/*.cpp' 2>/dev/null ||
    find src python -name '*.cpp') | grep -v -e '_test\.cpp$' -e '^src/illum/testing/')
jobs=$(nproc 2>/dev/null || echo 2)
record=$root/.ci/tidy-clean
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 "$root/scripts/tidy_fingerprints.py" "$root" "$build" "${files[@]}" >"$work/fingerprints"
touch "$record"
todo=()
declare -A fingerprintOf
while read -r fp file; do fingerprintOf[$file]=$fp; done <"$work/fingerprints"
for f in "${files[@]}"; do
    fp=${fingerprintOf[$f]:-}
    if [ -z "${ILLUM_TIDY_ALL:-}" ] && [ -n "$fp" ] && grep -qx "$fp" "$record"; then
        echo "$fp" >>"$work/clean"
    else
        todo+=("$f")
    fi
done
echo "clang-tidy: ${#todo[@]} of ${#files[@]} files to lint (the others' inputs are those of a clean run, .ci/tidy-clean)"

# One file a clang-tidy, its output kept apart: a file with no finding is clean.
lint() {
    local f=$1 log
    log=$work/$(echo "$f" | tr / _).log
    clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option "$f" 2>&1 |
        grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed|^Use -header-filter|^Error while processing' \
            >"$log" || true
    cat "$log"
    if ! grep -q -E 'warning:|error:' "$log"; then echo "$f" >"$log.clean"; fi
}
export -f lint
export build work
printf '%s\n' "${todo[@]}" | xargs -r -P "$jobs" -I{} bash -c 'lint "$1"' _ {} |
    tee "$build/tidy.log"
# A file edited while it was linted is not recorded: its fingerprint is taken again.
python3 "$root/scripts/tidy_fingerprints.py" "$root" "$build" "${todo[@]}" >"$work/after"
declare -A after
while read -r fp file; do after[$file]=$fp; done <"$work/after"
for f in "${todo[@]}"; do
    fp=${fingerprintOf[$f]:-}
    if [ -n "$fp" ] && [ "${after[$f]:-}" = "$fp" ] &&
        [ -f "$work/$(echo "$f" | tr / _).log.clean" ]; then
        echo "$fp" >>"$work/clean"
    fi
done
# The record: the fingerprints of the files clean now (kept as they were where the folder is
# read-only, as a CI checkout may be).
if [ -f "$work/clean" ]; then sort -u "$work/clean" >"$work/record"; else : >"$work/record"; fi
cp "$work/record" "$record" 2>/dev/null || true
! grep -q -E 'warning:|error:' "$build/tidy.log"
