// The wedge LI pass on llvmpipe (or whatever GL the headless context gets), with its switches:
// hull cutting at the receivers (WedgeOptions::clip_hulls) on and off, on the hand-built render
// fixture and on the generated default scene (skinned humanoid, 2 lights). Counters: the LI
// pass and the whole frame in ms (glFinish-bracketed), wedges and hull triangles per frame.
// Compare the variants as ratios within one run; PENUMBRA_SHADER_DIR points the renderer at a
// copy of content/shaders for experiments.
#include "../render/scene_fixture.hpp"
#include "gpu/gl_fixture.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "testing/paths.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

using namespace penumbra;

namespace {

std::shared_ptr<assets::Model> scene_model(int which) {
    if (which == 0) return test::make_test_scene({0.3f, 2, true});
    const std::filesystem::path file =
        std::filesystem::path(PENUMBRA_GENERATED_CONTENT) / "default.gltf";
    auto m = assets::load_gltf(file);
    if (!m) return nullptr;
    return std::make_shared<assets::Model>(std::move(*m));
}

void BM_WedgeLiPass(benchmark::State& state) {
    if (!test::gl_context()) {
        state.SkipWithError("no headless GL context");
        return;
    }
    auto model = scene_model(int(state.range(0)));
    if (!model) {
        state.SkipWithError("generated content missing (build penumbra_content)");
        return;
    }
    ecs::Registry reg;
    scene::instantiate(reg, model);
    const int size = 512;
    render::RendererOptions o;
    o.width = o.height = size;
    o.shader_dirs = {test::content_dir() / "shaders"};
    // Shader experiments without touching the tree: PENUMBRA_SHADER_DIR=/copy/of/shaders.
    if (const char* dir = std::getenv("PENUMBRA_SHADER_DIR"); dir && *dir) o.shader_dirs = {dir};
    o.hot_reload = false;
    o.timing = gpu::TimingMode::Finish;
    auto r = render::Renderer::create(o);
    if (!r) {
        state.SkipWithError(r.error().message.c_str());
        return;
    }
    pipeline::FramePipeline frame(**r);
    frame.li().mode = shadow::LiMode::PerLight;
    frame.shadows().settings().wedges.clip_hulls = state.range(1) != 0;
    if (auto m = frame.set_method({.kind = shadow::MethodKind::Wedges}); !m) {
        state.SkipWithError(m.error().message.c_str());
        return;
    }
    const shadow::ShadowSystem& shadows = frame.shadows();
    auto cam = scene::find_camera(reg, "main");
    scene::CameraView view =
        cam ? scene::make_view(reg.get<scene::WorldTransform>(*cam).value,
                               {reg.get<scene::CameraComponent>(*cam).camera.yfov, 0.1f}, size,
                               size)
            : scene::look_at({0, 3, 6}, {0, 0, 0}, {0.8f, 0.1f}, size, size);
    scene::update_world_transforms(reg);
    JobSystem jobs(0);
    double li_ms = 0.0, frame_ms = 0.0;
    int frames = 0;
    for (auto _ : state) {
        Stopwatch sw;
        frame.run(reg, jobs, view);
        glFinish();
        frame_ms += sw.elapsed_ms();
        for (const auto& p : (*r)->timer().latest())
            if (p.name.rfind("li_", 0) == 0) li_ms += p.ms;
        ++frames;
    }
    state.counters["li_ms"] = li_ms / frames;
    state.counters["frame_ms"] = frame_ms / frames;
    state.counters["wedges"] = double(shadows.timings().wedges);
    state.counters["hull_vertices"] = double(shadows.frame().vertices.size());
    state.SetLabel(std::string(state.range(0) ? "default.gltf" : "fixture") +
                   (state.range(1) ? ", hulls cut at the receivers" : ", infinite hulls"));
}

BENCHMARK(BM_WedgeLiPass)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"scene", "clip"})
    ->Iterations(6)
    ->Repetitions(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
