// SPDX-License-Identifier: Apache-2.0
#include "illum/output/image_io.h"
#include "illum/io/pfm_reader.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/render/tile_rows.h"
#include "illum/util/error.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "illum/testing/png.h"

namespace illum {
namespace {

Image gradient() {
    Image image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            float* p = image.at(x, y);
            p[0] = 0.25f * static_cast<float>(x);  // 0 … 1
            p[1] = 0.5f * static_cast<float>(y);   // 0 … 1
            p[2] = x == 4 ? 3.0f : -1.0f;          // out of range: clamped in 8 bits only
        }
    return image;
}

std::string temp(const std::string& name) { return ::testing::TempDir() + name; }

TEST(ImageIo, SrgbEncodingRoundsTheTransferFunction) {
    // Computed here from IEC 61966-2-1: 12.92c below 0.0031308, else 1.055c^(1/2.4) − 0.055.
    Image image(6, 1);
    const float values[6] = {0.0f, 0.001f, 0.0031308f, 0.18f, 0.5f, 0.999f};
    for (int i = 0; i < 6; ++i)
        image.at(i, 0)[0] = image.at(i, 0)[1] = image.at(i, 0)[2] = values[i];
    const auto rgb = toRgb8(image, Encoding::srgb);
    for (int i = 0; i < 6; ++i) {
        const double c = values[i];
        const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
        EXPECT_EQ(rgb[3 * static_cast<std::size_t>(i)], static_cast<int>(std::lround(255.0 * s)))
            << values[i];
    }
}

TEST(ImageIo, SrgbCodesOfEveryFloatRangeMatchTheFunction) {
    // The encoder's table of float buckets must give exactly round(255·srgb(c)): a float
    // every 1021 bit patterns over (0, 1) (about 30 in each bucket), and the floats either side of
    // each code's threshold.
    std::vector<float> values;
    for (std::uint32_t bits = 1; bits < 0x3F800000u; bits += 1021)
        values.push_back(std::bit_cast<float>(bits));
    for (int v = 1; v <= 255; ++v) {
        const double s = (v - 0.5) / 255.0;
        const auto t =
            static_cast<float>(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
        for (float f = std::nextafter(t, 0.0f), k = 0; k < 3; ++k, f = std::nextafter(f, 1.0f))
            values.push_back(f);
    }
    Image image(static_cast<int>(values.size()), 1);
    for (std::size_t i = 0; i < values.size(); ++i)
        image.pixels[3 * i] = image.pixels[3 * i + 1] = image.pixels[3 * i + 2] = values[i];
    const auto rgb = toRgb8(image, Encoding::srgb);
    int wrong = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double c = values[i];
        const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
        const long expected = std::lround(255.0 * s);
        // Exactly halfway (to double precision) either rounding is the function's.
        if (std::abs(255.0 * s - std::floor(255.0 * s) - 0.5) < 1e-9) continue;
        if (rgb[3 * i] != expected && ++wrong < 5)
            ADD_FAILURE() << values[i] << " → " << int(rgb[3 * i]);
    }
    EXPECT_EQ(wrong, 0);
}

TEST(ImageIo, LinearCodesOfAWholeImageAreThoseOfOneValue) {
    // toRgb8's loop over a row (vectorised) against toByte's one value, for every kind of
    // float: NaN, the infinities, zero's two signs, subnormals, values either side of each
    // code's half step, and past 1.
    std::vector<float> values = {std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(),
                                 0.0f,
                                 -0.0f,
                                 std::numeric_limits<float>::denorm_min(),
                                 std::nextafter(1.0f, 0.0f),
                                 1.0f,
                                 2.5f,
                                 -1e-30f};
    for (int v = 0; v < 256; ++v) {
        const float half = (static_cast<float>(v) + 0.5f) / 255.0f;
        values.insert(values.end(), {std::nextafter(half, 0.0f), half, std::nextafter(half, 1.0f)});
    }
    Image image(static_cast<int>(values.size()), 1);
    for (std::size_t i = 0; i < values.size(); ++i)
        image.pixels[3 * i] = image.pixels[3 * i + 1] = image.pixels[3 * i + 2] = values[i];
    const auto rgb = toRgb8(image, Encoding::linear);
    for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_EQ(int(rgb[3 * i]), int(toByte(values[i], Encoding::linear))) << values[i];
    EXPECT_EQ(rgb[0], 0);        // NaN
    EXPECT_EQ(rgb[3], 255);      // +inf
    EXPECT_EQ(rgb[6], 0);        // −inf
    EXPECT_EQ(rgb[3 * 6], 255);  // just below 1: 254.99997 + 0.5
}

TEST(ImageIo, LinearEncodingClampsAndScales) {
    const auto rgb = toRgb8(gradient(), Encoding::linear);
    EXPECT_EQ(rgb[0], 0);    // (0, 0)
    EXPECT_EQ(rgb[3], 64);   // 0.25·255 = 63.75
    EXPECT_EQ(rgb[6], 128);  // 127.5 rounds up
    EXPECT_EQ(rgb[12], 255);
    EXPECT_EQ(rgb[2], 0);     // −1 → 0
    EXPECT_EQ(rgb[14], 255);  // 3 → 255
}

TEST(ImageIo, Png8BytesRefusesAnRgbBufferOfTheWrongSize) {
    // The encoder copies row by row from the buffer: one short of 2×2 is refused, not read
    // past; the right size encodes.
    EXPECT_THROW(png8Bytes(std::vector<std::uint8_t>(11, 0), 2, 2, true), Error);
    EXPECT_THROW(png8Bytes(std::vector<std::uint8_t>(13, 0), 2, 2, true), Error);
    EXPECT_THROW(png8Bytes({}, 0, 0, true), Error);
    const std::string png = png8Bytes(std::vector<std::uint8_t>(12, 200), 2, 2, true);
    EXPECT_EQ(png.substr(1, 3), "PNG");
}

std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ImageIo, PngEncodedBesideTheRenderIsThePngWrittenAfterIt) {
    // `illum render`'s way: tiles top to bottom, the rows encoded on a thread as they are
    // final. 331 × 205 at 4 spp: tiles cut by both edges, a render long enough that rows read
    // too early would be read (one render thread, so that the encoder has a core of its own).
    // The bytes are writeImage's, and writeFileBytes writes them.
    const Scene scene(
        loadSceneString(defaultSceneText(), "phong-grid.yaml",
                        {"output.width=331", "output.height=205", "output.samples=4"}));
    const Image after = render(scene);
    const std::string expected = temp("beside-expected.png"), got = temp("beside-got.png");
    writeImage(after, expected, Encoding::srgb);
    // What a row read too early would hold instead of the render's.
    Image image(331, 205);
    std::fill(image.pixels.begin(), image.pixels.end(), 0.5f);
    TileRowsInOrder rows(331, 205);
    RenderOptions options;
    options.threads = 1;
    options.nextTile = [&] { return rows.nextTile(); };
    options.tileDone = [&](int tile) { rows.tileDone(tile); };
    std::string bytes;
    std::exception_ptr error;
    std::thread encoder([&] {
        try {
            bytes = pngBytesAsRendered(image, Encoding::srgb,
                                       [&](int y) { return rows.waitForRow(y); });
        } catch (...) {
            error = std::current_exception();
        }
    });
    renderInto(scene, image, options);
    encoder.join();
    ASSERT_FALSE(error);
    EXPECT_EQ(bytes, fileBytes(expected));
    writeFileBytes(got, bytes);
    EXPECT_EQ(fileBytes(got), fileBytes(expected));
}

