// SPDX-License-Identifier: Apache-2.0
// `illum render` and `illum explain` on animated scenes, end to end (docs/animation.md):
// frames equal their instant rendered alone, videos, resuming, stopping, usage errors.

#include <webp/demux.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "illum/app/frame_sequence.h"
#include "illum/testing/png.h"
#include "illum/testing/run_command.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using testing::runIllum;

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every frame of an animated WebP file, decoded to RGBA by libwebp's own decoder.
struct DecodedWebP {
    struct Frame {
        std::vector<std::uint8_t> rgba;
        int timestamp = 0;  ///< ms: when the frame ends
    };
    int width = 0;
    int height = 0;
    std::vector<Frame> frames;
};

DecodedWebP decodeWebP(const fs::path& path) {
    const std::string bytes = bytesOf(path);
    WebPData data{reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()};
    WebPAnimDecoderOptions options;
    DecodedWebP out;
    if (!WebPAnimDecoderOptionsInit(&options)) return out;
    options.color_mode = MODE_RGBA;
    WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
    if (!decoder) return out;
    WebPAnimInfo info;
    if (WebPAnimDecoderGetInfo(decoder, &info)) {
        out.width = static_cast<int>(info.canvas_width);
        out.height = static_cast<int>(info.canvas_height);
    }
    uint8_t* rgba = nullptr;
    int timestamp = 0;
    const std::size_t size = static_cast<std::size_t>(out.width) * out.height * 4;
    while (WebPAnimDecoderGetNext(decoder, &rgba, &timestamp))
        out.frames.push_back({std::vector<std::uint8_t>(rgba, rgba + size), timestamp});
    WebPAnimDecoderDelete(decoder);
    return out;
}

// Every kind of keyed value: the camera, a light (smooth), material numbers and colours, the
// depth cue, a model switch (step), a sphere's centre, a box's rotation and a mesh's
// translation (an Embree instance), with a static plane beside them.
const char* kEveryKind = R"(animation: {duration: 1, fps: 4}
camera: {eye: {keys: [[0, [0, 2, 12]], [1, [3, 3, 11]]]}, look_at: [0, 0, 0], fov_y: 40}
lights:
  - {type: point, position: {keys: [[0, [-6, 6, 6]], [0.5, [0, 8, 6]], [1, [6, 6, 6]]], interpolation: smooth}, intensity: {keys: [[0, 0.8], [1, 1.2]]}}
materials:
  red: {kd: 0.6, ks: {keys: [[0, 0.2], [1, 0.6]]}, n: {keys: [[0, 5], [1, 80]]}, color: {keys: [[0, [1, 0.2, 0.2]], [1, [0.2, 0.2, 1]]]}}
  grey: {kd: 0.5, kr: {keys: [[0, 0], [1, 0.3]]}}
model: {specular: {keys: [[0, phong], [0.5, blinn]], interpolation: step}}
depth_cue: {front: 5, back: {keys: [[0, 30], [1, 20]]}, sf: 1, sb: 0.2, color: [0.1, 0.1, 0.2]}
objects:
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: grey}
  - {type: sphere, center: {keys: [[0, [-2, 0, 0]], [1, [-2, 1, 0]]]}, radius: 1, material: red}
  - {type: box, min: [-0.7, -0.7, -0.7], max: [0.7, 0.7, 0.7], material: red, transform: [{rotate: {keys: [[0, [0, 1, 0, 0]], [1, [0, 1, 0, 90]]]}}, {translate: [2, 0, 0]}]}
  - {type: torus, major: 0.8, minor: 0.3, segments: 24, sides: 12, material: red, transform: [{rotate: [1, 0, 0, 90]}, {translate: {keys: [[0, [0, 0, -2]], [1, [0, 1.5, -2]]], interpolation: smooth}}]}
output: {width: 80, height: 60, samples: 4}
)";

