#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The lecture's sphere grid as a labelled figure, through `illum grid`: n left to right, ks top
# to bottom, the lecture's caption below.
#   examples/lecture/phong-grid/make.sh [PATH_TO_ILLUM [OUTPUT.png|.svg]]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
illum=${1:-$here/../../../build/release/illum}
out=${2:-phong-grid-labelled.png}
exec "$illum" grid "$here/sphere.yaml" -q \
    --rows materials.sphere.ks=0.1,0.25,0.5 \
    --cols materials.sphere.n=3,5,10,27,200 \
    --caption "Phong illumination for different values of Ks and n. Ia = Ip = 1.0, Ka = 0.1, \
Kd = 0.45. Left to right, n = 3, 5, 10, 27, 200; top to bottom, Ks = 0.1, 0.25, 0.5." \
    -o "$out"
