#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/layers.sh BUILD_DIR FROM:TO:VERDICT:HEADER...: builds every layer probe of
# tests/CMakeLists.txt in one go (ninja -k 0). A probe whose verdict is "fails" (layer FROM
# including a header of a layer it does not link) must fail to compile, because the header is
# not found; one whose verdict is "builds" must compile.
set -uo pipefail
build=$1
shift
targets=()
for probe in "$@"; do
    IFS=: read -r from to _ _ <<<"$probe"
    targets+=("illum_layer_probe_${from}_${to}")
done
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# Start clean, so that every probe compiles now.
cmake --build "$build" --target clean-layer-probes >/dev/null 2>&1 || true
cmake --build "$build" --target "${targets[@]}" -- -k 0 >"$log" 2>&1
fail=0
built=0
refused=0
for probe in "$@"; do
    IFS=: read -r from to verdict header <<<"$probe"
    # The compiler's messages for this probe: from its FAILED line to the next ninja line.
    messages=$(awk -v t="illum_layer_probe_${from}_${to}.dir/" '
        /^FAILED: / { on = index($0, t) > 0; if (on) print; next }
        /^\[[0-9]+\/[0-9]+\] / { on = 0 }
        on { print }' "$log")
    if [ "$verdict" = builds ]; then
        if [ -n "$messages" ]; then
            echo "layer $from cannot include $header, which it links:"
            echo "$messages"
            fail=1
        fi
        built=$((built + 1))
    else
        if [ -z "$messages" ]; then
            echo "layer $from includes $header of layer $to, which it does not link: it built"
            fail=1
        elif ! grep -q -e "$header: No such file" -e "'$header' file not found" <<<"$messages"; then
            echo "layer $from including $header failed, but not for want of the header:"
            echo "$messages"
            fail=1
        fi
        refused=$((refused + 1))
    fi
done
[ $((built + refused)) -eq $# ] || fail=1
echo "layers: $built allowed includes built, $refused wrong-way includes refused"
exit $fail
