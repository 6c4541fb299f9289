// SPDX-License-Identifier: Apache-2.0
// In-process render timings (Google Benchmark): scene S1 of bench/README.md, "Scenes", the
// lecture's sphere grid, at 1920×1080 with 1 and 4 samples per pixel, and the 8-bit/PNG stage
// alone; scene S2 (a 1,000,000-triangle mesh) loaded, built and rendered, from the files make_s2
// writes into $ILLUM_S2_DIR (bench/run-s2.sh sets it; the S2 benchmarks are skipped without it).

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "illum/io/obj_reader.h"
#include "illum/io/obj_scene.h"
#include "illum/io/scene_yaml.h"
#include "illum/output/image_io.h"
#include "illum/render/renderer.h"
#include "illum/scene/scene.h"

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

void BM_BuildS2(benchmark::State& state) {
    if (s2Dir().empty()) return state.SkipWithError("ILLUM_S2_DIR is not set");
    const illum::SceneDescription description = s2Description();
    double built = 0;
    for (auto _ : state) {
        const double before = residentMiB();
        illum::Scene scene(description);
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
BENCHMARK(BM_BuildS2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderS2(benchmark::State& state) {
    if (s2Dir().empty()) return state.SkipWithError("ILLUM_S2_DIR is not set");
    const illum::Scene scene(s2Description());
    illum::RenderOptions options;
    options.threads = static_cast<int>(state.range(0));
    illum::Image image;
    for (auto _ : state) {
        illum::renderInto(scene, image, options);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}
BENCHMARK(BM_RenderS2)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
