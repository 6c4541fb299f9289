#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The project's main job, run by `scripts/setup.sh run` after the build: renders the lecture's
# sphere-grid figure (n × ks) from the scene embedded in illum, to phong-grid.png in the
# current folder. Extra arguments go to `illum render` (e.g. -o grid.exr --samples 4).
set -euo pipefail
illum=${1:?usage: scripts/main-job.sh PATH_TO_ILLUM [illum render flags]}
shift || true
exec "$illum" render "$@"
