// Import costs: whole-file loads of the sample characters (with and without image decoding)
// and the helpers that run per primitive / per node. Skips when ../shared is absent.
#include "penumbra/assets/geometry.hpp"
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/log.hpp"

#include "testing/paths.hpp"

#include <benchmark/benchmark.h>

using namespace penumbra;
using namespace penumbra::assets;

namespace {

void load_file(benchmark::State& state, const char* rel, bool images) {
    if (!test::shared_available()) {
        state.SkipWithError("../shared/assets not found");
        return;
    }
    LoadOptions options;
    options.load_images = images;
    auto path = test::shared_gltf(rel);
    for (auto _ : state) {
        auto m = load_gltf(path, options);
        if (!m) state.SkipWithError(m.error().message.c_str());
        benchmark::DoNotOptimize(m);
    }
}

void BM_LoadCesiumMan(benchmark::State& s) {
    load_file(s, "CesiumMan/CesiumMan.glb", true);
}
void BM_LoadCesiumManNoImages(benchmark::State& s) {
    load_file(s, "CesiumMan/CesiumMan.glb", false);
}
void BM_LoadSuzanneNoImages(benchmark::State& s) {
    load_file(s, "Suzanne/Suzanne.gltf", false);
}
BENCHMARK(BM_LoadCesiumMan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadCesiumManNoImages)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadSuzanneNoImages)->Unit(benchmark::kMillisecond);

void BM_AreaWeightedNormalsSuzanne(benchmark::State& state) {
    LoadOptions options;
    options.load_images = false;
    auto m = load_gltf(test::shared_gltf("Suzanne/Suzanne.gltf"), options);
    if (!m) {
        state.SkipWithError("Suzanne not available");
        return;
    }
    const Primitive& p = m->meshes.at(0).primitives.at(0);
    for (auto _ : state)
        benchmark::DoNotOptimize(area_weighted_normals(p.positions, p.indices));
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(p.indices.size() / 3));
}
BENCHMARK(BM_AreaWeightedNormalsSuzanne)->Unit(benchmark::kMicrosecond);

void BM_WorldMatricesCesiumMan(benchmark::State& state) {
    LoadOptions options;
    options.load_images = false;
    auto m = load_gltf(test::shared_gltf("CesiumMan/CesiumMan.glb"), options);
    if (!m) {
        state.SkipWithError("CesiumMan not available");
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(world_matrices(*m));
}
BENCHMARK(BM_WorldMatricesCesiumMan)->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char** argv) {
    log::set_level(log::Level::Error);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
