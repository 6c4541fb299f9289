// SPDX-License-Identifier: Apache-2.0
// The library facade (include/illum/illum.h) against the renderer it wraps.

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "illum/illum.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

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

// Pixels of `doc` at 48×27, and those of a scene built from scratch with the same overrides.
bool sameAsFreshBuild(const SceneDocument& doc, const std::string& text) {
    RenderSettings small;
    small.width = 48;
    small.height = 27;
    const Rendering r = doc.render(small);
    std::vector<std::string> overrides = doc.overrides();
    overrides.insert(overrides.end(), {"output.width=48", "output.height=27"});
    const Image fresh = render(Scene(loadSceneString(text, "fresh.yaml", overrides)));
    return r.image.size() == fresh.pixels.size() &&
           std::equal(r.image.data(), r.image.data() + r.image.size(), fresh.pixels.data());
}

TEST(SceneDocument, EditsOfMaterialsLightsAndCameraShareTheBuiltGeometry) {
    const std::string text = R"(
camera: {eye: [0, 2, 10], look_at: [0, 0, 0]}
lights: [{position: [5, 5, 5]}]
materials: {shiny: {kd: 0.5, ks: 0.5, n: 20}, glass: {kd: 0.1, kt: 0.8, ior: 1.5}}
objects:
  - {type: sphere, center: [-1, 0, 0], radius: 1, material: shiny}
  - {type: icosphere, subdivisions: 2, center: [1.5, 0, 0], material: glass}
  - {type: box, min: [-3, -2, -2], max: [3, -1.5, 2], material: shiny}
model: {shadows: true}
)";
    const SceneDocument base = SceneDocument::parse(text, "edits.yaml");
    // Each of these keeps the objects: the new document shares the BVH and renders what a
    // fresh build of the same overrides renders.
    for (const std::vector<std::string>& edit : std::vector<std::vector<std::string>>{
             {"materials.shiny.n=200", "materials.glass.kt=0.3"},
             {"lights.0.position=[-5, 5, 5]", "lights.0.intensity=[1, 0.5, 0.5]"},
             {"camera.eye=[3, 3, 9]"},
             {"model.specular=blinn", "model.shadows=false", "depth_cue={front: 8, back: 14}"},
             {"output.samples=4"}}) {
        const SceneDocument edited = base.withOverrides(edit);
        EXPECT_TRUE(edited.sharesGeometryWith(base)) << edit[0];
        EXPECT_TRUE(sameAsFreshBuild(edited, text)) << edit[0];
    }
    // Edits of objects, or of the shading mode meshes are built for, build it again.
    for (const char* edit :
         {"objects.0.radius=0.5", "objects.2.material=glass", "model.shading=gouraud"}) {
        const SceneDocument edited = base.withOverrides({std::string(edit)});
        EXPECT_FALSE(edited.sharesGeometryWith(base)) << edit;
        EXPECT_TRUE(sameAsFreshBuild(edited, text)) << edit;
    }
    // A bad edit throws and names itself.
    try {
        (void)base.withOverrides({"materials.shiny.kd=-1"});
        ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.location().file, "--set materials.shiny.kd=-1");
    }
}

TEST(SceneDocument, PlanesAreBuiltAgainWhenTheEyeChangesTheScale) {
    const std::string text = R"(
camera: {eye: [0, 1, 6], look_at: [0, 0, 0]}
lights: [{position: [3, 4, 5]}]
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1}
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0]}
)";
    const SceneDocument base = SceneDocument::parse(text, "plane.yaml");
    // Inside the sphere's box the eye leaves the scale alone.
    const SceneDocument near = base.withOverrides({"camera.eye=[0, 1, 0.5]"});
    const SceneDocument far = base.withOverrides({"camera.eye=[0, 30, 60]"});
    EXPECT_FALSE(far.sharesGeometryWith(base));
    EXPECT_TRUE(sameAsFreshBuild(far, text));
    EXPECT_TRUE(sameAsFreshBuild(near, text));
}

TEST(SceneDocument, YamlRendersTheSameSceneFromAnywhere) {
    SceneDocument doc = SceneDocument::open(ILLUM_SOURCE_DIR "/examples/obj/illum-models.yaml");
    doc.set("lights.1.intensity", "0.6");
    doc.set("camera.fov_y", "40");
    const std::string text = doc.yaml();
    // Paths are absolute, so the text loads from another folder.
    EXPECT_NE(text.find(ILLUM_SOURCE_DIR "/examples/obj/illum-models.obj"), std::string::npos)
        << text;
    const SceneDocument copy = SceneDocument::parse(text, "/tmp/elsewhere/exported.yaml");
    RenderSettings small;
    small.width = 64;
    small.height = 36;
    const Rendering a = doc.render(small);
    const Rendering b = copy.render(small);
    ASSERT_EQ(a.image.size(), b.image.size());
    EXPECT_TRUE(std::equal(a.image.data(), a.image.data() + a.image.size(), b.image.data()));
    // The lecture's grid exports its overrides.
    SceneDocument grid = SceneDocument::lecture();
    grid.set("materials.n27-ks050.n", "123");
    EXPECT_NE(grid.yaml().find("123"), std::string::npos);
    EXPECT_EQ(SceneDocument::parse(grid.yaml()).withOverrides({}).overrides().size(), 0u);
}

