// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as `--set` overrides (one per line) on the lecture's sphere
// grid, then built; errors must name the override.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "illum/io/scene_yaml.h"
#include "illum/scene/scene.h"
#include "illum/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> overrides;
    std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string line; std::getline(lines, line) && overrides.size() < 16;)
        overrides.push_back(line);
    try {
        const illum::Scene scene(
            illum::loadSceneString(illum::defaultSceneText(), "phong-grid.yaml", overrides));
    } catch (const illum::Error& e) {
        // Only the overrides can be wrong; the grid itself is valid.
        if (!illum::isOverrideError(e) && e.location().file != "phong-grid.yaml") std::abort();
    }
    return 0;
}
