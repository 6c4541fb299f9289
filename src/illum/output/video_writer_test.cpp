// SPDX-License-Identifier: Apache-2.0
#include "illum/output/video_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <webp/demux.h>

#include "illum/image/srgb.h"
#include "illum/testing/env_setting.h"
#include "illum/testing/scratch_folder.h"
#include "illum/util/error.h"

namespace illum {
namespace {

namespace vfs = std::filesystem;

// A fresh folder for one test, removed with its contents.
struct VideoScratch : testing::ScratchFolder {
    VideoScratch() : ScratchFolder("illum-video-") {}
};

// PATH set to `value` for the test's duration.
struct VideoPathOverride : testing::EnvSetting {
    explicit VideoPathOverride(const std::string& value) : EnvSetting("PATH", value.c_str()) {}
};

// An odd size on purpose: H.264 needs an even one, WebP's YUV an even one for its chroma.
constexpr int kClipWidth = 33;
constexpr int kClipHeight = 17;
constexpr int kClipFrames = 5;

// The 8-bit code of channel c at (x, y) in frame k: a pattern that differs per frame, channel
// and pixel (with jumps where it wraps around, which only a lossless coder keeps).
std::uint8_t clipCode(int k, int x, int y, int c) {
    return static_cast<std::uint8_t>((40 * k + 7 * x + 3 * y + 85 * c) % 256);
}

// A smooth pattern for the lossy coders.
std::uint8_t smoothCode(int k, int x, int y, int c) {
    const int codes[3] = {60 + 20 * k + 2 * x, 200 - 3 * x + y, 100 + 4 * y + 5 * k};
    return static_cast<std::uint8_t>(codes[c]);
}

// Frame k with the linear values that sRGB-encode to the codes: each code's decoding, which
// lies in the middle of the code's interval, so that toRgb8 gives the code back (SPEC §9.4).
template <typename Code>
Image clipFrame(int k, Code code, int width = kClipWidth, int height = kClipHeight) {
    const std::array<float, 256>& decode = srgbDecodeTable();
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) image.at(x, y)[c] = decode[code(k, x, y, c)];
    return image;
}

struct DecodedWebp {
    int width = 0;
    int height = 0;
    int loopCount = -1;
    int frameCount = 0;
    std::vector<int> endTimestamps;               ///< each frame's end, ms
    std::vector<std::vector<std::uint8_t>> rgba;  ///< the canvas after each frame
};

DecodedWebp decodeWebp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) throw std::runtime_error("cannot read " + path);
    WebPData data;
    data.bytes = reinterpret_cast<const std::uint8_t*>(bytes.data());
    data.size = bytes.size();
    WebPAnimDecoderOptions options;
    if (!WebPAnimDecoderOptionsInit(&options)) throw std::runtime_error("libwebp mismatch");
    options.color_mode = MODE_RGBA;
    options.use_threads = 0;
    const std::unique_ptr<WebPAnimDecoder, decltype(&WebPAnimDecoderDelete)> decoder(
        WebPAnimDecoderNew(&data, &options), WebPAnimDecoderDelete);
    if (!decoder) throw std::runtime_error("not an animated WebP: " + path);
    WebPAnimInfo info;
    if (!WebPAnimDecoderGetInfo(decoder.get(), &info)) throw std::runtime_error("no info");
    DecodedWebp result;
    result.width = static_cast<int>(info.canvas_width);
    result.height = static_cast<int>(info.canvas_height);
    result.loopCount = static_cast<int>(info.loop_count);
    result.frameCount = static_cast<int>(info.frame_count);
    const std::size_t size = static_cast<std::size_t>(result.width) * result.height * 4;
    while (WebPAnimDecoderHasMoreFrames(decoder.get())) {
        std::uint8_t* pixels = nullptr;
        int timestamp = 0;
        if (!WebPAnimDecoderGetNext(decoder.get(), &pixels, &timestamp))
            throw std::runtime_error("cannot decode a frame");
        result.endTimestamps.push_back(timestamp);
        result.rgba.emplace_back(pixels, pixels + size);
    }
    return result;
}

