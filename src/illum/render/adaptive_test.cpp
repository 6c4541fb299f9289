// SPDX-License-Identifier: Apache-2.0
// Adaptive anti-aliasing (docs/scene-format.md, `output.adaptive`): which pixels get more
// samples, what their values are, and that the image is the same for any thread count and
// any order of the tiles.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "illum/image/srgb.h"
#include "illum/io/scene_yaml.h"
#include "illum/render/renderer.h"
#include "illum/util/error.h"

namespace illum {
namespace {

// The sphere grid at a small size, with overrides.
Scene adaptiveGrid(const std::vector<std::string>& extra) {
    std::vector<std::string> overrides = {"output.width=200", "output.height=120",
                                          "output.adaptive=true"};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    return Scene(loadSceneString(defaultSceneText(), "phong-grid.yaml", overrides));
}

struct AdaptiveRender {
    Image image;
    Image samples;  // the samples AOV
};

AdaptiveRender renderWithSamples(const Scene& scene, RenderOptions options,
                                 RenderStats* stats = nullptr) {
    options.aovs = {Aov::samples};
    AdaptiveRender r;
    std::vector<Image> aovs;
    renderInto(scene, r.image, options, stats, &aovs);
    r.samples = std::move(aovs.at(0));
    return r;
}

TEST(AdaptiveSampling, SameBitsForAnyThreadCountAndTileOrder) {
    for (const char* samples : {"output.samples=1", "output.samples=4"}) {
        const Scene scene = adaptiveGrid({samples});
        RenderOptions one;
        one.threads = 1;
        const AdaptiveRender a = renderWithSamples(scene, one);
        for (const int threads : {2, 7}) {
            RenderOptions many;
            many.threads = threads;
            const AdaptiveRender b = renderWithSamples(scene, many);
            EXPECT_TRUE(a.image.pixels == b.image.pixels) << samples << ", " << threads;
            EXPECT_TRUE(a.samples.pixels == b.samples.pixels) << samples << ", " << threads;
        }
        // Tiles handed out from elsewhere, last first (as illum-mpi's ranks take them): each
        // tile's first pass then covers its neighbours' edge pixels itself.
        RenderOptions handed;
        handed.threads = 3;
        std::atomic<int> next{renderTileCount(200, 120)};
        handed.nextTile = [&next] { return --next; };
        const AdaptiveRender c = renderWithSamples(scene, handed);
        EXPECT_TRUE(a.image.pixels == c.image.pixels) << samples;
        EXPECT_TRUE(a.samples.pixels == c.samples.pixels) << samples;
    }
}

// The mean of the five samples a refined pixel (x, y) of 3×3 strata takes first (its centre
// and the four corner strata, at (i + 0.5)/3 of the pixel for i = 0, 2), from `third`, a 1-spp
// image of three times the width and height: its pixel (3x + i, 3y + j) has its centre there.
float firstStageMean(const Image& third, int x, int y, int c) {
    float sum = 0.0f;
    for (const auto& [i, j] : {std::pair{0, 0}, {2, 0}, {1, 1}, {0, 2}, {2, 2}})
        sum += third.at(3 * x + i, 3 * y + j)[c];
    return sum / 5.0f;
}

TEST(AdaptiveSampling, PixelsAreTheFirstSampleOrTheUniformAverage) {
    // Unrefined pixels are the 1-spp image's; refined ones with every stratum the uniform k×k
    // image's (their samples at the same strata, summed in the same order; with odd k the
    // centre stratum's sample is the first pass's). With 3×3 strata a refined pixel whose five
    // first samples agree keeps those five: their mean.
    for (const int samples : {4, 9}) {
        const std::string spp = "output.samples=" + std::to_string(samples);
        const AdaptiveRender adaptive = renderWithSamples(adaptiveGrid({spp}), {});
        const Image first = render(adaptiveGrid({"output.adaptive=false", "output.samples=1"}));
        const Image uniform = render(adaptiveGrid({"output.adaptive=false", spp}));
        const Image third = render(adaptiveGrid({"output.adaptive=false", "output.samples=1",
                                                 "output.width=600", "output.height=360"}));
        int refined = 0, five = 0, fiveOff = 0;
        for (int y = 0; y < 120; ++y) {
            for (int x = 0; x < 200; ++x) {
                const float count = adaptive.samples.at(x, y)[0];
                ASSERT_TRUE(count == 1.0f || count == static_cast<float>(samples) ||
                            (samples == 9 && count == 5.0f))
                    << count;
                refined += count > 1.0f;
                if (count == 5.0f) {
                    // The same rays as the large image's up to the rounding of their
                    // directions, which can move a sample across a silhouette.
                    ++five;
                    bool off = false;
                    for (int c = 0; c < 3; ++c)
                        off = off || std::fabs(adaptive.image.at(x, y)[c] -
                                               firstStageMean(third, x, y, c)) > 1e-5f;
                    fiveOff += off;
                    continue;
                }
                const Image& expected = count == 1.0f ? first : uniform;
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(adaptive.image.at(x, y)[c], expected.at(x, y)[c], 1e-6)
                        << x << "," << y << " at " << count << " samples";
            }
        }
        // The 15 silhouettes (2π·14.6 pixels round at this size, 1 unit = 120/8.19 pixels)
        // and, this small, much of the shading's gradients: neither none nor all.
        EXPECT_GT(refined, 15 * 2 * 90) << samples;
        EXPECT_LT(refined, 200 * 120 / 2) << samples;
        if (samples == 9) {
            EXPECT_GT(five, refined / 10);  // the pixels beside an edge, not on it
            EXPECT_LE(fiveOff, five / 100) << five;
        }
    }
}

TEST(AdaptiveSampling, AovsAverageTheSamplesTheColourAverages) {
    // The diffuse term and the depth of each pixel average the same samples as its colour:
    // the 1-spp image's, the uniform 9-spp image's, or the five first samples' (from the 1-spp
    // image three times as large, as above).
    const auto withAovs = [](const Scene& scene) {
        RenderOptions options;
        options.aovs = {Aov::diffuse, Aov::depth, Aov::samples};
        std::vector<Image> aovs;
        Image image;
        renderInto(scene, image, options, nullptr, &aovs);
        return aovs;
    };
    const std::vector<Image> adaptive = withAovs(adaptiveGrid({}));
    const std::vector<Image> first = withAovs(adaptiveGrid({"output.adaptive=false"}));
    const std::vector<Image> nine =
        withAovs(adaptiveGrid({"output.adaptive=false", "output.samples=9"}));
    const std::vector<Image> third =
        withAovs(adaptiveGrid({"output.adaptive=false", "output.width=600", "output.height=360"}));
    int counted[10] = {}, fiveOff = 0;
    for (int y = 0; y < 120; ++y) {
        for (int x = 0; x < 200; ++x) {
            const float count = adaptive[2].at(x, y)[0];
            ASSERT_TRUE(count == 1.0f || count == 5.0f || count == 9.0f) << count;
            ++counted[static_cast<int>(count)];
            for (int a = 0; a < 2; ++a) {
                for (int c = 0; c < 3; ++c) {
                    const float got = adaptive[static_cast<std::size_t>(a)].at(x, y)[c];
                    if (count == 5.0f) {
                        fiveOff +=
                            std::fabs(got - firstStageMean(third[static_cast<std::size_t>(a)], x, y,
                                                           c)) > 1e-4f;
                        continue;
                    }
                    const std::vector<Image>& expected = count == 1.0f ? first : nine;
                    ASSERT_NEAR(got, expected[static_cast<std::size_t>(a)].at(x, y)[c], 1e-5)
                        << x << "," << y << " AOV " << a << " at " << count << " samples";
                }
            }
        }
    }
    EXPECT_GT(counted[5], 100);
    EXPECT_GT(counted[9], 100);
    // (Values, 6 a pixel: a few, where a sample lies on a silhouette.)
    EXPECT_LE(fiveOff, counted[5] / 100) << counted[5];
}

// A flat-coloured sphere (ambient only: ka·Ia·Od everywhere on it, SPEC §3.1) on a black
// background, radius 1 at distance 10 under a 40° field of view, 64×64 pixels: its silhouette
// is a circle of radius tan(asin(1/10))/tan(20°)·32 = 0.10050/0.36397·32 ≈ 8.836 pixels about
// the image centre (32, 32).
const char* kFlatSphere = R"(
camera: {eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
ambient: [1, 1, 1]
lights: []
materials:
  a: {ka: 1, kd: 0, ks: 0, color: [0.8, 0.4, 0.2]}
  b: {ka: 1, kd: 0, ks: 0, color: [0.8, 0.4, 0.2]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: a}
output: {width: 64, height: 64, samples: 16, adaptive: true}
)";

// kFlatSphere with `objects` (YAML list items) for its sphere, adaptive at `samples`.
std::string flatSphereReplaced(const std::string& objects, int samples) {
    std::string text = kFlatSphere;
    text.replace(text.find("  - {type: sphere"), std::string::npos,
                 objects + "output: {width: 64, height: 64, samples: " + std::to_string(samples) +
                     ", adaptive: true}\n");
    return text;
}

TEST(AdaptiveSampling, EdgePixelsGetMoreSamplesThanFlatOnes) {
    RenderStats stats;
    const AdaptiveRender r =
        renderWithSamples(Scene(loadSceneString(kFlatSphere, "flat.yaml")), {}, &stats);
    // Inside the sphere and far outside every neighbour has the same colour and hit: 1 sample.
    EXPECT_EQ(r.samples.at(32, 32)[0], 1.0f);
    EXPECT_EQ(r.samples.at(2, 2)[0], 1.0f);
    EXPECT_EQ(r.samples.at(32, 28)[0], 1.0f);
    // Rows 31 to 33 (centres 0.5 and 1.5 off the middle) cross the circle at x + 0.5 =
    // 32 ± √(8.836² − 1.5²) = 32 ± 8.71 at least and 32 ± 8.822 at most: pixel centres 22.5
    // and 41.5 miss, 23.5 and 40.5 hit. So pixels 22 and 23 differ in what they hit, as do
    // 40 and 41: all four are refined, and 21 and 24 (whose neighbours agree) are not.
    EXPECT_EQ(r.samples.at(22, 32)[0], 16.0f);
    EXPECT_EQ(r.samples.at(23, 32)[0], 16.0f);
    EXPECT_EQ(r.samples.at(40, 32)[0], 16.0f);
    EXPECT_EQ(r.samples.at(41, 32)[0], 16.0f);
    EXPECT_EQ(r.samples.at(21, 32)[0], 1.0f);
    EXPECT_EQ(r.samples.at(24, 32)[0], 1.0f);
    EXPECT_EQ(r.samples.at(39, 32)[0], 1.0f);
    EXPECT_EQ(r.samples.at(42, 32)[0], 1.0f);
    // An edge pixel mixes sphere (0.8, 0.4, 0.2) and background (0): strictly between.
    EXPECT_GT(r.image.at(23, 32)[0], 0.0f);
    EXPECT_LT(r.image.at(23, 32)[0], 0.8f);
    EXPECT_EQ(r.image.at(32, 32)[0], 0.8f);
    // The stats count the first pass (one ray a pixel, 64² = 4096) and 16 more at each refined
    // pixel (4×4 strata: none of them at the pixel's centre, where the first sample was).
    int refined = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) refined += r.samples.at(x, y)[0] > 1.0f;
    EXPECT_EQ(stats.refinedPixels, static_cast<std::uint64_t>(refined));
    EXPECT_EQ(stats.primaryRays, std::uint64_t{4096} + 16u * static_cast<std::uint64_t>(refined));
}

TEST(AdaptiveSampling, ADifferentHitRefinesWhereTheColourIsTheSame) {
    // Two spheres side by side of one colour, of one material or of two: colour alone would
    // refine only the outer silhouette; the objects differ, so where they meet is refined.
    const std::string one = flatSphereReplaced(
        "  - {type: sphere, center: [-1, 0, 0], radius: 1, material: a}\n"
        "  - {type: sphere, center: [1, 0, 0], radius: 1, material: MAT}\n",
        4);
    std::string same = one;
    same.replace(same.find("MAT"), 3, "a");
    std::string other = one;
    other.replace(other.find("MAT"), 3, "b");
    const AdaptiveRender a = renderWithSamples(Scene(loadSceneString(same, "same.yaml")), {});
    const AdaptiveRender b = renderWithSamples(Scene(loadSceneString(other, "other.yaml")), {});
    // The spheres touch at the origin, seen at the image centre (between pixels 31 and 32,
    // whose centres 31.5 and 32.5 see the left and the right sphere). Within one sphere, a
    // pixel away from every silhouette (22: the left sphere's centre is at 32 − 0.1/0.36397·32
    // ≈ 23.2) is flat.
    for (const AdaptiveRender* r : {&a, &b}) {
        EXPECT_EQ(r->samples.at(31, 32)[0], 4.0f);
        EXPECT_EQ(r->samples.at(32, 32)[0], 4.0f);
        EXPECT_EQ(r->image.at(31, 32)[0], r->image.at(32, 32)[0]);
    }
    EXPECT_EQ(a.samples.at(22, 32)[0], 1.0f);
    EXPECT_EQ(b.samples.at(22, 32)[0], 1.0f);
}

TEST(AdaptiveSampling, HitsThatDifferOnlyAboveTheirLowByteRefine) {
    // 300 spheres of one material (identities 1 to 300: two bytes), all of one colour, two of
    // them side by side in view: objects 10 and 266, whose identities 11 and 267 share their low
    // byte. Where they meet is refined all the same; within one of them, nothing is.
    std::string objects;
    for (int k = 0; k < 300; ++k) {
        const double x = k == 10 ? -1.0 : k == 266 ? 1.0 : 1000.0 + 3.0 * k;
        objects += "  - {type: sphere, center: [" + std::to_string(x) +
                   ", 0, 0], radius: 1, material: a}\n";
    }
    const AdaptiveRender r =
        renderWithSamples(Scene(loadSceneString(flatSphereReplaced(objects, 4), "bytes.yaml")), {});
    EXPECT_EQ(r.samples.at(31, 32)[0], 4.0f);
    EXPECT_EQ(r.samples.at(32, 32)[0], 4.0f);
    EXPECT_EQ(r.samples.at(22, 32)[0], 1.0f);
    EXPECT_EQ(r.samples.at(41, 32)[0], 1.0f);
}

TEST(AdaptiveSampling, AnotherHitAmongTheFiveSamplesTakesTheOtherFour) {
    // Two overlapping spheres of one colour, shifted so that the seam between them (where
    // their surfaces meet, at about 0.04·9.19 pixels right of the image centre on the middle
    // rows) crosses pixel 32 of row 32 between its left corner strata (32 + 1/6) and its centre
    // (32.5): its colour agrees everywhere, what it hits does not, so it takes all nine samples;
    // pixel 31, refined beside it, sees the left sphere with all five and keeps them.
    const std::string text = flatSphereReplaced(
        "  - {type: sphere, center: [-0.86, 0, 0], radius: 1, material: a}\n"
        "  - {type: sphere, center: [0.94, 0, 0], radius: 1, material: a}\n",
        1);
    const AdaptiveRender r = renderWithSamples(Scene(loadSceneString(text, "seam.yaml")), {});
    EXPECT_EQ(r.samples.at(31, 32)[0], 5.0f);
    EXPECT_EQ(r.samples.at(32, 32)[0], 9.0f);
    EXPECT_EQ(r.samples.at(22, 32)[0], 1.0f);
    for (const int x : {31, 32})
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.image.at(x, 32)[c], r.image.at(22, 32)[c], 1e-6);
}

