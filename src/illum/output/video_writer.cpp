// SPDX-License-Identifier: Apache-2.0
#include "illum/output/video_writer.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>  // environ, with _GNU_SOURCE (g++'s default)

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include "illum/util/atomic_file.h"

namespace illum {

namespace {

Error videoError(const std::string& path, const std::string& message) {
    return Error(SourceLocation{path, 0, 0}, message);
}

std::string errnoMessage(int err) { return std::generic_category().message(err); }

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The folders of PATH in the order execvp searches them: PATH unset means the system's
// default path, an empty entry the current folder.
std::vector<std::string> searchPath() {
    std::string path;
    if (const char* env = std::getenv("PATH")) {
        path = env;
    } else {
        const std::size_t size = ::confstr(_CS_PATH, nullptr, 0);
        if (size > 0) {
            path.resize(size);
            ::confstr(_CS_PATH, path.data(), size);
            path.resize(size - 1);
        }
    }
    std::vector<std::string> folders;
    std::size_t start = 0;
    while (true) {
        const std::size_t colon = path.find(':', start);
        const std::string folder =
            path.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        folders.push_back(folder.empty() ? "." : folder);
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    return folders;
}

// The program's path: the first regular, executable file of that name on PATH.
std::optional<std::string> findProgram(const std::string& name) {
    for (const std::string& folder : searchPath()) {
        std::string candidate = folder;
        candidate += '/';
        candidate += name;
        struct stat info {};
        if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return std::nullopt;
}

// Creates (or empties) the temporary file at open(), so that a folder that is missing or not
// writable is an error before any frame is rendered.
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

// An owned file descriptor.
class FileDescriptor {
  public:
    FileDescriptor() = default;
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() { reset(); }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;

    int get() const { return fd_; }
    void reset() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

  private:
    int fd_ = -1;
};

// SIGPIPE blocked in this thread while frames go down the pipe, so that a write to an ffmpeg
// that has exited returns EPIPE (an Error with ffmpeg's message) instead of killing the
// process; a SIGPIPE raised meanwhile is consumed before the mask is restored. The process's
// signal dispositions stay as the program set them.
class SigpipeBlocked {
  public:
    SigpipeBlocked() {
        sigemptyset(&pipe_);
        sigaddset(&pipe_, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipe_, &previous_);
        sigset_t pending;
        sigemptyset(&pending);
        sigpending(&pending);
        wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    }
    ~SigpipeBlocked() {
        if (!wasPending_) {
            const timespec now{};
            while (sigtimedwait(&pipe_, nullptr, &now) == SIGPIPE) {
            }
        }
        pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
    }
    SigpipeBlocked(const SigpipeBlocked&) = delete;
    SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

  private:
    sigset_t pipe_{};
    sigset_t previous_{};
    bool wasPending_ = false;
};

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
            // (bench/README.md, "Animation").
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
        log_ = std::make_unique<FileDescriptor>(::mkostemp(logName.data(), O_CLOEXEC));
        if (log_->get() < 0)
            throw videoError(path_, "cannot create a temporary file: " + errnoMessage(errno));
        ::unlink(logName.c_str());  // read through the descriptor; nothing left behind

        int ends[2];
        if (::pipe2(ends, O_CLOEXEC) != 0)
            throw videoError(path_, "cannot create a pipe: " + errnoMessage(errno));
        const FileDescriptor readEnd(ends[0]);
        pipe_ = std::make_unique<FileDescriptor>(ends[1]);

        const std::vector<std::string> args =
            ffmpegArguments(format, width, height, options, file_.temp());
        std::vector<char*> argv;
        argv.reserve(args.size() + 1);
        for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
        argv.push_back(nullptr);

        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, readEnd.get(), STDIN_FILENO);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, log_->get(), STDERR_FILENO);
        // ffmpeg starts with no signal blocked and SIGPIPE at its default, whatever this
        // thread has.
        posix_spawnattr_t attributes;
        posix_spawnattr_init(&attributes);
        sigset_t none;
        sigemptyset(&none);
        posix_spawnattr_setsigmask(&attributes, &none);
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGPIPE);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
        pid_t pid = -1;
        const int spawned =
            posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
        posix_spawnattr_destroy(&attributes);
        posix_spawn_file_actions_destroy(&actions);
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
        const SigpipeBlocked blocked;
        std::size_t done = 0;
        while (done < rgb.size()) {
            const ssize_t n = ::write(pipe_->get(), rgb.data() + done, rgb.size() - done);
            if (n < 0) {
                if (errno == EINTR) continue;
                const int err = errno;
                // ffmpeg has stopped reading: its exit status and message say why.
                pipe_.reset();
                const int status = waitForFfmpeg();
                throw videoError(
                    path_, failure(status, "cannot send a frame to ffmpeg: " + errnoMessage(err)));
            }
            done += static_cast<std::size_t>(n);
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
    // Waits for ffmpeg to exit; its status (wait's), after which it is gone.
    int waitForFfmpeg() {
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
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
        const off_t size = ::lseek(log_->get(), 0, SEEK_END);
        if (size <= 0) return {};
        const off_t start = std::max<off_t>(0, size - kTail);
        std::string text(static_cast<std::size_t>(size - start), '\0');
        const ssize_t n = ::pread(log_->get(), text.data(), text.size(), start);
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
    std::unique_ptr<FileDescriptor> log_;
    std::unique_ptr<FileDescriptor> pipe_;
    pid_t pid_ = -1;
    int frames_ = 0;
};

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
    if (*format == VideoFormat::webp)
        return std::make_unique<WebpVideoWriter>(path, width, height, options);
    const std::optional<std::string> program = findProgram("ffmpeg");
    if (!program)
        throw MissingProgram(
            SourceLocation{path, 0, 0},
            fmt::format("writing .{} needs the ffmpeg program: apt-get install ffmpeg",
                        nameOf(*format)));
    return std::make_unique<FfmpegVideoWriter>(path, *format, width, height, options, *program);
}

}  // namespace illum
