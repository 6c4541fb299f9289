#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# tests/intrinsics.sh ROOT: no source outside math/ and the files compiled for one instruction
# set spells a raw SIMD intrinsic or register type (_mm_*, _mm256_*, _mm512_*, __m128 …): the
# renderer's SIMD goes through math/lanes.h's float and byte lanes (CONTRIBUTING.md, "Style").
# The per-instruction-set files are *_sse.cpp, *_avx2.cpp, *_avx512.cpp and the headers only
# they include, listed here.
set -uo pipefail
root=${1:?usage: tests/intrinsics.sh ROOT}
cd "$root" || exit 2
perIsaHeaders='^src/illum/(render/shade_lanes\.h|render/rays_lanes\.h|scene/camera_lanes\.h)$'
found=0
while IFS= read -r file; do
    case $file in
        src/illum/math/* | *_sse.cpp | *_avx2.cpp | *_avx512.cpp) continue ;;
    esac
    [[ $file =~ $perIsaHeaders ]] && continue
    # Code only: comments may name an intrinsic (as big_allocations.cpp names _mm_malloc).
    hits=$(sed -e 's|//.*$||' "$file" | grep -nE '\b_mm(256|512)?_[a-z]|\b__m(128|256|512)[di]?\b') || continue
    while IFS= read -r hit; do
        echo "$file:${hit%%:*}: a raw intrinsic outside math/ and the per-instruction-set files: ${hit#*:}"
        found=1
    done <<<"$hits"
done < <(git ls-files 'src/*.cpp' 'src/*.h' 'python/*.cpp' 2>/dev/null || find src python -name '*.cpp' -o -name '*.h')
# The per-instruction-set headers must be included by per-instruction-set files only.
for header in render/shade_lanes.h render/rays_lanes.h scene/camera_lanes.h; do
    includers=$(grep -rlE "#include \"illum/$header\"" src | grep -vE '_(sse|avx2|avx512)\.cpp$|/rays_lanes\.h$')
    if [ -n "$includers" ]; then
        echo "src/illum/$header is compiled for one instruction set only, yet included by: $includers"
        found=1
    fi
done
if [ "$found" -ne 0 ]; then
    echo "intrinsics: spell SIMD through math/lanes.h (Float4/8/16, Bytes16) outside math/ and the per-instruction-set files"
    exit 1
fi
echo "intrinsics: none outside math/ and the per-instruction-set files"
