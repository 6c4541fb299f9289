// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a scene file, built and rendered at 8×6 (so that shading
// sees whatever the loader accepted); no output pixel may be NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        illum::SceneDescription d = illum::loadSceneString(text, "fuzz.yaml");
        d.output.samples = 1;
        d.maxDepth = std::min(d.maxDepth, 3);
        const illum::Scene scene(std::move(d));
        illum::RenderOptions options;
        options.width = 8;
        options.height = 6;
        options.threads = 1;
        const illum::Image image = illum::render(scene, options);
        for (float v : image.pixels)
            if (std::isnan(v)) std::abort();  // a NaN reached an output pixel
    } catch (const illum::Error&) {
    }
    return 0;
}
