// The library facade (include/illum/illum.h) against the renderer it wraps.

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "illum/illum.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

TEST(SceneDocument, RendersWhatTheRendererRenders) {
    const SceneDocument grid = SceneDocument::lecture();
    EXPECT_EQ(grid.width(), 1920);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    settings.samples = 4;
    settings.aovs = {"specular", "depth"};
    const Rendering r = grid.render(settings);
    const Image expected =
        render(Scene(loadSceneString(defaultSceneText(), "g.yaml",
                                     {"output.width=64", "output.height=36", "output.samples=4"})));
    ASSERT_EQ(r.image.size(), expected.pixels.size());
    EXPECT_TRUE(
        std::equal(r.image.data(), r.image.data() + r.image.size(), expected.pixels.data()));
    ASSERT_EQ(r.aovs.size(), 2u);
    EXPECT_EQ(r.aovs[0].first, "specular");
    EXPECT_EQ(r.aovs[1].second.width, 64);
    // Copies share the pixels.
    const FloatImage copy = r.image;
    EXPECT_EQ(copy.data(), r.image.data());
}

TEST(SceneDocument, SetIsAnOverrideAndABadOneChangesNothing) {
    SceneDocument doc = SceneDocument::lecture();
    doc.set("output.width", "32");
    doc.set("output.height", "18");
    EXPECT_EQ(doc.width(), 32);
    EXPECT_EQ(doc.overrides(), (std::vector<std::string>{"output.width=32", "output.height=18"}));
    try {
        doc.set("materials.n27-ks050.kd", "-2");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "--set materials.n27-ks050.kd=-2:1:1: error: kd must be >= 0 (got -2)");
    }
    EXPECT_EQ(doc.overrides().size(), 2u);
    EXPECT_EQ(doc.render().image.width, 32);
    RenderSettings bad;
    bad.aovs = {"glow"};
    EXPECT_THROW(doc.render(bad), Error);
    bad.aovs.clear();
    bad.samples = 3;
    EXPECT_THROW(doc.render(bad), Error);
}

TEST(SceneDocument, ParseReportsPositionsAndExplainMatchesThePixel) {
    try {
        SceneDocument::parse("materials:\n  m: {ks: [1, 2]}\n", "mine.yaml");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.location().file, "mine.yaml");
        EXPECT_EQ(e.location().line, 2);
    }
    const SceneDocument grid = SceneDocument::lecture();
    RenderSettings settings;
    settings.width = 96;
    settings.height = 54;
    const Rendering r = grid.render(settings);
    const auto j = nlohmann::json::parse(grid.explainJson(31, 20, 96, 54));
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(static_cast<float>(j["final"][c].get<double>()), r.image.at(31, 20)[c]);
    EXPECT_NE(grid.explainText(31, 20, 96, 54).find("I = ambient"), std::string::npos);
}

TEST(SceneDocument, EvaluateProbeIsIllumEval) {
    const auto j = nlohmann::json::parse(evaluateProbe(
        "points: [[0, 0, 0]]\nnormal: [0, 1, 0]\nmaterial: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27}\n"
        "lights: [{position: [0, 5, 0]}]\nviewer: {position: [0, 5, 5]}\n"));
    // The worked example of docs/model.md: I = 0.1 + 0.45 + 0.5·(1/√2)^27.
    EXPECT_NEAR(j["points"][0]["I"][0].get<double>(), 0.55 + 0.5 * std::pow(0.5, 13.5), 1e-12);
}

}  // namespace
}  // namespace illum