// A sphere under a light that crosses above it, from x = −6 at 0 s to x = 6 at 1 s.
std::string movingLight(const char* interpolation = "linear") {
    return std::string("animation: {duration: 1, fps: 4}\n") +
           "camera: {eye: [0, 0, 8], look_at: [0, 0, 0]}\n"
           "lights: [{position: {keys: [[0, [-6, 4, 0]], [1, [6, 4, 0]]], interpolation: " +
           interpolation +
           "}}]\n"
           "materials: {m: {kd: 0.6, ks: 0.5, n: 30}}\n"
           "objects: [{type: sphere, center: [0, 0, 0], radius: 1.5, material: m}]\n"
           "output: {width: 48, height: 27}\n";
}

// The same scene, still, with the light at x = `x` (on the same lines: explain names the
// objects' lines).
std::string stillLight(const std::string& x) {
    return "# still\n"
           "camera: {eye: [0, 0, 8], look_at: [0, 0, 0]}\n"
           "lights: [{position: [" +
           x +
           ", 4, 0]}]\n"
           "materials: {m: {kd: 0.6, ks: 0.5, n: 30}}\n"
           "objects: [{type: sphere, center: [0, 0, 0], radius: 1.5, material: m}]\n"
           "output: {width: 48, height: 27}\n";
}

std::vector<float> pixelsOf(const SceneDocument& doc, std::optional<double> time = {}) {
    RenderSettings settings;
    settings.time = time;
    const Rendering r = doc.render(settings);
    return {r.image.data(), r.image.data() + r.image.size()};
}

TEST(SceneDocument, AnAnimationHasItsFramesAndTheirTimes) {
    const SceneDocument doc = SceneDocument::parse(movingLight(), "moving.yaml");
    EXPECT_TRUE(doc.animated());
    EXPECT_EQ(doc.duration(), 1.0);
    EXPECT_EQ(doc.fps(), 4.0);
    // 1 s at 4 fps: t = 0, 0.25, 0.5, 0.75, 1 (both ends).
    EXPECT_EQ(doc.frameCount(), 5);
    EXPECT_EQ(doc.frameTime(0), 0.0);
    EXPECT_EQ(doc.frameTime(1), 0.25);
    EXPECT_EQ(doc.frameTime(4), 1.0);
    EXPECT_THROW((void)doc.frameTime(5), Error);
    EXPECT_THROW((void)doc.frameTime(-1), Error);
    EXPECT_EQ(doc.animatedPaths(), std::vector<std::string>{"lights.0.position"});
    // With loop the frame at 1 s is the first again: 4 frames.
    EXPECT_FALSE(doc.loops());
    EXPECT_TRUE(doc.withOverrides({"animation.loop=true"}).loops());
    EXPECT_EQ(doc.withOverrides({"animation.loop=true"}).frameCount(), 4);
    // 0.99 s at 24 fps: floor(23.76) + 1 = 24 frames, the last one at 23 / 24 s, within it.
    const SceneDocument odd =
        SceneDocument::parse(stillLight("0") + "animation: {duration: 0.99, fps: 24}\n", "odd");
    EXPECT_EQ(odd.frameCount(), 24);
    EXPECT_EQ(odd.frameTime(23), 23.0 / 24.0);
    EXPECT_EQ(pixelsOf(odd, odd.frameTime(23)).size(), 48u * 27u * 3u);
    // A still scene: one frame, at 0.
    const SceneDocument still = SceneDocument::parse(stillLight("0"), "still.yaml");
    EXPECT_FALSE(still.animated());
    EXPECT_EQ(still.duration(), 0.0);
    EXPECT_EQ(still.frameCount(), 1);
    EXPECT_EQ(still.frameTime(0), 0.0);
    EXPECT_TRUE(still.animatedPaths().empty());
}

