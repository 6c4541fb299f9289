#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every file of tests/bad-inputs/ through the command line (`illum eval --json` for
# probe-json-*, `illum eval` for probe-*, else `illum render`): its exit code and first line of messages exactly as EXPECTED lists them
# (file, exit code, message, tab-separated); never a crash (a signal) or a hang (20 s), and
# no output file when it fails.
#   tests/bad_inputs.sh ILLUM tests/bad-inputs
set -uo pipefail
cli=$(realpath "$1")
dir=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$dir" || exit 1
fail=0
count=0
while IFS=$'\t' read -r file code message; do
    count=$((count + 1))
    case $file in
        probe-json-*) args=(eval "$file" --json) ;;
        probe-*) args=(eval "$file") ;;
        *) args=(render "$file" -q -o "$out/out.png") ;;
    esac
    rm -f "$out/out.png"
    err=$(timeout -k 5 20 "$cli" "${args[@]}" 2>&1 >/dev/null)
    got=$?
    first=$(head -n 1 <<<"$err")
    first=${first//$PWD\//}
    if [ "$got" != "$code" ]; then
        echo "$file: exit code $got, expected $code: $err"
        fail=1
        continue
    fi
    if [ "$first" != "$message" ]; then
        printf '%s:\n  got      %s\n  expected %s\n' "$file" "$first" "$message"
        fail=1
    fi
    if [ "$code" != 0 ] && [ -e "$out/out.png" ]; then
        echo "$file: an output was written despite the error"
        fail=1
    fi
done <EXPECTED
if [ "$count" -lt 40 ]; then
    echo "only $count cases"
    fail=1
fi
[ "$fail" = 0 ] && echo "bad inputs: $count cases as expected"
exit "$fail"
