// SPDX-License-Identifier: Apache-2.0
#include "illum/output/image_io.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>
#include <spng.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "illum/util/atomic_file.h"
#include "illum/util/error.h"

namespace illum {

namespace {

namespace fs = std::filesystem;

void writeBytes(const std::string& path, const void* data, std::size_t size,
                const std::string& target) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        throw Error(SourceLocation{target, 0, 0}, "cannot write: " + std::string(strerror(errno)));
    const std::size_t written = std::fwrite(data, 1, size, f);
    const bool ok = written == size && std::fflush(f) == 0;
    if (std::fclose(f) != 0 || !ok)
        throw Error(SourceLocation{target, 0, 0}, "cannot write: disk full?");
}

// The PNG file's bytes, from malloc (spng's buffer), its rows written into `row` by
// `rowAt(y, row)` one at a time (3 bytes a pixel).
template <typename RowAt>
std::unique_ptr<void, decltype(&std::free)> encodePngRows(int width, int height, bool srgb,
                                                          std::size_t& length, bool fast,
                                                          RowAt&& rowAt) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            spng_ctx_free);
    if (!ctx) throw Error("cannot create a PNG encoder");
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    // Rendered images are smooth and mostly flat: fast zlib levels lose little size. One
    // filter (up) rather than spng's choice of sub or up row by row: the choice tries both,
    // much of the encoding's time, for files a few % smaller (measured in bench/). `fast` (a
    // viewer's live frames): zlib's fastest level, no filtering.
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, fast ? 1 : 2);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE,
                    fast ? SPNG_DISABLE_FILTERING : SPNG_FILTER_CHOICE_UP);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(width);
    ihdr.height = static_cast<std::uint32_t>(height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx.get(), &ihdr);
    if (srgb) spng_set_srgb(ctx.get(), 0);  // perceptual intent
    int err = spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG,
                                SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE);
    const std::size_t rowBytes = 3 * static_cast<std::size_t>(width);
    std::vector<std::uint8_t> row(rowBytes);
    for (int y = 0; y < height && !err; ++y) {
        rowAt(y, row.data());
        err = spng_encode_row(ctx.get(), row.data(), rowBytes);
        if (err == SPNG_EOI && y == height - 1) err = 0;  // the last row: the PNG is finished
    }
    if (err) throw Error(fmt::format("PNG encoding failed: {}", spng_strerror(err)));
    void* png = spng_get_png_buffer(ctx.get(), &length, &err);
    if (!png || err) throw Error(fmt::format("PNG encoding failed: {}", spng_strerror(err)));
    return {png, std::free};
}

std::unique_ptr<void, decltype(&std::free)> encodePngBuffer(const std::vector<std::uint8_t>& rgb,
                                                            int width, int height, bool srgb,
                                                            std::size_t& length,
                                                            bool fast = false) {
    const std::size_t rowBytes = 3 * static_cast<std::size_t>(width);
    if (width < 1 || height < 1 || rgb.size() != rowBytes * static_cast<std::size_t>(height))
        throw Error(fmt::format("PNG encoding failed: {} bytes for a {}x{} RGB image", rgb.size(),
                                width, height));
    return encodePngRows(width, height, srgb, length, fast, [&](int y, std::uint8_t* row) {
        std::memcpy(row, rgb.data() + static_cast<std::size_t>(y) * rowBytes, rowBytes);
    });
}

// An image's PNG, each row converted to 8 bits as the encoder takes it (no 8-bit copy of the
// whole image: at 1920×1080 that copy's 6 MB of fresh pages cost more than the conversion),
// after `ready(y)` (true) says it may be read.
template <typename Ready>
std::unique_ptr<void, decltype(&std::free)> encodeImagePng(const Image& image, Encoding encoding,
                                                           std::size_t& length, bool fast,
                                                           Ready&& ready) {
    const std::size_t channels = 3 * static_cast<std::size_t>(image.width);
    return encodePngRows(image.width, image.height, encoding == Encoding::srgb, length, fast,
                         [&](int y, std::uint8_t* row) {
                             if (!ready(y)) throw Error("interrupted");
                             toBytes(image.at(0, y), channels, encoding, row);
                         });
}

std::unique_ptr<void, decltype(&std::free)> encodeImagePng(const Image& image, Encoding encoding,
                                                           std::size_t& length, bool fast) {
    return encodeImagePng(image, encoding, length, fast, [](int) { return true; });
}

void encodePng(const std::vector<std::uint8_t>& rgb, int width, int height, bool srgb,
               const std::string& path, const std::string& target, bool fast = false) {
    std::size_t length = 0;
    const auto png = encodePngBuffer(rgb, width, height, srgb, length, fast);
    writeBytes(path, png.get(), length, target);
}

void writePng(const Image& image, const std::string& path, Encoding encoding,
              const std::string& target, bool fast) {
    std::size_t length = 0;
    const auto png = encodeImagePng(image, encoding, length, fast);
    writeBytes(path, png.get(), length, target);
}

