// SPDX-License-Identifier: Apache-2.0
#pragma once

// Scenes that change with time (docs/animation.md): a scene file whose numbers, vectors and
// colours (and, stepwise, the model's switches) may be keyframed,
//
//     position: {keys: [[0, [-6, 4, 0]], [1, [6, 4, 0]]], interpolation: linear}
//
// under `animation: {duration: SECONDS, fps: N}`. The file is read once; the scene at a time
// t is the file with every keyed value replaced by its value at t, read by the same reader
// as a still scene, so that it is validated the same way and its errors point at the keys.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "illum/scene/scene_description.h"
#include "illum/util/enum_names.h"

namespace illum {

/// How a keyed value goes from one key to the next (docs/animation.md, "Interpolation").
enum class Interpolation {
    linear,  ///< straight from key to key
    smooth,  ///< monotone cubic Hermite: C¹, no overshoot, easing in and out at the ends
    step,    ///< the last key's value until the next key (the only one for names and flags)
};
template <>
struct EnumNames<Interpolation> {
    static constexpr std::array<EnumName<Interpolation>, 3> kTable = {
        {{Interpolation::linear, "linear"},
         {Interpolation::smooth, "smooth"},
         {Interpolation::step, "step"}}};
};

/// The `animation` mapping: frames at t_k = k / fps for k = 0 … frameCount() − 1, every t_k
/// within [0, duration], both ends where duration·fps is whole; with `loop`, the frame at
/// `duration` (the first again) is left out, so that the sequence repeats without a doubled
/// frame.
struct AnimationSettings {
    double duration = 0.0;  ///< seconds; key times are in seconds too
    double fps = 24.0;
    bool loop = false;

    int frameCount() const;
    /// The time of frame `k`: k / fps.
    double timeOf(int frame) const { return static_cast<double>(frame) / fps; }
};

/// One keyed value at a given time (the interpolation module, for tests and the viewer):
/// `times` strictly increasing, `values` one list of numbers per key (all the same length).
std::vector<double> interpolate(Interpolation interpolation, const std::vector<double>& times,
                                const std::vector<std::vector<double>>& values, double t);

/// A scene file read once, whose scene can be taken at any time. Immutable after loading
/// and safe to share between threads.
class AnimatedScene {
  public:
    /// Reads a scene file, applying `overrides` ("path=value", a value may be keys) in order;
    /// every key value is checked where it stands, with file:line:col.
    static AnimatedScene fromFile(const std::string& path,
                                  const std::vector<std::string>& overrides = {});
    /// The same from text; `name` stands for the file in diagnostics.
    static AnimatedScene fromString(const std::string& text, const std::string& name,
                                    const std::vector<std::string>& overrides = {});
    /// Generated `defaults` under an overlay file, as loadSceneWithDefaults merges them.
    /// `readBefore`: a file already read that the scene uses (the model the defaults were
    /// generated from), kept for the scene's lifetime so that its reads take it from the file
    /// cache instead of reading the file again.
    static AnimatedScene withDefaults(const std::string& defaults, const std::string& defaultsName,
                                      const std::string& overlayPath,
                                      const std::vector<std::string>& overrides = {},
                                      std::shared_ptr<const void> readBefore = nullptr);

    /// True when the file has an `animation` mapping.
    bool animated() const;
    /// The animation's settings (a still scene: duration 0, one frame).
    const AnimationSettings& animation() const;
    /// The keyed values' paths ("lights.0.position"), in the file's order.
    std::vector<std::string> animatedPaths() const;
    /// The scene at `time` seconds (in [0, duration]; outside it, an Error). Objects with a
    /// keyed value are marked ObjectDescription::dynamic. An error only a time in between
    /// keys can meet (look_at reaching eye, say) names the time.
    SceneDescription at(double time) const;
    /// The scene's YAML with the overrides applied, keys kept and relative paths made
    /// absolute (exportSceneString's text).
    std::string exportText() const;

    struct Impl;  ///< opaque: the tree and its keyed values
    explicit AnimatedScene(std::shared_ptr<const Impl> impl);

  private:
    std::shared_ptr<const Impl> impl_;
};

}  // namespace illum
