// SPDX-License-Identifier: Apache-2.0
#pragma once

// The one include for programs that use illum as a library (docs/library.md): load a scene
// file (or an OBJ model, or text), change values by path as `--set` does, render to float
// images with per-term images, explain a pixel, evaluate the model at points. Errors are
// illum::Error exceptions carrying file:line:col. Nothing here exposes Embree, oneTBB or
// yaml-cpp; glm's vectors are the only third-party types (through illum/math/vec.h).
//
//   illum::SceneDocument scene = illum::SceneDocument::lecture();
//   scene.set("materials.n27-ks050.n", "200");
//   illum::Rendering r = scene.render({.width = 960, .height = 540});
//   std::string why = scene.explainText(1256, 836);

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "illum/math/vec.h"
#include "illum/shading/optics.h"
#include "illum/shading/terms.h"
#include "illum/util/error.h"
#include "illum/version.h"

namespace illum {

class Scene;
class SceneDocument;
namespace detail {
/// The built scene behind a document (in-tree users: the viewer's server).
const Scene& sceneOf(const SceneDocument& document);
/// The built scene at `time` seconds (in [0, duration()], else Error): sceneOf at 0, else a
/// frame built sharing the geometry of the last one built for this document.
std::shared_ptr<const Scene> sceneAt(const SceneDocument& document, double time);
}  // namespace detail

/// Linear RGB floats (depth cueing included, unclamped), three per pixel, rows from the top.
/// The pixels are the renderer's own buffer, shared (copies of a FloatImage share them; a
/// NumPy array from the Python module keeps them alive without copying).
struct FloatImage {
    int width = 0;
    int height = 0;
    std::shared_ptr<float[]> pixels;  ///< width·height·3 floats

    std::size_t size() const {
        return 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    const float* data() const { return pixels.get(); }
    const float* at(int x, int y) const {
        return pixels.get() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                   static_cast<std::size_t>(x));
    }
};

/// What to render; unset sizes take the scene's `output`.
struct RenderSettings {
    std::optional<int> width;
    std::optional<int> height;
    std::optional<int> samples;  ///< a square k·k
    int threads = 0;             ///< 0: every core; the image is the same for any count
    /// Per-term images: ambient, diffuse, specular, reflected, transmitted, normal, depth, s0,
    /// n_dot_l (as `illum render --aov`).
    std::vector<std::string> aovs;
    /// Seconds into the scene's animation, in [0, duration()] (else Error); absent: 0.
    std::optional<double> time;
};

struct Rendering {
    FloatImage image;
    std::vector<std::pair<std::string, FloatImage>> aovs;  ///< in the order asked for
    double seconds = 0.0;                                  ///< the render alone
};

/// A scene to render and explain: a scene file, an OBJ model with its generated scene, YAML
/// text, or the lecture's sphere grid, with the overrides set on it so far. Copies share the
/// built scene; `set` gives the document a new one. A scene file with an `animation` mapping
/// and keyed values (docs/animation.md) is read once and rendered at any time in it.
class SceneDocument {
  public:
    /// A scene file (.yaml) or an OBJ model (.obj, framed and lit as `illum render model.obj`).
    static SceneDocument open(const std::string& path);
    /// A scene from YAML text; `name` stands for the file in error messages.
    static SceneDocument parse(const std::string& yaml, const std::string& name = "scene.yaml");
    /// The lecture's sphere grid (examples/lecture/phong-grid.yaml), built into the library.
    static SceneDocument lecture();

    /// Sets the value at `path` ("materials.shiny.n", "lights.0.intensity", "camera.eye") to
    /// `value`, YAML text ("200", "[1, 0, 0]"), exactly as `--set path=value`. On a bad path or
    /// value throws Error naming the override, and the document stays as it was.
    void set(const std::string& path, const std::string& value);
    /// The overrides set so far, "path=value", in order.
    const std::vector<std::string>& overrides() const;
    /// The same source with exactly `overrides` ("path=value", in order) instead of this
    /// document's: a viewer's current edits. The built geometry is shared, not built again,
    /// where the objects stay as they are (edits of materials, lights, the model, the camera
    /// or the output); throws Error as `set` does.
    SceneDocument withOverrides(std::vector<std::string> overrides) const;
    /// The scene file with the overrides applied, as YAML that `illum render` renders to the
    /// same image from wherever it is saved (mesh and texture paths made absolute); keyed
    /// values keep their keys (an override of a keyed value is the constant it set).
    std::string yaml() const;
    /// True when this document and `other` share one built geometry.
    bool sharesGeometryWith(const SceneDocument& other) const;

    int width() const;    ///< the scene's output.width
    int height() const;   ///< the scene's output.height
    int samples() const;  ///< the scene's output.samples
    std::vector<std::string> materialNames() const;
    /// What loading approximated or ignored (OBJ/MTL), "file:line: warning: ...".
    std::vector<std::string> warnings() const;

    /// True when the scene has an `animation` mapping (its values may be keyed over time).
    bool animated() const;
    /// The animation's length in seconds (0 for a still scene).
    double duration() const;
    /// The animation's frames per second (a still scene: the default, 24).
    double fps() const;
    /// True when the animation repeats (`loop: true`): its end is its start again.
    bool loops() const;
    /// The number of frames: round(duration·fps) + 1, or without the repeated last one when
    /// the animation loops; a still scene has one.
    int frameCount() const;
    /// The time of frame `frame` (0 ≤ frame < frameCount(), else Error): frame / fps, at most
    /// duration().
    double frameTime(int frame) const;
    /// The paths of the keyed values ("lights.0.position"), in the file's order.
    std::vector<std::string> animatedPaths() const;

    /// Renders the scene; the same floats as `illum render` writes to a .pfm.
    Rendering render(const RenderSettings& settings = {}) const;
    /// Pixel (x, y) explained as `illum explain` prints it, of an image of the scene's output
    /// size or of `width` × `height` (as rendered with those), at `time` seconds (absent: 0;
    /// as RenderSettings::time), in `language`: "en" or "pt" (European Portuguese; else Error).
    std::string explainText(int x, int y, std::optional<int> width = {},
                            std::optional<int> height = {}, std::optional<double> time = {},
                            const std::string& language = "en") const;
    /// The same as `illum explain --json`.
    std::string explainJson(int x, int y, std::optional<int> width = {},
                            std::optional<int> height = {}, std::optional<double> time = {}) const;

  private:
    friend const Scene& detail::sceneOf(const SceneDocument&);
    friend std::shared_ptr<const Scene> detail::sceneAt(const SceneDocument&, double);
    struct State;
    explicit SceneDocument(std::shared_ptr<const State> state);
    std::shared_ptr<const State> state_;
};

/// `illum eval` with a probe (YAML or JSON text, docs/model.md "Probe files"): the JSON
/// `illum eval --json` prints for it (a sweep's samples and maxima where it has one).
std::string evaluateProbe(const std::string& probe, const std::string& name = "probe.yaml");

}  // namespace illum
