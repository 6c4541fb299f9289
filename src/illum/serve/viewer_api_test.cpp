// SPDX-License-Identifier: Apache-2.0
// The viewer's API (viewer_api.h) and its HTTP server: responses against the library's own
// renders and explanations, refusals of bad requests, newest-wins cancellation, and 100
// concurrent renders over loopback.

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "illum/io/load_limits.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/explain.h"
#include "illum/render/renderer.h"
#include "illum/serve/server.h"
#include "illum/testing/png.h"

namespace illum {
namespace {

using nlohmann::json;

// The PNG `illum render --set ... -o x.png` writes for the grid with these overrides.
std::string expectedPng(const std::vector<std::string>& overrides) {
    const Scene scene(loadSceneString(defaultSceneText(), "phong-grid.yaml", overrides));
    return pngBytes(render(scene), scene.description().output.encoding);
}

std::string request(const json& overrides, int width, int height, const char* extra = nullptr) {
    json r = {{"overrides", overrides}, {"width", width}, {"height", height}};
    if (extra) r.update(json::parse(extra));
    return r.dump();
}

TEST(ViewerApi, SceneListsEveryControlWithItsPath) {
    ViewerApi api(SceneDocument::lecture());
    const json scene = json::parse(api.scene().body);
    ASSERT_EQ(scene["materials"].size(), 15u);  // the grid's 5 × 3
    const json& m = scene["materials"][0];
    EXPECT_EQ(m["path"], "materials." + m["name"].get<std::string>());
    EXPECT_TRUE(m["editable"]);
    for (const char* key : {"ka", "kd", "ks", "n", "color", "specular_color"})
        EXPECT_EQ(m[key].size(), 3u) << key;
    EXPECT_EQ(scene["lights"][0]["path"], "lights.0");
    EXPECT_EQ(scene["model"]["specular"], "phong");
    EXPECT_EQ(scene["output"]["width"], 1920);
    EXPECT_TRUE(scene["depth_cue"].is_null());
    EXPECT_GT(scene["bounds"]["radius"].get<double>(), 1.0);
}

TEST(ViewerApi, SceneSendsTheChoicesAndTheSrgbDecoding) {
    ViewerApi api(SceneDocument::lecture());
    const json scene = json::parse(api.scene().body);
    // The names the page offers, in the order the scene format lists them.
    const json& o = scene["options"];
    EXPECT_EQ(o["specular"], json({"phong", "blinn"}));
    EXPECT_EQ(o["shading"], json({"flat", "gouraud", "phong"}));
    EXPECT_EQ(o["attenuation"], json({"none", "linear", "quadratic", "polynomial"}));
    EXPECT_EQ(o["light_types"], json({"point", "directional", "spot"}));
    EXPECT_EQ(o["aovs"], json({"ambient", "diffuse", "specular", "reflected", "transmitted",
                               "normal", "depth", "s0", "n_dot_l", "samples"}));
    EXPECT_EQ(o["encoding"], json({"srgb", "linear"}));
    EXPECT_EQ(o["viewer"], json({"local", "infinite"}));
    EXPECT_EQ(o["projection"], json({"perspective", "orthographic"}));
    EXPECT_FALSE(scene.contains("aovs"));  // only under options
    // 8-bit code → linear, docs/model.md §9.4: s/12.92 up to s = 0.04045, else
    // ((s + 0.055)/1.055)^2.4.
    const json& table = scene["srgb_to_linear"];
    ASSERT_EQ(table.size(), 256u);
    EXPECT_EQ(table[0].get<double>(), 0.0);
    EXPECT_NEAR(table[10].get<double>(), (10.0 / 255.0) / 12.92, 1e-7);  // 0.0030353
    EXPECT_NEAR(table[128].get<double>(), 0.2158605, 1e-6);              // (0.527925)^2.4
    EXPECT_NEAR(table[255].get<double>(), 1.0, 1e-7);
}

TEST(ViewerApi, RenderSaysHowItsPixelsAreEncoded) {
    ViewerApi api(SceneDocument::lecture());
    const auto encoding = [&](const json& edits, const char* extra) {
        const ApiReply r = api.render(request(edits, 32, 18, extra));
        EXPECT_EQ(r.status, 200) << r.body;
        for (const auto& [name, value] : r.headers)
            if (name == "X-Illum-Encoding") return value;
        return std::string("(none)");
    };
    const json srgb = json::array({json::array({"output.encoding", "srgb"})});
    EXPECT_EQ(encoding(json::array(), nullptr), "linear");  // the grid's output.encoding
    EXPECT_EQ(encoding(srgb, nullptr), "srgb");
    EXPECT_EQ(encoding(srgb, R"({"view": "specular"})"), "srgb");
    // As --aov-format png writes them: normal, depth, s0 and n_dot_l linear.
    EXPECT_EQ(encoding(srgb, R"({"view": "normal"})"), "linear");
    EXPECT_EQ(encoding(srgb, R"({"view": "n_dot_l", "format": "rgba"})"), "linear");
}

TEST(ViewerApi, RenderIsTheCommandLinesPngAndMaterialEditsKeepTheBvh) {
    ViewerApi api(SceneDocument::lecture());
    const json edits =
        json::array({json::array({"materials.n27-ks050.n", 200}),
                     json::array({"lights.0.intensity", json::array({1, 0.5, 0.5})})});
    const ApiReply r = api.render(request(edits, 96, 54));
    ASSERT_EQ(r.status, 200) << r.body;
    EXPECT_EQ(r.contentType, "image/png");
    EXPECT_EQ(r.body, expectedPng({"materials.n27-ks050.n=200", "lights.0.intensity=[1,0.5,0.5]",
                                   "output.width=96", "output.height=54"}));
    bool shared = false;
    for (const auto& [name, value] : r.headers)
        if (name == "X-Illum-Geometry") shared = value == "shared";
    EXPECT_TRUE(shared);
    // Live frames: raw RGBA, or a PNG compressed less, of the same pixels.
    const ApiReply rgba = api.render(request(edits, 96, 54, R"({"format": "rgba"})"));
    ASSERT_EQ(rgba.status, 200) << rgba.body;
    EXPECT_EQ(rgba.body.size(), 96u * 54u * 4u);
    const ApiReply fast = api.render(request(edits, 96, 54, R"({"format": "png-fast"})"));
    ASSERT_EQ(fast.status, 200) << fast.body;
    const std::string path = ::testing::TempDir() + "fast.png";
    std::ofstream(path, std::ios::binary) << fast.body;
    const illum::testing::Rgb8Image decoded = illum::testing::readPng(path);
    ASSERT_EQ(decoded.rgb.size(), 96u * 54u * 3u);
    for (std::size_t p = 0; p < 96u * 54u; ++p)
        for (int c = 0; c < 3; ++c)
            ASSERT_EQ(decoded.rgb[3 * p + c], static_cast<std::uint8_t>(rgba.body[4 * p + c])) << p;
    // An AOV view is that AOV's PNG.
    const ApiReply spec = api.render(request(json::array(), 32, 18, R"({"view": "specular"})"));
    ASSERT_EQ(spec.status, 200) << spec.body;
    EXPECT_NE(spec.body, api.render(request(json::array(), 32, 18)).body);
}

TEST(ViewerApi, FramesRenderedIntoTheKeptImageAreThoseOfAFreshOne) {
    // The server renders into one image, kept from frame to frame: after frames of another
    // size, another scene and adaptive sampling, each is the command line's PNG still.
    ViewerApi api(SceneDocument::lecture());
    const json a = json::array({json::array({"materials.n27-ks050.n", 200})});
    const json b = json::array(
        {json::array({"output.adaptive", true}), json::array({"materials.n3-ks025.kd", 0.9})});
    const std::string pngA =
        expectedPng({"materials.n27-ks050.n=200", "output.width=96", "output.height=54"});
    EXPECT_EQ(api.render(request(a, 96, 54)).body, pngA);
    EXPECT_EQ(api.render(request(b, 96, 54)).body,
              expectedPng({"output.adaptive=true", "materials.n3-ks025.kd=0.9", "output.width=96",
                           "output.height=54"}));
    EXPECT_EQ(api.render(request(a, 40, 30)).body,
              expectedPng({"materials.n27-ks050.n=200", "output.width=40", "output.height=30"}));
    EXPECT_EQ(api.render(request(a, 96, 54)).body, pngA);
}

TEST(ViewerApi, BadRequestsAre400WithTheMessageAndThePath) {
    ViewerApi api(SceneDocument::lecture());
    const auto refused = [&](const std::string& body) {
        const ApiReply r = api.render(body);
        EXPECT_EQ(r.status, 400) << body;
        return json::parse(r.body);
    };
    EXPECT_NE(refused("{not json").at("message").get<std::string>().find("not JSON"),
              std::string::npos);
    EXPECT_EQ(refused(R"({"overides": []})").at("path"), "overides");
    EXPECT_EQ(refused(R"({"width": 100000})").at("path"), "width");
    EXPECT_EQ(refused(R"({"width": "wide"})").at("path"), "width");
    EXPECT_EQ(refused(R"({"view": "shiny"})").at("path"), "view");
    EXPECT_EQ(refused(R"({"overrides": [["a=b", 1]]})").at("path"), "a=b");
    EXPECT_EQ(refused(R"([1, 2])").at("message"), "the request must be a JSON object");
    // A value the model rejects names its override; the message is the CLI's.
    const json bad = refused(R"({"overrides": [["materials.n27-ks050.kd", -1]], "width": 8})");
    EXPECT_EQ(bad.at("path"), "materials.n27-ks050.kd");
    EXPECT_NE(bad.at("message").get<std::string>().find("kd must be >= 0"), std::string::npos);
    // The scene's own 1920×1080 is fine; a 5000-pixel scene needs a size.
    EXPECT_EQ(api.render(R"({"overrides": [["output.width", 5000]]})").status, 400);
    // And the API still works.
    EXPECT_EQ(api.render(request(json::array(), 8, 8)).status, 200);
}

TEST(ViewerApi, ExplainIsIllumExplainAndExportRendersTheSameImage) {
    ViewerApi api(SceneDocument::lecture());
    const json edits = json::array({json::array({"materials.n27-ks050.ks", 0.9}),
                                    json::array({"camera.eye", json::array({1, 2, 20})})});
    const ApiReply e = api.explain(
        json{{"overrides", edits}, {"x", 50}, {"y", 30}, {"width", 192}, {"height", 108}}.dump());
    ASSERT_EQ(e.status, 200) << e.body;
    SceneDocument doc = SceneDocument::lecture();
    doc.set("materials.n27-ks050.ks", "0.9");
    doc.set("camera.eye", "[1, 2, 20]");
    EXPECT_EQ(json::parse(e.body)["text"], doc.explainText(50, 30, 192, 108));
    EXPECT_EQ(json::parse(e.body)["breakdown"], json::parse(doc.explainJson(50, 30, 192, 108)));
    EXPECT_EQ(api.explain(R"({"x": 5000, "y": 1})").status, 400);

    const ApiReply y = api.exportScene(json{{"overrides", edits}}.dump());
    ASSERT_EQ(y.status, 200) << y.body;
    const Scene exported(
        loadSceneString(y.body, "exported.yaml", {"output.width=64", "output.height=36"}));
    const Scene direct(loadSceneString(defaultSceneText(), "phong-grid.yaml",
                                       {"materials.n27-ks050.ks=0.9", "camera.eye=[1,2,20]",
                                        "output.width=64", "output.height=36"}));
    EXPECT_EQ(render(exported).pixels, render(direct).pixels);
    EXPECT_EQ(api.exportScene(R"({"overrides": [["model.specular", "shiny"]]})").status, 400);
}

// A sphere under a light that crosses above it: x = −6 at 0 s to 6 at 1 s, at 4 fps.
constexpr const char* kMovingLight = R"(animation: {duration: 1, fps: 4}
camera: {eye: [0, 0, 8], look_at: [0, 0, 0]}
lights: [{position: {keys: [[0, [-6, 4, 0]], [1, [6, 4, 0]]], interpolation: linear}}]
materials: {m: {kd: 0.6, ks: 0.5, n: 30}}
objects: [{type: sphere, center: [0, 0, 0], radius: 1.5, material: m}]
output: {width: 48, height: 27}
)";

// The same scene, still, with the light at x = `x`.
std::string stillLight(const std::string& x) {
    std::string text = kMovingLight;
    text.replace(0, text.find('\n'), "# still");  // the same lines: explain names them
    const std::size_t from = text.find("{position: {keys");
    const std::size_t to = text.find("}}]", from);
    return text.replace(from, to + 2 - from, "{position: [" + x + ", 4, 0]}");
}

std::string header(const ApiReply& r, const std::string& name) {
    for (const auto& [key, value] : r.headers)
        if (key == name) return value;
    return "(none)";
}

TEST(ViewerApi, SceneDescribesTheAnimationAndItsValuesAtATime) {
    EXPECT_TRUE(
        json::parse(ViewerApi(SceneDocument::lecture()).scene().body)["animation"].is_null());
    ViewerApi api(SceneDocument::parse(kMovingLight, "moving.yaml"));
    const json scene = json::parse(api.scene().body);
    EXPECT_EQ(scene["animation"], json({{"duration", 1.0},
                                        {"fps", 4.0},
                                        {"loop", false},
                                        {"frame_count", 5},
                                        {"paths", {"lights.0.position"}}}));
    EXPECT_EQ(scene["time"], 0.0);
    EXPECT_EQ(scene["lights"][0]["position"], json({-6.0, 4.0, 0.0}));
    // POST /api/scene: the values at a time, with the edits. x = −6 + 12·0.75 = 3.
    const ApiReply later = api.sceneAt(R"({"overrides": [], "time": 0.75})");
    ASSERT_EQ(later.status, 200) << later.body;
    EXPECT_EQ(json::parse(later.body)["lights"][0]["position"], json({3.0, 4.0, 0.0}));
    EXPECT_EQ(json::parse(later.body)["time"], 0.75);
    // An edit of the keyed value is a constant at every time.
    const ApiReply edited =
        api.sceneAt(R"({"overrides": [["lights.0.position", [1, 2, 3]]], "time": 0.75})");
    ASSERT_EQ(edited.status, 200) << edited.body;
    EXPECT_EQ(json::parse(edited.body)["lights"][0]["position"], json({1.0, 2.0, 3.0}));
    EXPECT_TRUE(json::parse(edited.body)["animation"]["paths"].empty());
}

TEST(ViewerApi, RenderAndExplainAtATimeAreThatFrame) {
    ViewerApi api(SceneDocument::parse(kMovingLight, "moving.yaml"));
    const Scene still(loadSceneString(stillLight("3"), "still.yaml"));
    const ApiReply r = api.render(R"({"overrides": [], "time": 0.75})");
    ASSERT_EQ(r.status, 200) << r.body;
    // The PNG `illum render` writes for the scene with the light where it is at 0.75 s.
    EXPECT_EQ(r.body, pngBytes(render(still), still.description().output.encoding));
    EXPECT_EQ(header(r, "X-Illum-Time"), "0.75");
    EXPECT_EQ(header(r, "X-Illum-Geometry"), "shared");  // a light moved, not an object
    const ApiReply first = api.render(R"({"overrides": []})");
    ASSERT_EQ(first.status, 200);
    EXPECT_NE(first.body, r.body);
    EXPECT_EQ(api.render(R"({"overrides": [], "time": 0})").body, first.body);

    const ApiReply e = api.explain(R"({"overrides": [], "x": 30, "y": 10, "time": 0.75})");
    ASSERT_EQ(e.status, 200) << e.body;
    const SceneDocument at = SceneDocument::parse(stillLight("3"), "still.yaml");
    EXPECT_EQ(json::parse(e.body)["text"], at.explainText(30, 10));
    EXPECT_EQ(json::parse(e.body)["breakdown"], json::parse(at.explainJson(30, 10)));

    // The export keeps the keys.
    const ApiReply y = api.exportScene(R"({"overrides": []})");
    ASSERT_EQ(y.status, 200) << y.body;
    EXPECT_NE(y.body.find("keys"), std::string::npos) << y.body;
}

TEST(ViewerApi, ATimeOutsideTheAnimationIs400NamingTheTime) {
    ViewerApi api(SceneDocument::parse(kMovingLight, "moving.yaml"));
    for (const char* body : {R"({"time": 1.5})", R"({"time": -1})", R"({"time": "soon"})"}) {
        const ApiReply r = api.render(body);
        EXPECT_EQ(r.status, 400) << body;
        EXPECT_EQ(json::parse(r.body)["path"], "time") << r.body;
        const ApiReply e = api.explain(std::string(body).insert(1, R"("x": 1, "y": 1, )"));
        EXPECT_EQ(e.status, 400) << body;
        EXPECT_EQ(json::parse(e.body)["path"], "time") << e.body;
    }
    EXPECT_NE(json::parse(api.render(R"({"time": 1.5})").body)["message"].get<std::string>().find(
                  "outside the animation"),
              std::string::npos);
    // A still scene has only 0; the export takes no time.
    ViewerApi grid(SceneDocument::lecture());
    EXPECT_EQ(grid.render(request(json::array(), 8, 8, R"({"time": 0.5})")).status, 400);
    EXPECT_EQ(grid.render(request(json::array(), 8, 8, R"({"time": 0})")).status, 200);
    EXPECT_EQ(json::parse(api.exportScene(R"({"time": 0.5})").body)["path"], "time");
    // And the API still works.
    EXPECT_EQ(api.render(R"({"time": 0.5})").status, 200);
}

TEST(ViewerApi, ANewerRequestOnAChannelCancelsTheOlder) {
    ViewerApi api(SceneDocument::lecture());
    ApiReply slow;
    std::thread first([&] {
        slow = api.render(request(json::array(), 4096, 4096, R"({"samples": 64, "channel": "v"})"));
    });
    // Let it start rendering (it takes seconds), then overtake it.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const ApiReply fast = api.render(request(json::array(), 16, 9, R"({"channel": "v"})"));
    first.join();
    EXPECT_EQ(slow.status, 409) << slow.body;
    EXPECT_EQ(fast.status, 200);
    EXPECT_EQ(api.rendersCancelled(), 1u);
    // Numbered requests: one older than the newest seen is dropped however late it comes.
    EXPECT_EQ(api.render(request(json::array(), 16, 9, R"({"channel": "w", "seq": 5})")).status,
              200);
    EXPECT_EQ(api.render(request(json::array(), 16, 9, R"({"channel": "w", "seq": 3})")).status,
              409);
    EXPECT_EQ(api.render(request(json::array(), 16, 9, R"({"channel": "w", "seq": 6})")).status,
              200);
}

// The resident set's peak, in MiB (Linux).
double peakMiB() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    return 0.0;
}

