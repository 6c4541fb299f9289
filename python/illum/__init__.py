# SPDX-License-Identifier: Apache-2.0
"""illum from Python: the lecture's local illumination models, rendered with NumPy.

    import illum
    scene = illum.Scene.load("examples/lecture/phong-grid.yaml")   # or .lecture(), an .obj
    scene.set("materials.n27-ks050.n", 200)                        # as --set does
    image = scene.render(width=960, height=540)                    # float32, H x W x 3
    terms = scene.render(width=960, height=540, aov=["diffuse", "specular"])
    why = scene.explain(628, 418)                                  # illum explain --json
    for t, frame in illum.Scene.load("highlight-orbit.yaml").frames():  # an animation
        ...
    illum.eval(point=[0, 0, 0], normal=[0, 1, 0], viewer=[0, 5, 5], light=[0, 5, 0],
               ka=0.1, kd=0.45, ks=0.5, n=27)                      # illum eval --json

Images are linear floats, exactly those `illum render` writes to a .pfm; the arrays share the
renderer's memory (no copy). Rendering releases the GIL. Errors raise illum.Error, whose
message starts with file:line:col (or the override that caused it).
"""

import json as _json

from . import _illum
from ._illum import Error, __version__

__all__ = ["Error", "Scene", "eval", "__version__"]


def _yaml(value):
    """A Python value as the YAML text of an override: strings as they are, the rest as JSON
    (which YAML reads)."""
    return value if isinstance(value, str) else _json.dumps(value)


class Scene:
    """A scene file (YAML), a model (OBJ, glTF, PLY, ...) with its generated scene, YAML text, or the
    lecture's sphere grid; with the overrides set on it so far."""

    def __init__(self, document):
        self._doc = document

    @classmethod
    def load(cls, path):
        """A scene file (.yaml) or a model (.obj, .gltf, .glb, .ply, .stl, .dae, .fbx, .3ds,
        .off; framed and lit)."""
        return cls(_illum.SceneDocument.open(str(path)))

    @classmethod
    def from_string(cls, yaml, name="scene.yaml"):
        """A scene from YAML text; `name` stands for the file in error messages."""
        return cls(_illum.SceneDocument.parse(yaml, name))

    @classmethod
    def lecture(cls):
        """The lecture's sphere grid, built into the library."""
        return cls(_illum.SceneDocument.lecture())

    def set(self, path, value):
        """Sets `path` ("materials.shiny.n", "lights.0.intensity") to `value` as
        `--set path=value` does; raises illum.Error naming the override (the scene stays as
        it was). Returns the scene, for chaining."""
        self._doc.set(path, _yaml(value))
        return self

    @property
    def width(self):
        return self._doc.width

    @property
    def height(self):
        return self._doc.height

    @property
    def samples(self):
        return self._doc.samples

    @property
    def materials(self):
        """The material names."""
        return list(self._doc.materials)

    @property
    def warnings(self):
        """What loading approximated or ignored (OBJ/MTL), "file:line: warning: ..."."""
        return list(self._doc.warnings)

    @property
    def overrides(self):
        """The overrides set so far, "path=value"."""
        return list(self._doc.overrides)

    @property
    def animated(self):
        """True when the scene has an `animation` mapping (docs/animation.md)."""
        return self._doc.animated

    @property
    def duration(self):
        """The animation's length in seconds (0 for a still scene)."""
        return self._doc.duration

    @property
    def fps(self):
        """The animation's frames per second."""
        return self._doc.fps

    @property
    def loop(self):
        """True when the animation repeats: its last frame is not the first one again."""
        return self._doc.loop

    @property
    def frame_count(self):
        """The number of frames (1 for a still scene)."""
        return self._doc.frame_count

    @property
    def animated_paths(self):
        """The keyed values' paths ("lights.0.position"), in the file's order."""
        return list(self._doc.animated_paths)

    def frame_time(self, frame):
        """The time of frame `frame` in seconds: frame / fps (at most the duration)."""
        return self._doc.frame_time(frame)

    def render(self, width=None, height=None, samples=None, threads=0, aov=None, time=None):
        """Renders the scene: a float32 array of shape (height, width, 3). With `aov` (a list
        of ambient, diffuse, specular, reflected, transmitted, normal, depth, s0, n_dot_l,
        samples) a
        dict of arrays instead: "image" and one per AOV. `time`: seconds into the animation,
        in [0, duration] (None: 0)."""
        aovs = [aov] if isinstance(aov, str) else list(aov or [])
        result = self._doc.render(width, height, samples, threads, aovs,
                                  None if time is None else float(time))
        if not aovs:
            return result["image"]
        return {name: result[name] for name in ["image", *aovs]}

    def frames(self, start=None, stop=None, step=None, width=None, height=None, samples=None,
               threads=0, aov=None):
        """The animation's frames, rendered one after the other as they are asked for:
        (time, image) pairs, the image as `render` returns it (an array, or a dict with
        `aov`). `start`, `stop` and `step` pick frame numbers as a slice of
        range(frame_count) does (negative ones count from the end). Each frame shares the
        geometry of the one before where the objects did not move."""
        for k in range(*slice(start, stop, step).indices(self.frame_count)):
            t = self.frame_time(k)
            yield t, self.render(width, height, samples, threads, aov, time=t)

    def explain(self, x, y, width=None, height=None, time=None):
        """Pixel (x, y) explained, as `illum explain --json`: a dict. The pixel is of an image
        of the scene's size, or of width x height (as rendered with those), at `time`
        seconds (None: 0)."""
        return _json.loads(self._doc.explain_json(x, y, width, height,
                                                  None if time is None else float(time)))

    def explain_text(self, x, y, width=None, height=None, time=None, lang="en"):
        """Pixel (x, y) explained in the lecture's notation, as `illum explain` prints it, in
        `lang`: "en" or "pt" (European Portuguese)."""
        return self._doc.explain_text(x, y, width, height, None if time is None else float(time),
                                      lang)