TEST(AdaptiveSampling, ThresholdDecidesColourEdges) {
    // The shaded grid: with the largest threshold only what the pixels hit refines (the
    // silhouettes); with 0 every change of code does (the shading gradients too).
    const auto refinedAt = [](int threshold) {
        const AdaptiveRender r = renderWithSamples(
            adaptiveGrid({"output.adaptive_threshold=" + std::to_string(threshold)}), {});
        return std::count_if(r.samples.pixels.begin(), r.samples.pixels.end(),
                             [](float v) { return v > 1.0f; });
    };
    const auto strict = refinedAt(0);
    const auto normal = refinedAt(4);
    const auto loose = refinedAt(255);
    EXPECT_GT(strict, normal);
    EXPECT_GT(normal, loose);
    EXPECT_GT(loose, 0);
}

// Flat colours (ambient only) in three spheres, one cut by the image's right and bottom edges,
// at a size of part tiles both ways: each object one colour, so a pixel's neighbours differ
// exactly where their colours do.
std::string flatSpheres(const std::string& camera) {
    return "camera: " + camera + R"(
ambient: [1, 1, 1]
lights: []
materials:
  a: {ka: 1, kd: 0, ks: 0, color: [0.8, 0.4, 0.2]}
  b: {ka: 1, kd: 0, ks: 0, color: [0.2, 0.6, 0.9]}
  c: {ka: 1, kd: 0, ks: 0, color: [0.9, 0.9, 0.3]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: a}
  - {type: sphere, center: [1.8, 0.6, -1], radius: 1.2, material: b}
  - {type: sphere, center: [6.0, -3.4, 0], radius: 1, material: c}
output: {width: 203, height: 117, samples: 1, adaptive: true}
)";
}

