// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as an MTL library.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "illum/io/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<illum::ObjMaterial> materials;
    std::vector<illum::Warning> warnings;
    try {
        illum::readMtlString(text, "fuzz.mtl", "/nonexistent", materials, warnings);
    } catch (const illum::Error&) {
    }
    return 0;
}
