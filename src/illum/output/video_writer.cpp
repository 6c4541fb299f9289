// SPDX-License-Identifier: Apache-2.0
// The video writers' entry point: the arguments checked, then a writer of the format's kind
// (webp_writer.cpp, ffmpeg_writer.cpp), and what they share (video_writer_parts.h).
#include "illum/output/video_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/format.h>
#include <webp/encode.h>

#include "illum/output/video_writer_parts.h"
#include "illum/util/child_process.h"

namespace illum {

namespace video {

Error videoError(const std::string& path, const std::string& message) {
    return Error(SourceLocation{path, 0, 0}, message);
}

std::string errnoMessage(int err) { return std::generic_category().message(err); }

void createEmptyFile(const std::string& file, const std::string& target) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw videoError(target, "cannot write: " + errnoMessage(errno));
    ::close(fd);
}

void checkFrame(const Image& image, int width, int height, const std::string& path) {
    if (image.width != width || image.height != height ||
        image.pixels.size() != static_cast<std::size_t>(width) * height * 3)
        throw videoError(path, fmt::format("a frame of {}×{} pixels in a video of {}×{}",
                                           image.width, image.height, width, height));
}

}  // namespace video

namespace {

using video::videoError;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

std::optional<VideoFormat> videoFormatFor(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext.size() < 2) return std::nullopt;
    return enumFromName<VideoFormat>(std::string_view(ext).substr(1));
}

bool ffmpegAvailable() { return findProgram("ffmpeg").has_value(); }

VideoWriter::~VideoWriter() = default;

std::unique_ptr<VideoWriter> VideoWriter::open(const std::string& path, int width, int height,
                                               const VideoOptions& options) {
    const std::optional<VideoFormat> format = videoFormatFor(path);
    if (!format)
        throw Error(fmt::format("'{}': unknown video format '{}' (use .webp, .mp4 or .webm)", path,
                                lowerExtension(path)));
    if (width <= 0 || height <= 0)
        throw videoError(path, fmt::format("a video of {}×{} pixels", width, height));
    if (*format == VideoFormat::webp && (width > WEBP_MAX_DIMENSION || height > WEBP_MAX_DIMENSION))
        throw videoError(path, fmt::format("WebP frames are at most {0}×{0} pixels, not {1}×{2}",
                                           WEBP_MAX_DIMENSION, width, height));
    // WebP's timestamps are whole milliseconds: above 1000 frames per second some would be 0 ms.
    const double maxFps = *format == VideoFormat::webp ? 1000.0 : 1e6;
    if (!(options.fps > 0.0 && options.fps <= maxFps))
        throw videoError(
            path, fmt::format("a frame rate of {} (must be in (0, {}])", options.fps, maxFps));
    if (options.quality && (*options.quality < 0 || *options.quality > 100))
        throw videoError(path,
                         fmt::format("a quality of {} (must be in 0 … 100)", *options.quality));
    if (*format == VideoFormat::webp) return video::openWebp(path, width, height, options);
    const std::optional<std::string> program = findProgram("ffmpeg");
    if (!program)
        throw MissingProgram(
            SourceLocation{path, 0, 0},
            fmt::format("writing .{} needs the ffmpeg program: apt-get install ffmpeg",
                        nameOf(*format)));
    return video::openFfmpeg(path, *format, width, height, options, *program);
}

}  // namespace illum