std::string readVideoFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeClip(const std::string& path, const VideoOptions& options) {
    const auto writer = VideoWriter::open(path, kClipWidth, kClipHeight, options);
    for (int k = 0; k < kClipFrames; ++k) writer->addFrame(clipFrame(k, clipCode));
    EXPECT_EQ(writer->frames(), kClipFrames);
    writer->finish();
}

TEST(VideoWriter, FormatFollowsTheExtension) {
    EXPECT_EQ(videoFormatFor("out/a.webp"), VideoFormat::webp);
    EXPECT_EQ(videoFormatFor("A.MP4"), VideoFormat::mp4);
    EXPECT_EQ(videoFormatFor("clip.WebM"), VideoFormat::webm);
    EXPECT_EQ(videoFormatFor("frame.png"), std::nullopt);
    EXPECT_EQ(videoFormatFor("webp"), std::nullopt);
    EXPECT_EQ(videoFormatFor("clip."), std::nullopt);
    EXPECT_EQ(nameOf(VideoFormat::webm), "webm");
    EXPECT_EQ(namesOf<VideoFormat>(), (std::vector<std::string>{"webp", "mp4", "webm"}));
}

TEST(VideoWriter, BadArgumentsAreErrorsBeforeAnyFile) {
    const VideoScratch dir;
    const std::string path = dir.file("clip.webp");
    EXPECT_THROW(VideoWriter::open(dir.file("clip.gif"), 4, 4, {}), Error);
    EXPECT_THROW(VideoWriter::open(path, 0, 4, {}), Error);
    EXPECT_THROW(VideoWriter::open(path, 16384, 4, {}), Error);
    VideoOptions options;
    options.fps = 0.0;
    EXPECT_THROW(VideoWriter::open(path, 4, 4, options), Error);
    options.fps = std::nan("");
    EXPECT_THROW(VideoWriter::open(path, 4, 4, options), Error);
    options.fps = 24.0;
    options.quality = 101;
    EXPECT_THROW(VideoWriter::open(path, 4, 4, options), Error);
    options.quality = -1;
    EXPECT_THROW(VideoWriter::open(path, 4, 4, options), Error);
    EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWebp, LosslessFramesDecodeExactly) {
    const VideoScratch dir;
    const std::string path = dir.file("clip.webp");
    writeClip(path, {});
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.webp"});  // no temporary file

    const DecodedWebp webp = decodeWebp(path);
    EXPECT_EQ(webp.width, kClipWidth);
    EXPECT_EQ(webp.height, kClipHeight);
    EXPECT_EQ(webp.loopCount, 0);  // forever
    EXPECT_EQ(webp.frameCount, kClipFrames);
    // Frame k starts at round(k·1000/24) ms and ends where k + 1 starts: 1000/24 = 41.67,
    // 2000/24 = 83.33, 3000/24 = 125, 4000/24 = 166.67, 5000/24 = 208.33.
    EXPECT_EQ(webp.endTimestamps, (std::vector<int>{42, 83, 125, 167, 208}));
    ASSERT_EQ(webp.rgba.size(), static_cast<std::size_t>(kClipFrames));
    for (int k = 0; k < kClipFrames; ++k) {
        int wrong = 0;
        for (int y = 0; y < kClipHeight; ++y)
            for (int x = 0; x < kClipWidth; ++x) {
                const std::uint8_t* p =
                    &webp.rgba[k][(static_cast<std::size_t>(y) * kClipWidth + x) * 4];
                for (int c = 0; c < 3; ++c)
                    if (p[c] != clipCode(k, x, y, c) && ++wrong <= 3)
                        ADD_FAILURE()
                            << "frame " << k << " (" << x << ", " << y << ") channel " << c << ": "
                            << int{p[c]} << " for " << int{clipCode(k, x, y, c)};
                if (p[3] != 255 && ++wrong <= 3) ADD_FAILURE() << "alpha " << int{p[3]};
            }
        EXPECT_EQ(wrong, 0) << "frame " << k;
    }
    // The same 8-bit values as the PNG writer's (toRgb8 is what writePng8's callers pass).
    const std::vector<std::uint8_t> png = toRgb8(clipFrame(0, clipCode), Encoding::srgb);
    std::vector<std::uint8_t> rgb;
    for (std::size_t i = 0; i < webp.rgba[0].size(); i += 4)
        rgb.insert(rgb.end(), webp.rgba[0].begin() + static_cast<std::ptrdiff_t>(i),
                   webp.rgba[0].begin() + static_cast<std::ptrdiff_t>(i) + 3);
    EXPECT_EQ(rgb, png);
}

