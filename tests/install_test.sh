#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `cmake --install` into a scratch prefix, then what a user outside the tree does with it:
# build examples/cpp against the CMake package, build it again with pkg-config, run both,
# import the Python module from the prefix, and find the man page and bash completion.
#   tests/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
trap 'echo "install test: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
# No `cmd | grep -q` below: grep -q stops reading early, and with pipefail the writer's
# SIGPIPE would fail the test at random; outputs are captured first.
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null

# The CMake package.
cmake -S "$src/examples/cpp" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/example" >/dev/null
out=$("$work/example/lecture_grid")
grep -q "rendered 960x540" <<<"$out"
grep -q "material 'n27-ks050'" <<<"$out"
# It links the shared library from the prefix.
libs=$(ldd "$work/example/lecture_grid")
grep -q "$prefix/lib/libillum.so" <<<"$libs"

# pkg-config.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
test "$(pkg-config --modversion illum)" = "$(sed -n 's/.*kVersion = "\(.*\)".*/\1/p' "$prefix/include/illum/version.h")"
# shellcheck disable=SC2046
g++ -O1 -o "$work/by-pkg-config" "$src/examples/cpp/lecture_grid.cpp" $(pkg-config --cflags --libs illum)
out=$(LD_LIBRARY_PATH=$prefix/lib "$work/by-pkg-config")
grep -q "rendered 960x540" <<<"$out"

# The static library, whole (every object, so that each private dependency it has, libwebp's
# included, must be found): through the CMake package's illum::illum_static and through
# pkg-config's Libs.private.
mkdir "$work/static-src"
cat >"$work/static-src/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.25)
project(illum_static_example LANGUAGES CXX)
find_package(illum 0.1 REQUIRED)
add_executable(lecture_grid "$src/examples/cpp/lecture_grid.cpp")
target_link_libraries(lecture_grid PRIVATE "\$<LINK_LIBRARY:WHOLE_ARCHIVE,illum::illum_static>")
EOF
cmake -S "$work/static-src" -B "$work/static" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/static" >/dev/null
libs=$(ldd "$work/static/lecture_grid")
if grep -q "libillum.so" <<<"$libs"; then
    echo "install test: the static example links libillum.so" >&2
    exit 1
fi
pc_libs=$(pkg-config --static --libs illum)
# shellcheck disable=SC2086
g++ -O1 -o "$work/static-by-pkg-config" "$src/examples/cpp/lecture_grid.cpp" \
    $(pkg-config --cflags illum) -Wl,--whole-archive "$prefix/lib/libillum.a" \
    -Wl,--no-whole-archive ${pc_libs//-lillum /}
out=$("$work/static-by-pkg-config")
grep -q "rendered 960x540" <<<"$out"

# The command line, the Python module, the man page, bash completion.
version=$("$prefix/bin/illum" --version)
grep -q "[0-9]" <<<"$version"
if [ -d "$prefix/lib/python3/dist-packages/illum" ]; then
    PYTHONPATH=$prefix/lib/python3/dist-packages /usr/bin/python3 -c \
        "import illum; assert illum.Scene.lecture().render(width=8, height=8).shape == (8, 8, 3)"
fi
test -s "$prefix/share/man/man1/illum.1"
grep -q "illum render" "$prefix/share/man/man1/illum.1"
test -s "$prefix/share/bash-completion/completions/illum"
completion=$(bash -c "source '$prefix/share/bash-completion/completions/illum' && complete -p illum")
grep -q _illum <<<"$completion"
echo "install test: ok"
