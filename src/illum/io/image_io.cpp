#include "illum/io/image_io.h"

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

// Linear values where the 8-bit sRGB code steps from v − 1 to v, for v = 1..255.
const std::array<double, 255>& srgbThresholds() {
    static const std::array<double, 255> thresholds = [] {
        std::array<double, 255> t{};
        for (int v = 1; v <= 255; ++v) {
            const double s = (v - 0.5) / 255.0;  // the sRGB value halfway between codes
            t[v - 1] = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
        }
        return t;
    }();
    return thresholds;
}

std::uint8_t encodeChannel(float value, Encoding encoding, const std::array<double, 255>& t) {
    if (!(value > 0.0f)) return 0;  // also NaN
    if (value >= 1.0f) return 255;
    if (encoding == Encoding::linear) {
        // value is in (0, 1): adding 0.5 and truncating rounds half up, without lround's call.
        const float scaled = value * 255.0f + 0.5f;
        return static_cast<std::uint8_t>(scaled);
    }
    return static_cast<std::uint8_t>(std::upper_bound(t.begin(), t.end(), value) - t.begin());
}

// The sRGB code of every float in (0, 1) by its top bits: floats sharing their bits above the
// 15 lowest get one code, unless a threshold falls among them (−1: search). The same codes as
// encodeChannel, without its search for all but 1 in 128 buckets.
constexpr int kBucketShift = 15;
constexpr std::uint32_t kOneBits = 0x3F800000u;  // 1.0f

const std::vector<std::int16_t>& srgbBuckets() {
    static const std::vector<std::int16_t> buckets = [] {
        const auto& t = srgbThresholds();
        std::vector<std::int16_t> b(kOneBits >> kBucketShift);
        for (std::uint32_t i = 0; i < b.size(); ++i) {
            const auto lo = std::bit_cast<float>(i << kBucketShift);
            const auto hi = std::bit_cast<float>(((i + 1) << kBucketShift) - 1);
            const std::uint8_t a = encodeChannel(lo, Encoding::srgb, t);
            b[i] = a == encodeChannel(hi, Encoding::srgb, t) ? static_cast<std::int16_t>(a)
                                                             : std::int16_t{-1};
        }
        return b;
    }();
    return buckets;
}

std::uint8_t encodeChannelFast(float value, Encoding encoding, const std::array<double, 255>& t,
                               const std::vector<std::int16_t>& buckets) {
    if (encoding == Encoding::srgb && value > 0.0f && value < 1.0f) {
        const std::int16_t code = buckets[std::bit_cast<std::uint32_t>(value) >> kBucketShift];
        if (code >= 0) return static_cast<std::uint8_t>(code);
    }
    return encodeChannel(value, encoding, t);
}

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

// The PNG file's bytes, from malloc (spng's buffer).
std::unique_ptr<void, decltype(&std::free)> encodePngBuffer(const std::vector<std::uint8_t>& rgb,
                                                            int width, int height, bool srgb,
                                                            std::size_t& length,
                                                            bool fast = false) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            spng_ctx_free);
    if (!ctx) throw Error("cannot create a PNG encoder");
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    // Rendered images are smooth and mostly flat: fast zlib levels lose little size.
    // `fast` (a viewer's live frames): zlib's fastest level, no filtering.
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, fast ? 1 : 2);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE,
                    fast ? SPNG_DISABLE_FILTERING : SPNG_FILTER_CHOICE_SUB | SPNG_FILTER_CHOICE_UP);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(width);
    ihdr.height = static_cast<std::uint32_t>(height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx.get(), &ihdr);
    if (srgb) spng_set_srgb(ctx.get(), 0);  // perceptual intent
    int err =
        spng_encode_image(ctx.get(), rgb.data(), rgb.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    if (err) throw Error(fmt::format("PNG encoding failed: {}", spng_strerror(err)));
    void* png = spng_get_png_buffer(ctx.get(), &length, &err);
    if (!png || err) throw Error(fmt::format("PNG encoding failed: {}", spng_strerror(err)));
    return {png, std::free};
}

void encodePng(const std::vector<std::uint8_t>& rgb, int width, int height, bool srgb,
               const std::string& path, const std::string& target) {
    std::size_t length = 0;
    const auto png = encodePngBuffer(rgb, width, height, srgb, length);
    writeBytes(path, png.get(), length, target);
}

void writePng(const Image& image, const std::string& path, Encoding encoding,
              const std::string& target) {
    encodePng(toRgb8(image, encoding), image.width, image.height, encoding == Encoding::srgb, path,
              target);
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
    // PFM: "PF", the size, a negative scale for little-endian floats, rows bottom to top.
    std::string data = fmt::format("PF\n{} {}\n-1.0\n", image.width, image.height);
    const std::size_t header = data.size();
    const std::size_t row = static_cast<std::size_t>(image.width) * 3 * sizeof(float);
    data.resize(header + row * image.height);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(&data[header + row * (image.height - 1 - y)], image.at(0, y), row);
    static_assert(std::endian::native == std::endian::little, "PFM writer assumes little endian");
    writeBytes(path, data.data(), data.size(), target);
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

double srgbEncode(double c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::vector<std::uint8_t> toRgb8(const Image& image, Encoding encoding) {
    std::vector<std::uint8_t> out(image.pixels.size());
    const auto& t = srgbThresholds();
    const auto& buckets = srgbBuckets();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, image.pixels.size(), 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              out[i] = encodeChannelFast(image.pixels[i], encoding, t, buckets);
                      });
    return out;
}

void writeImage(const Image& image, const std::string& path, Encoding encoding) {
    const ImageFormat format = imageFormatFor(path);
    AtomicFile file(path);
    switch (format) {
        case ImageFormat::png:
            writePng(image, file.temp(), encoding, path);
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

std::string pngBytes(const Image& image, Encoding encoding, bool fast) {
    std::size_t length = 0;
    const auto png = encodePngBuffer(toRgb8(image, encoding), image.width, image.height,
                                     encoding == Encoding::srgb, length, fast);
    return std::string(static_cast<const char*>(png.get()), length);
}

void prepareAovForPng(Aov aov, Image& image, Encoding& encoding) {
    if (aov == Aov::normal) {
        for (float& v : image.pixels) v = 0.5f * (v + 1.0f);
    } else if (aov == Aov::depth) {
        float farthest = 0.0f;
        for (float v : image.pixels) farthest = std::max(farthest, v);
        if (farthest > 0.0f)
            for (float& v : image.pixels) v /= farthest;
    }
    if (aov == Aov::normal || aov == Aov::depth || aov == Aov::s0 || aov == Aov::nDotL)
        encoding = Encoding::linear;
}

Image readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    int width = 0, height = 0;
    double scale = 0.0;
    in >> magic >> width >> height >> scale;
    in.get();
    if (!in || magic != "PF" || width <= 0 || height <= 0 || scale >= 0.0)
        throw Error(SourceLocation{path, 0, 0}, "not a little-endian colour PFM");
    Image image(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * 3 * sizeof(float);
    for (int y = height - 1; y >= 0; --y)
        in.read(reinterpret_cast<char*>(image.at(0, y)), static_cast<std::streamsize>(row));
    if (!in) throw Error(SourceLocation{path, 0, 0}, "truncated PFM");
    return image;
}

}  // namespace illum
