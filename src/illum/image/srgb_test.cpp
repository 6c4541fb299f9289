// SPDX-License-Identifier: Apache-2.0
// toBytes (16 values at a time in the float lanes) against toByte one value at a time.
#include "illum/image/srgb.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace illum {
namespace {

TEST(Srgb, ToBytesIsToByteValueByValue) {
    // Below 0, above 1, NaN, infinities, the code boundaries' neighbourhoods; 53 values, so that
    // the last 5 take the scalar tail.
    std::vector<float> values = {-1.0f,
                                 -0.0f,
                                 0.0f,
                                 1.0f,
                                 2.0f,
                                 std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity()};
    for (int i = 0; values.size() < 53; ++i)
        values.push_back(static_cast<float>(i) / 40.0f + (i % 2 == 0 ? 0.5f : -0.5f) / 255.0f);
    for (const Encoding encoding : {Encoding::linear, Encoding::srgb}) {
        std::vector<std::uint8_t> bytes(values.size());
        toBytes(values.data(), values.size(), encoding, bytes.data());
        for (std::size_t i = 0; i < values.size(); ++i)
            EXPECT_EQ(bytes[i], toByte(values[i], encoding)) << "value " << values[i];
    }
}

}  // namespace
}  // namespace illum