TEST(VideoWebp, PlaysOnceWithoutLoopAndTimesFramesFromTheRate) {
    const VideoScratch dir;
    const std::string path = dir.file("once.webp");
    VideoOptions options;
    options.loop = false;
    options.fps = 10.0;
    writeClip(path, options);
    const DecodedWebp webp = decodeWebp(path);
    EXPECT_EQ(webp.loopCount, 1);
    EXPECT_EQ(webp.endTimestamps, (std::vector<int>{100, 200, 300, 400, 500}));
}

TEST(VideoWebp, LinearEncodingScalesTheCodes) {
    // Linear 8-bit: code = round(255·v); v = 0.2 → 51, v = 0.5 → 127.5 → 128, v = 1 → 255.
    const VideoScratch dir;
    const std::string path = dir.file("linear.webp");
    VideoOptions options;
    options.encoding = Encoding::linear;
    const auto writer = VideoWriter::open(path, 2, 2, options);
    Image frame(2, 2);
    for (std::size_t i = 0; i < frame.pixels.size(); i += 3) {
        frame.pixels[i] = 0.2f;
        frame.pixels[i + 1] = 0.5f;
        frame.pixels[i + 2] = 1.0f;
    }
    writer->addFrame(frame);
    writer->finish();
    // One frame makes a still WebP (libwebp's choice), which decodes as one frame too.
    const DecodedWebp webp = decodeWebp(path);
    ASSERT_EQ(webp.rgba.size(), 1u);
    EXPECT_EQ(webp.rgba[0][0], 51);
    EXPECT_EQ(webp.rgba[0][1], 128);
    EXPECT_EQ(webp.rgba[0][2], 255);
}

TEST(VideoWebp, LossyFramesDecodeClose) {
    const VideoScratch dir;
    const std::string path = dir.file("lossy.webp");
    VideoOptions options;
    options.quality = 80;
    const auto writer = VideoWriter::open(path, kClipWidth, kClipHeight, options);
    for (int k = 0; k < kClipFrames; ++k) writer->addFrame(clipFrame(k, smoothCode));
    writer->finish();
    const DecodedWebp webp = decodeWebp(path);
    EXPECT_EQ(webp.frameCount, kClipFrames);
    ASSERT_EQ(webp.rgba.size(), static_cast<std::size_t>(kClipFrames));
    for (int k = 0; k < kClipFrames; ++k) {
        int worst = 0;
        double sum = 0.0;
        for (int y = 0; y < kClipHeight; ++y)
            for (int x = 0; x < kClipWidth; ++x)
                for (int c = 0; c < 3; ++c) {
                    const int got =
                        webp.rgba[k][(static_cast<std::size_t>(y) * kClipWidth + x) * 4 + c];
                    const int error = std::abs(got - smoothCode(k, x, y, c));
                    worst = std::max(worst, error);
                    sum += error;
                }
        // Lossy VP8 at quality 80 on a smooth pattern: a few codes off on average.
        EXPECT_LE(sum / (kClipWidth * kClipHeight * 3), 4.0) << "frame " << k;
        EXPECT_LE(worst, 24) << "frame " << k;
    }
}

