// SPDX-License-Identifier: Apache-2.0
// `illum eval` end to end: the JSON it prints and its error exits.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "illum/testing/run_command.h"

namespace illum {
namespace {

using testing::runIllum;

const char* kLectureExample =
    "eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --ka 0.1 --kd 0.45 --ks 0.5 "
    "--n 27 --ia 1 --ip 1";

void expectRelative(double actual, double expected, double rel = 1e-6) {
    EXPECT_NEAR(actual, expected, rel * std::fabs(expected)) << "expected " << expected;
}

TEST(EvalCli, LectureExampleJsonMatchesTheSpec) {
    const auto r = runIllum(std::string(kLectureExample) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["points"].size(), 1u);
    const auto& p = j["points"][0];
    const double spec = 0.5 * std::pow(2.0, -13.5);  // 0.5·(1/√2)^27
    for (int c = 0; c < 3; ++c) {
        expectRelative(p["ambient"][c], 0.1);
        expectRelative(p["lights"][0]["diffuse"][c], 0.45);
        expectRelative(p["lights"][0]["specular"][c], spec);
        expectRelative(p["I"][c], 0.55 + spec);
    }
    const auto& light = p["lights"][0];
    expectRelative(light["d"], 5.0);
    expectRelative(light["f_att"], 1.0);
    expectRelative(light["N.L"], 1.0);
    expectRelative(light["R.V"], 1.0 / std::sqrt(2.0));
    expectRelative(light["N.H"], std::cos(M_PI / 8.0));
    EXPECT_EQ(p["point"], nlohmann::json::array({0.0, 0.0, 0.0}));
}

TEST(EvalCli, TableNamesEveryTerm) {
    const auto r = runIllum(kLectureExample);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* word : {"ambient", "diffuse", "specular", "f_att", "N.L", "R.V", "N.H", "I ="})
        EXPECT_NE(r.out.find(word), std::string::npos) << word << " missing in\n" << r.out;
    EXPECT_NE(r.out.find("0.550043"), std::string::npos) << r.out;
}

TEST(EvalCli, BlinnAttenuationAndDirectionalLight) {
    const auto r = runIllum(
        "eval --point 0,0,0 --normal 0,1,0 --viewer-direction 0,-1,-1 --light 0,4,0 "
        "--light-direction 0,-1,0 --ip 1 --ip 0.5 --kd 0.5 --ks 0.5 --n 1 --specular blinn "
        "--attenuation polynomial --kc 1 --kl 0.5 --kq 0.25 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& lights = j["points"][0]["lights"];
    ASSERT_EQ(lights.size(), 2u);
    // Light 1: d = 4, f_att = 1/(1 + 2 + 4); light 2 directional: d = null, f_att = 1.
    expectRelative(lights[0]["f_att"], 1.0 / 7.0);
    EXPECT_TRUE(lights[1]["d"].is_null());
    expectRelative(lights[1]["f_att"], 1.0);
    // V = (0, 1, 1)/√2, L = (0, 1, 0): N·H = cos 22.5°; ka = kd = 0.5.
    const double nh = std::cos(M_PI / 8.0);
    expectRelative(lights[0]["specular"][0], 0.5 * nh / 7.0);
    expectRelative(lights[1]["specular"][0], 0.5 * 0.5 * nh);
    expectRelative(j["points"][0]["I"][1], 0.5 + 0.5 / 7.0 + 0.25 + 0.5 * nh / 7.0 + 0.25 * nh);
}

TEST(EvalCli, SweepReportsTheMaximum) {
    const auto r = runIllum(
        "eval --point -2,0,0 --point 0,0,0 --point 2,0,0 --normal 0,1,0 --ka 0.5 --kd 0.5 "
        "--ks 0 --n 1 --sweep-light -5,5,0:5,5,0 --sweep-viewer 5,5,0:-5,5,0 --samples 11 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["samples"].size(), 11u);
    EXPECT_EQ(j["samples"][5]["light"], nlohmann::json::array({0.0, 5.0, 0.0}));
    ASSERT_EQ(j["max"].size(), 3u);
    expectRelative(j["max"][1]["t"], 0.5);
    expectRelative(j["max"][1]["I"][0], 1.0);
    expectRelative(j["max"][0]["t"], 0.3);
    // At t = 0 A is brightest: 5/√34 > 5/√50 > 5/√74.
    const auto& first = j["samples"][0]["points"];
    EXPECT_GT(first[0]["I"][0].get<double>(), first[1]["I"][0].get<double>());
    EXPECT_GT(first[1]["I"][0].get<double>(), first[2]["I"][0].get<double>());
}

TEST(EvalCli, ProbeFileWithFlagOverride) {
    const std::string path = ::testing::TempDir() + "probe_cli.yaml";
    std::ofstream(path) << "points: [{name: P, position: [0, 0, 0]}]\n"
                           "lights: [{position: [0, 5, 0]}]\n"
                           "viewer: {position: [0, 5, 5]}\n"
                           "material: {kd: 0.45, ka: 0.1}\n";
    const auto r = runIllum("eval " + path + " --kd 0.2 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["points"][0]["name"], "P");
    expectRelative(j["points"][0]["I"][0], 0.1 + 0.2);
}

struct BadEval {
    const char* name;
    const char* args;
    const char* flag;  // the flag the one-line message must name
    int exitCode;
};

class EvalCliErrors : public ::testing::TestWithParam<BadEval> {};

std::string caseName(const ::testing::TestParamInfo<BadEval>& info) { return info.param.name; }

TEST_P(EvalCliErrors, OneLineNamingTheFlag) {
    const BadEval& bad = GetParam();
    const auto r = runIllum(std::string("eval ") + bad.args);
    EXPECT_EQ(r.exitCode, bad.exitCode) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_NE(r.err.find(bad.flag), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, EvalCliErrors,
    ::testing::Values(
        BadEval{"ZeroNormal", "--point 0,0,0 --normal 0,0,0 --viewer 0,5,5 --light 0,5,0",
                "--normal", 2},
        BadEval{"LightAtPoint", "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,0,0",
                "--light", 2},
        BadEval{"ViewerAtPoint", "--point 0,0,0 --normal 0,1,0 --viewer 0,0,0 --light 0,5,0",
                "--viewer", 2},
        BadEval{"UnknownAttenuation",
                "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --attenuation cubic",
                "--attenuation", 2},
        BadEval{"UnknownSpecular",
                "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --specular gouraud",
                "--specular", 2},
        BadEval{"ShortPoint", "--point 0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0", "--point",
                2},
        BadEval{"NotANumber", "--point 0,0,x --normal 0,1,0 --viewer 0,5,5 --light 0,5,0",
                "--point", 2},
        BadEval{"NegativeKd", "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --kd -1",
                "--kd", 2},
        BadEval{"NegativeN", "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --n -2",
                "--n", 2},
        BadEval{"NanKd", "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --kd nan",
                "--kd", 2},
        BadEval{"KcWithoutPolynomial",
                "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --kc 1", "--kc", 2},
        BadEval{"UnknownFlag",
                "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --bogus 1", "--bogus",
                2},
        BadEval{"MissingPoint", "--normal 0,1,0 --viewer 0,5,5 --light 0,5,0", "--point", 2},
        BadEval{"MissingViewer", "--point 0,0,0 --normal 0,1,0 --light 0,5,0", "--viewer", 2},
        BadEval{"MissingLight", "--point 0,0,0 --normal 0,1,0 --viewer 0,5,5", "--light", 2}),
    caseName);

TEST(EvalCli, BadProbeFileExitsOneWithPosition) {
    const std::string path = ::testing::TempDir() + "bad_probe.yaml";
    std::ofstream(path) << "points: [[0, 0, 0]]\nlights: [{position: [0, 5, 0]}]\n"
                           "viewer: {position: [0, 5, 5]}\nmaterial: {kd: 0.5, shiny: 3}\n";
    const auto r = runIllum("eval " + path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(path + ":4:21: error: unknown key 'shiny'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace illum

namespace illum {
namespace {

TEST(EvalCli, ExerciseProbeExample) {
    const auto r = testing::runIllum(std::string("eval ") + ILLUM_SOURCE_DIR +
                                     "/examples/lecture/exercise.yaml --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["max"].size(), 3u);
    EXPECT_EQ(j["max"][1]["name"], "P");
    // The light is overhead P at t = 0.5: I = ka·Ia + kd·Ip·1 = 1.
    EXPECT_DOUBLE_EQ(j["max"][1]["t"].get<double>(), 0.5);
    EXPECT_NEAR(j["max"][1]["I"][0].get<double>(), 1.0, 1e-12);
}

}  // namespace
}  // namespace illum

namespace illum {
namespace {

TEST(EvalCli, ExerciseAnswersAndPlot) {
    const std::string svg = ::testing::TempDir() + "exercise.svg";
    const auto r = testing::runIllum(std::string("eval ") + ILLUM_SOURCE_DIR +
                                     "/examples/lecture/exercise.yaml --plot " + svg);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // (a) P is brightest with the light overhead, and the viewer cannot matter (ks = 0).
    EXPECT_NE(r.out.find("point P: I = 1 at t = 0.5 (light (0, 4, 0)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the viewer's position does not matter"), std::string::npos);
    // (b) at the start the light is over the side of A: A, then P, then B.
    EXPECT_NE(r.out.find("at t = 0, brightest first: point A"), std::string::npos);
    EXPECT_LT(r.out.find("point A (I ="), r.out.find("point P (I ="));
    EXPECT_LT(r.out.find("point P (I ="), r.out.find("point B (I ="));
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<svg"), std::string::npos);
    EXPECT_NE(text.find("max 1 at t = 0.5"), std::string::npos);

    const auto j = testing::runIllum(std::string("eval ") + ILLUM_SOURCE_DIR +
                                     "/examples/lecture/exercise.yaml --json");
    const auto json = nlohmann::json::parse(j.out);
    EXPECT_TRUE(json["max"][1]["specular_zero"].get<bool>());
    EXPECT_EQ(json["start_order"], nlohmann::json::array({0, 1, 2}));
}

TEST(EvalCli, AnimatedPlotLoopsWithTheExerciseMotion) {
    const std::string svg = ::testing::TempDir() + "exercise-animated.svg";
    std::remove(svg.c_str());
    const auto r =
        testing::runIllum(std::string("eval ") + ILLUM_SOURCE_DIR +
                          "/examples/lecture/exercise.yaml --plot " + svg + " --plot-seconds 4");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto count = [&](const std::string& what) {
        int n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
        return n;
    };
    // 49 samples over 4 s, as exercise-motion.yaml's 49 frames at 12 fps: each held 1/12 s, one
    // loop 49/12 = 4.083333 s. A line (x1, x2) and a dot per point (cx, cy): 2 + 3·2 animations.
    EXPECT_EQ(count("<animate "), 8) << text;
    EXPECT_EQ(count("dur=\"4.083333s\" repeatCount=\"indefinite\" calcMode=\"discrete\""), 8);
    EXPECT_EQ(count("<circle class=\"now\""), 3);
    // P's dot: I = 0.5 + 0.5·4/sqrt(x² + 16) at the light's offset x = 6 − 12·k/48; y runs to
    // 1.1·max I = 1.1, so y = 340 − I/1.1·300: at k = 0 I = 0.5 + 2/sqrt(52) = 0.777350,
    // y = 128.00 (127.9954); at k = 24 (t = 0.5) I = 1, y = 67.27.
    const auto p = text.find(
        "<circle class=\"now\" cx=\"70.00\" cy=\"128.00\" r=\"5\" "
        "fill=\"white\" stroke=\"#1f77b4\"");
    ASSERT_NE(p, std::string::npos) << text;
    const auto cy = text.find("attributeName=\"cy\"", p);
    const auto values = text.find("values=\"", cy);
    const auto end = text.find('"', values + 8);
    std::vector<std::string> ys;
    std::string list = text.substr(values + 8, end - values - 8);
    for (std::size_t at = 0; at <= list.size();) {
        const auto semi = std::min(list.find(';', at), list.size());
        ys.push_back(list.substr(at, semi - at));
        at = semi + 1;
    }
    ASSERT_EQ(ys.size(), 49u);
    EXPECT_EQ(ys[0], "128.00");
    EXPECT_EQ(ys[24], "67.27");
    EXPECT_EQ(ys[48], "128.00");
}

TEST(EvalCli, PlotSecondsUsageErrors) {
    const std::string probe =
        std::string("eval ") + ILLUM_SOURCE_DIR + "/examples/lecture/exercise.yaml";
    const std::string svg = ::testing::TempDir() + "never.svg";
    std::remove(svg.c_str());
    for (const std::string& args :
         {probe + " --plot-seconds 4", probe + " --plot " + svg + " --plot-seconds 0",
          probe + " --plot " + svg + " --plot-seconds -1",
          probe + " --plot " + svg + " --plot-seconds soon",
          probe + " --plot " + svg + " --plot-seconds inf"}) {
        const auto r = testing::runIllum(args);
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
        EXPECT_NE(r.err.find("--plot-seconds"), std::string::npos) << r.err;
        EXPECT_FALSE(std::ifstream(svg).good()) << args << " wrote " << svg;
    }
}

TEST(EvalCli, PlotNeedsASweep) {
    const auto r = testing::runIllum(
        "eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --plot /tmp/x.svg");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--plot"), std::string::npos);
}

}  // namespace
}  // namespace illum
