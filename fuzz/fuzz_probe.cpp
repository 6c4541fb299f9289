// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: any bytes as an `illum eval` probe file, evaluated (sweeps included).
#include <cstddef>
#include <cstdint>
#include <string>

#include "illum/io/probe_yaml.h"
#include "illum/output/breakdown_json.h"
#include "illum/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const illum::Probe probe = illum::loadProbeString(text, "fuzz.yaml");
        if (probe.sweep && probe.sweep->samples > 10000) return 0;  // time, not a finding
        (void)illum::dumpJson(illum::probeJson(probe));
    } catch (const illum::Error&) {
    }
    return 0;
}
