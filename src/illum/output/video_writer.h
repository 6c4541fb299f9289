// SPDX-License-Identifier: Apache-2.0
#pragma once

// Writing animations, one frame at a time: animated WebP in process (libwebp's animation
// encoder), MP4 (H.264) and WebM (VP9) through the `ffmpeg` program, which reads raw RGB frames
// from a pipe (FFmpeg's libraries are never linked). Like the image writers, the file goes to a
// temporary file beside the target and is renamed into place only when complete: an
// abandoned or failed write leaves nothing under the name, and a previous file there stays.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "illum/image/image.h"
#include "illum/image/srgb.h"
#include "illum/util/enum_names.h"
#include "illum/util/error.h"

namespace illum {

/// The video formats by file extension.
enum class VideoFormat { webp, mp4, webm };

template <>
struct EnumNames<VideoFormat> {
    static constexpr std::array<EnumName<VideoFormat>, 3> kTable = {
        {{VideoFormat::webp, "webp"}, {VideoFormat::mp4, "mp4"}, {VideoFormat::webm, "webm"}}};
};

/// The video format of `path`'s extension (.webp .mp4 .webm, any case), or nullopt for
/// anything else.
std::optional<VideoFormat> videoFormatFor(const std::string& path);

struct VideoOptions {
    double fps = 24.0;                   ///< frames per second, > 0
    std::optional<int> quality;          ///< 0..100; absent: lossless WebP / the encoder's default
    Encoding encoding = Encoding::srgb;  ///< how linear floats become 8-bit codes (toRgb8)
    bool loop = true;                    ///< WebP: loop forever (else play once)
};

/// Thrown when a video needs the ffmpeg program and it is not on PATH; the message names the
/// package ("apt-get install ffmpeg"). The command line exits 2 on it.
class MissingProgram : public Error {
  public:
    using Error::Error;
};

/// True when the `ffmpeg` program can be run (found on PATH, executable).
bool ffmpegAvailable();

/// An animation being written. Not thread-safe; frames go in the order they are added.
class VideoWriter {
  public:
    /// A writer for `path` in the format its extension names, frames of `width` × `height`
    /// pixels; throws Error on an unknown extension, bad options or a folder it cannot write
    /// in, MissingProgram when the format needs ffmpeg and it is not found, all before any frame.
    static std::unique_ptr<VideoWriter> open(const std::string& path, int width, int height,
                                             const VideoOptions& options);

    /// Unfinished: stops ffmpeg and removes every temporary file; nothing is left under `path`.
    virtual ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Appends a frame of linear float RGB, width × height; throws Error.
    virtual void addFrame(const Image& image) = 0;
    /// Completes the file and renames it onto `path` (a previous file there stays until then);
    /// throws Error (at least one frame is needed), and then leaves nothing under `path`.
    virtual void finish() = 0;
    /// The frames added so far.
    virtual int frames() const = 0;

  protected:
    VideoWriter() = default;
};

}  // namespace illum
