// SPDX-License-Identifier: Apache-2.0
// MP4 and WebM through the ffmpeg program (video_writer.h): raw frames down a pipe into its
// stdin, never FFmpeg's libraries linked.

#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "illum/image/srgb.h"
#include "illum/output/video_writer_parts.h"
#include "illum/util/atomic_file.h"
#include "illum/util/child_process.h"

namespace illum::video {

namespace {

// The constant rate factor for a quality in 0..100 on an encoder's scale 0 (best) … worst.
int crfFor(int quality, int worst) {
    return static_cast<int>(std::lround(worst - quality * (worst / 100.0)));
}

std::vector<std::string> ffmpegArguments(VideoFormat format, int width, int height,
                                         const VideoOptions& options, const std::string& output) {
    std::vector<std::string> args = {"ffmpeg",
                                     "-hide_banner",
                                     "-loglevel",
                                     "error",
                                     "-nostdin",  // no interaction: stdin carries the frames
                                     "-y",
                                     "-f",
                                     "rawvideo",
                                     "-pix_fmt",
                                     "rgb24",
                                     "-s",
                                     fmt::format("{}x{}", width, height),
                                     "-r",
                                     fmt::format("{}", options.fps),
                                     "-i",
                                     "-"};
    // 4:2:0 as players expect, with BT.709's matrix (sRGB's primaries are BT.709's); H.264's
    // 4:2:0 needs an even size, so an odd one gets a black column or row.
    const std::string toYuv = "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p";
    if (format == VideoFormat::mp4) {
        args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2," + toYuv, "-c:v", "libx264",
                                 "-pix_fmt", "yuv420p"});
        if (options.quality)
            args.insert(args.end(), {"-crf", std::to_string(crfFor(*options.quality, 51))});
        args.insert(args.end(), {"-movflags", "+faststart", "-f", "mp4"});
    } else {
        // Constant quality (-b:v 0 with a crf; 31 is libvpx's suggestion for HD) and the
        // "good" deadline at a fast speed, rows in parallel.
        const int crf = options.quality ? crfFor(*options.quality, 63) : 31;
        args.insert(args.end(), {"-vf", toYuv, "-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v",
                                 "0", "-crf", std::to_string(crf), "-deadline", "good", "-cpu-used",
                                 "4", "-row-mt", "1", "-f", "webm"});
    }
    args.insert(args.end(), {"-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc",
                             options.encoding == Encoding::srgb ? "iec61966-2-1" : "linear"});
    // "file:" so that no name is read as an option or a protocol.
    args.push_back("file:" + output);
    return args;
}

// MP4 and WebM: the ffmpeg program, reading raw RGB24 frames from a pipe on its stdin and
// writing the temporary file; its stderr goes to an unlinked temporary file, whose last lines
// become the Error when it fails.
class FfmpegVideoWriter final : public VideoWriter {
  public:
    FfmpegVideoWriter(std::string path, VideoFormat format, int width, int height,
                      const VideoOptions& options, const std::string& program)
        : path_(std::move(path)), width_(width), height_(height), options_(options), file_(path_) {
        createEmptyFile(file_.temp(), path_);
        std::error_code ignored;
        std::filesystem::path folder = std::filesystem::temp_directory_path(ignored);
        if (ignored) folder = "/tmp";
        std::string logName = (folder / "illum-ffmpeg-XXXXXX").string();
        log_.reset(::mkostemp(logName.data(), O_CLOEXEC));
        if (!log_.valid())
            throw videoError(path_, "cannot create a temporary file: " + errnoMessage(errno));
        ::unlink(logName.c_str());  // read through the descriptor; nothing left behind

        std::optional<Pipe> ends = makePipe();
        if (!ends) throw videoError(path_, "cannot create a pipe: " + errnoMessage(errno));
        const FileDescriptor readEnd = std::move(ends->read);
        pipe_ = std::move(ends->write);

        // Its stdin the pipe, its stdout /dev/null, its stderr the log.
        pid_t pid = -1;
        const int spawned =
            startProgram(program, ffmpegArguments(format, width, height, options, file_.temp()),
                         {readEnd.get(), -1, log_.get()}, pid);
        if (spawned != 0)
            throw videoError(path_,
                             fmt::format("cannot run {}: {}", program, errnoMessage(spawned)));
        pid_ = pid;
    }

