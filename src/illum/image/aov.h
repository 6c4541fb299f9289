// SPDX-License-Identifier: Apache-2.0
#pragma once

// The per-term images (AOVs) a render can make besides the colour, and their names.

#include <array>
#include <optional>
#include <string_view>

#include "illum/util/enum_names.h"

namespace illum {

/// Per-term images (AOVs). ambient + diffuse + specular + reflected + transmitted is the image
/// before depth cueing; `normal` is N facing the viewer; `depth` the distance along the view
/// axis (radial under radial depth cueing); `s0` the depth-cue scale; `n_dot_l` N·L of the
/// first light; reflected and transmitted kr·I(reflected) and kt·Tc·I(transmitted). Misses
/// give 0 (s0: 0 under depth cueing, else 1). `samples` is the number of samples the pixel
/// averages (varying under adaptive sampling).
enum class Aov {
    ambient,
    diffuse,
    specular,
    reflected,
    transmitted,
    normal,
    depth,
    s0,
    nDotL,
    samples
};

/// The AOVs' names in flags, file names, EXR layers and the viewer: ambient, …, samples.
template <>
struct EnumNames<Aov> {
    static constexpr std::array<EnumName<Aov>, 10> kTable = {{{Aov::ambient, "ambient"},
                                                              {Aov::diffuse, "diffuse"},
                                                              {Aov::specular, "specular"},
                                                              {Aov::reflected, "reflected"},
                                                              {Aov::transmitted, "transmitted"},
                                                              {Aov::normal, "normal"},
                                                              {Aov::depth, "depth"},
                                                              {Aov::s0, "s0"},
                                                              {Aov::nDotL, "n_dot_l"},
                                                              {Aov::samples, "samples"}}};
};

/// Every AOV, in the enum's order.
inline constexpr std::array<Aov, 10> kAllAovs = [] {
    std::array<Aov, 10> all{};
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = EnumNames<Aov>::kTable[i].value;
    return all;
}();

/// The AOV's name (a NUL-terminated literal from the table).
inline const char* aovName(Aov aov) { return nameOf(aov).data(); }
/// The AOV called `name`, if any.
inline std::optional<Aov> parseAov(std::string_view name) { return enumFromName<Aov>(name); }

}  // namespace illum
