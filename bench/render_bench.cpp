// SPDX-License-Identifier: Apache-2.0
// In-process render timings (Google Benchmark): scene S1 of bench/README.md, the
// lecture's sphere grid, at 1920×1080 with 1 and 4 samples per pixel, and the 8-bit/PNG stage
// alone; scene S2 (a 1,000,000-triangle mesh) loaded, built and rendered, from the files make_s2
// writes into $ILLUM_S2_DIR (bench/run-s2.sh sets it; the S2 benchmarks are skipped without it);
// animation frames that move only S2's mesh (generated in memory), built with the previous
// frame to reuse against a full rebuild.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/io/obj_reader.h"
#include "illum/io/obj_scene.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"
#include "s2_mesh.h"

namespace {

illum::Scene gridScene(int samples) {
    return illum::Scene(illum::loadSceneString(illum::defaultSceneText(), "phong-grid.yaml",
                                               {"output.samples=" + std::to_string(samples)}));
}

void BM_RenderS1(benchmark::State& state) {
    const illum::Scene scene = gridScene(static_cast<int>(state.range(0)));
    illum::RenderOptions options;
    options.threads = static_cast<int>(state.range(1));
    illum::Image image;  // steady state: one buffer, frame after frame, like a viewer
    for (auto _ : state) {
        illum::renderInto(scene, image, options);
        benchmark::DoNotOptimize(image.pixels.data());
    }
    state.counters["Mrays/s"] =
        benchmark::Counter(1920.0 * 1080.0 * static_cast<double>(state.range(0)) *
                               static_cast<double>(state.iterations()) * 1e-6,
                           benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderS1)
    ->ArgsProduct({{1, 4}, {1, 2}})
    ->ArgNames({"spp", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_EncodePngS1(benchmark::State& state) {
    const illum::Image image = illum::render(gridScene(1));
    const std::string path = "/tmp/illum-bench-s1.png";
    for (auto _ : state) illum::writeImage(image, path, illum::Encoding::linear);
}
BENCHMARK(BM_EncodePngS1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildS1(benchmark::State& state) {
    for (auto _ : state) {
        illum::Scene scene = gridScene(1);
        benchmark::DoNotOptimize(&scene);
    }
}
BENCHMARK(BM_BuildS1)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string s2Dir() {
    const char* dir = std::getenv("ILLUM_S2_DIR");
    return dir ? dir : "";
}

void BM_LoadObjS2(benchmark::State& state) {
    if (s2Dir().empty()) return state.SkipWithError("ILLUM_S2_DIR is not set");
    for (auto _ : state) {
        illum::ObjModel model = illum::readObjFile(s2Dir() + "/s2.obj");
        benchmark::DoNotOptimize(model.mesh.indices.data());
    }
}
BENCHMARK(BM_LoadObjS2)->Unit(benchmark::kMillisecond)->UseRealTime();

illum::SceneDescription s2Description() {
    return illum::loadObjScene(s2Dir() + "/s2.obj", s2Dir() + "/s2.yaml");
}

// Resident memory, in MiB.
double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    double size = 0, resident = 0;
    statm >> size >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// S2's scene built for one frame (many:0, as `illum render` builds a still) or for many
// (many:1, as the viewer and SceneDocument build theirs): Embree's LOW or MEDIUM build.
illum::SceneUse s2Use(const benchmark::State& state, int arg) {
    return state.range(arg) != 0 ? illum::SceneUse::manyFrames : illum::SceneUse::oneFrame;
}

void BM_BuildS2(benchmark::State& state) {
    if (s2Dir().empty()) return state.SkipWithError("ILLUM_S2_DIR is not set");
    const illum::SceneDescription description = s2Description();
    double built = 0;
    for (auto _ : state) {
        const double before = residentMiB();
        illum::Scene scene(description, s2Use(state, 0));
        built = residentMiB() - before;
        benchmark::DoNotOptimize(&scene);
    }
    // What the built scene holds beyond the loaded mesh: Embree's vertex copy and its BVH.
    state.counters["scene_MiB"] = built;
    const illum::TriangleMesh& mesh = *description.objects.front().mesh;
    state.counters["mesh_float_MiB"] =
        static_cast<double>((mesh.positions.size() + mesh.normals.size()) * sizeof(float)) /
        (1024.0 * 1024.0);
}
BENCHMARK(BM_BuildS2)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("many")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RenderS2(benchmark::State& state) {
    if (s2Dir().empty()) return state.SkipWithError("ILLUM_S2_DIR is not set");
    const illum::Scene scene(s2Description(), s2Use(state, 1));
    illum::RenderOptions options;
    options.threads = static_cast<int>(state.range(0));
    illum::Image image;
    for (auto _ : state) {
        illum::renderInto(scene, image, options);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}
BENCHMARK(BM_RenderS2)
    ->Args({2, 1})
    ->Args({2, 0})
    ->ArgNames({"threads", "many"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Animated transforms: S2's camera and light, a floor and two spheres (static), and S2's mesh
// (1,000,000 triangles), dynamic or not, turned about y by one degree a frame.
const std::shared_ptr<const illum::TriangleMesh>& s2Mesh() {
    static const std::shared_ptr<const illum::TriangleMesh> mesh = [] {
        const s2::Mesh m = s2::make();
        auto t = std::make_shared<illum::TriangleMesh>();
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            for (int c = 0; c < 3; ++c) {
                t->positions.push_back(static_cast<float>(m.positions[v][c]));
                t->normals.push_back(static_cast<float>(m.normals[v][c]));
            }
        t->indices = m.indices;
        return t;
    }();
    return mesh;
}

illum::SceneDescription animatedS2(bool dynamic) {
    illum::SceneDescription d = illum::loadSceneString(R"(
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 23.141}
lights: [{type: point, position: [-10, 10, 15]}]
materials:
  knot: {ka: 0.1, kd: 0.6, ks: 0.4, n: 50, color: [1, 0.7, 0.3]}
  grey: {ka: 0.1, kd: 0.5}
objects:
  - {type: plane, point: [0, -4, 0], normal: [0, 1, 0], material: grey}
  - {type: sphere, center: [-5, 2.5, -3], radius: 1, material: grey}
  - {type: sphere, center: [5, 2.5, -3], radius: 1, material: grey}
model: {specular: blinn}
output: {width: 1920, height: 1080}
)",
                                                       "animated-s2.yaml");
    illum::ObjectDescription knot;
    knot.type = illum::ObjectType::mesh;
    knot.mesh = s2Mesh();
    knot.material = 0;
    knot.dynamic = dynamic;
    d.objects.push_back(std::move(knot));
    return d;
}

illum::SceneDescription frameOf(const illum::SceneDescription& base, int frame) {
    illum::SceneDescription d = base;
    d.objects.back().transform =
        glm::rotate(glm::dmat4(1.0), glm::radians(1.0 * frame), glm::dvec3(0.0, 1.0, 0.0));
    return d;
}

// Frame after frame, each built with the previous one to reuse (reuse:1) or not: with the mesh
// dynamic the next frame shares its object-space BVH and rebuilds the top level; without, it
// rebuilds everything (the objects changed).
void BM_NextFrameAnimatedS2(benchmark::State& state) {
    const bool reuse = state.range(0) != 0;
    const illum::SceneDescription base = animatedS2(state.range(1) != 0);
    auto previous = std::make_unique<illum::Scene>(frameOf(base, 0));
    int frame = 1;
    for (auto _ : state) {
        auto next = std::make_unique<illum::Scene>(frameOf(base, frame++),
                                                   reuse ? previous.get() : nullptr);
        previous = std::move(next);  // the frame before is released, as a viewer does
        benchmark::DoNotOptimize(previous.get());
    }
}
BENCHMARK(BM_NextFrameAnimatedS2)
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({0, 1})
    ->ArgNames({"reuse", "dynamic"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// What the instances cost the render: one frame of the animated S2, two levels or one.
void BM_RenderAnimatedS2(benchmark::State& state) {
    const illum::Scene scene(frameOf(animatedS2(state.range(0) != 0), 10));
    illum::RenderOptions options;
    options.threads = 2;
    illum::Image image;
    for (auto _ : state) {
        illum::renderInto(scene, image, options);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}
BENCHMARK(BM_RenderAnimatedS2)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("dynamic")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Embree's build quality on S2's mesh alone (reported in bench/README.md): the
// commit of a scene of its 1,000,000 triangles at LOW, MEDIUM or HIGH, and the 1920×1080
// primary rays of S2's camera through the result (rtcIntersect16, one thread).
const std::vector<float>& s2Positions() {
    static const std::vector<float> positions = [] {
        const s2::Mesh m = s2::make();
        std::vector<float> p;
        p.reserve(3 * m.positions.size());
        for (const glm::dvec3& v : m.positions)
            for (int c = 0; c < 3; ++c) p.push_back(static_cast<float>(v[c]));
        return p;
    }();
    return positions;
}
const std::vector<std::uint32_t>& s2Indices() {
    static const std::vector<std::uint32_t> indices = s2::make().indices;
    return indices;
}

RTCScene buildS2Embree(RTCDevice device, RTCBuildQuality quality) {
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, quality);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(g, quality);  // as illum sets both (src/illum/scene/scene.cpp)
    const std::vector<float>& p = s2Positions();
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p.size() / 3));
    std::copy(p.begin(), p.end(), vertices);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, s2Indices().data(), 0,
                               3 * sizeof(std::uint32_t), s2Indices().size() / 3);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    return scene;
}

constexpr RTCBuildQuality kQualities[] = {RTC_BUILD_QUALITY_LOW, RTC_BUILD_QUALITY_MEDIUM,
                                          RTC_BUILD_QUALITY_HIGH};

void BM_EmbreeBuildS2(benchmark::State& state) {
    RTCDevice device = rtcNewDevice("verbose=0");
    s2Positions();  // generated once, outside the timing
    s2Indices();
    for (auto _ : state) rtcReleaseScene(buildS2Embree(device, kQualities[state.range(0)]));
    rtcReleaseDevice(device);
}
BENCHMARK(BM_EmbreeBuildS2)
    ->ArgName("quality")  // 0 LOW, 1 MEDIUM, 2 HIGH
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// S2's 1920×1080 primary rays through its mesh alone, as packets of 16 (4×4 pixels, the
// renderer's blocks), on `threads` threads (rows of packets shared out by TBB): Embree's own
// time for the rays of S2's frame, with no shading, the least any render of S2 through
// Embree can take.
void BM_EmbreeTraceS2(benchmark::State& state) {
    RTCDevice device = rtcNewDevice("verbose=0");
    RTCScene scene = buildS2Embree(device, kQualities[state.range(0)]);
    const auto threads = static_cast<int>(state.range(1));
    const double h = std::tan(23.141 * M_PI / 360.0), w = h * 1920.0 / 1080.0;
    // The packets of rows [by0, by1) of 4 pixels.
    const auto traceRows = [&](int by0, int by1) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[16];
        for (int& v : valid) v = -1;
        for (int by = 4 * by0; by < 4 * by1; by += 4) {
            for (int bx = 0; bx < 1920; bx += 4) {
                for (int l = 0; l < 16; ++l) {  // S2's camera: eye (0, 0, 20), looking down −z
                    packet.ray.org_x[l] = packet.ray.org_y[l] = 0.0f;
                    packet.ray.org_z[l] = 20.0f;
                    packet.ray.dir_x[l] =
                        static_cast<float>((2.0 * (bx + l % 4 + 0.5) / 1920.0 - 1.0) * w);
                    packet.ray.dir_y[l] =
                        static_cast<float>((1.0 - 2.0 * (by + l / 4 + 0.5) / 1080.0) * h);
                    packet.ray.dir_z[l] = -1.0f;
                    packet.ray.tnear[l] = 0.0f;
                    packet.ray.tfar[l] = INFINITY;
                    packet.ray.mask[l] = ~0u;
                    packet.ray.flags[l] = 0;
                    packet.ray.time[l] = 0.0f;
                    packet.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
                }
                rtcIntersect16(valid, scene, &context, &packet);
                benchmark::DoNotOptimize(packet.hit.geomID[0]);
            }
        }
    };
    tbb::task_arena arena(threads);
    for (auto _ : state) {
        if (threads == 1) {
            traceRows(0, 1080 / 4);
            continue;
        }
        arena.execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<int>(0, 1080 / 4, 2),
                [&](const tbb::blocked_range<int>& r) { traceRows(r.begin(), r.end()); });
        });
    }
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
}
BENCHMARK(BM_EmbreeTraceS2)
    ->ArgsProduct({{0, 1, 2}, {1}})
    ->Args({1, 2})
    ->ArgNames({"quality", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