    ~FfmpegVideoWriter() override {
        // Unfinished: no more frames, ffmpeg stopped and waited for; file_ then removes the
        // temporary file.
        pipe_.reset();
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            waitForFfmpeg();
        }
    }
    FfmpegVideoWriter(const FfmpegVideoWriter&) = delete;
    FfmpegVideoWriter& operator=(const FfmpegVideoWriter&) = delete;

    void addFrame(const Image& image) override {
        if (pid_ <= 0) throw videoError(path_, "a frame added to a finished video");
        checkFrame(image, width_, height_, path_);
        const std::vector<std::uint8_t> rgb = toRgb8(image, options_.encoding);
        // A write to an ffmpeg that has exited: EPIPE, not the end of this process.
        const SigpipeBlocked blocked;
        if (!writeAll(pipe_.get(), rgb.data(), rgb.size())) {
            const int err = errno;
            // ffmpeg has stopped reading: its exit status and message say why.
            pipe_.reset();
            const int status = waitForFfmpeg();
            throw videoError(
                path_, failure(status, "cannot send a frame to ffmpeg: " + errnoMessage(err)));
        }
        ++frames_;
    }

    void finish() override {
        if (pid_ <= 0) throw videoError(path_, "the video is finished already");
        if (frames_ == 0) throw videoError(path_, "no frames to write");
        pipe_.reset();  // end of input: ffmpeg completes the file and exits
        const int status = waitForFfmpeg();
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            throw videoError(path_, failure(status, ""));
        std::error_code ec;
        if (std::filesystem::file_size(file_.temp(), ec) == 0 || ec)
            throw videoError(path_, failure(status, "ffmpeg wrote nothing"));
        file_.commit();
    }

    int frames() const override { return frames_; }

  private:
    // Waits for ffmpeg to exit; its status (wait's), after which it is gone. One that cannot be
    // waited for (reaped already, where SIGCHLD is ignored) reads as a clean exit: the file it
    // wrote then decides.
    int waitForFfmpeg() {
        const int status = waitForExit(pid_).value_or(0);
        pid_ = -1;
        return status;
    }

    // "ffmpeg failed (exit status 1): its last lines", or `what` when it exited 0.
    std::string failure(int status, const std::string& what) const {
        std::string how;
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !what.empty())
            how = what;
        else if (WIFEXITED(status))
            how = fmt::format("ffmpeg failed (exit status {})", WEXITSTATUS(status));
        else if (WIFSIGNALED(status))
            how = fmt::format("ffmpeg failed (signal {})", WTERMSIG(status));
        else
            how = "ffmpeg failed";
        const std::string lines = logTail();
        return lines.empty() ? how : how + ": " + lines;
    }

    // The last few lines ffmpeg wrote to stderr, joined by "; ".
    std::string logTail() const {
        constexpr off_t kTail = 4096;
        const off_t size = ::lseek(log_.get(), 0, SEEK_END);
        if (size <= 0) return {};
        const off_t start = std::max<off_t>(0, size - kTail);
        std::string text(static_cast<std::size_t>(size - start), '\0');
        const ssize_t n = ::pread(log_.get(), text.data(), text.size(), start);
        if (n <= 0) return {};
        text.resize(static_cast<std::size_t>(n));
        if (start > 0) text.erase(0, std::min(text.size(), text.find('\n') + 1));  // a part line
        std::vector<std::string> lines;
        std::size_t begin = 0;
        while (begin < text.size()) {
            std::size_t end = text.find('\n', begin);
            if (end == std::string::npos) end = text.size();
            std::string line = text.substr(begin, end - begin);
            while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
                line.pop_back();
            if (!line.empty()) lines.push_back(std::move(line));
            begin = end + 1;
        }
        constexpr std::size_t kLines = 5;
        const std::size_t first = lines.size() > kLines ? lines.size() - kLines : 0;
        std::string joined;
        for (std::size_t i = first; i < lines.size(); ++i)
            joined += (joined.empty() ? "" : "; ") + lines[i];
        return joined;
    }

    std::string path_;
    int width_;
    int height_;
    VideoOptions options_;
    AtomicFile file_;
    FileDescriptor log_;
    FileDescriptor pipe_;
    pid_t pid_ = -1;
    int frames_ = 0;
};

}  // namespace

std::unique_ptr<VideoWriter> openFfmpeg(const std::string& path, VideoFormat format, int width,
                                        int height, const VideoOptions& options,
                                        const std::string& program) {
    return std::make_unique<FfmpegVideoWriter>(path, format, width, height, options, program);
}

}  // namespace illum::video
