// `explainPixel` against the rendered image: the explained value is the image's, exactly, at
// one sample per pixel, and the breakdown in double precision adds up to it.

#include "illum/render/explain.h"

#include <cctype>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"

namespace illum {
namespace {

class ExplainLecture : public ::testing::TestWithParam<const char*> {};

TEST_P(ExplainLecture, TotalEqualsTheRenderedPixel) {
    const std::string path = std::string(ILLUM_SOURCE_DIR) + "/examples/" + GetParam() + ".yaml";
    const Scene scene(
        loadSceneFile(path, {"output.width=64", "output.height=36", "output.samples=1"}));
    const Image image = render(scene);
    int hits = 0;
    for (int y = 1; y < 36; y += 5) {
        for (int x = 2; x < 64; x += 7) {
            const PixelExplanation e = explainPixel(scene, x, y);
            const float* p = image.at(x, y);
            // The renderer's own path: the same floats.
            EXPECT_EQ(static_cast<float>(e.final.r), p[0]) << GetParam() << " " << x << "," << y;
            EXPECT_EQ(static_cast<float>(e.final.g), p[1]) << GetParam() << " " << x << "," << y;
            EXPECT_EQ(static_cast<float>(e.final.b), p[2]) << GetParam() << " " << x << "," << y;
            if (!e.hit) continue;
            ++hits;
            // The double breakdown: ambient + Σ(diffuse + specular) = local I; plus the mirror
            // and glass terms; then depth cueing.
            const Rgb sum = e.breakdown.ambient + e.breakdown.diffuse + e.breakdown.specular +
                            e.breakdown.emission;
            Rgb composite = e.breakdown.total + e.reflected + e.transmitted;
            const double d = e.factors.opacity;
            if (d < 1.0) composite = d * composite + (1.0 - d) * e.behind;
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(sum[c], e.breakdown.total[c], 1e-12);
                EXPECT_NEAR(composite[c], e.composite[c], 1e-12);
                EXPECT_NEAR(e.afterDepthCue[c], e.final[c], 2e-5 * (1.0 + std::fabs(e.final[c])))
                    << GetParam() << " " << x << "," << y;
            }
            if (e.isMesh && e.shading == ShadingMode::gouraud) continue;  // no per-light terms
            const SurfaceFactors& f = e.factors;
            Rgb perLight(0.0);
            for (const LightTerms& t : e.lights)
                perLight += f.diffuse * t.diffuse + f.specular * t.specular;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(perLight[c], e.breakdown.diffuse[c] + e.breakdown.specular[c], 1e-12);
        }
    }
    EXPECT_GT(hits, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExplainLecture,
                         ::testing::Values("lecture/phong-grid", "lecture/ambient-only",
                                           "lecture/diffuse-only", "lecture/ambient-diffuse",
                                           "lecture/attenuation", "lecture/attenuation-faces",
                                           "lecture/phong-vs-blinn", "lecture/rgb",
                                           "lecture/depth-cue", "lecture/refraction", "mirror",
                                           "meshes", "obj/illum-models"),
                         [](const auto& param) {
                             std::string n = param.param;
                             for (char& c : n)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

TEST(Explain, OutsideTheImageIsAnError) {
    const Scene scene(
        loadSceneString(defaultSceneText(), "g.yaml", {"output.width=10", "output.height=10"}));
    EXPECT_THROW(explainPixel(scene, 10, 0), Error);
    EXPECT_THROW(explainPixel(scene, 0, -1), Error);
}

}  // namespace
}  // namespace illum
