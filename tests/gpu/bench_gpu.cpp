// GPU-layer costs on the current machine (llvmpipe here): the shader preprocessor, a program
// build, and PassTimer overhead in both modes. Quote the renderer string with any figure.
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/debug.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/pass_timer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/platform/context.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace {
namespace fs = std::filesystem;
using namespace penumbra;

platform::Context* context() {
    static std::unique_ptr<platform::Context> ctx = [] {
        platform::ContextDesc d;
        d.debug = false;
        auto c = platform::Context::create(d);
        return c ? std::move(*c) : nullptr;
    }();
    return ctx.get();
}

fs::path shader_dir() {
    static fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / "penumbra_bench_gpu";
        fs::create_directories(d);
        std::string lib = "#pragma once\n";
        for (int i = 0; i < 200; ++i)
            lib += "float f" + std::to_string(i) + "(float x) { return x * " + std::to_string(i) +
                   ".0; }\n";
        (void)file::write_text(d / "lib.glsl", lib);
        (void)file::write_text(d / "a.frag", "#version 450 core\n#include \"lib.glsl\"\n"
                                             "out vec4 o;\nvoid main() { o = vec4(f3(1.0)); }\n");
        (void)file::write_text(d / "a.vert", "#version 450 core\nvoid main() { gl_Position = "
                                             "vec4(0); }\n");
        return d;
    }();
    return dir;
}

void BM_Preprocess(benchmark::State& state) {
    const fs::path dir = shader_dir();
    for (auto _ : state) {
        auto src = gpu::preprocess_shader(dir / "a.frag", {});
        benchmark::DoNotOptimize(src);
    }
}
BENCHMARK(BM_Preprocess);

void BM_ProgramBuild(benchmark::State& state) {
    if (!context()) {
        state.SkipWithError("no headless GL context");
        return;
    }
    const fs::path dir = shader_dir();
    gpu::ShaderLibrary lib({dir}, gpu::ShaderLibraryOptions{.hot_reload = false});
    auto h = lib.load("a", {"a.vert", "a.frag"});
    if (!h) {
        state.SkipWithError(h.error().message.c_str());
        return;
    }
    for (auto _ : state)
        benchmark::DoNotOptimize(lib.reload_all());
    state.SetLabel(context()->renderer_string());
}
BENCHMARK(BM_ProgramBuild)->Unit(benchmark::kMillisecond);

void BM_PassTimer(benchmark::State& state) {
    if (!context()) {
        state.SkipWithError("no headless GL context");
        return;
    }
    const auto mode = state.range(0) ? gpu::TimingMode::Finish : gpu::TimingMode::TimerQuery;
    gpu::Texture t = gpu::Texture::create_2d(GL_RGBA8, 64, 64);
    gpu::Framebuffer fb = gpu::Framebuffer::create();
    fb.attach_color(0, t);
    gpu::PassTimer timer(mode);
    for (auto _ : state) {
        for (int p = 0; p < 4; ++p) {
            timer.begin("pass");
            fb.clear_color(0, glm::vec4(float(p)));
            timer.end();
        }
        timer.end_frame();
    }
    state.SetLabel(std::string(gpu::timing_source(mode)) + ", 4 passes/frame, " +
                   context()->renderer_string());
}
BENCHMARK(BM_PassTimer)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char** argv) {
    penumbra::log::set_level(penumbra::log::Level::Warn); // reloads log at Info
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
