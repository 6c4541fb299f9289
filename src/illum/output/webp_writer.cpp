// SPDX-License-Identifier: Apache-2.0
// Animated WebP through libwebp's animation encoder (video_writer.h).

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include "illum/image/srgb.h"
#include "illum/output/video_writer_parts.h"
#include "illum/util/atomic_file.h"

namespace illum::video {

namespace {

// Animated WebP through libwebp's animation encoder: each frame is encoded as it is added,
// the file assembled and written at finish().
class WebpVideoWriter final : public VideoWriter {
  public:
    WebpVideoWriter(std::string path, int width, int height, const VideoOptions& options)
        : path_(std::move(path)),
          width_(width),
          height_(height),
          options_(options),
          file_(path_),
          encoder_(nullptr, WebPAnimEncoderDelete) {
        createEmptyFile(file_.temp(), path_);
        WebPAnimEncoderOptions encoderOptions;
        if (!WebPAnimEncoderOptionsInit(&encoderOptions) || !WebPConfigInit(&config_))
            throw videoError(path_, "libwebp's version does not match its headers");
        encoderOptions.anim_params.loop_count = options_.loop ? 0 : 1;  // 0: forever
        if (options_.quality) {
            config_.lossless = 0;
            config_.quality = static_cast<float>(*options_.quality);
            // Every frame a key frame: lossy sub-frames blended over the previous frame let
            // small changes below the encoder's threshold go unwritten, and the error of a
            // slowly changing scene piles up frame after frame (blocks left behind).
            encoderOptions.kmax = 1;
        } else {
            // Lossless at libwebp's fastest effort: a rendered frame is mostly flat colour,
            // which the lowest effort already packs well, at a fraction of the default's time
            // (measured in bench/).
            if (!WebPConfigLosslessPreset(&config_, 0))
                throw videoError(path_, "invalid WebP settings");
        }
        if (!WebPValidateConfig(&config_)) throw videoError(path_, "invalid WebP settings");
        encoder_.reset(WebPAnimEncoderNew(width_, height_, &encoderOptions));
        if (!encoder_) throw videoError(path_, "cannot create a WebP encoder");
    }

    void addFrame(const Image& image) override {
        if (finished_) throw videoError(path_, "a frame added to a finished video");
        checkFrame(image, width_, height_, path_);
        const std::vector<std::uint8_t> rgb = toRgb8(image, options_.encoding);
        WebPPicture picture;
        if (!WebPPictureInit(&picture))
            throw videoError(path_, "libwebp's version does not match its headers");
        picture.use_argb = 1;  // what the animation encoder works on
        picture.width = width_;
        picture.height = height_;
        const std::unique_ptr<WebPPicture, decltype(&WebPPictureFree)> owned(&picture,
                                                                             WebPPictureFree);
        if (!WebPPictureImportRGB(&picture, rgb.data(), 3 * width_))
            throw videoError(path_, "out of memory for a WebP frame");
        if (!WebPAnimEncoderAdd(encoder_.get(), &picture, timestampMs(frames_), &config_))
            throw videoError(path_, fmt::format("WebP encoding failed: {}",
                                                WebPAnimEncoderGetError(encoder_.get())));
        ++frames_;
    }

    void finish() override {
        if (finished_) throw videoError(path_, "the video is finished already");
        if (frames_ == 0) throw videoError(path_, "no frames to write");
        // The end of the last frame: its duration.
        if (!WebPAnimEncoderAdd(encoder_.get(), nullptr, timestampMs(frames_), nullptr))
            throw videoError(path_, fmt::format("WebP encoding failed: {}",
                                                WebPAnimEncoderGetError(encoder_.get())));
        WebPData data;
        WebPDataInit(&data);
        const std::unique_ptr<WebPData, void (*)(WebPData*)> owned(
            &data, [](WebPData* d) { WebPDataClear(d); });
        if (!WebPAnimEncoderAssemble(encoder_.get(), &data))
            throw videoError(path_, fmt::format("WebP encoding failed: {}",
                                                WebPAnimEncoderGetError(encoder_.get())));
        std::FILE* out = std::fopen(file_.temp().c_str(), "wb");
        if (!out) throw videoError(path_, "cannot write: " + errnoMessage(errno));
        const bool written =
            std::fwrite(data.bytes, 1, data.size, out) == data.size && std::fflush(out) == 0;
        if (std::fclose(out) != 0 || !written) throw videoError(path_, "cannot write: disk full?");
        file_.commit();
        finished_ = true;
        encoder_.reset();
    }

    int frames() const override { return frames_; }

  private:
    // Frame k starts at round(k·1000/fps) ms, so that the durations add up to the exact total.
    int timestampMs(int frame) const {
        return static_cast<int>(std::lround(frame * 1000.0 / options_.fps));
    }

    std::string path_;
    int width_;
    int height_;
    VideoOptions options_;
    AtomicFile file_;
    WebPConfig config_{};
    std::unique_ptr<WebPAnimEncoder, decltype(&WebPAnimEncoderDelete)> encoder_;
    int frames_ = 0;
    bool finished_ = false;
};

}  // namespace

std::unique_ptr<VideoWriter> openWebp(const std::string& path, int width, int height,
                                      const VideoOptions& options) {
    return std::make_unique<WebpVideoWriter>(path, width, height, options);
}

}  // namespace illum::video
