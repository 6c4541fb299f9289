#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# One-stop set-up for a fresh Debian 12 machine: installs the project's Debian packages (only
# those missing), configures and builds, then runs the main job or the whole test suite.
#
#   scripts/setup.sh run    # build (release) and render the lecture's main figure
#   scripts/setup.sh test   # also install ffmpeg (the video writer's .mp4/.webm tests); build
#                           # the ci preset (optimised, -Werror) and run its tests (the
#                           # CLI, Python, install, browser and lint), then the whole suite
#                           # under ASan + UBSan (clang-14), then 15 s of each fuzz target
#   scripts/setup.sh bench  # also install the peers (POV-Ray, OSMesa); run bench/run-s1.sh,
#                           # run-s2.sh and the viewer's latency (serve_latency.mjs)
#
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
caller=$PWD  # the main job writes its image where the user ran the script
cd "$here"
mode=${1:-run}

# The project's Debian packages (README.md, "License"; CONTRIBUTING.md).
packages=(
    g++ cmake ninja-build pkg-config
    libgtest-dev libgmock-dev libbenchmark-dev
    libembree-dev libtbb-dev libyaml-cpp-dev libtinyobjloader-dev libglm-dev
    libspng-dev libwebp-dev libopenexr-dev libstb-dev fonts-dejavu-core libcli11-dev libfmt-dev nlohmann-json3-dev
    libcpp-httplib-dev libfast-float-dev
    pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
    gettext
    jupyter-notebook python3-ipywidgets python3-nbclient python3-ipykernel
    clang-format clang-tidy
    clang-14 libclang-rt-14-dev
    nodejs chromium
    mpi-default-dev openmpi-bin
)

# The ffmpeg program (run, never linked) writes .mp4 and .webm; its tests skip without it.
if [ "$mode" = test ]; then
    packages+=(ffmpeg)
fi
if [ "$mode" = bench ]; then
    packages+=(povray libosmesa6-dev time)
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
# npm: Debian's package, unless a Node.js that bundles its own is installed already.
if ! command -v npm >/dev/null 2>&1; then
    missing+=(npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}" >&2
    sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    "${sudo[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
        "${missing[@]}"
fi

case "$mode" in
    run)
        cmake --preset release >/dev/null
        cmake --build --preset release
        shift || true
        cd "$caller"
        exec "$here/scripts/main-job.sh" "$here/build/release/illum" "$@"
        ;;
    test)
        # Each stage's wall time on standard error, to see where CI's minutes go.
        stage() {
            local start=$SECONDS
            "$@"
            echo "setup: '$*' took $((SECONDS - start)) s" >&2
        }
        # playwright-core for the viewer's browser tests (pinned in tests/web/package-lock.json;
        # it drives /usr/bin/chromium and downloads no browser).
        stage npm ci --prefix tests/web --no-audit --no-fund --loglevel=error
        stage cmake --preset ci
        stage cmake --build --preset ci
        stage ctest --preset ci
        # The suite again under AddressSanitizer (leaks checked) and UBSan; the same build
        # holds the fuzz targets, each run briefly on its seeds (fuzz/run.sh).
        stage cmake --preset asan
        stage cmake --build --preset asan
        stage ctest --preset asan
        # Every target at once (each gets less of the 2 cores, the wall time stays 15 s).
        ILLUM_FUZZ_JOBS=$(ls "$here"/fuzz/fuzz_*.cpp | wc -l) \
            stage "$here/fuzz/run.sh" "$here/build/asan" "${ILLUM_FUZZ_SECONDS:-15}"
        ;;
    bench)
        npm ci --prefix tests/web --no-audit --no-fund --loglevel=error
        cmake --preset release >/dev/null
        cmake --build --preset release
        shift || true
        "$here/bench/run-s1.sh" "$here/build/release" "$@"
        "$here/bench/run-s2.sh" "$here/build/release" "$@"
        exec node "$here/bench/serve_latency.mjs" "$here/build/release/illum" 100
        ;;
    *)
        echo "usage: scripts/setup.sh run|test|bench" >&2
        exit 2
        ;;
esac
