# SPDX-License-Identifier: Apache-2.0
"""The lecture's sphere grid from Python, and a row profile through its middle row of
highlights: how wide the highlight is against n.

    PYTHONPATH=build/release/python python3 examples/python/lecture.py [OUT_DIR]
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import illum  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "."
scene = illum.Scene.lecture()
image = scene.render(width=960, height=540, samples=4)  # linear floats, H x W x 3
plt.imsave(f"{out}/phong-grid.png", np.clip(image, 0, 1) ** (1 / 2.2))

# The middle row of spheres (ks = 0.25) passes through their centres at y = 270; the
# highlights sit a little above, towards the light: take the row through them.
row = 252
profile = image[row, :, 0]
plt.figure(figsize=(9, 3))
plt.plot(profile)
plt.xlabel("x (pixels)")
plt.ylabel("I (red channel, linear)")
plt.title(f"row {row} of the sphere grid: n = 3, 5, 10, 27, 200 from left to right")
plt.tight_layout()
plt.savefig(f"{out}/row-profile.png", dpi=100)

# Why the brightest pixel of the n = 27 sphere (the fourth column, centred near x = 645)
# has its colour.
x = 600 + int(np.argmax(profile[600:690]))
why = scene.explain(x, row, width=960, height=540)
print(f"pixel ({x}, {row}): material {why['material']}, I = {why['I']}, "
      f"specular = {why['specular']}")