TEST(AnimationCli, EveryFrameEqualsItsInstantRenderedAlone) {
    const fs::path dir = freshDir("anim-every-kind");
    const fs::path scene = dir / "every.yaml";
    std::ofstream(scene) << kEveryKind;
    const auto seq = runIllum(fmt::format("render {} -q --aov normal,depth --aov-format pfm -o {}",
                                          scene.string(), (dir / "f-##.pfm").string()));
    ASSERT_EQ(seq.exitCode, 0) << seq.err;
    for (int k = 0; k <= 4; ++k) {
        const std::string time = fmt::format("{}", k / 4.0);
        const fs::path alone = dir / fmt::format("t{}.pfm", k);
        const auto r =
            runIllum(fmt::format("render {} -q --time {} --aov normal,depth "
                                 "--aov-format pfm -o {}",
                                 scene.string(), time, alone.string()));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string frame = (dir / fmt::format("f-{:02d}", k)).string();
        const std::string single = (dir / fmt::format("t{}", k)).string();
        EXPECT_EQ(bytesOf(frame + ".pfm"), bytesOf(single + ".pfm")) << "frame " << k;
        EXPECT_EQ(bytesOf(frame + ".normal.pfm"), bytesOf(single + ".normal.pfm")) << k;
        EXPECT_EQ(bytesOf(frame + ".depth.pfm"), bytesOf(single + ".depth.pfm")) << k;
    }
    // And the frames differ: each keyed value moved something.
    EXPECT_NE(bytesOf(dir / "f-00.pfm"), bytesOf(dir / "f-02.pfm"));
    EXPECT_NE(bytesOf(dir / "f-02.pfm"), bytesOf(dir / "f-04.pfm"));
}

