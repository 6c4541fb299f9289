// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as an OBJ file (and the normals it then needs); must end in a
// model or an illum::Error, never a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "illum/io/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        illum::ObjModel model = illum::readObjString(text, "fuzz.obj", "/nonexistent");
        illum::computeNormals(model.mesh, 60.0);
    } catch (const illum::Error&) {
    }
    return 0;
}
