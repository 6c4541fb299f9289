// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pieces of the video writers (an internal header of the output layer), shared by their
// files: webp_writer.cpp (animated WebP through libwebp), ffmpeg_writer.cpp (MP4 and WebM
// through the ffmpeg program) and video_writer.cpp (VideoWriter::open, which checks the
// arguments and picks one).

#include <memory>
#include <string>

#include "illum/image/image.h"
#include "illum/output/video_writer.h"
#include "illum/util/error.h"

namespace illum::video {

/// An Error about the video `path`.
Error videoError(const std::string& path, const std::string& message);

/// The system's words for the error number `err`.
std::string errnoMessage(int err);

/// Creates (or empties) `file`, the temporary file of the video `target`, so that a folder that
/// is missing or not writable is an error before any frame is rendered.
void createEmptyFile(const std::string& file, const std::string& target);

/// Throws unless `image` is a frame of `width` × `height` pixels.
void checkFrame(const Image& image, int width, int height, const std::string& path);

/// An animated WebP writer (the arguments checked by VideoWriter::open).
std::unique_ptr<VideoWriter> openWebp(const std::string& path, int width, int height,
                                      const VideoOptions& options);

/// An MP4 or WebM writer running `program` (ffmpeg's path); the arguments checked by
/// VideoWriter::open.
std::unique_ptr<VideoWriter> openFfmpeg(const std::string& path, VideoFormat format, int width,
                                        int height, const VideoOptions& options,
                                        const std::string& program);

}  // namespace illum::video