TEST(AnimationCli, WebPHasEveryFrameAndTheFirstIsThePngFrame) {
    const fs::path dir = freshDir("anim-webp");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/shininess-sweep.yaml";
    const std::string size = "--width 48 --height 36 --samples 1 --set animation.fps=2";
    auto r = runIllum(fmt::format("render {} {} -q -o {}", scene, size, (dir / "a.webp").string()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runIllum(
        fmt::format("render {} {} -q --frames 0:0 -o {}", scene, size, (dir / "f-#.png").string()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const DecodedWebP webp = decodeWebP(dir / "a.webp");
    EXPECT_EQ(webp.frames.size(), 11u);  // 5 s at 2 fps, both ends
    EXPECT_EQ(webp.width, 48);
    ASSERT_FALSE(webp.frames.empty());
    EXPECT_EQ(webp.frames[0].timestamp, 500);  // the first frame ends at 1/fps
    const auto png = testing::readPng((dir / "f-0.png").string());
    ASSERT_EQ(png.rgb.size(), 48u * 36u * 3u);
    std::size_t differing = 0;
    for (std::size_t p = 0; p < 48u * 36u; ++p)
        for (int c = 0; c < 3; ++c)
            if (webp.frames[0].rgba[4 * p + c] != png.rgb[3 * p + c]) ++differing;
    EXPECT_EQ(differing, 0u);  // lossless
}

// Lossy WebP of a slowly changing scene: every frame stays close to its PNG frame (lossy
// sub-frames blended over earlier ones would leave their error behind, frame after frame).
TEST(AnimationCli, LossyWebPFramesStayCloseToTheirImages) {
    const fs::path dir = freshDir("anim-lossy");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/exercise-motion.yaml";
    const std::string size = "--width 192 --height 108 --samples 1";
    auto r = runIllum(
        fmt::format("render {} {} -q --quality 80 -o {}", scene, size, (dir / "a.webp").string()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runIllum(fmt::format("render {} {} -q -o {}", scene, size, (dir / "f-##.png").string()));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const DecodedWebP webp = decodeWebP(dir / "a.webp");
    int frames = 0;
    for (const DecodedWebP::Frame& frame : webp.frames) {
        const auto png = testing::readPng((dir / fmt::format("f-{:02d}.png", frames)).string());
        double error = 0.0;
        for (std::size_t p = 0; p < 192u * 108u; ++p)
            for (int c = 0; c < 3; ++c)
                error += std::abs(frame.rgba[4 * p + c] - png.rgb[3 * p + c]);
        EXPECT_LT(error / (192.0 * 108.0 * 3.0), 3.0) << "frame " << frames;
        ++frames;
    }
    EXPECT_EQ(frames, 49);
}

bool haveFfmpeg() { return testing::runCommand("command -v ffmpeg ffprobe").exitCode == 0; }

TEST(AnimationCli, Mp4AndWebmThroughFfmpeg) {
    if (!haveFfmpeg())
        GTEST_SKIP() << "ffmpeg is not installed (scripts/setup.sh test installs it)";
    const fs::path dir = freshDir("anim-ffmpeg");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/highlight-orbit.yaml";
    for (const char* name : {"a.mp4", "a.webm"}) {
        const fs::path out = dir / name;
        const auto r = runIllum(
            fmt::format("render {} --width 64 --height 48 --samples 1 --frames 0:95:4 -q -o {}",
                        scene, out.string()));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto probe = testing::runCommand(
            fmt::format("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=nb_read_frames,width,height -of csv=p=0 {}",
                        out.string()));
        EXPECT_EQ(probe.out, "64,48,24\n") << name << ": " << probe.err;
    }
    // No temporary file stays beside them.
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 2u);
}

TEST(AnimationCli, WithoutFfmpegAVideoIsAUsageError) {
    const fs::path dir = freshDir("anim-no-ffmpeg");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/highlight-orbit.yaml";
    const auto r =
        testing::runCommand(fmt::format("PATH={} {} render {} -q -o {}", dir.string(),
                                        ILLUM_CLI_PATH, scene, (dir / "a.mp4").string()));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("apt-get install ffmpeg"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "a.mp4"));
}

TEST(AnimationCli, SkipExistingRendersOnlyTheMissingFrames) {
    const fs::path dir = freshDir("anim-skip");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/shininess-sweep.yaml";
    const std::string pattern = (dir / "f-###.png").string();
    const std::string args = fmt::format(
        "render {} --width 32 --height 24 --samples 1 "
        "--frames 0:6:2 -o {}",
        scene, pattern);
    auto r = runIllum(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int k : {0, 2, 4, 6}) EXPECT_TRUE(fs::exists(app::framePath(pattern, k))) << k;
    EXPECT_FALSE(fs::exists(app::framePath(pattern, 1)));
    fs::remove(app::framePath(pattern, 4));
    const auto before = fs::last_write_time(app::framePath(pattern, 2));
    r = runIllum(args + " --skip-existing");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("1 frames of 32x24"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("3 written before kept"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(app::framePath(pattern, 4)));
    EXPECT_EQ(fs::last_write_time(app::framePath(pattern, 2)), before);
    r = runIllum(args + " --skip-existing");
    EXPECT_NE(r.err.find("all 4 frames are written already"), std::string::npos) << r.err;
}

// Ctrl-C in the middle of a sequence: the frames written are complete images, nothing else
// is left in the folder; in the middle of a video: nothing at all. (The signal waits 1.5 s;
// 100 samples keep the 96 frames rendering well past it on 2 cores, which 16 no longer did.)
TEST(AnimationCli, CtrlCLeavesOnlyCompleteFrames) {
    const fs::path dir = freshDir("anim-stop");
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/highlight-orbit.yaml";
    for (const char* out : {"f-##.png", "a.webp"}) {
        const std::string script = fmt::format(
            "{} render {} --width 640 --height 480 --samples 100 -q -o {} & pid=$!; sleep 1.5; "
            "kill -INT $pid; wait $pid; echo $?",
            ILLUM_CLI_PATH, scene, (dir / out).string());
        const auto r = testing::runCommand("bash -c '" + script + "'");
        EXPECT_EQ(r.out, "130\n") << r.err;
        EXPECT_NE(r.err.find("stopped"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "a.webp"));
    int frames = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        ASSERT_EQ(name.rfind("f-", 0), 0u) << "left behind: " << name;
        const auto png = testing::readPng(entry.path().string());
        EXPECT_EQ(png.width, 640) << name;
        ++frames;
    }
    EXPECT_GT(frames, 0);
    EXPECT_LT(frames, 96);
}

TEST(AnimationCli, UsageErrors) {
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/shininess-sweep.yaml";
    const std::string still = std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/rgb.yaml";
    const std::string out = ::testing::TempDir();
    const auto expectUsage = [](const std::string& args, const std::string& message) {
        const auto r = runIllum(args);
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    };
    expectUsage(fmt::format("render {} -o {}x.png", scene, out),
                "is one image, and the scene is animated (121 frames)");
    expectUsage(fmt::format("render {} --time 9 -o {}x.png", scene, out),
                "--time: 9 s is outside the animation, [0, 5] s");
    expectUsage(fmt::format("render {} --time 0.5 -o {}x.png", still, out),
                "--time: 0.5 s is outside a still scene (only 0)");
    expectUsage(fmt::format("render {} --time 1 -o {}f-#.png", scene, out),
                "--time renders one instant");
    expectUsage(fmt::format("render {} --frames 5:2 -o {}f-#.png", scene, out),
                "--frames: '5:2' is not within the animation's frames, 0:120");
    expectUsage(fmt::format("render {} --frames 1:x -o {}f-#.png", scene, out),
                "--frames: expected A:B or A:B:STEP");
    expectUsage(fmt::format("render {} --frames 0:4:0 -o {}f-#.png", scene, out),
                "the step must be at least 1");
    expectUsage(fmt::format("render {} --skip-existing -o {}a.webp", scene, out),
                "--skip-existing: for frames");
    expectUsage(fmt::format("render {} --aov depth -o {}a.webp", scene, out), "--aov: for frames");
    expectUsage(fmt::format("render {} -o {}f-#-#.png", scene, out), "one run of '#'");
    expectUsage(fmt::format("render {} --quality 50 -o {}f-#.png", scene, out),
                "--quality: for a video");
}

// Without -o an animation is written as <scene name>.webp, where a still would be a PNG.
TEST(AnimationCli, TheDefaultOutputOfAnAnimationIsAWebP) {
    const fs::path dir = freshDir("anim-default-name");
    const auto r = testing::runCommand(
        "cd " + dir.string() + " && " + ILLUM_CLI_PATH + " render " + ILLUM_SOURCE_DIR +
        "/examples/lecture/shininess-sweep.yaml --width 32 --height 24 --set animation.fps=1 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "shininess-sweep.webp"));
    EXPECT_FALSE(fs::exists(dir / "shininess-sweep.png"));
}

TEST(AnimationCli, ExplainAtATime) {
    const std::string scene =
        std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/shininess-sweep.yaml";
    const auto earlyRun = runIllum("explain " + scene + " --time 0 --pixel 240,180 --json");
    const auto lateRun = runIllum("explain " + scene + " --time 5 --pixel 240,180 --json");
    ASSERT_EQ(earlyRun.exitCode, 0) << earlyRun.err;
    ASSERT_EQ(lateRun.exitCode, 0) << lateRun.err;
    // n is keyed from 1 at t = 0 to 200 at t = 5, with ks = 0.5 and the light fixed: the
    // specular term is 0.5·(R·V)^n, the same R·V at both times.
    const auto early = nlohmann::json::parse(earlyRun.out)["lights"][0];
    const auto late = nlohmann::json::parse(lateRun.out)["lights"][0];
    const double rv = early["R.V"].get<double>();
    EXPECT_DOUBLE_EQ(late["R.V"].get<double>(), rv);
    EXPECT_NEAR(early["specular"][0].get<double>(), 0.5 * rv, 1e-12);
    EXPECT_NEAR(late["specular"][0].get<double>(), 0.5 * std::pow(rv, 200.0), 1e-40);
}

TEST(FrameSequence, PatternsAndRanges) {
    EXPECT_EQ(app::framePath("out/f-####.png", 7), "out/f-0007.png");
    EXPECT_EQ(app::framePath("f#.exr", 123), "f123.exr");
    EXPECT_EQ(app::framePatternError("out/f-####.png"), "");
    EXPECT_NE(app::framePatternError("out#/f.png"), "");
    std::string error;
    const auto range = app::parseFrameRange("2:10:4", 11, error);
    ASSERT_TRUE(range) << error;
    EXPECT_EQ(range->frames(), (std::vector<int>{2, 6, 10}));
    EXPECT_FALSE(app::parseFrameRange("2:11", 11, error));
    EXPECT_FALSE(app::parseFrameRange("-1:3", 11, error));
    EXPECT_FALSE(app::parseFrameRange("3", 11, error));
}

}  // namespace
}  // namespace illum