TEST(ImageIo, PngEncodedBesideAStoppedRenderThrows) {
    // Rows 0 and 1 final, then the render stops.
    EXPECT_THROW((void)pngBytesAsRendered(gradient(), Encoding::srgb, [](int y) { return y < 2; }),
                 Error);
}

TEST(ImageIo, PfmHoldsTheFloatsAsComputed) {
    const Image image = gradient();
    writeImage(image, temp("g.pfm"), Encoding::srgb);
    const Image back = readPfm(temp("g.pfm"));
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_TRUE(back.pixels == image.pixels);  // unclamped, bit for bit
}

TEST(ImageIo, ExrHoldsTheFloatsAsComputed) {
    const Image image = gradient();
    writeImage(image, temp("g.exr"), Encoding::srgb);
    Imf::InputFile file(temp("g.exr").c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ASSERT_EQ(window.max.x - window.min.x + 1, 5);
    ASSERT_EQ(window.max.y - window.min.y + 1, 3);
    std::vector<float> r(15);
    std::vector<float> b(15);
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(r.data()), sizeof(float),
                                 5 * sizeof(float)));
    frame.insert("B", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(b.data()), sizeof(float),
                                 5 * sizeof(float)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    EXPECT_FLOAT_EQ(r[2], 0.5f);
    EXPECT_FLOAT_EQ(b[4], 3.0f);
    EXPECT_FLOAT_EQ(b[0], -1.0f);
}

TEST(ImageIo, PngIsEightBitRgb) {
    writeImage(gradient(), temp("g.png"), Encoding::linear);
    const auto png = testing::readPng(temp("g.png"));
    EXPECT_EQ(png.width, 5);
    EXPECT_EQ(png.height, 3);
    EXPECT_EQ(png.rgb[3], 64);
    EXPECT_EQ(png.rgb[16], 128);  // (0, 1): G = 0.5
}

TEST(ImageIo, UnknownExtensionIsAnError) {
    EXPECT_THROW(writeImage(gradient(), temp("g.jpg"), Encoding::srgb), Error);
    EXPECT_FALSE(std::filesystem::exists(temp("g.jpg")));
}

TEST(ImageIo, FailedWriteLeavesNothingAndKeepsThePreviousFile) {
    // The target is a directory: the rename fails, the temporary file is removed, the
    // directory stays.
    const std::string dir = temp("taken.png");
    std::filesystem::create_directories(dir);
    EXPECT_THROW(writeImage(gradient(), dir, Encoding::srgb), Error);
    EXPECT_TRUE(std::filesystem::is_directory(dir));
    for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir()))
        EXPECT_EQ(entry.path().filename().string().find(".taken.png.tmp"), std::string::npos);
    // A folder that does not exist: an error, no file.
    EXPECT_THROW(writeImage(gradient(), temp("missing/out.png"), Encoding::srgb), Error);
}

}  // namespace
}  // namespace illum