// One EXR file with a layer per entry ("" for the plain R, G, B channels).
void writeExrFile(const std::vector<std::pair<std::string, const Image*>>& layers,
                  const std::string& path, const std::string& target) {
    try {
        const Image& first = *layers.front().second;
        Imf::Header header(first.width, first.height);
        header.compression() = Imf::ZIP_COMPRESSION;
        Imf::FrameBuffer frame;
        for (const auto& [name, image] : layers) {
            if (image->width != first.width || image->height != first.height)
                throw Error("EXR layers must have the same size");
            auto* base = const_cast<char*>(reinterpret_cast<const char*>(image->pixels.data()));
            const std::size_t xStride = 3 * sizeof(float);
            const std::size_t yStride = xStride * image->width;
            const char* channels[3] = {"R", "G", "B"};
            for (int c = 0; c < 3; ++c) {
                const std::string channel = name.empty() ? channels[c] : name + "." + channels[c];
                header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
                frame.insert(channel,
                             Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
            }
        }
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(first.height);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(SourceLocation{target, 0, 0}, fmt::format("cannot write EXR: {}", e.what()));
    }
}

void writeExr(const Image& image, const std::string& path, const std::string& target) {
    writeExrFile({{"", &image}}, path, target);
}

void writePfm(const Image& image, const std::string& path, const std::string& target) {
    // PFM: "PF", the size, a negative scale for little-endian floats, rows bottom to top,
    // each written from the image itself (a copy of a 4K image would be 100 MB more to fill).
    static_assert(std::endian::native == std::endian::little, "PFM writer assumes little endian");
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        throw Error(SourceLocation{target, 0, 0}, "cannot write: " + std::string(strerror(errno)));
    const std::string header = fmt::format("PF\n{} {}\n-1.0\n", image.width, image.height);
    const std::size_t row = static_cast<std::size_t>(image.width) * 3 * sizeof(float);
    bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size();
    for (int y = image.height - 1; y >= 0 && ok; --y)
        ok = row == 0 || std::fwrite(image.at(0, y), 1, row, f) == row;
    ok = ok && std::fflush(f) == 0;
    if (std::fclose(f) != 0 || !ok)
        throw Error(SourceLocation{target, 0, 0}, "cannot write: disk full?");
}

}  // namespace

ImageFormat imageFormatFor(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png") return ImageFormat::png;
    if (ext == ".exr") return ImageFormat::exr;
    if (ext == ".pfm") return ImageFormat::pfm;
    throw Error(fmt::format("'{}': unknown image format '{}' (use .png, .exr or .pfm)", path, ext));
}

void writeImage(const Image& image, const std::string& path, Encoding encoding, bool fastPng) {
    const ImageFormat format = imageFormatFor(path);
    AtomicFile file(path);
    switch (format) {
        case ImageFormat::png:
            writePng(image, file.temp(), encoding, path, fastPng);
            break;
        case ImageFormat::exr:
            writeExr(image, file.temp(), path);
            break;
        case ImageFormat::pfm:
            writePfm(image, file.temp(), path);
            break;
    }
    file.commit();
}

std::string pngBytesAsRendered(const Image& image, Encoding encoding,
                               const std::function<bool(int)>& waitForRow) {
    std::size_t length = 0;
    const auto png = encodeImagePng(image, encoding, length, false, waitForRow);
    return std::string(static_cast<const char*>(png.get()), length);
}

void writeFileBytes(const std::string& path, const std::string& bytes) {
    AtomicFile file(path);
    writeBytes(file.temp(), bytes.data(), bytes.size(), path);
    file.commit();
}

void writeExrLayers(const std::vector<std::pair<std::string, const Image*>>& layers,
                    const std::string& path) {
    if (layers.empty()) throw Error("no layers to write");
    AtomicFile file(path);
    writeExrFile(layers, file.temp(), path);
    file.commit();
}

void writePng8(const std::vector<std::uint8_t>& rgb, int width, int height, const std::string& path,
               bool srgb) {
    AtomicFile file(path);
    encodePng(rgb, width, height, srgb, file.temp(), path);
    file.commit();
}

std::string png8Bytes(const std::vector<std::uint8_t>& rgb, int width, int height, bool srgb) {
    std::size_t length = 0;
    const auto png = encodePngBuffer(rgb, width, height, srgb, length);
    return std::string(static_cast<const char*>(png.get()), length);
}

std::string pngBytes(const Image& image, Encoding encoding, bool fast) {
    std::size_t length = 0;
    const auto png = encodeImagePng(image, encoding, length, fast);
    return std::string(static_cast<const char*>(png.get()), length);
}

void prepareAovForPng(Aov aov, Image& image, Encoding& encoding) {
    if (aov == Aov::normal) {
        for (float& v : image.pixels) v = 0.5f * (v + 1.0f);
    } else if (aov == Aov::depth || aov == Aov::samples) {
        float farthest = 0.0f;
        for (float v : image.pixels) farthest = std::max(farthest, v);
        if (farthest > 0.0f)
            for (float& v : image.pixels) v /= farthest;
    }
    if (aov == Aov::normal || aov == Aov::depth || aov == Aov::s0 || aov == Aov::nDotL ||
        aov == Aov::samples)
        encoding = Encoding::linear;
}

}  // namespace illum
