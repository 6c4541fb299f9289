#!/usr/bin/env bash
# The project's main job, run by `scripts/setup.sh run` after the build: the lecture's worked
# example evaluated by `illum eval` (docs/model.md, "Worked example").
set -euo pipefail
illum=${1:?usage: scripts/main-job.sh PATH_TO_ILLUM}
shift || true
exec "$illum" eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 \
    --ka 0.1 --kd 0.45 --ks 0.5 --n 27 --ia 1 --ip 1 "$@"
