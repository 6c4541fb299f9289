// SPDX-License-Identifier: Apache-2.0
// OBJ models and the features they bring, end to end: textures seen through the renderer,
// shadows through glass, ray offsets at very large and very small scales, and the generated
// scene of `illum render model.obj` with its overlay.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/animated_scene.h"
#include "illum/io/model_reader.h"
#include "illum/io/obj_scene.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/explain.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene_data.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

class ObjScenes : public ::testing::Test {
  protected:
    void SetUp() override {
        folder = fs::temp_directory_path() /
                 ("illum-objscene-" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(folder);
        fs::create_directories(folder);
        // A unit quad facing +z, its uv over [0, 1]², with a 2×2 texture: red, green on top,
        // blue, white below.
        write(
            "quad.obj",
            "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl %MTL%\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
        writePng8({255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}, 2, 2,
                  (folder / "tex.png").string(), true);
        write("quad.mtl",
              "newmtl colour\nKd 1 1 1\nmap_Kd tex.png\nillum 0\n"
              "newmtl lit\nKa 0 0 0\nKd 0.5 0.5 0.5\nmap_Kd tex.png\nillum 1\n");
    }
    void TearDown() override { fs::remove_all(folder); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(folder / name, std::ios::binary) << text;
        return (folder / name).string();
    }
    // The quad with material `mtl`, seen face-on by a 2×2 orthographic camera that frames it
    // exactly: pixel centres fall on texel centres.
    Image renderQuad(const std::string& mtl, const std::string& extra = "") {
        std::ifstream in(folder / "quad.obj");
        std::string obj((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        obj.replace(obj.find("%MTL%"), 5, mtl);
        write(mtl + ".obj", obj);
        const std::string scene =
            write("quad.yaml",
                  fmt::format("camera: {{type: orthographic, eye: [0, 0, 5], look_at: [0, 0, 0], "
                              "height: 2}}\nambient: 0\n"
                              "lights: [{{type: directional, direction: [0, 0, -1]}}]\n"
                              "objects: [{{type: mesh, file: {}.obj}}]\n"
                              "output: {{width: 2, height: 2, encoding: linear}}\n{}",
                              mtl, extra));
        return render(Scene(loadSceneFile(scene)));
    }
    fs::path folder;
};

void expectPixel(const Image& image, int x, int y, Rgb want, double tol = 1e-6) {
    const Rgb got = image.rgb(x, y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tol) << x << "," << y << " " << c;
}

TEST_F(ObjScenes, IllumZeroShowsTheTextureItself) {
    const Image image = renderQuad("colour");
    expectPixel(image, 0, 0, Rgb(1, 0, 0));
    expectPixel(image, 1, 0, Rgb(0, 1, 0));
    expectPixel(image, 0, 1, Rgb(0, 0, 1));
    expectPixel(image, 1, 1, Rgb(1, 1, 1));
}

TEST_F(ObjScenes, MapKdModulatesTheDiffuseTerm) {
    // Kd·map_Kd·Ip·(N·L) = 0.5·texel·1·1, no ambient (Ka 0, Ia 0).
    const Image image = renderQuad("lit");
    expectPixel(image, 0, 0, Rgb(0.5, 0, 0));
    expectPixel(image, 1, 1, Rgb(0.5, 0.5, 0.5));
    // --set reaches the MTL's material through the scene: the scene's own materials of the
    // same name win.
    const Image dimmer = renderQuad("lit", "materials: {lit: {kd: 1, color: 0.25, ka: 0}}\n");
    expectPixel(dimmer, 1, 1, Rgb(0.25, 0.25, 0.25));
}

TEST(TransparentShadows, EachGlassSurfaceOnTheWayFiltersTheLight) {
    // A floor seen from above, lit along (1, −1, 0)/√2; a glass slab (kt 0.5, Tc (1, 0.5, 0.25))
    // at x ∈ [−3, −1], y ∈ [1, 1.2] shadows x ∈ [−2, 0] of it, crossing two of its faces; an
    // opaque block shadows the floor beyond x > 1.
    const std::string text = R"(
camera: {type: orthographic, eye: [0, 10, 0], look_at: [0, 0, 0], up: [0, 0, -1], height: 8}
ambient: 0
lights: [{type: directional, direction: [1, -1, 0]}]
materials:
  floor: {ka: 0, kd: 0.8}
  glass: {ka: 0, kd: 0, kt: 0.5, transmission_color: [1, 0.5, 0.25], ior: 1.5}
  stone: {ka: 0, kd: 0}
objects:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
  - {type: box, min: [-3, 1, -4], max: [-1, 1.2, 4], material: glass}
  - {type: box, min: [1.5, 1, -4], max: [2.5, 1.2, 4], material: stone}
model: {shadows: true, max_depth: 0}
output: {width: 80, height: 80, encoding: linear}
)";
    const Image image = render(Scene(loadSceneString(text, "shadow.yaml")));
    // x = −0.5 + 8·(px + 0.5)/80 − 4 → px for x = −0.45 is 35; x = −3.5 is 5; x = 2.5 is 65.
    const double lit = 0.8 * std::sqrt(0.5);    // kd·Ip·(N·L), N·L = cos 45°
    expectPixel(image, 5, 40, Rgb(lit), 1e-5);  // unshadowed, left of everything
    const Rgb filter = Rgb(0.5) * Rgb(1, 0.5, 0.25);
    expectPixel(image, 35, 40, lit * filter * filter, 1e-5);  // through both glass faces
    expectPixel(image, 68, 40, Rgb(0.0), 1e-6);               // behind the stone block
}

// The same scene at `scale`: a sphere on a floor with a shadow and a mirror sphere.
Image scaledScene(double scale) {
    const auto s = [scale](double v) { return v * scale; };
    const std::string text = fmt::format(
        "camera: {{eye: [0, {}, {}], look_at: [0, {}, 0], fov_y: 35}}\n"
        "ambient: 0.2\n"
        "lights: [{{position: [{}, {}, {}]}}]\n"
        "materials:\n  matte: {{kd: 0.7, ka: 0.2}}\n  mirror: {{kd: 0.1, ka: 0, kr: 0.8}}\n"
        "objects:\n"
        "  - {{type: icosphere, subdivisions: 3, center: [{}, {}, 0], radius: {}, material: "
        "matte}}\n"
        "  - {{type: sphere, center: [{}, {}, 0], radius: {}, material: mirror}}\n"
        "  - {{type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: matte}}\n"
        "model: {{shadows: true, max_depth: 3}}\n"
        "output: {{width: 96, height: 64, encoding: linear}}\n",
        s(2), s(8), s(0.8), s(-3), s(6), s(4), s(-1.2), s(1), s(1), s(1.2), s(1), s(1));
    return render(Scene(loadSceneString(text, "scaled.yaml")));
}

TEST(RayOffsets, ScaleWithTheSceneNoAcneLargeOrSmall) {
    const Image reference = scaledScene(1.0);
    for (double scale : {1e-4, 1e4}) {
        const Image image = scaledScene(scale);
        int differing = 0;
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            if (std::abs(image.pixels[i] - reference.pixels[i]) > 0.02) ++differing;
        // Only float rounding on silhouettes may differ; acne or leaking light would differ
        // over whole surfaces.
        EXPECT_LT(differing, static_cast<int>(image.pixels.size() / 400)) << "scale " << scale;
    }
}

TEST_F(ObjScenes, GeneratedSceneFramesTheModelAndOverlaysChangeIt) {
    const std::string obj = (folder / "colour.obj").string();
    renderQuad("colour");  // writes colour.obj
    SceneDescription d = loadObjScene(obj, "");
    EXPECT_EQ(d.name, "colour");
    ASSERT_EQ(d.objects.size(), 1u);
    EXPECT_EQ(d.lights.size(), 2u);
    EXPECT_TRUE(d.shadows);
    EXPECT_EQ(d.model.specularModel, SpecularModel::blinn);
    // The camera looks at the middle of the bounds and sees all of the model.
    EXPECT_NEAR(glm::length(d.camera.lookAt), 0.0, 1e-9);
    const Image image =
        render(Scene(loadObjScene(obj, "", {"output.width=64", "output.height=36"})));
    int covered = 0;
    for (int y = 0; y < 36; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool edge = x == 0 || y == 0 || x == 63 || y == 35;
            const bool background = glm::length(image.rgb(x, y) - d.background) < 1e-6;
            if (edge) {
                EXPECT_TRUE(background) << "the model touches the frame at " << x << "," << y;
            }
            covered += background ? 0 : 1;
        }
    EXPECT_GT(covered, 64 * 36 / 10);
    // An overlay: its keys win, its objects are added.
    const std::string overlay =
        write("overlay.yaml",
              "camera: {fov_y: 20}\nlights: [{type: directional, direction: [0, 0, -1]}]\n"
              "objects: [{type: sphere, center: [0, 0, -3], radius: 0.5}]\noutput: {width: 32}\n");
    d = loadObjScene(obj, overlay, {"output.height=10"});
    EXPECT_EQ(d.camera.fovY, 20.0);
    EXPECT_EQ(d.lights.size(), 1u);
    EXPECT_EQ(d.objects.size(), 2u);
    EXPECT_EQ(d.output.width, 32);
    EXPECT_EQ(d.output.height, 10);
    // An error in the overlay names the overlay's line and column.
    const std::string bad = write("bad.yaml", "model:\n  shading: smooth\n");
    try {
        loadObjScene(obj, bad);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  bad +
                      ":2:12: error: unknown value 'smooth' (expected one of: flat, gouraud, "
                      "phong)");
    }
}

// `illum render model.obj` reads the model once: the scene generated from it holds that
// reading, so that the file cache gives it to every frame's read (S2's whole process was
// twice its OBJ read when the frames read the file again).
TEST_F(ObjScenes, GeneratedSceneReadsTheModelOnce) {
    renderQuad("colour");  // writes colour.obj
    const std::string obj = (folder / "colour.obj").string();
    const AnimatedScene scene = loadAnimatedObjScene(obj, "", {});
    const std::shared_ptr<const ObjModel> cached = loadModelCached(obj);
    EXPECT_GT(cached.use_count(), 1) << "the scene let go of the model it was made from";
    for (int frame = 0; frame < 2; ++frame) {
        const SceneDescription d = scene.at(0.0);
        ASSERT_EQ(d.objects.size(), 1u);
        EXPECT_EQ(d.objects[0].mesh.get(), &cached->mesh);
    }
}

// A mesh the scene needs as it is (no transform) is traced from its own positions, with no
// copy: the OBJ reader leaves room for the float past them that Embree's 16-byte loads read.
// A copy of the mesh without that room, or a transformed mesh, is traced from Embree's copy;
// the images agree.
TEST_F(ObjScenes, UntransformedMeshIsTracedFromItsOwnPositions) {
    renderQuad("colour");  // writes colour.obj
    const std::string obj = (folder / "colour.obj").string();
    SceneDescription d = loadObjScene(obj, "", {"output.width=24", "output.height=24"});
    ASSERT_EQ(d.objects.size(), 1u);
    const std::shared_ptr<const TriangleMesh> mesh = d.objects[0].mesh;
    ASSERT_GT(mesh->positions.capacity(), mesh->positions.size());
    const Scene inPlace(d);
    ASSERT_EQ(inPlace.data().geometry->meshes.size(), 1u);
    EXPECT_EQ(inPlace.data().geometry->meshes[0].positions, mesh->positions.data());

    auto tight = std::make_shared<TriangleMesh>(*mesh);
    tight->positions.shrink_to_fit();
    d.objects[0].mesh = tight;
    const Scene copied(d);
    EXPECT_NE(copied.data().geometry->meshes[0].positions, tight->positions.data());
    EXPECT_TRUE(render(inPlace).pixels == render(copied).pixels);

    d.objects[0].mesh = mesh;
    d.objects[0].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -0.5));
    const Scene moved(d);
    EXPECT_NE(moved.data().geometry->meshes[0].positions, mesh->positions.data());
}

