// SPDX-License-Identifier: Apache-2.0
#include "illum/render/explain.h"

#include <fmt/format.h>

#include "illum/image/srgb.h"
#include "illum/render/integrator.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/combine.h"
#include "illum/shading/depth_cue.h"
#include "illum/util/error.h"

namespace illum {

PixelExplanation explainPixel(const Scene& scene, int x, int y, std::optional<int> width,
                              std::optional<int> height) {
    const detail::SceneData& data = scene.data();
    const SceneDescription& d = data.description;
    const int imageWidth = width.value_or(d.output.width);
    const int imageHeight = height.value_or(d.output.height);
    if (imageWidth < 1 || imageHeight < 1 || imageWidth > 65536 || imageHeight > 65536)
        throw Error(fmt::format("cannot explain a {}x{} image", imageWidth, imageHeight));
    if (x < 0 || y < 0 || x >= imageWidth || y >= imageHeight)
        throw Error(fmt::format("pixel ({}, {}) is outside the {}x{} image", x, y, imageWidth,
                                imageHeight));
    const Camera camera(d.camera, imageWidth, imageHeight);
    const ShadingContext context(data, camera);
    PixelExplanation e;
    e.x = x;
    e.y = y;
    e.width = imageWidth;
    e.height = imageHeight;
    e.ray = camera.ray(x + 0.5, y + 0.5);

    // The renderer's own path: a packet whose first lane is this pixel's centre ray.
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[16] = {};
    initPacket(packet);
    const float px[4] = {static_cast<float>(x + 0.5), static_cast<float>(x + 1.5),
                         static_cast<float>(x + 2.5), static_cast<float>(x + 3.5)};
    camera.rawRays4(px, y + 0.5, &packet.ray.org_x[0], &packet.ray.org_y[0], &packet.ray.org_z[0],
                    &packet.ray.dir_x[0], &packet.ray.dir_y[0], &packet.ray.dir_z[0]);
    resetPacketHits(packet);
    valid[0] = -1;
    RTCIntersectContext ictx;
    rtcInitIntersectContext(&ictx);
    rtcIntersect16(valid, data.geometry->scene, &ictx, &packet);
    PacketOutput out;
    const Rgb miss = context.missColor();
    out.setMiss(0, miss, d.depthCue.has_value());
    std::uint64_t shadowRays = 0;
    context.shadePacket(packet, valid, out, shadowRays);
    Image one(1, 1);
    for (int c = 0; c < 3; ++c) one.at(0, 0)[c] = out.value[PacketOutput::kColor + c][0];
    e.final = one.rgb(0, 0);
    const auto rgb8 = toRgb8(one, d.output.encoding);
    e.final8 = {rgb8[0], rgb8[1], rgb8[2]};
    e.afterDepthCue = miss;

    const unsigned geomID = packet.hit.geomID[0];
    if (geomID == RTC_INVALID_GEOMETRY_ID) return e;

    // The breakdown in double precision, from the same hit.
    e.hit = true;
    const float ng[3] = {packet.hit.Ng_x[0], packet.hit.Ng_y[0], packet.hit.Ng_z[0]};
    const LaneGeometry g =
        geometryOf(data, packet.hit.instID[0][0], geomID, packet.hit.primID[0], packet.hit.u[0],
                   packet.hit.v[0], lineNg(data, packet.hit.instID[0][0], geomID, ng));
    e.object = g.object;
    e.material = g.material;
    const Vec3 origin(packet.ray.org_x[0], packet.ray.org_y[0], packet.ray.org_z[0]);
    const Vec3 direction(packet.ray.dir_x[0], packet.ray.dir_y[0], packet.ray.dir_z[0]);
    const SurfaceHit h =
        surfaceHitOf(origin, direction, static_cast<double>(packet.ray.tfar[0]), g);
    e.surface = {h.position, h.normal};
    e.shading = g.mesh >= 0 ? data.geometry->meshes[static_cast<std::size_t>(g.mesh)].mode
                            : ShadingMode::phong;
    e.isMesh = g.mesh >= 0;
    e.barycentric = {1.0 - g.b1 - g.b2, g.b1, g.b2};
    e.distance = glm::length(h.hitPoint - e.ray.origin);
    e.visibility.assign(d.lights.size(), Rgb(1.0));
    if (d.shadows && !g.gouraud) {
        const Vec3 from = context.shadowOrigin(g, e.surface.position, e.surface.normal);
        for (std::size_t i = 0; i < d.lights.size(); ++i)
            e.visibility[i] =
                context.lightVisibility(from, e.surface.normal, d.lights[i], shadowRays);
    }
    e.lights.resize(d.lights.size());
    const V3<double> dir3{h.direction.x, h.direction.y, h.direction.z};
    const V3<double> toViewer = context.toViewer(dir3);
    e.factors = context.factorsAt(g);
    e.breakdown =
        context.localTerms(h, Vec3(toViewer.x, toViewer.y, toViewer.z), e.visibility, e.lights);
    const Material& m = d.materials[g.material];
    if (d.maxDepth >= 1 && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0))) {
        static_cast<SecondaryTerms&>(e) =
            context.secondaryTerms(h.position, outwardNormal(g, h.position), h.direction, m, 1,
                                   shadowRays, outwardShadingNormal(g, h.position));
        e.secondary = true;
    }
    const bool dissolved = d.maxDepth >= 1 && e.factors.opacity < 1.0;
    if (dissolved) {
        const Vec3 through = glm::normalize(direction);
        e.behind =
            context.traceSecondary(h.hitPoint + context.offset() * through, through, 1, shadowRays);
    }
    if (d.depthCue) {
        const DepthCue& cue = *d.depthCue;
        const Vec3 fromEye = h.hitPoint - camera.eye();
        e.depth = cue.radial ? glm::length(fromEye) : glm::dot(fromEye, camera.forward());
        e.depthCueScale = depthCueScale(cue, *e.depth);
    }
    // The renderer's combining step, in double: SPEC §7.3 and §6.1.
    const CombinedT<double> c =
        combine(e.breakdown.total, e.reflected, e.transmitted, dissolved, e.factors.opacity,
                e.behind, d.depthCue ? &*d.depthCue : nullptr, e.depthCueScale.value_or(1.0));
    e.composite = toRgb(c.beforeDepthCue);
    e.afterDepthCue = toRgb(c.color);
    return e;
}

}  // namespace illum
