// penumbra-soak: the long-run check. Renders an animated multi-light scene headless for
// N fixed-step frames with wedge shadows, reloads every shader every K frames (the hot-reload
// path, compiled from the files each time), and watches what a player leaving the game running
// would suffer from: resident memory growth, GL errors, frame times that creep up. Prints a
// summary (Markdown) and exits non-zero when a check fails:
//   - RSS at the end more than max(8 MiB, 10 %) above RSS after the warm-up blocks,
//   - any GL error reported through KHR_debug,
//   - the last block's median frame time more than 1.5x the first measured block's.
#include "scene_setup.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/app/app.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/debug.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <unistd.h>
#include <vector>

using namespace penumbra;

namespace {

// Resident set size from /proc/self/statm (pages), in MiB.
double rss_mib() {
    std::ifstream f("/proc/self/statm");
    size_t pages = 0, resident = 0;
    if (!(f >> pages >> resident)) return 0.0;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    std::filesystem::path scene_file = PENUMBRA_GENERATED_CONTENT_DIR "/default.gltf";
    std::filesystem::path content = PENUMBRA_CONTENT_DIR;
    int frames = 20000, reload_every = 500, block = 1000, size = 128, lights = 3;
    bool time_check = true;
    CLI::App cli{"penumbra-soak: a long headless run with shader reloads; checks memory, GL "
                 "errors and frame-time growth"};
    cli.add_option("--scene", scene_file, "animated glTF scene")->capture_default_str();
    cli.add_option("--frames", frames, "frames to render")->check(CLI::PositiveNumber);
    cli.add_option("--reload-every", reload_every, "reload every shader every K frames (0: never)")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--block", block, "frames per reported block")->check(CLI::PositiveNumber);
    cli.add_option("--size", size, "square image size")->check(CLI::Range(16, 4096));
    cli.add_option("--lights", lights, "lights (defaults are added)")->check(CLI::Range(1, 8));
    cli.add_option("--content", content, "content directory (shaders/)");
    cli.add_flag("!--no-time-check", time_check,
                 "report frame-time growth without failing on it (short runs on busy machines)");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e);
    }
    log::set_level(log::Level::Warn);
    block = std::min(block, frames);

    app::AppDesc desc;
    desc.context.headless = true;
    desc.context.width = desc.context.height = size;
    desc.fixed_dt = 1.0 / 60.0;
    desc.fixed_frame_time = true;
    desc.retain_heap = true;
    auto app = app::App::create(desc);
    if (!app) {
        std::fprintf(stderr, "penumbra-soak: %s\n", app.error().message.c_str());
        return 2;
    }
    auto& reg = (*app)->registry();
    auto scene = flythrough::load_scene(reg, scene_file, "main", {lights, std::nullopt});
    if (!scene) {
        std::fprintf(stderr, "penumbra-soak: %s\n", scene.error().message.c_str());
        return 1;
    }
    animation::add_default_animators(reg);
    render::RendererOptions ro;
    ro.width = ro.height = size;
    ro.shader_dirs = {content / "shaders"};
    ro.hot_reload = false; // reloads are forced below, every K frames
    auto renderer = render::Renderer::create(ro);
    if (!renderer) {
        std::fprintf(stderr, "penumbra-soak: %s\n", renderer.error().message.c_str());
        return 1;
    }
    pipeline::FramePipeline pipe(**renderer);
    pipe.li().mode = shadow::LiMode::PerLight;
    if (auto s = pipe.set_method({.kind = shadow::MethodKind::Wedges}); !s) {
        std::fprintf(stderr, "penumbra-soak: %s\n", s.error().message.c_str());
        return 1;
    }

    const uint64_t gl_errors_before = gpu::debug_error_count();
    std::vector<double> block_ms, block_medians, block_rss;
    int reloads = 0;
    const double rss_start = rss_mib();
    for (int f = 0; f < frames; ++f) {
        Stopwatch sw;
        bool alive = (*app)->frame([&](const app::FrameInfo& info) {
            animation::animate(reg, float(info.frame_dt > 0.0 ? info.frame_dt : 1.0 / 60.0));
            pipe.run(reg, (*app)->jobs(),
                     [&] { return flythrough::scene_camera(reg, *scene, size, size); });
        });
        glFinish();
        if (!alive) break;
        block_ms.push_back(sw.elapsed_ms());
        if (reload_every > 0 && (f + 1) % reload_every == 0) {
            (*renderer)->shaders().reload_all();
            ++reloads;
        }
        if (int(block_ms.size()) == block) {
            block_medians.push_back(median(block_ms));
            block_rss.push_back(rss_mib());
            block_ms.clear();
            std::printf("frames %6d: median %.2f ms, RSS %.1f MiB\n", f + 1, block_medians.back(),
                        block_rss.back());
            std::fflush(stdout);
        }
    }
    const uint64_t gl_errors = gpu::debug_error_count() - gl_errors_before;
    if (block_medians.empty()) {
        std::fprintf(stderr, "penumbra-soak: no complete block\n");
        return 1;
    }
    // Memory and time are judged from the second block on (the first holds the warm-up: JIT
    // compiles, first allocations of every buffer).
    const size_t ref = block_medians.size() > 1 ? 1 : 0;
    const double rss_ref = block_rss[ref], rss_end = block_rss.back();
    const double growth_allowed = std::max(8.0, 0.10 * rss_ref);
    const bool rss_ok = rss_end - rss_ref <= growth_allowed;
    const bool time_ok = !time_check || block_medians.back() <= 1.5 * block_medians[ref];
    const bool gl_ok = gl_errors == 0;
    std::printf("\n| check | value | verdict |\n|---|---|---|\n");
    const uint64_t reload_failures = (*renderer)->shaders().reload_failures();
    std::printf("| frames | %d at %dx%d, %d lights, %d reloads of every shader (%llu failed) | |\n",
                frames, size, size, lights, reloads,
                static_cast<unsigned long long>(reload_failures));
    std::printf("| RSS MiB: start / after warm-up / end | %.1f / %.1f / %.1f | %s |\n", rss_start,
                rss_ref, rss_end, rss_ok ? "flat" : "GROWS");
    std::printf("| median frame ms: first block / last block | %.2f / %.2f | %s |\n",
                block_medians[ref], block_medians.back(), time_ok ? "no growth" : "GROWS");
    std::printf("| GL errors | %llu | %s |\n", static_cast<unsigned long long>(gl_errors),
                gl_ok ? "none" : "ERRORS");
    return rss_ok && time_ok && gl_ok ? 0 : 1;
}