TEST_F(ObjScenes, ExplainOnAMeshEqualsTheRenderedPixel) {
    for (const char* mode : {"flat", "gouraud", "phong"}) {
        const Scene scene(loadSceneString(
            fmt::format("camera: {{eye: [0.3, 0.5, 4], look_at: [0, 0, 0], fov_y: 40}}\n"
                        "lights: [{{position: [3, 4, 5]}}]\n"
                        "materials: {{m: {{kd: 0.6, ks: 0.5, n: 30, ka: 0.1}}}}\n"
                        "objects: [{{type: icosphere, subdivisions: 2, material: m}},\n"
                        "          {{type: plane, point: [0, -1, 0], normal: [0, 1, 0]}}]\n"
                        "model: {{shading: {}, shadows: true}}\n"
                        "output: {{width: 40, height: 30}}\n",
                        mode),
            "m.yaml"));
        const Image image = render(scene);
        int hits = 0;
        for (int y = 2; y < 30; y += 3)
            for (int x = 1; x < 40; x += 3) {
                const PixelExplanation e = explainPixel(scene, x, y);
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(static_cast<float>(e.final[c]), image.at(x, y)[c]) << mode;
                if (!e.hit || !e.isMesh) continue;
                ++hits;
                EXPECT_EQ(std::string(nameOf(e.shading)), std::string(mode));
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(e.afterDepthCue[c], e.final[c], 2e-5)
                        << mode << " " << x << "," << y;
            }
        EXPECT_GT(hits, 20) << mode;
    }
}