TEST(AdaptiveSampling, RefinedPixelsAreThoseADifferentNeighbourMakesChange) {
    // Worked out from the 1-spp and uniform 9-spp images and a 1-spp image three times as
    // large (whose pixels' centres are the 3×3 strata's) alone: a refined pixel has a
    // neighbour (8 around, beyond the image none) of another colour; every pixel with such a
    // neighbour whose 9 samples differ from its first is refined. A refined pixel whose five
    // first samples (the centre and the corner strata) are of one colour keeps those five
    // (their colour: 5 samples), and one whose five differ takes all nine (the 9-spp image's
    // pixel). Perspective and orthographic (their rays are computed for refined pixels one by
    // one).
    for (const char* camera : {"{eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}",
                               "{type: orthographic, eye: [0, 0, 10], look_at: [0, 0, 0], up: [0, "
                               "1, 0], height: 7.3}"}) {
        const std::string text = flatSpheres(camera);
        const Scene scene(loadSceneString(text, "flat.yaml", {}));
        const AdaptiveRender adaptive = renderWithSamples(scene, {});
        const Image first =
            render(Scene(loadSceneString(text, "flat.yaml", {"output.adaptive=false"})));
        const Image nine = render(Scene(
            loadSceneString(text, "flat.yaml", {"output.adaptive=false", "output.samples=9"})));
        const Image third = render(Scene(
            loadSceneString(text, "flat.yaml",
                            {"output.adaptive=false", "output.width=609", "output.height=351"})));
        const int w = 203, h = 117;
        const auto same = [](const Image& a, int x0, int y0, const Image& b, int x1, int y1) {
            for (int c = 0; c < 3; ++c)
                if (a.at(x0, y0)[c] != b.at(x1, y1)[c]) return false;
            return true;
        };
        int refined = 0, cut = 0, five = 0, flipped = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                bool differs = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx >= 0 && ny >= 0 && nx < w && ny < h)
                            differs = differs || !same(first, x, y, first, nx, ny);
                    }
                // Whether the five first samples agree, as the large image has them.
                bool agree = true;
                for (const auto& [i, j] : {std::pair{0, 0}, {2, 0}, {0, 2}, {2, 2}})
                    agree = agree && same(third, 3 * x + i, 3 * y + j, first, x, y);
                const float count = adaptive.samples.at(x, y)[0];
                ASSERT_TRUE(count == 1.0f || count == 5.0f || count == 9.0f) << x << "," << y;
                if (count > 1.0f) {
                    ++refined;
                    cut += x >= 192 || y >= 112;
                    EXPECT_TRUE(differs) << x << "," << y << " " << camera;
                }
                if (count == 9.0f) {
                    flipped += agree;
                    for (int c = 0; c < 3; ++c)
                        ASSERT_NEAR(adaptive.image.at(x, y)[c], nine.at(x, y)[c], 1e-6)
                            << x << "," << y << " " << camera;
                } else if (count == 5.0f) {
                    ++five;
                    flipped += !agree;
                    for (int c = 0; c < 3; ++c)
                        ASSERT_NEAR(adaptive.image.at(x, y)[c], first.at(x, y)[c], 1e-6)
                            << x << "," << y << " " << camera;
                } else {
                    EXPECT_FALSE(differs && !same(nine, x, y, first, x, y))
                        << x << "," << y << " " << camera;
                    EXPECT_TRUE(same(adaptive.image, x, y, first, x, y));
                }
            }
        }
        EXPECT_GT(refined, 200) << camera;       // three silhouettes and an overlap
        EXPECT_GT(cut, 5) << camera;             // in the tiles the image's edges cut
        EXPECT_GT(five, refined / 4) << camera;  // beside the silhouettes, not on them
        // The large image's rays are the strata's up to rounding, which may move a sample
        // lying on a silhouette across it: a few at most.
        EXPECT_LE(flipped, 3) << camera;
    }
}

