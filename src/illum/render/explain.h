// SPDX-License-Identifier: Apache-2.0
#pragma once

// Why a pixel has its colour: the shading module's full breakdown for the centre ray of one
// pixel, next to the value the renderer computes for that ray (the same code path as the
// image, so the two agree exactly at one sample per pixel).

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "illum/render/integrator.h"
#include "illum/scene/camera.h"
#include "illum/scene/scene.h"
#include "illum/shading/terms.h"

namespace illum {

/// What `illum explain` reports of one pixel. Its mirror and glass part (depth-1 rays, where
/// the material has kr or kt and `secondary` holds) is the integrator's SecondaryTerms:
/// reflected (kr·I(reflected ray), plus kt's share on total reflection), transmitted
/// (kt·Tc·I(transmitted ray)), their directions, η = ηi/ηr, entering, totalInternalReflection.
struct PixelExplanation : SecondaryTerms {
    int x = 0;
    int y = 0;
    int width = 0;  ///< the image size the pixel is of
    int height = 0;
    Ray ray;  ///< the pixel's centre ray (unit direction)
    bool hit = false;
    int object = -1;                 ///< index into the scene's objects
    int material = -1;               ///< index into the scene's materials
    double distance = 0.0;           ///< t along the ray
    SurfacePoint surface;            ///< P and N (facing the ray)
    Breakdown breakdown;             ///< ambient, sums and the local I (double precision)
    std::vector<LightTerms> lights;  ///< one per scene light
    std::vector<Rgb> visibility;     ///< one per scene light: 1, 0 in shadow, kt·Tc behind glass
    bool isMesh = false;             ///< the hit is on a triangle mesh
    ShadingMode shading = ShadingMode::phong;  ///< the mesh's mode
    std::array<double, 3> barycentric{};       ///< the hit's weights of the triangle's corners
    /// The material maps' factors at the hit and the opacity d (1 without maps).
    SurfaceFactors factors;
    Rgb behind{0.0};                      ///< what a dissolved surface (d < 1) lets through
    bool secondary = false;               ///< the material has kr or kt: the SecondaryTerms are set
    Rgb composite{0.0};                   ///< the local I + reflected + transmitted
    std::optional<double> depth;          ///< the depth used for depth cueing
    std::optional<double> depthCueScale;  ///< s0
    Rgb afterDepthCue{0.0};  ///< I' = s0·I + (1 − s0)·Idc (= I without depth cueing)
    Rgb final{0.0};          ///< the renderer's linear value for this ray (float lanes)
    std::array<std::uint8_t, 3> final8{};  ///< `final` in the scene's 8-bit encoding
};

/// Explains pixel (x, y) of `scene` at its output size, or at `width` × `height`; throws
/// Error outside the image.
PixelExplanation explainPixel(const Scene& scene, int x, int y, std::optional<int> width = {},
                              std::optional<int> height = {});

}  // namespace illum
