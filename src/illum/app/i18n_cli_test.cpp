// SPDX-License-Identifier: Apache-2.0
// `--lang`: explain and eval (its text and its plot) in European Portuguese, the default
// taken from the environment, and the flag's errors.

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "illum/testing/run_command.h"

namespace illum {
namespace {

using testing::runCommand;
using testing::runIllum;

bool hasText(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string exerciseProbe() {
    return std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/exercise.yaml";
}

TEST(I18nCli, ExplainInPortuguese) {
    const auto r = runIllum("explain --pixel 1256,836 --lang pt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The sphere n = 27, ks = 0.5 of the grid, lit by its one light (Ia = Ip = 1, ka = 0.1,
    // kd = 0.45): the lecture's words around the lecture's notation, the numbers unchanged.
    for (const char* text :
         {"píxel (1256, 836) de 1920x1080: raio central a partir de (0, 0, 20) na direcção",
          "intersecção: objecto 13 (sphere, ",
          "material 'n27-ks050', à distância t = ", "ambiente = ka·Ia·Od\n",
          "  ambiente_R = 0.1·1·1 = 0.1\n", "luz 1 (point em (-10, 10, 15), atenuação none):",
          "f_att = 1 (sem atenuação: attenuation none) = 1",
          "  difusa_R = f_att·Ip·kd·Od·(N·L) = 1·1·0.45·1·",
          "  especular_R = f_att·Ip·ks·Os·max(R·V, 0)^n = 1·1·0.5·1·",
          "I = ambiente + Σ(difusa + especular) = ",
          "reflectida = 0, transmitida = 0 (sem raios secundários: o material não tem kr nem "
          "kt)",
          "final (linear, tal como renderizado) = ", "8 bits (linear) = (255, 255, 255)"})
        EXPECT_TRUE(hasText(r.out, text)) << text << "\n" << r.out;
    // No English word is left (the notation and the scene's keywords stay).
    for (const char* english : {"pixel", "hit:", " ambient_", "= ambient ", " diffuse", " specular",
                                "light 1", "reflected", "final (linear, as"})
        EXPECT_FALSE(hasText(r.out, english)) << english << "\n" << r.out;
    // The same numbers as in English: only the words differ.
    const auto en = runIllum("explain --pixel 1256,836 --lang en");
    ASSERT_EQ(en.exitCode, 0);
    EXPECT_TRUE(hasText(en.out, "  ambient_R = 0.1·1·1 = 0.1\n"));
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'),
              std::count(en.out.begin(), en.out.end(), '\n'));
}

TEST(I18nCli, ExplainDepthCueAndMissInPortuguese) {
    const std::string scene = std::string(ILLUM_SOURCE_DIR) + "/examples/lecture/depth-cue.yaml";
    const auto hit = runIllum("explain " + scene + " --pixel 400,225 --lang pt");
    ASSERT_EQ(hit.exitCode, 0) << hit.err;
    EXPECT_TRUE(hasText(hit.out, "atenuação atmosférica: profundidade")) << hit.out;
    EXPECT_TRUE(hasText(hit.out, "I'_R = s0·I + (1 − s0)·Idc = ")) << hit.out;
    const auto miss = runIllum("explain " + scene + " --pixel 0,0 --lang pt");
    ASSERT_EQ(miss.exitCode, 0) << miss.err;
    EXPECT_TRUE(hasText(miss.out, "sem intersecção: o raio sai da cena")) << miss.out;
}

TEST(I18nCli, EvalTableInPortuguese) {
    // The lecture's example: N = (0, 1, 0), L = (0, 1, 0) from the light at (0, 5, 0), V from
    // (0, 5, 5): N·L = 1, so diffuse = 0.45 and ambient = 0.1.
    const auto r = runIllum(
        "eval --point 0,0,0 --normal 0,1,0 --viewer 0,5,5 --light 0,5,0 --ka 0.1 --kd 0.45 "
        "--ks 0.5 --n 27 --lang pt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* text :
         {"ponto 1 (0, 0, 0)", "  ambiente  ka*Ia*Od", "  luz 1: point em (0, 5, 0)",
          "    difusa   f_att*Ip*kd*Od*(N.L)", "    especular f_att*Ip*ks*Os*(R.V)^n",
          "  I = ambiente + soma(difusa + especular)"})
        EXPECT_TRUE(hasText(r.out, text)) << text << "\n" << r.out;
    EXPECT_TRUE(hasText(r.out, "0.1         0.1         0.1")) << r.out;
    EXPECT_TRUE(hasText(r.out, "0.45        0.45        0.45")) << r.out;
}

TEST(I18nCli, EvalExerciseAndPlotInPortuguese) {
    const std::string svg = ::testing::TempDir() + "exercise-pt.svg";
    const auto r = runIllum("eval " + exerciseProbe() + " --lang pt --plot " + svg);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The exercise's answers (docs/exercise.md): P brightest with the light overhead, at
    // t = 0.5; at the start A, then P, then B.
    for (const char* text :
         {"varrimento: 49 amostras, t de 0 a 1; luz (-6, 4, 0) -> (6, 4, 0); observador (6, 4, "
          "0) -> (-6, 4, 0)",
          "maior intensidade (pela soma de R, G, B):",
          "  ponto P: I = 1 em t = 0.5 (luz (0, 4, 0), observador (0, 4, 0)), onde N.L = 1",
          "a posição do observador não importa",
          "em t = 0, do mais iluminado para o menos iluminado: ponto A (I = 0.9), ponto P"})
        EXPECT_TRUE(hasText(r.out, text)) << text << "\n" << r.out;
    std::ifstream in(svg);
    const std::string plot((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(
        hasText(plot, ">I em cada ponto enquanto a fonte de luz e o observador se deslocam<"));
    EXPECT_TRUE(hasText(plot, "fonte de luz P_L0 -&gt; P_L1, observador P_V0 -&gt; P_V1"));
    EXPECT_TRUE(hasText(plot, ">máx. 1 em t = 0.5<")) << plot;
    EXPECT_FALSE(hasText(plot, "max 1 at"));
}

TEST(I18nCli, DefaultFromTheEnvironment) {
    const std::string cli = std::string(ILLUM_CLI_PATH) + " explain --pixel 1256,836";
    const auto env = [&](const std::string& vars) {
        return runCommand("env -u LANGUAGE -u LC_ALL -u LC_MESSAGES -u LANG " + vars + " " + cli);
    };
    EXPECT_TRUE(hasText(env("LANG=pt_PT.UTF-8").out, "ambiente_R = 0.1·1·1"));
    EXPECT_TRUE(hasText(env("").out, "ambient_R = 0.1·1·1"));
    EXPECT_TRUE(hasText(env("LANG=C.UTF-8").out, "ambient_R = 0.1·1·1"));
    EXPECT_TRUE(hasText(env("LANG=en_US.UTF-8 LC_MESSAGES=pt_PT").out, "ambiente_R"));
    EXPECT_TRUE(hasText(env("LANG=pt_PT.UTF-8 LANGUAGE=en").out, "ambient_R"));
    // --lang wins over the environment.
    EXPECT_TRUE(
        hasText(runCommand("LANG=pt_PT.UTF-8 LANGUAGE=pt " + cli + " --lang en").out, "ambient_R"));
}

TEST(I18nCli, UnknownLanguageIsAUsageError) {
    const auto a = runIllum("explain --pixel 1,1 --lang fr");
    EXPECT_EQ(a.exitCode, 2);
    EXPECT_TRUE(hasText(a.err, "--lang")) << a.err;
    const auto b = runIllum("eval " + exerciseProbe() + " --lang de");
    EXPECT_EQ(b.exitCode, 2);
    EXPECT_TRUE(hasText(b.err, "--lang")) << b.err;
    const auto c = runIllum("serve --lang es --port 0");
    EXPECT_EQ(c.exitCode, 2);
    EXPECT_TRUE(hasText(c.err, "--lang")) << c.err;
}

}  // namespace
}  // namespace illum