TEST(AdaptiveSampling, ColourStepsAndGradientsRefineWhereNeighboursDifferByMoreThanTheThreshold) {
    // One plane filling the view, every pixel hitting it, so that only the colour decides:
    // lit from close above, its shading falls from steep (under the light) to gentle (at the
    // edges); lit from straight above with an occluder behind the camera, it is flat but for
    // a shadow's edge a step of about 11 codes, within a neighbourhood's range a little above
    // the threshold. The comparison takes its codes from a table within one code of the exact
    // encoding: a pixel whose exact codes differ from a neighbour's by more than threshold + 2
    // is refined, one whose differ by at most threshold − 2 everywhere is not. Flat stretches
    // are skipped block by block (their neighbourhoods' ranges within the threshold); the tiles
    // cut by the image's edges too (203 × 117).
    const std::string gradient = R"(
ambient: 0
lights:
  - {type: point, position: [0.4, 0.25, -0.3], intensity: 1}
)";
    const std::string step = R"(
ambient: 0.2
model: {shadows: true}
lights:
  - {type: directional, direction: [0, -1, 0], intensity: 0.04}
)";
    for (const std::string& lighting : {gradient, step}) {
        const std::string text = lighting + R"(
camera: {eye: [0, 3, 0.01], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 100}
background: [0, 0, 0]
materials:
  m: {ka: 1, kd: 1, ks: 0, color: [1, 0.8, 0.6]}
objects:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: m}
  - {type: sphere, center: [0.7, 8, 0.3], radius: 2, material: m}
