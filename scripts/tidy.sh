#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy over the project's own sources, using the compile database of build dir $1.
# Exits non-zero on any finding (.clang-tidy sets WarningsAsErrors).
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
printf '%s\n' "${files[@]}" |
    xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option 2>&1 |
    grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed|^Use -header-filter|^Error while processing' |
    tee "$build/tidy.log" || true
! grep -q -E 'warning:|error:' "$build/tidy.log"
