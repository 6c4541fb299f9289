#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""examples/notebooks/lecture.ipynb, run headless by nbclient as a user would run it: stored
without outputs, every cell runs without an error, and what it shows is the lecture's (the
grid, the slider's sphere following ks and n, the explained pixel, the exercise's answers).

    PYTHONPATH=build/release/python /usr/bin/python3 tests/notebook_test.py NOTEBOOK
"""

import sys
from pathlib import Path

try:
    import nbclient
    import nbformat
except ImportError as e:  # ctest reports the test as skipped (scripts/setup.sh installs them)
    print(f"notebook: skipped, {e} (Debian: python3-nbclient python3-ipykernel "
          "python3-ipywidgets)")
    sys.exit(77)


def fail(message):
    sys.exit(f"notebook: {message}")


def main():
    path = Path(sys.argv[1])
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    for k, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and (cell.outputs or cell.execution_count is not None):
            fail(f"cell {k} is stored with outputs: clear them before committing")
    if "widgets" in nb.metadata:
        fail("the notebook is stored with widget state: clear it before committing")

    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    with client.setup_kernel():
        for k, cell in enumerate(nb.cells):
            client.execute_cell(cell, k)  # raises CellExecutionError on an error
        # The sliders' function, called as the sliders call it: a higher ks and n give a
        # brighter, narrower highlight, so the image follows them.
        probe = nbformat.v4.new_code_cell(
            "a, b = show(ks=0.9, n=200), show(ks=0.1, n=3)\nprint('slider', a > b + 0.5)")
        nb.cells.append(probe)
        client.execute_cell(probe, len(nb.cells) - 1)

    text = ""
    images = 0
    widgets = 0
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.output_type == "stream":
                text += out.text
            elif out.output_type in ("display_data", "execute_result"):
                images += "image/png" in out.data
                widgets += "application/vnd.jupyter.widget-view+json" in out.data
                text += out.data.get("text/plain", "") + "\n"
            elif out.output_type == "error":
                fail(f"{out.ename}: {out.evalue}")
    expected = [
        "material 'n27-ks050'",            # the pixel explained, at the n = 27, ks = 0.5 sphere
        "specular_R = f_att·Ip·ks·Os·max(R·V, 0)^n",
        "P: greatest I = 1 at t = 0.5",     # the exercise: (a)
        "at t = 0, brightest first: A, P, B",  # (b)
        "slider True",
    ]
    for e in expected:
        if e not in text:
            fail(f"'{e}' is not in the outputs:\n{text}")
    if images < 3:  # the grid, the exercise's plot and the probe's two sphere images
        fail(f"only {images} images shown")
    if widgets < 1:
        fail("the sliders (ipywidgets interact) are not shown")
    print(f"notebook: {len(nb.cells)} cells ran, {images} images, {widgets} widget views")


if __name__ == "__main__":
    main()