output: {width: 203, height: 117, samples: 1, adaptive: true, adaptive_threshold: 6}
)";
        const Scene scene(loadSceneString(text, "plane.yaml", {}));
        const AdaptiveRender adaptive = renderWithSamples(scene, {});
        const Image first =
            render(Scene(loadSceneString(text, "plane.yaml", {"output.adaptive=false"})));
        const int w = first.width, h = first.height, threshold = 6;
        const auto code = [&](int x, int y, int c) {
            return static_cast<int>(toByte(first.at(x, y)[c], Encoding::srgb));
        };
        int must = 0, mustNot = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                int largest = 0;  // the largest difference of codes from a neighbour's
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                        for (int c = 0; c < 3; ++c)
                            largest = std::max(largest, std::abs(code(x, y, c) - code(nx, ny, c)));
                    }
                const bool refined = adaptive.samples.at(x, y)[0] > 1.0f;
                if (largest > threshold + 2) {
                    ++must;
                    EXPECT_TRUE(refined) << x << "," << y << " differs by " << largest;
                } else if (largest <= threshold - 2) {
                    ++mustNot;
                    EXPECT_FALSE(refined) << x << "," << y << " differs by " << largest;
                }
            }
        }
        // Both kinds are plentiful: the steep middle or the shadow's edge, and the rest.
        EXPECT_GT(must, 150) << lighting;
        EXPECT_GT(mustNot, 5000) << lighting;
    }
}