// `clients` renders posted at once, request i's body `bodyOf(i)`: how many got their PNG, how
// many a 503 (too many waiting), and how many anything else.
struct Burst {
    int ok = 0, busy = 0, other = 0;
};

Burst renderAtOnce(int port, int clients, const std::function<json(int)>& bodyOf) {
    std::atomic<int> ok{0}, busy{0}, other{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < clients; ++i)
        threads.emplace_back([&, i] {
            httplib::Client c("127.0.0.1", port);
            c.set_read_timeout(120, 0);
            const auto r = c.Post("/api/render", bodyOf(i).dump(), "application/json");
            if (r && r->status == 200 && r->body.rfind("\x89PNG", 0) == 0)
                ++ok;
            else if (r && r->status == 503)
                ++busy;
            else
                ++other;
        });
    for (std::thread& t : threads) t.join();
    return {ok.load(), busy.load(), other.load()};
}

TEST(ViewerServer, ServesThePageRefusesBadRequestsAndSurvivesAHundredRenders) {
    ServeOptions options;
    options.port = 0;
    options.maxBody = 64 * 1024;
    ViewerServer server(SceneDocument::lecture(), options);
    const int port = server.bind();
    std::thread serving([&] { server.run(); });
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(60, 0);

    const auto page = client.Get("/");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<script type=\"module\" src=\"app.js\">"), std::string::npos);
    EXPECT_EQ(client.Get("/app.js")->status, 200);
    // Only the embedded files: no path reaches the filesystem.
    for (const char* path :
         {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/etc/passwd", "/CMakeLists.txt"})
        EXPECT_EQ(client.Get(path)->status, 404) << path;
    EXPECT_EQ(client.Post("/api/render", "{bad", "application/json")->status, 400);
    EXPECT_EQ(client.Post("/api/render", std::string(100 * 1024, ' '), "application/json")->status,
              413);
    EXPECT_EQ(client.Post("/api/nothing", "{}", "application/json")->status, 404);

    // 100 clients at once: each gets its image (or 503 when too many wait), none crashes it.
    const double before = peakMiB();
    const Burst burst = renderAtOnce(port, 100, [](int i) {
        return json{{"overrides", json::array({json::array({"materials.n27-ks050.n", 1 + i})})},
                    {"width", 320},
                    {"height", 180}};
    });
    EXPECT_EQ(burst.other, 0);
    EXPECT_EQ(burst.ok + burst.busy, 100);
    EXPECT_GT(burst.ok, 8);
    // Renders run one at a time; the queue is bounded: memory stays small.
    EXPECT_LT(peakMiB() - before, 512.0);
    const auto after = client.Get("/api/scene");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->status, 200);
    server.stop();
    serving.join();
}

