#include "illum/render/explain.h"

#include <fmt/format.h>

#include "illum/io/image_io.h"
#include "illum/render/hit.h"
#include "illum/scene/scene_data.h"
#include "illum/shading/depth_cue.h"
#include "illum/util/error.h"

namespace illum {

PixelExplanation explainPixel(const Scene& scene, int x, int y) {
    const detail::SceneData& data = scene.data();
    const SceneDescription& d = data.description;
    if (x < 0 || y < 0 || x >= d.output.width || y >= d.output.height)
        throw Error(fmt::format("pixel ({}, {}) is outside the {}x{} image", x, y, d.output.width,
                                d.output.height));
    const Camera camera(d.camera, d.output.width, d.output.height);
    const ShadingContext context(data, camera);
    PixelExplanation e;
    e.x = x;
    e.y = y;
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
    rtcIntersect16(valid, data.scene, &ictx, &packet);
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
    const LaneGeometry g = geometryOf(data, geomID, packet.hit.primID[0]);
    e.object = g.object;
    e.material = g.material;
    const auto v3 = [](float a, float b, float c) {
        return V3<double>{static_cast<double>(a), static_cast<double>(b), static_cast<double>(c)};
    };
    const HitGeometryT<double> h =
        hitGeometryT(v3(packet.ray.org_x[0], packet.ray.org_y[0], packet.ray.org_z[0]),
                     v3(packet.ray.dir_x[0], packet.ray.dir_y[0], packet.ray.dir_z[0]),
                     static_cast<double>(packet.ray.tfar[0]), g.sphere, v3(g.cx, g.cy, g.cz),
                     static_cast<double>(g.radius), v3(g.nx, g.ny, g.nz));
    const auto vec = [](const V3<double>& v) { return Vec3(v.x, v.y, v.z); };
    e.surface = {vec(h.position), vec(h.normal)};
    e.distance = glm::length(e.surface.position - e.ray.origin);
    e.visibility.assign(d.lights.size(), 1.0);
    std::vector<Rgb> visibility(d.lights.size(), Rgb(1.0));
    if (d.shadows) {
        for (std::size_t i = 0; i < d.lights.size(); ++i) {
            e.visibility[i] = context.lightVisibility(e.surface.position, e.surface.normal,
                                                      d.lights[i], shadowRays);
            visibility[i] = Rgb(e.visibility[i]);
        }
    }
    e.lights.resize(d.lights.size());
    e.breakdown = shade(e.surface, vec(context.toViewer(h.direction)), d.materials[g.material],
                        d.ambient, d.lights, d.model, visibility, e.lights);
    e.composite = e.breakdown.total;
    const Material& m = d.materials[g.material];
    if (d.maxDepth >= 1 && (m.reflection != Rgb(0.0) || m.transmission != Rgb(0.0))) {
        const ShadingContext::SecondaryTerms st =
            context.secondaryTerms(e.surface.position, outwardNormal(g, e.surface.position),
                                   vec(h.direction), m, 1, shadowRays);
        e.secondary = true;
        e.reflected = st.reflected;
        e.transmitted = st.transmitted;
        e.reflectedDirection = st.reflectedDirection;
        e.transmittedDirection = st.transmittedDirection;
        e.eta = st.eta;
        e.entering = st.entering;
        e.totalInternalReflection = st.totalInternalReflection;
        e.composite += st.reflected + st.transmitted;
    }
    e.afterDepthCue = e.composite;
    if (d.depthCue) {
        const DepthCue& cue = *d.depthCue;
        const Vec3 fromEye = e.surface.position - camera.eye();
        e.depth = cue.radial ? glm::length(fromEye) : glm::dot(fromEye, camera.forward());
        e.depthCueScale = depthCueScale(cue, *e.depth);
        e.afterDepthCue = applyDepthCue(e.composite, *e.depthCueScale, cue.color);
    }
    return e;
}

}  // namespace illum