TEST(AdaptiveSampling, UniformSamplesAovIsTheSampleCount) {
    const AdaptiveRender r =
        renderWithSamples(adaptiveGrid({"output.adaptive=false", "output.samples=9"}), {});
    EXPECT_TRUE(std::all_of(r.samples.pixels.begin(), r.samples.pixels.end(),
                            [](float v) { return v == 9.0f; }));
}

// Stopped during the second pass (once the first pass's tiles are all done), the render
// throws at once: the refinement of the tiles left is not done (the progress reported stays
// under 1), and the tile refining when the flag was set stops at its next stage.
TEST(AdaptiveSampling, CancelledDuringRefinementThrows) {
    const Scene scene = adaptiveGrid({"output.width=640", "output.height=360"});
    for (const int threads : {1, 2}) {
        std::atomic<bool> cancel{false};
        double last = 0.0;
        RenderOptions options;
        options.threads = threads;
        options.cancel = &cancel;
        options.progress = [&](double done) {
            last = done;
            if (done > 0.5) cancel = true;  // the second of two passes begun
        };
        Image image;
        try {
            renderInto(scene, image, options);
            ADD_FAILURE() << "no error on " << threads << " threads";
        } catch (const Error& e) {
            EXPECT_STREQ(e.what(), "error: interrupted") << threads;
        }
        EXPECT_GT(last, 0.5) << threads;
        EXPECT_LT(last, 1.0) << threads;
    }
}

}  // namespace
}  // namespace illum
