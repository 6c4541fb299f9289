// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as a scene file, read as `illum render` reads it (keys and all,
// AnimatedScene), built and rendered at 8×6 at time 0 (so that shading sees whatever the
// loader accepted); no output pixel may be NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "illum/io/animated_scene.h"
#include "illum/render/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        illum::SceneDescription d = illum::AnimatedScene::fromString(text, "fuzz.yaml").at(0.0);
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