TEST(VideoWebp, UnfinishedWriterLeavesNothing) {
    const VideoScratch dir;
    { const auto writer = VideoWriter::open(dir.file("none.webp"), kClipWidth, kClipHeight, {}); }
    {
        const auto writer = VideoWriter::open(dir.file("part.webp"), kClipWidth, kClipHeight, {});
        writer->addFrame(clipFrame(0, clipCode));
        writer->addFrame(clipFrame(1, clipCode));
    }
    EXPECT_TRUE(dir.names().empty());
}

TEST(VideoWebp, PreviousFileStaysUntilFinished) {
    const VideoScratch dir;
    const std::string path = dir.file("clip.webp");
    { std::ofstream(path, std::ios::binary) << "previous"; }
    {
        const auto writer = VideoWriter::open(path, kClipWidth, kClipHeight, {});
        writer->addFrame(clipFrame(0, clipCode));
        EXPECT_EQ(readVideoFile(path), "previous");
    }
    EXPECT_EQ(readVideoFile(path), "previous");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.webp"});
    writeClip(path, {});
    EXPECT_EQ(decodeWebp(path).frameCount, kClipFrames);
}

TEST(VideoWebp, ErrorsLeaveNothing) {
    const VideoScratch dir;
    // A missing folder: at open(), before any frame.
    EXPECT_THROW(VideoWriter::open(dir.file("missing/clip.webp"), 4, 4, {}), Error);
    const std::string path = dir.file("clip.webp");
    const auto writer = VideoWriter::open(path, kClipWidth, kClipHeight, {});
    EXPECT_THROW(writer->finish(), Error);                        // no frames
    EXPECT_THROW(writer->addFrame(Image(kClipWidth, 3)), Error);  // another size
    writer->addFrame(clipFrame(0, clipCode));
    writer->finish();
    EXPECT_THROW(writer->addFrame(clipFrame(1, clipCode)), Error);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.webp"});
}

// ffprobe's count of decoded frames and the stored size: "width,height,frames".
std::string probeVideo(const std::string& path) {
    const std::string command =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=width,height,nb_read_frames -of csv=p=0 '" +
        path + "'";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return "popen failed";
    std::string out;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    ::pclose(pipe);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

TEST(VideoFfmpeg, Mp4HasEveryFramePaddedToAnEvenSize) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg program (apt-get install ffmpeg)";
    const VideoScratch dir;
    const std::string path = dir.file("clip.mp4");
    writeClip(path, {});
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.mp4"});
    EXPECT_EQ(probeVideo(path), "34,18,5");  // 33×17 padded to 34×18 for 4:2:0
    VideoOptions options;
    options.quality = 30;
    const std::string low = dir.file("low.mp4");
    writeClip(low, options);
    EXPECT_EQ(probeVideo(low), "34,18,5");
}

// The first frame of `path` decoded by ffmpeg to 8-bit RGB.
std::vector<std::uint8_t> firstVideoFrame(const std::string& path) {
    const std::string command =
        "ffmpeg -v error -nostdin -i '" + path + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 -";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return {};
    std::vector<std::uint8_t> rgb;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        rgb.insert(rgb.end(), buffer, buffer + n);
    ::pclose(pipe);
    return rgb;
}

TEST(VideoFfmpeg, ColoursSurviveTheRoundTrip) {
    // A flat colour at the best quality comes back within a few codes: the RGB → YUV matrix
    // (BT.709) and the one the file is tagged with agree.
    if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg program (apt-get install ffmpeg)";
    const VideoScratch dir;
    const auto flat = [](int /*k*/, int /*x*/, int /*y*/, int c) {
        return static_cast<std::uint8_t>(std::array<int, 3>{200, 90, 30}[c]);
    };
    for (const char* name : {"flat.mp4", "flat.webm"}) {
        const std::string path = dir.file(name);
        VideoOptions options;
        options.quality = 100;
        const auto writer = VideoWriter::open(path, 16, 16, options);
        for (int k = 0; k < 2; ++k) writer->addFrame(clipFrame(k, flat, 16, 16));
        writer->finish();
        const std::vector<std::uint8_t> rgb = firstVideoFrame(path);
        ASSERT_EQ(rgb.size(), 16u * 16u * 3u) << name;
        int worst = 0;
        for (std::size_t i = 0; i < rgb.size(); ++i)
            worst = std::max(worst,
                             std::abs(int{rgb[i]} - int{flat(0, 0, 0, static_cast<int>(i % 3))}));
        EXPECT_LE(worst, 3) << name;
    }
}

