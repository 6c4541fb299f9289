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
    # Debian 12's ipywidgets (6) opens a widget's comm without its state, which nbclient's
    # Output-widget handler (written for ipywidgets 7+) expects: let it see only those with one.
    output_widget = client.comm_open_handlers["jupyter.widget"]
    client.comm_open_handlers["jupyter.widget"] = (
        lambda msg: output_widget(msg) if "state" in msg["content"]["data"] else None)
    with client.setup_kernel():
        for k, cell in enumerate(nb.cells):
            client.execute_cell(cell, k)  # raises CellExecutionError on an error
        # The sliders as a user moves them: the interact box re-renders the sphere for each
        # new value (its result is the image's brightest value), and a higher ks and n give a
        # brighter highlight, so the image follows them.
        probe = nbformat.v4.new_code_cell(
            "import ipywidgets\n"
            "box = [w for w in list(ipywidgets.Widget.widgets.values())\n"
            "       if isinstance(w, ipywidgets.interactive)][-1]\n"
            "sliders = {w.description: w for w in box.children if hasattr(w, 'description')}\n"
            "sliders['ks'].value = 0.1\n"
            "sliders['n'].value = 3\n"
            "dim = box.result\n"
            "sliders['ks'].value = 0.9\n"
            "sliders['n'].value = 200\n"
            "bright = box.result\n"
            "print('sliders', ' '.join(sorted(k for k in sliders if k)))\n"
            "print('moved', bright == show(ks=0.9, n=200), dim == show(ks=0.1, n=3),"
            " bright > dim + 0.5)\n")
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
        "sliders ks n",
        "moved True True True",
    ]
    for e in expected:
        if e not in text:
            fail(f"'{e}' is not in the outputs:\n{text}")
    # The grid, the slider's sphere (a widget view where ipywidgets has Output widgets, an
    # image where it has not, as Debian 12's 6.0) and the exercise's plot.
    if images + widgets < 3:
        fail(f"only {images} images and {widgets} widgets shown")
    print(f"notebook: {len(nb.cells)} cells ran, {images} images, {widgets} widget views")


if __name__ == "__main__":
    main()
