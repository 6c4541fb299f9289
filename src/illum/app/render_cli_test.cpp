// SPDX-License-Identifier: Apache-2.0
// `illum render` end to end: outputs, exit codes, and that nothing is written on errors.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "illum/io/pfm_reader.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/testing/png.h"
#include "illum/testing/run_command.h"

namespace illum {
namespace {

namespace fs = std::filesystem;
using testing::runIllum;

std::string cliTemp(const std::string& name) { return ::testing::TempDir() + name; }

TEST(RenderCli, EmbeddedGridWithOverridesMatchesTheLibrary) {
    const std::string out = cliTemp("grid-cli.pfm");
    fs::remove(out);
    const auto r = runIllum("render -o " + out + " --width 96 --height 54 --samples 4 --threads 2");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The closing line: each stage's time, in the order they run.
    const std::regex closing(
        "illum: 96x54, 4 spp, read in [0-9.]+ ms, built in [0-9.]+ ms, rendered in [0-9.]+ ms "
        "\\([0-9.]+ Mrays/s\\), written in [0-9.]+ ms -> .*grid-cli\\.pfm\n");
    EXPECT_TRUE(std::regex_search(r.err, closing)) << r.err;
    const Image cli = readPfm(out);
    const Image lib =
        render(Scene(loadSceneString(defaultSceneText(), "phong-grid.yaml",
                                     {"output.width=96", "output.height=54", "output.samples=4"})));
    EXPECT_TRUE(cli.pixels == lib.pixels);
}

TEST(RenderCli, AdaptiveFlagIsTheSceneKey) {
    // --adaptive is output.adaptive=true: the image the library makes with the key, and the
    // closing line says how many pixels were refined; --aov samples shows 1, 5 and 9 samples.
    const std::string out = cliTemp("grid-adaptive.pfm");
    fs::remove(out);
    const auto r = runIllum("render -o " + out +
                            " --width 96 --height 54 --adaptive --aov samples --aov-format pfm");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("96x54, adaptive 1, 5 or 9 spp ("), std::string::npos) << r.err;
    const Image cli = readPfm(out);
    const Image lib = render(
        Scene(loadSceneString(defaultSceneText(), "phong-grid.yaml",
                              {"output.width=96", "output.height=54", "output.adaptive=true"})));
    EXPECT_TRUE(cli.pixels == lib.pixels);
    const Image samples = readPfm(cliTemp("grid-adaptive.samples.pfm"));
    int five = 0, nine = 0;
    for (float v : samples.pixels) {
        EXPECT_TRUE(v == 1.0f || v == 5.0f || v == 9.0f) << v;
        five += v == 5.0f;
        nine += v == 9.0f;
    }
    EXPECT_GT(five, 0);
    EXPECT_GT(nine, 0);
}

TEST(RenderCli, DefaultOutputNameIsTheSceneName) {
    const fs::path dir = cliTemp("default-name");
    fs::create_directories(dir);
    const auto r = testing::runCommand("cd " + dir.string() + " && " + ILLUM_CLI_PATH +
                                       " render --width 32 --height 18 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // -q
    const auto png = testing::readPng((dir / "phong-grid.png").string());
    EXPECT_EQ(png.width, 32);
}

TEST(RenderCli, HugePagesSettingLeavesTheImageAsItWas) {
    // ILLUM_HUGE_PAGES (util/huge_pages.h): on, off and timed render the same bytes; a value it
    // does not know is refused before anything is read or written.
    std::string first;
    for (const char* setting : {"on", "off", "auto"}) {
        const std::string out = cliTemp(std::string("huge-") + setting + ".png");
        const auto r =
            testing::runCommand(std::string("ILLUM_HUGE_PAGES=") + setting + " " + ILLUM_CLI_PATH +
                                " render -q --width 64 --height 36 " + "-o " + out);
        ASSERT_EQ(r.exitCode, 0) << setting << ": " << r.err;
        std::ifstream in(out, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        if (first.empty()) first = bytes;
        EXPECT_TRUE(bytes == first) << setting;
    }
    const std::string out = cliTemp("huge-maybe.png");
    fs::remove(out);
    const auto r = testing::runCommand("ILLUM_HUGE_PAGES=maybe " + std::string(ILLUM_CLI_PATH) +
                                       " render -q --width 64 --height 36 -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err,
              "illum render: error: ILLUM_HUGE_PAGES=maybe: unknown setting (expected auto, on "
              "or off)\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, EveryLectureSceneRenders) {
    for (const char* name :
         {"phong-grid", "ambient-only", "diffuse-only", "ambient-diffuse", "attenuation",
          "attenuation-faces", "phong-vs-blinn", "rgb", "depth-cue", "phong-grid/sphere",
          "near-far-light", "atmosphere", "specular-weight", "flat-faces"}) {
        std::string file = name;
        std::replace(file.begin(), file.end(), '/', '-');
        const std::string out = cliTemp(file + ".png");
        const auto r = runIllum(std::string("render ") + ILLUM_SOURCE_DIR + "/examples/lecture/" +
                                name + ".yaml -q --width 64 --height 36 -o " + out);
        EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
        EXPECT_TRUE(fs::exists(out)) << name;
    }
}

TEST(RenderCli, BadSceneExitsOneAndWritesNothing) {
    const std::string scene = cliTemp("bad.yaml");
    std::ofstream(scene) << "materials:\n  m: {kd: -1}\n";
    const std::string out = cliTemp("bad-out.png");
    fs::remove(out);
    const auto r = runIllum("render " + scene + " -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, scene + ":2:11: error: kd must be >= 0 (got -1)\n");
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, BadOverrideExitsTwo) {
    const std::string out = cliTemp("override-out.png");
    fs::remove(out);
    auto r = runIllum("render -o " + out + " --set materials.n3-ks010.n=-3");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--set materials.n3-ks010.n=-3:1:1: error: n must be >= 0"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
    r = runIllum("render -o " + out + " --width 0");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "illum render: error: --width: width must be in [1, 65536] pixels (got 0)\n");
    EXPECT_EQ(runIllum("render -o " + out + " --height -5").exitCode, 2);
    EXPECT_EQ(runIllum("render -o " + out + " --samples 2").exitCode, 2);
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, BadOutputs) {
    auto r = runIllum("render -o " + cliTemp("x.jpg"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown image format '.jpg'"), std::string::npos) << r.err;
    r = runIllum("render -o " + cliTemp("no/such/dir/x.png"));
    EXPECT_EQ(r.exitCode, 3);
    r = runIllum("render /no/such/scene.yaml");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, "/no/such/scene.yaml: error: cannot open the scene file\n");
}

TEST(RenderCli, AnObjModelRendersWithItsOwnScene) {
    const std::string model = std::string(ILLUM_SOURCE_DIR) + "/examples/obj/illum-models.obj";
    const std::string out = cliTemp("illum-models.png");
    fs::remove(out);
    auto r = runIllum("render " + model + " -q --width 64 --height 36 -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // the example's MTL is fully supported
    EXPECT_EQ(testing::readPng(out).width, 64);
    // --scene overlays a scene file; --set reaches the MTL's materials by name.
    const std::string overlay = cliTemp("overlay.yaml");
    std::ofstream(overlay) << "output: {width: 40, height: 20}\n";
    r = runIllum("render " + model + " -q --scene " + overlay + " --set materials.plastic.n=5 -o " +
                 out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(testing::readPng(out).height, 20);
    // --scene without an OBJ is a usage error.
    r = runIllum("render --scene " + overlay + " -o " + out);
    EXPECT_EQ(r.exitCode, 2);
}

TEST(RenderCli, OtherModelFormatsRenderWithTheirOwnScene) {
    // A PLY quad with vertex colours (red, green, blue, white corners) and an OFF quad, framed
    // and lit as an OBJ is; --set reaches the PLY's vertex-colors material, --scene overlays.
    const std::string dir = cliTemp("models-cli");
    fs::create_directories(dir);
    std::ofstream(dir + "/tri.ply")
        << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
           "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 255\n3 0 1 2\n3 0 2 3\n";
    std::ofstream(dir + "/quad.off") << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
    const std::string out = dir + "/m.pfm";
    for (const char* model : {"/tri.ply", "/quad.off"}) {
        fs::remove(out);
        const auto r = runIllum("render " + dir + model + " -q --width 32 --height 18 -o " + out);
        ASSERT_EQ(r.exitCode, 0) << model << ": " << r.err;
        const Image image = readPfm(out);
        // The model fills the middle of the frame: not the background there.
        const Rgb px = image.rgb(16, 9);
        EXPECT_GT(std::abs(px.r - 0.05) + std::abs(px.g - 0.055) + std::abs(px.b - 0.065), 0.05)
            << model;
    }
    // kd = 0, ka·Ia = 0.1 (the generated ambient): the centre is ka·Ia·Od with Od a vertex
    // colour mix, no channel above 0.1 (no highlight: ks = 0 too).
    const std::string overlay = dir + "/dim.yaml";
    std::ofstream(overlay) << "output: {width: 32, height: 18, encoding: linear}\n";
    fs::remove(out);
    auto r = runIllum("render " + dir + "/tri.ply -q --scene " + overlay +
                      " --set materials.vertex-colors.kd=0 --set materials.vertex-colors.ks=0 -o " +
                      out);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Rgb centre = readPfm(out).rgb(16, 9);
    for (int c = 0; c < 3; ++c) EXPECT_LE(centre[c], 0.1 + 1e-6) << c;
    EXPECT_GT(centre.r + centre.g + centre.b, 0.05);

    // A binary STL that promises 5 facets and holds 1: exit 1, the file named, nothing written.
    std::string stl(80, ' ');
    stl += std::string("\x05\0\0\0", 4) + std::string(50, '\0');
    std::ofstream(dir + "/cut.stl", std::ios::binary) << stl;
    fs::remove(out);
    r = runIllum("render " + dir + "/cut.stl -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.rfind(dir + "/cut.stl: error: cannot import the model: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, ObjProblemsAreWarningsOrPositionedErrors) {
    const std::string dir = cliTemp("objcli");
    fs::create_directories(dir);
    std::ofstream(dir + "/warn.obj") << "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                        "usemtl nothing\nf 1 2 3\n";
    const std::string out = dir + "/warn.png";
    fs::remove(out);
    auto r = runIllum("render " + dir + "/warn.obj -q --width 16 --height 9 -o " + out);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find(dir + "/warn.obj:1: warning: cannot open the material library"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("usemtl 'nothing' names no material"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out));

    std::ofstream(dir + "/bad.obj", std::ios::binary) << "v 0 0 0\r\nv 1 0 0\r\nf 1 2 3\r\n";
    const std::string badOut = dir + "/bad.png";
    fs::remove(badOut);
    r = runIllum("render " + dir + "/bad.obj -o " + badOut);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, dir +
                         "/bad.obj:3:7: error: vertex index 3 out of range (the file has 2 "
                         "vertices)\n");
    EXPECT_FALSE(fs::exists(badOut));
    r = runIllum("render " + dir + "/none.obj -o " + badOut);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cannot open the OBJ file"), std::string::npos) << r.err;
}

// An OBJ whose size implies more memory than --max-memory is refused before it is read; one
// being read stops on Ctrl-C (exit 130) with nothing written.
TEST(RenderCli, ChecksAnObjsMemoryFirstAndStopsItsReadOnCtrlC) {
    const std::string dir = cliTemp("obj-limits");
    fs::create_directories(dir);
    const std::string obj = dir + "/big.obj";
    {
        // About 200 MB of vertices and faces: a second or more to read on 2 cores.
        std::string block;
        for (int i = 0; i < 20000; ++i)
            block += fmt::format("v {}.125 {}.25 0.5\nv {}.5 {}.75 1.5\nv 2.5 3.5 {}.5\n", i, i, i,
                                 i, i);
        for (int i = 0; i < 20000; ++i)
            block += fmt::format("f {} {} {}\n", 3 * i + 1, 3 * i + 2, 3 * i + 3);
        std::ofstream file(obj, std::ios::binary);
        while (file.tellp() < 200'000'000) file << block;
    }
    const std::string out = dir + "/out.png";
    fs::remove(out);
    auto r = runIllum("render " + obj + " --max-memory 100 -q -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(obj + ": error: the file is "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("MiB --max-memory allows"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    const std::string script =
        fmt::format("{} render {} -q -o {} & pid=$!; sleep 0.2; kill -INT $pid; wait $pid; echo $?",
                    ILLUM_CLI_PATH, obj, out);
    r = testing::runCommand("bash -c '" + script + "'");
    EXPECT_EQ(r.out, "130\n") << r.err;
    EXPECT_NE(r.err.find("interrupted: stopped, nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(dir);
}

// A render long enough to interrupt (seconds), signalled after it has started: it must stop
// within a second, exit 128 + the signal, and leave nothing under the output name.
void expectStopsOn(const char* signal, int code) {
    const std::string out = cliTemp(std::string("interrupted-") + signal + ".png");
    fs::remove(out);
    const std::string script = fmt::format(
        "{} render --width 4096 --height 4096 --samples 64 -q -o {} & pid=$!; sleep 0.7; "
        "start=$(date +%s%N); kill -{} $pid; wait $pid; code=$?; end=$(date +%s%N); "
        "echo $code $(( (end - start) / 1000000 ))",
        ILLUM_CLI_PATH, out, signal);
    const auto r = testing::runCommand("bash -c '" + script + "'");
    int exitCode = -1, ms = -1;
    ASSERT_EQ(std::sscanf(r.out.c_str(), "%d %d", &exitCode, &ms), 2) << r.out << r.err;
    EXPECT_EQ(exitCode, code) << r.err;
#ifdef NDEBUG
    constexpr int kLimit = 1000;  // optimised builds (CI): far within it
#else
    // Unoptimised, the 200 MB image's element-wise set-up and tear-down alone take a second.
    constexpr int kLimit = 4000;
#endif
    EXPECT_LT(ms, kLimit) << "took " << ms << " ms to stop";
    EXPECT_NE(r.err.find("stopped, nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    // No temporary file left beside it either.
    for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
        EXPECT_EQ(entry.path().filename().string().find(".interrupted-"), std::string::npos)
            << entry.path();
}

TEST(RenderCli, CtrlCStopsWithinASecondAndWritesNothing) { expectStopsOn("INT", 130); }
TEST(RenderCli, SigtermStopsWithinASecondAndWritesNothing) { expectStopsOn("TERM", 143); }

// `illum serve` in the background of a script (which ignores SIGINT there, as `&` does)
// stops on Ctrl-C and SIGTERM with exit 0; a port already taken is exit 3.
TEST(ServeCli, StopsOnSignalsAndReportsAPortInUse) {
    for (const char* signal : {"INT", "TERM"}) {
        const std::string script = fmt::format(
            "{} serve --port 0 > /dev/null & pid=$!; sleep 1; kill -{} $pid; wait $pid; "
            "echo $?",
            ILLUM_CLI_PATH, signal);
        const auto r = testing::runCommand("bash -c '" + script + "'");
        EXPECT_EQ(r.out, "0\n") << signal << r.err;
        EXPECT_NE(r.err.find("illum serve: stopped"), std::string::npos) << r.err;
    }
    const std::string taken = fmt::format(
        "{0} serve --port 0 > url & pid=$!; sleep 1; port=$(sed -n "
        "\"s/.*:\\([0-9]*\\)\\/.*/\\1/p\" url); "
        "{0} serve --port $port; echo $?; kill $pid; wait $pid",
        ILLUM_CLI_PATH);
    const auto r =
        testing::runCommand("cd " + ::testing::TempDir() + " && bash -c '" + taken + "'");
    EXPECT_EQ(r.out, "3\n") << r.err;
    EXPECT_NE(r.err.find("illum serve: error: cannot listen on 127.0.0.1:"), std::string::npos)
        << r.err;
}

TEST(RenderCli, LimitsRefuseBeforeAllocating) {
    const std::string out = cliTemp("limited.png");
    fs::remove(out);
    // 1920×1080 needs about 36 MiB of images: refused under a 10 MiB limit.
    auto r = runIllum("render --width 1920 --height 1080 --max-memory 10 -o " + out);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err,
              "illum render: error: the render needs about 35.6 MiB, more than the 10.0 MiB "
              "--max-memory allows\n");
    // Sides beyond --max-size (16384 by default).
    r = runIllum("render --width 20000 --height 10 -o " + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("20000x10 pixels exceeds the largest side allowed, 16384"),
              std::string::npos)
        << r.err;
    // Hours of work: refused with the estimate unless --allow-long.
    r = runIllum("render --width 16384 --height 16384 --samples 1024 --max-memory 100000 -o " +
                 out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("hours"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--allow-long runs it anyway"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    // Within the limits (raised), it renders.
    r = runIllum("render --width 20000 --height 4 --max-size 20000 -q -o " + out);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(testing::readPng(out).width, 20000);
}

}  // namespace
}  // namespace illum
