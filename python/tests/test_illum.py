# SPDX-License-Identifier: Apache-2.0
"""The Python module against the command line: the same floats, the same explanations and
evaluations, errors as exceptions with their positions, and the GIL released while rendering.
Run by ctest (python.pytest) with PYTHONPATH at the build tree's module and ILLUM_CLI at the
command line."""

import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import illum

CLI = os.environ.get("ILLUM_CLI", "illum")
SOURCE = os.environ.get("ILLUM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
LECTURE = os.path.join(SOURCE, "examples", "lecture")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        width, height = map(int, f.readline().split())
        assert float(f.readline()) < 0  # little-endian
        data = np.frombuffer(f.read(), dtype="<f4").reshape(height, width, 3)
    return data[::-1]  # PFM rows run bottom to top


def test_render_equals_the_cli_pfm_bit_for_bit(tmp_path):
    out = tmp_path / "grid.pfm"
    r = cli("render", "-q", "-o", str(out), "--width", "96", "--height", "54", "--samples", "4")
    assert r.returncode == 0, r.stderr
    image = illum.Scene.lecture().render(width=96, height=54, samples=4)
    assert image.shape == (54, 96, 3) and image.dtype == np.float32
    assert np.array_equal(image, read_pfm(out))


def test_overrides_and_aovs_equal_the_cli(tmp_path):
    scene_file = os.path.join(LECTURE, "rgb.yaml")
    out = tmp_path / "rgb.pfm"
    r = cli("render", scene_file, "-q", "-o", str(out), "--width", "64", "--height", "36",
            "--set", "lights.0.intensity=[1, 0.5, 0.25]", "--aov", "diffuse,specular",
            "--aov-format", "pfm")
    assert r.returncode == 0, r.stderr
    scene = illum.Scene.load(scene_file).set("lights.0.intensity", [1, 0.5, 0.25])
    result = scene.render(width=64, height=36, aov=["diffuse", "specular"])
    assert set(result) == {"image", "diffuse", "specular"}
    assert np.array_equal(result["image"], read_pfm(out))
    assert np.array_equal(result["diffuse"], read_pfm(tmp_path / "rgb.diffuse.pfm"))
    assert np.array_equal(result["specular"], read_pfm(tmp_path / "rgb.specular.pfm"))


def test_arrays_share_the_renderers_memory():
    image = illum.Scene.lecture().render(width=32, height=18)
    assert not image.flags["OWNDATA"]  # a view of the renderer's buffer, kept alive by it
    assert image.base is not None
    assert image.strides == (32 * 3 * 4, 12, 4)


def test_errors_are_exceptions_with_positions(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("materials:\n  m: {kd: -1}\n")
    with pytest.raises(illum.Error) as e:
        illum.Scene.load(bad)
    assert str(e.value) == f"{bad}:2:11: error: kd must be >= 0 (got -1)"
    scene = illum.Scene.lecture()
    with pytest.raises(illum.Error) as e:
        scene.set("materials.n27-ks050.n", -1)
    assert str(e.value).startswith("--set materials.n27-ks050.n=-1:1:1: error: n must be >= 0")
    assert scene.overrides == []  # unchanged
    with pytest.raises(illum.Error, match="unknown AOV 'glow'"):
        scene.render(width=8, height=8, aov=["glow"])
    with pytest.raises(illum.Error, match="outside the 8x8 image"):
        scene.explain(8, 0, width=8, height=8)


def test_set_changes_the_picture():
    scene = illum.Scene.lecture()
    before = scene.render(width=96, height=54)
    scene.set("materials.n27-ks050.ks", 0)
    after = scene.render(width=96, height=54)
    assert scene.overrides == ["materials.n27-ks050.ks=0"]
    assert not np.array_equal(before, after)


def test_explain_equals_the_cli():
    r = cli("explain", "--pixel", "1256,836", "--json")
    assert r.returncode == 0, r.stderr
    mine = illum.Scene.lecture().explain(1256, 836)
    assert mine == json.loads(r.stdout)
    assert mine["hit"] and mine["material"] == "n27-ks050"
    text = illum.Scene.lecture().explain_text(1256, 836)
    assert text == cli("explain", "--pixel", "1256,836").stdout


def test_explain_text_in_portuguese_equals_the_cli():
    text = illum.Scene.lecture().explain_text(1256, 836, lang="pt")
    assert text == cli("explain", "--pixel", "1256,836", "--lang", "pt").stdout
    assert "ambiente_R = 0.1·1·1 = 0.1" in text and "píxel (1256, 836)" in text
    with pytest.raises(illum.Error, match="unknown language 'fr'"):
        illum.Scene.lecture().explain_text(1, 1, lang="fr")


def test_explain_at_a_rendered_size_matches_the_pixel():
    scene = illum.Scene.lecture()
    image = scene.render(width=96, height=54)
    e = scene.explain(31, 20, width=96, height=54)
    assert np.array_equal(np.float32(e["final"]), image[20, 31])


def test_eval_mirrors_the_cli():
    args = ["--point", "0,0,0", "--normal", "0,1,0", "--viewer", "0,5,5", "--light", "0,5,0",
            "--ka", "0.1", "--kd", "0.45", "--ks", "0.5", "--n", "27", "--json"]
    r = cli("eval", *args)
    assert r.returncode == 0, r.stderr
    mine = illum.eval(point=[0, 0, 0], normal=[0, 1, 0], viewer=[0, 5, 5], light=[0, 5, 0],
                      ka=0.1, kd=0.45, ks=0.5, n=27)
    assert mine == json.loads(r.stdout)
    assert mine["points"][0]["I"][0] == pytest.approx(0.550043, abs=1e-6)
    exercise = os.path.join(LECTURE, "exercise.yaml")
    with open(exercise) as f:
        assert illum.eval(f.read()) == json.loads(cli("eval", exercise, "--json").stdout)
    with pytest.raises(illum.Error, match="error"):
        illum.eval({"points": [[0, 0, 0]], "normal": [0, 0, 0]})


def test_rendering_releases_the_gil():
    scene = illum.Scene.lecture()
    ticks = 0
    stop = False

    def count():
        nonlocal ticks
        while not stop:
            ticks += 1
            time.sleep(0)

    worker = threading.Thread(target=count)
    worker.start()
    time.sleep(0.05)
    before = ticks
    start = time.perf_counter()
    # (16 samples: long enough, on one thread, to be measured beside the counter however
    # fast the renderer gets; 4 no longer outlasted the bound asserted below.)
    scene.render(width=1920, height=1080, samples=16, threads=1)
    elapsed = time.perf_counter() - start
    during = ticks - before
    stop = True
    worker.join()
    # With the GIL held the counter could not move while the render ran.
    assert elapsed > 0.05
    assert during > 100, f"{during} ticks in {elapsed:.3f} s of rendering"


def test_the_python_example_runs(tmp_path):
    example = os.path.join(SOURCE, "examples", "python", "lecture.py")
    r = subprocess.run([sys.executable, example, str(tmp_path)], capture_output=True, text=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stderr
    for name in ("phong-grid.png", "row-profile.png"):
        assert (tmp_path / name).stat().st_size > 1000
    assert "material n27-ks025" in r.stdout


# A sphere under a light that crosses above it, x = -6 at 0 s to x = 6 at 1 s, at 4 fps.
MOVING_LIGHT = """
animation: {duration: 1, fps: 4}
camera: {eye: [0, 0, 8], look_at: [0, 0, 0]}
lights: [{position: {keys: [[0, [-6, 4, 0]], [1, [6, 4, 0]]], interpolation: linear}}]
materials: {m: {kd: 0.6, ks: 0.5, n: 30}}
objects: [{type: sphere, center: [0, 0, 0], radius: 1.5, material: m}]
output: {width: 48, height: 27}
"""


def still_light(x):
    """The same scene, still, with the light at x."""
    lines = MOVING_LIGHT.strip().splitlines()[1:]
    lines[1] = f"lights: [{{position: [{x}, 4, 0]}}]"
    return "\n".join(lines) + "\n"


def test_an_animation_has_its_frames_and_times():
    scene = illum.Scene.from_string(MOVING_LIGHT, "moving.yaml")
    assert scene.animated
    assert scene.duration == 1.0 and scene.fps == 4.0
    assert scene.frame_count == 5  # 0, 0.25, 0.5, 0.75 and 1 s
    assert not scene.loop
    assert illum.Scene.from_string(MOVING_LIGHT).set("animation.loop", True).frame_count == 4
    assert scene.animated_paths == ["lights.0.position"]
    assert [scene.frame_time(k) for k in range(5)] == [0.0, 0.25, 0.5, 0.75, 1.0]
    still = illum.Scene.from_string(still_light(0), "still.yaml")
    assert not still.animated and still.duration == 0.0 and still.frame_count == 1
    assert [t for t, _ in still.frames()] == [0.0]


def test_render_at_a_time_is_the_constant_of_that_time():
    scene = illum.Scene.from_string(MOVING_LIGHT, "moving.yaml")
    # Linear keys: x = -6 + 12 t, -3 at 0.25 s and 3 at 0.75 s.
    quarter = scene.render(time=0.25)
    assert np.array_equal(quarter, illum.Scene.from_string(still_light(-3)).render())
    later = scene.render(time=0.75)
    assert np.array_equal(later, illum.Scene.from_string(still_light(3)).render())
    assert not np.array_equal(quarter, later)
    assert np.array_equal(scene.render(), illum.Scene.from_string(still_light(-6)).render())
    e = scene.explain(30, 10, time=0.75)
    assert e == illum.Scene.from_string(still_light(3)).explain(30, 10)
    assert np.array_equal(np.float32(e["final"]), later[10, 30])
    with pytest.raises(illum.Error, match="outside the animation"):
        scene.render(time=1.5)
    with pytest.raises(illum.Error, match="not animated"):
        illum.Scene.from_string(still_light(0)).render(time=0.5)


def test_frames_iterate_over_the_animation():
    scene = illum.Scene.from_string(MOVING_LIGHT, "moving.yaml")
    frames = list(scene.frames())
    assert [t for t, _ in frames] == [0.0, 0.25, 0.5, 0.75, 1.0]
    for t, image in frames:
        assert image.shape == (27, 48, 3) and image.dtype == np.float32
        assert np.array_equal(image, scene.render(time=t))
    assert np.array_equal(frames[1][1], illum.Scene.from_string(still_light(-3)).render())
    # start, stop and step are frame numbers, as a slice of range(frame_count) takes them.
    assert [t for t, _ in scene.frames(start=1, stop=4, step=2)] == [0.25, 0.75]
    assert [t for t, _ in scene.frames(start=-2)] == [0.75, 1.0]
    # A lazy iterator: nothing is rendered before it is asked for.
    it = scene.frames(width=8, height=4, aov=["diffuse"])
    t, result = next(it)
    assert t == 0.0 and set(result) == {"image", "diffuse"}
    assert result["image"].shape == (4, 8, 3)


# Models through assimp (docs/formats.md): each format loads as the CLI loads it.
_TRIANGLE_PLY = """ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 1
property list uchar int vertex_indices
end_header
0 0 0 255 0 0
1 0 0 0 255 0
0 1 0 0 0 255
3 0 1 2
"""

_TRIANGLE_STL = """solid t
facet normal 0 0 1
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 1 0
endloop
endfacet
endsolid t
"""

_SQUARE_OFF = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"


@pytest.mark.parametrize("name,text", [("t.ply", _TRIANGLE_PLY), ("t.stl", _TRIANGLE_STL),
                                       ("s.off", _SQUARE_OFF)])
def test_models_of_other_formats_equal_the_cli(tmp_path, name, text):
    model = tmp_path / name
    model.write_text(text)
    out = tmp_path / "model.pfm"
    r = cli("render", str(model), "-q", "-o", str(out), "--width", "48", "--height", "32")
    assert r.returncode == 0, r.stderr
    image = illum.Scene.load(model).render(width=48, height=32)
    assert np.array_equal(image, read_pfm(out))
    assert image.max() > 0.05  # the model is in the picture


def test_a_broken_model_is_an_error_naming_it(tmp_path):
    model = tmp_path / "broken.ply"
    model.write_text("ply\nformat ascii 1.0\nelement vertex 3\n")
    with pytest.raises(illum.Error) as e:
        illum.Scene.load(model)
    assert str(model) in str(e.value) and "end_header" in str(e.value)


def _checker_glb():
    """A square whose base colour is an 8×8 red-and-white checker PNG held in the .glb."""
    import struct
    import zlib
    rows = b"".join(b"\0" + b"".join(b"\xff\x20\x20" if (x + y) % 2 else b"\xff\xff\xff"
                                     for x in range(8)) for y in range(8))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 8, 8, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
    binary = (struct.pack("12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0) +
              struct.pack("8f", 0, 1, 1, 1, 1, 0, 0, 0) + struct.pack("6H", 0, 1, 2, 0, 2, 3))
    binary += b"\0" * (-len(binary) % 4)
    image_at = len(binary)
    binary += png + b"\0" * (-len(png) % 4)
    gltf = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [{"name": "checker", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}, "metallicFactor": 0}}],
        "textures": [{"source": 0}],
        "images": [{"bufferView": 3, "mimeType": "image/png"}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                        {"buffer": 0, "byteOffset": 80, "byteLength": 12},
                        {"buffer": 0, "byteOffset": image_at, "byteLength": len(png)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [-1, -1, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    return (struct.pack("<III", 0x46546C67, 2, 28 + len(text) + len(binary)) +
            struct.pack("<II", len(text), 0x4E4F534A) + text +
            struct.pack("<II", len(binary), 0x004E4942) + binary)


def test_a_glb_draws_its_own_image(tmp_path):
    model = tmp_path / "checker.glb"
    model.write_bytes(_checker_glb())
    out = tmp_path / "checker.pfm"
    r = cli("render", str(model), "-q", "-o", str(out), "--width", "64", "--height", "48")
    assert r.returncode == 0, r.stderr
    image = illum.Scene.load(model).render(width=64, height=48)
    assert np.array_equal(image, read_pfm(out))
    # The checker's red squares: red well above green where the square is drawn.
    square = image[image.max(axis=2) > 0.2]
    assert (square[:, 0] > 2 * square[:, 1]).any() and (square[:, 1] > 0.5 * square[:, 0]).any()