TEST_F(ObjScenes, SmoothMeshOfTwoMaterialsMirroredAndShadowedEqualsExplain) {
    // A UV sphere with radial normals, its faces in bands of two materials, mirrored by its
    // transform, casting a shadow on a plane: packets of a smooth mesh take the renderer's
    // lane path for such meshes, which must give every pixel the double-precision terms
    // `explain` computes (the right material at a band's edge, the mirrored face normal that
    // tells the sides apart, shadow rays from the curved surface).
    std::string obj = "mtllib ball.mtl\n";
    constexpr int kRings = 16, kSegments = 24;
    for (int i = 0; i <= kRings; ++i)
        for (int j = 0; j <= kSegments; ++j) {
            const double theta = M_PI * i / kRings, phi = 2.0 * M_PI * j / kSegments;
            const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta),
                         z = std::sin(theta) * std::sin(phi);
            obj += fmt::format("v {} {} {}\nvn {} {} {}\n", x, y, z, x, y, z);
        }
    const auto vertex = [](int i, int j) { return i * (kSegments + 1) + j + 1; };
    for (int j = 0; j < kSegments; ++j) {
        obj += (j / 3) % 2 ? "usemtl red\n" : "usemtl blue\n";
        for (int i = 0; i < kRings; ++i) {
            const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                      d = vertex(i, j + 1);
            if (i > 0) obj += fmt::format("f {0}//{0} {1}//{1} {2}//{2}\n", a, d, c);
            if (i < kRings - 1) obj += fmt::format("f {0}//{0} {1}//{1} {2}//{2}\n", a, c, b);
        }
    }
    write("ball.obj", obj);
    write("ball.mtl",
          "newmtl red\nKa 0.1 0 0\nKd 0.8 0.2 0.2\nKs 0.5 0.5 0.5\nNs 40\nillum 2\n"
          "newmtl blue\nKa 0 0 0.1\nKd 0.2 0.3 0.9\nKs 0.3 0.3 0.3\nNs 10\nillum 2\n");
    const Scene scene(
        loadSceneFile(write("ball.yaml",
                            "camera: {eye: [0.4, 0.9, 3.2], look_at: [0, -0.2, 0], fov_y: 50}\n"
                            "lights: [{position: [3, 4, 5]}]\n"
                            "objects:\n"
                            "  - {type: mesh, file: ball.obj, transform: [{scale: [-1, 1, 1]}, "
                            "{rotate: [0, 1, 0, 20]}]}\n"
                            "  - {type: plane, point: [0, -1.2, 0], normal: [0, 1, 0]}\n"
                            "model: {shading: phong, shadows: true}\n"
                            "output: {width: 64, height: 48, encoding: linear}\n")));
    ASSERT_TRUE(scene.data().geometry->meshes[0].mirrored);
    const Image image = render(scene);
    int meshHits = 0, shadowed = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const PixelExplanation e = explainPixel(scene, x, y);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(e.afterDepthCue[c], image.at(x, y)[c], 2e-5) << x << "," << y;
            meshHits += e.hit && e.isMesh;
            shadowed += e.hit && !e.isMesh && e.visibility[0] == Rgb(0.0);
        }

    EXPECT_GT(meshHits, 600);
    EXPECT_GT(shadowed, 50);
}

TEST(Examples, NoNaNOrInfinityReachesAnOutputPixel) {
    // Every example scene, with its per-term images, at a small size.
    int scenes = 0;
    for (const auto& entry :
         fs::recursive_directory_iterator(std::string(ILLUM_SOURCE_DIR) + "/examples")) {
        if (entry.path().extension() != ".yaml" || entry.path().filename() == "exercise.yaml")
            continue;
        const Scene scene(loadSceneFile(entry.path().string()));
        RenderOptions options;
        options.width = 48;
        options.height = 27;
        options.samples = 1;
        options.aovs = {Aov::ambient, Aov::diffuse, Aov::specular, Aov::reflected, Aov::transmitted,
                        Aov::normal,  Aov::depth,   Aov::s0,       Aov::nDotL};
        Image image;
        std::vector<Image> aovs;
        renderInto(scene, image, options, nullptr, &aovs);
        for (float v : image.pixels) ASSERT_TRUE(std::isfinite(v)) << entry.path();
        for (const Image& a : aovs)
            for (float v : a.pixels) ASSERT_TRUE(std::isfinite(v)) << entry.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 13);
}

}  // namespace
}  // namespace illum
