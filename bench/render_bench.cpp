// In-process render timings (Google Benchmark): scene S1 of BENCH.md, the lecture's sphere
// grid, at 1920×1080 with 1 and 4 samples per pixel, and the 8-bit/PNG stage alone.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "illum/io/image_io.h"
#include "illum/io/scene_yaml.h"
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

}  // namespace

BENCHMARK_MAIN();