// The viewer exposed (docs/serve.md, "Exposed"): a server on every address (0.0.0.0), reached
// here over loopback, opens only the files under its scene's folder and the scene's own, and
// keeps its bounds on bodies and waiting renders.
TEST(ViewerServer, ExposedOpensOnlyTheScenesFilesAndKeepsItsBounds) {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(::testing::TempDir()) / "illum-viewer-exposed";
    fs::remove_all(root);
    fs::create_directories(root / "served" / "models");
    fs::create_directories(root / "outside");
    const auto write = [](const fs::path& p, const std::string& text) {
        std::ofstream(p, std::ios::binary) << text;
    };
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    write(root / "served" / "models" / "tri.obj", triangle);
    write(root / "served" / "other.obj", triangle);
    write(root / "outside" / "secret.obj", triangle);
    write(root / "outside" / "own.png", png8Bytes({255, 0, 0}, 1, 1, true));
    write(root / "outside" / "secret.png", png8Bytes({0, 255, 0}, 1, 1, true));
    fs::create_symlink(root / "outside" / "secret.obj", root / "served" / "link.obj");
    // The scene names a texture outside its folder itself: that one stays allowed.
    write(root / "served" / "scene.yaml",
          "camera: {eye: [0.3, 0.3, 3], look_at: [0.3, 0.3, 0], fov_y: 40}\n"
          "lights: [{type: point, position: [0, 0, 3], intensity: 1}]\n"
          "materials: {m: {kd: 0.8, map_kd: ../outside/own.png}}\n"
          "objects: [{type: mesh, file: models/tri.obj, material: m}]\n"
          "output: {width: 32, height: 24}\n");

    auto [doc, files] = loadServedScene((root / "served" / "scene.yaml").string(), {});
    ServeOptions options;
    options.host = "0.0.0.0";
    options.port = 0;
    options.maxBody = 64 * 1024;
    options.limits.maxWaiting = 1;
    options.limits.files = files;
    ViewerServer server(std::move(doc), options);
    const int port = server.bind();
    std::thread serving([&] { server.run(); });
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(60, 0);
    const auto post = [&](const json& overrides) {
        return client.Post("/api/render", json{{"overrides", overrides}}.dump(),
                           "application/json");
    };
    const auto refusedFile = [&](const char* path, const std::string& value) {
        const auto r = post(json::array({json::array({path, value})}));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 400) << value << ": " << r->body;
        const json error = json::parse(r->body);
        EXPECT_EQ(error.value("path", ""), path) << r->body;
        EXPECT_NE(error.value("message", "")
                      .find("the viewer opens only files under the "
                            "scene's folder, " +
                            fs::canonical(root / "served").string()),
                  std::string::npos)
            << r->body;
    };
    refusedFile("objects.0.file", (root / "outside" / "secret.obj").string());
    refusedFile("objects.0.file", (root / "served" / ".." / "outside" / "secret.obj").string());
    refusedFile("objects.0.file", (root / "served" / "link.obj").string());
    refusedFile("materials.m.map_kd", (root / "outside" / "secret.png").string());
    // A whole object replaced names its file too.
    {
        const auto r = post(json::array({json::array(
            {"objects.0",
             json{{"type", "mesh"}, {"file", (root / "outside" / "secret.obj").string()}}})}));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 400) << r->body;
    }
    // Files under the folder, and the scene's own texture, render.
    for (const auto& [path, value] :
         {std::pair<std::string, std::string>{"objects.0.file",
                                              (root / "served" / "other.obj").string()},
          {"materials.m.map_kd", (root / "outside" / "own.png").string()},
          {"materials.m.kd", "0.5"}}) {
        const json v = path == "materials.m.kd" ? json(0.5) : json(value);
        const auto r = post(json::array({json::array({path, v})}));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 200) << path << ": " << r->body;
    }
    // Bodies bounded.
    EXPECT_EQ(client.Post("/api/render", std::string(100 * 1024, ' '), "application/json")->status,
              413);
    // Renders bounded: one running, one waiting, the others 503.
    const Burst burst = renderAtOnce(port, 8, [](int i) {
        return json{{"overrides", json::array({json::array({"materials.m.kd", 0.1 * i})})},
                    {"width", 1024},
                    {"height", 1024},
                    {"samples", 16},
                    {"channel", "c" + std::to_string(i)}};
    });
    EXPECT_EQ(burst.other, 0);
    EXPECT_GE(burst.ok, 1);
    EXPECT_GE(burst.busy, 1);
    server.stop();
    serving.join();
    fs::remove_all(root);
}