TEST(SceneDocument, AKeyedLightRendersAsTheConstantOfThatTime) {
    const SceneDocument doc = SceneDocument::parse(movingLight(), "moving.yaml");
    // Linear: x = −6 + 12·t, so −3 at 0.25 s and 3 at 0.75 s (exact in binary).
    const std::vector<float> quarter = pixelsOf(doc, 0.25);
    const std::vector<float> threeQuarters = pixelsOf(doc, 0.75);
    EXPECT_EQ(quarter, pixelsOf(SceneDocument::parse(stillLight("-3"), "a.yaml")));
    EXPECT_EQ(threeQuarters, pixelsOf(SceneDocument::parse(stillLight("3"), "b.yaml")));
    EXPECT_NE(quarter, threeQuarters);
    // No time is 0 s: the first key.
    EXPECT_EQ(pixelsOf(doc), pixelsOf(SceneDocument::parse(stillLight("-6"), "c.yaml")));
    EXPECT_EQ(pixelsOf(doc), pixelsOf(doc, 0.0));
    // Smooth: monotone cubic Hermite with zero end tangents, x = −6 + 12·(3s² − 2s³); at
    // s = 0.25, 3/16 − 2/64 = 0.15625, x = −6 + 1.875 = −4.125.
    const SceneDocument smooth = SceneDocument::parse(movingLight("smooth"), "smooth.yaml");
    EXPECT_EQ(pixelsOf(smooth, 0.25), pixelsOf(SceneDocument::parse(stillLight("-4.125"), "d")));
    // Explain at a time explains that frame's pixel.
    const SceneDocument at = SceneDocument::parse(stillLight("3"), "e.yaml");
    EXPECT_EQ(doc.explainJson(30, 10, {}, {}, 0.75), at.explainJson(30, 10));
    EXPECT_EQ(doc.explainText(30, 10, {}, {}, 0.75), at.explainText(30, 10));
    const auto j = nlohmann::json::parse(doc.explainJson(30, 10, {}, {}, 0.75));
    EXPECT_EQ(static_cast<float>(j["final"][0].get<double>()), threeQuarters[3 * (10 * 48 + 30)]);
}

TEST(SceneDocument, ATimeOutsideTheAnimationIsAnError) {
    const SceneDocument doc = SceneDocument::parse(movingLight(), "moving.yaml");
    for (const double t : {-0.25, 1.5}) {
        RenderSettings settings;
        settings.time = t;
        EXPECT_THROW(doc.render(settings), Error) << t;
        EXPECT_THROW((void)doc.explainText(1, 1, {}, {}, t), Error) << t;
    }
    RenderSettings later;
    later.time = 0.5;
    const SceneDocument still = SceneDocument::parse(stillLight("0"), "still.yaml");
    try {
        (void)still.render(later);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not animated"), std::string::npos) << e.what();
    }
    later.time = 0.0;
    EXPECT_EQ(still.render(later).image.width, 48);
}

TEST(SceneDocument, FramesShareTheGeometryAndYamlKeepsTheKeys) {
    const SceneDocument doc = SceneDocument::parse(movingLight(), "moving.yaml");
    // A light moves, not an object: each frame shares the BVH of the one before.
    const std::shared_ptr<const Scene> a = detail::sceneAt(doc, 0.25);
    const std::shared_ptr<const Scene> b = detail::sceneAt(doc, 0.5);
    EXPECT_TRUE(b->sharesGeometryWith(*a));
    EXPECT_TRUE(b->sharesGeometryWith(detail::sceneOf(doc)));
    EXPECT_EQ(detail::sceneAt(doc, 0.5), b);  // the last frame, not built again
    EXPECT_EQ(&*detail::sceneAt(doc, 0.0), &detail::sceneOf(doc));
    // The same overrides are the same document, its frames included.
    EXPECT_EQ(detail::sceneAt(doc.withOverrides({}), 0.5), b);
    // yaml() keeps the keys: the saved scene renders every frame the same.
    const std::string text = doc.yaml();
    EXPECT_NE(text.find("keys"), std::string::npos) << text;
    const SceneDocument saved = SceneDocument::parse(text, "/tmp/elsewhere/saved.yaml");
    EXPECT_TRUE(saved.animated());
    EXPECT_EQ(saved.frameCount(), 5);
    EXPECT_EQ(pixelsOf(saved, 0.75), pixelsOf(doc, 0.75));
    // An override of the keyed value is a constant at every time, and so in the YAML.
    const SceneDocument fixed = doc.withOverrides({"lights.0.position=[3, 4, 0]"});
    EXPECT_TRUE(fixed.animated());
    EXPECT_TRUE(fixed.animatedPaths().empty());
    EXPECT_EQ(fixed.yaml().find("keys"), std::string::npos) << fixed.yaml();
    EXPECT_EQ(pixelsOf(fixed, 0.25), pixelsOf(doc, 0.75));
}
}  // namespace
}  // namespace illum