# `illum eval` flags as probe-file keys.
_MATERIAL_KEYS = {"ka": "ka", "kd": "kd", "ks": "ks", "n": "n", "od": "color",
                  "os": "specular_color", "color": "color", "specular_color": "specular_color"}


def eval(probe=None, *, point=None, points=None, normal=None, viewer=None,
         viewer_direction=None, light=None, lights=None, light_direction=None, ia=None, ip=None,
         specular=None, attenuation=None, kc=None, kl=None, kq=None, **material):
    """`illum eval`: the model at points given by hand, as `illum eval --json` prints it.

    Either a probe (a dict, or YAML/JSON text, as probe files are: docs/model.md), or the
    flags of `illum eval` as keywords: point (or points), normal, viewer or viewer_direction,
    light (or lights) and light_direction, ka, kd, ks, n, od, os, ia, ip, specular
    ("phong"/"blinn"), attenuation with kc, kl, kq."""
    if probe is not None:
        text = probe if isinstance(probe, str) else _json.dumps(probe)
        return _json.loads(_illum.evaluate_probe(text, "probe"))
    unknown = set(material) - set(_MATERIAL_KEYS)
    if unknown:
        raise TypeError(f"eval() got unexpected keyword arguments {sorted(unknown)}")
    p = {}
    pts = points if points is not None else ([point] if point is not None else [])
    p["points"] = [list(x) for x in pts]
    if normal is not None:
        p["normal"] = list(normal)
    p["material"] = {_MATERIAL_KEYS[k]: v for k, v in material.items() if v is not None}
    if ia is not None:
        p["ambient"] = ia
    positions = lights if lights is not None else ([light] if light is not None else [])
    directions = light_direction if light_direction is not None else []
    if directions and not isinstance(directions[0], (list, tuple)):
        directions = [directions]
    intensities = ip if isinstance(ip, (list, tuple)) and ip and isinstance(ip[0], (list, tuple)) \
        else None
    out_lights = []
    for position in positions:
        entry = {"type": "point", "position": list(position)}
        if attenuation is not None:
            entry["attenuation"] = attenuation
        for key, value in (("kc", kc), ("kl", kl), ("kq", kq)):
            if value is not None:
                entry[key] = value
        out_lights.append(entry)
    out_lights += [{"type": "directional", "direction": list(d)} for d in directions]
    for i, entry in enumerate(out_lights):
        if intensities is not None:
            entry["intensity"] = intensities[i]
        elif ip is not None:
            entry["intensity"] = ip
    p["lights"] = out_lights
    if viewer is not None:
        p["viewer"] = {"position": list(viewer)}
    elif viewer_direction is not None:
        p["viewer"] = {"direction": list(viewer_direction)}
    if specular is not None:
        p["model"] = {"specular": specular}
    return _json.loads(_illum.evaluate_probe(_json.dumps(p), "illum.eval()"))
