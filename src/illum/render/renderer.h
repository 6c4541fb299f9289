#pragma once

// Rendering a built scene into a linear float image: primary rays in Embree packets, tiles in
// parallel on oneTBB. The image is the same, bit for bit, for any thread count.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "illum/render/image.h"
#include "illum/scene/scene.h"

namespace illum {

/// Per-term images (AOVs). ambient + diffuse + specular + reflected + transmitted is the image
/// before depth cueing; `normal` is N facing the viewer; `depth` the distance along the view
/// axis (radial under radial depth cueing); `s0` the depth-cue scale; `n_dot_l` N·L of the
/// first light; reflected and transmitted kr·I(reflected) and kt·Tc·I(transmitted). Misses
/// give 0 (s0: 0 under depth cueing, else 1).
enum class Aov { ambient, diffuse, specular, reflected, transmitted, normal, depth, s0, nDotL };

/// Every AOV, in the enum's order.
inline constexpr std::array<Aov, 9> kAllAovs = {Aov::ambient,   Aov::diffuse,     Aov::specular,
                                                Aov::reflected, Aov::transmitted, Aov::normal,
                                                Aov::depth,     Aov::s0,          Aov::nDotL};

/// The AOV's name in flags and file names: ambient, …, n_dot_l.
const char* aovName(Aov aov);
/// The AOV called `name`, if any.
std::optional<Aov> parseAov(std::string_view name);

struct RenderOptions {
    int threads = 0;  ///< 0: every core
    /// Called now and then with the fraction done, from any thread (calls are serialised).
    std::function<void(double)> progress;
    /// Set to true from elsewhere to stop early; render() then throws Error("interrupted").
    const std::atomic<bool>* cancel = nullptr;
    /// Per-term images to make besides the colour (see renderInto).
    std::vector<Aov> aovs;
    /// The image size and samples per pixel, instead of the scene's output settings (a
    /// viewer's preview, a library caller's size); checked like the scene's.
    std::optional<int> width, height, samples;
};

struct RenderStats {
    double seconds = 0.0;
    std::uint64_t primaryRays = 0;
    std::uint64_t shadowRays = 0;
};

/// Renders `scene` at its output settings (width, height, samples).
Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

/// The same into `image`, reusing its memory when it already has the right size (a viewer or
/// a benchmark rendering frame after frame). With options.aovs, `aovImages` receives one image
/// per AOV, in that order, filtered like the colour (scalar AOVs in all three channels).
void renderInto(const Scene& scene, Image& image, const RenderOptions& options = {},
                RenderStats* stats = nullptr, std::vector<Image>* aovImages = nullptr);

}  // namespace illum