TEST(VideoFfmpeg, WebmHasEveryFrameAtItsSize) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg program (apt-get install ffmpeg)";
    const VideoScratch dir;
    const std::string path = dir.file("clip.webm");
    VideoOptions options;
    options.quality = 90;
    writeClip(path, options);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.webm"});
    EXPECT_EQ(probeVideo(path), "33,17,5");
}

TEST(VideoFfmpeg, UnfinishedWriterLeavesNothing) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "no ffmpeg program (apt-get install ffmpeg)";
    const VideoScratch dir;
    const std::string previous = dir.file("previous.webm");
    { std::ofstream(previous, std::ios::binary) << "previous"; }
    for (const char* name : {"part.mp4", "part.webm", "none.mp4", "previous.webm"}) {
        const auto writer = VideoWriter::open(dir.file(name), kClipWidth, kClipHeight, {});
        if (std::string(name).starts_with("part") || std::string(name).starts_with("previous"))
            for (int k = 0; k < 3; ++k) writer->addFrame(clipFrame(k, clipCode));
    }
    EXPECT_EQ(dir.names(), std::vector<std::string>{"previous.webm"});
    EXPECT_EQ(readVideoFile(previous), "previous");
    EXPECT_THROW(VideoWriter::open(dir.file("missing/clip.mp4"), 4, 4, {}), Error);
}

TEST(VideoFfmpeg, MissingProgramNamesThePackage) {
    const VideoScratch dir;
    const VideoPathOverride path(dir.path().string());  // an empty folder: no ffmpeg
    EXPECT_FALSE(ffmpegAvailable());
    try {
        VideoWriter::open(dir.file("clip.mp4"), 4, 4, {});
        ADD_FAILURE() << "no MissingProgram";
    } catch (const MissingProgram& e) {
        EXPECT_NE(std::string(e.what()).find("writing .mp4 needs the ffmpeg program"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("apt-get install ffmpeg"), std::string::npos);
    }
    EXPECT_THROW(VideoWriter::open(dir.file("clip.webm"), 4, 4, {}), MissingProgram);
    // WebP needs no program.
    const auto writer = VideoWriter::open(dir.file("clip.webp"), 4, 4, {});
    writer->addFrame(clipFrame(0, clipCode, 4, 4));
    writer->finish();
    EXPECT_EQ(dir.names(), std::vector<std::string>{"clip.webp"});
}

TEST(VideoFfmpeg, FailingFfmpegIsAnErrorWithItsMessage) {
    // An "ffmpeg" that exits at once: the frames meet a closed pipe (EPIPE, not SIGPIPE's
    // death), and the Error carries its exit status and its last words.
    const VideoScratch bin;
    const std::string fake = bin.file("ffmpeg");
    {
        std::ofstream script(fake);
        script << "#!/bin/sh\necho 'first line' >&2\necho 'fake ffmpeg: no such codec' >&2\n"
                  "exit 1\n";
    }
    vfs::permissions(fake, vfs::perms::owner_all);
    const VideoScratch dir;
    const std::string path = dir.file("clip.mp4");
    const VideoPathOverride override(bin.path().string());
    ASSERT_TRUE(ffmpegAvailable());
    std::string message;
    try {
        const auto writer = VideoWriter::open(path, 128, 128, {});
        for (int k = 0; k < 20; ++k) writer->addFrame(clipFrame(k, smoothCode, 128, 128));
        writer->finish();
    } catch (const Error& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("exit status 1"), std::string::npos) << message;
    EXPECT_NE(message.find("first line; fake ffmpeg: no such codec"), std::string::npos) << message;
    EXPECT_TRUE(dir.names().empty());
}

}  // namespace
}  // namespace illum