TEST(ViewerApi, ExplainsInTheLanguageAskedAndTellsTheServersLanguage) {
    ViewerApi api(SceneDocument::lecture(), {}, "pt");
    EXPECT_EQ(json::parse(api.scene().body)["language"], "pt");
    EXPECT_TRUE(
        json::parse(ViewerApi(SceneDocument::lecture()).scene().body)["language"].is_null());
    const std::string pixel = R"("x": 31, "y": 20, "width": 96, "height": 54)";
    const ApiReply pt = api.explain("{" + pixel + R"(, "lang": "pt"})");
    ASSERT_EQ(pt.status, 200) << pt.body;
    const std::string text = json::parse(pt.body)["text"];
    EXPECT_EQ(text, SceneDocument::lecture().explainText(31, 20, 96, 54, {}, "pt"));
    EXPECT_NE(text.find("píxel (31, 20) de 96x54"), std::string::npos) << text;
    // Without `lang` the text is English, whatever the server's --lang (the page sends its own).
    const ApiReply en = api.explain("{" + pixel + "}");
    EXPECT_NE(json::parse(en.body)["text"].get<std::string>().find("pixel (31, 20) of 96x54"),
              std::string::npos);
    const ApiReply bad = api.explain("{" + pixel + R"(, "lang": "fr"})");
    EXPECT_EQ(bad.status, 400);
    EXPECT_EQ(json::parse(bad.body)["path"], "lang");
    EXPECT_THROW(ViewerApi(SceneDocument::lecture(), {}, "fr"), Error);
}

}  // namespace
}  // namespace illum
