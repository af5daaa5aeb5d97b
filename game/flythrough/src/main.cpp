// penumbra-flythrough: renders a scene headless (or in a window) for a number of fixed-step
// frames and writes what it drew. The --scene/--camera/--size/--frames/--dump-li interface is
// used by tools outside the project; keep it stable.
#include "options.hpp"
#include "scene_setup.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/app/app.hpp"
#include "penumbra/core/image.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/debug_view.hpp"
#include "penumbra/shadow/shadow_system.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

fs::path default_content_dir() {
    if (const char* env = std::getenv("PENUMBRA_CONTENT_DIR"); env && *env) return env;
    return PENUMBRA_CONTENT_DIR;
}

Status dump_li(const fs::path& dir, render::Renderer& r, size_t lights) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error::make(Errc::IoError, "{}: cannot create ({})", dir.string(), ec.message());
    int w = r.width(), h = r.height();
    auto depth = r.read_depth();
    Image8 mask(w, h, 1);
    for (size_t i = 0; i < depth.size(); ++i)
        mask.pixels[i] = depth[i] > 0.0f ? 255 : 0;
    auto to16 = [&](const std::vector<float>& li) {
        Image16 img(w, h, 1);
        for (size_t i = 0; i < li.size(); ++i)
            img.pixels[i] = mask.pixels[i] ? uint16_t(std::lround(li[i] / 255.0f * 65535.0f)) : 0;
        return img;
    };
    for (size_t k = 0; k < lights; ++k)
        if (auto s = write_png16(dir / fmt::format("light{}.png", k), to16(r.read_li(int(k)))); !s)
            return s;
    if (auto s = write_png16(dir / "mix.png", to16(r.read_li(render::kMixLayer))); !s) return s;
    return write_png(dir / "mask.png", mask);
}

int run(const flythrough::Options& opt) {
    app::AppDesc desc;
    desc.context.headless = !opt.window;
    desc.context.width = opt.width;
    desc.context.height = opt.height;
    desc.context.title = "Penumbra flythrough";
    desc.context.vsync = false;
    desc.fixed_dt = opt.dt;
    desc.fixed_frame_time = true;
    auto app = app::App::create(desc);
    if (!app) {
        std::fprintf(stderr, "penumbra-flythrough: %s\n", app.error().message.c_str());
        return 2;
    }
    auto& reg = (*app)->registry();
    auto scene =
        flythrough::load_scene(reg, opt.scene, opt.camera, {opt.light_count, opt.light_radius});
    if (!scene) {
        std::fprintf(stderr, "penumbra-flythrough: %s\n", scene.error().message.c_str());
        return 1;
    }
    // Animation at the fixed step; skinning once per rendered frame, after the transforms.
    animation::add_default_animators(reg);
    animation::SkinningSystem skinning;
    if (auto s = (*app)->fixed_schedule().add_system(
            {"animate",
             "animate",
             {},
             {},
             [](ecs::Registry& r, double dt) { animation::animate(r, float(dt)); }});
        !s) {
        std::fprintf(stderr, "penumbra-flythrough: %s\n", s.error().message.c_str());
        return 1;
    }
    render::RendererOptions ro;
    ro.width = opt.width;
    ro.height = opt.height;
    ro.shader_dirs = {opt.content_dir / "shaders"};
    ro.timing = opt.profile_finish ? gpu::TimingMode::Finish : gpu::TimingMode::TimerQuery;
    ro.hot_reload = opt.window;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) {
        std::fprintf(stderr, "penumbra-flythrough: %s\n", renderer.error().message.c_str());
        return 1;
    }
    shadow::ShadowSystem shadows;
    shadows.settings().falloff = opt.falloff;
    shadows.settings().li_mode =
        opt.li_mode == "mix" ? shadow::LiMode::Mix : shadow::LiMode::PerLight;
    if (!opt.dump_li.empty()) shadows.settings().li_mode = shadow::LiMode::Both;
    shadow::WedgeLiPass wedge_pass(shadows);
    shadow::VolumeLiPass volume_pass(shadows);
    shadow::ShadowDebugView debug_view(shadows);
    bool shadowed = opt.method != "none";
    if (opt.method == "wedges") (*renderer)->set_visibility_pass(&wedge_pass);
    if (opt.method == "hard") {
        shadows.settings().build_wedges = false;
        shadows.settings().build_volumes = true;
        (*renderer)->set_visibility_pass(&volume_pass);
    }
    if (opt.debug_wedges) (*renderer)->add_overlay(&debug_view);
    if (opt.debug_li) (*renderer)->set_debug_view(render::DebugView::LiBuffer);

    // Per-frame figures of the measured frames, summarised (medians) at the end.
    std::map<std::string, std::vector<double>> samples;
    auto median = [](std::vector<double> v) {
        if (v.empty()) return 0.0;
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    int total = opt.warmup + opt.frames;
    for (int f = 0; f < total; ++f) {
        bool alive = (*app)->frame([&](const app::FrameInfo&) {
            scene::update_world_transforms(reg);
            skinning.update(reg, (*app)->jobs());
            auto size = (*app)->context().framebuffer_size();
            int w = opt.window ? size.x : opt.width, h = opt.window ? size.y : opt.height;
            auto view = flythrough::scene_camera(reg, *scene, w, h);
            float near_radius =
                view.znear * std::sqrt(1.0f + std::pow(std::tan(view.yfov * 0.5f), 2.0f) *
                                                  (1.0f + float(w * w) / float(h * h)));
            if (shadowed) shadows.update(reg, (*app)->jobs(), view.position, near_radius);
            (*renderer)->render(reg, view);
            if (opt.window) (*renderer)->present(size.x, size.y);
            if (f < opt.warmup) return;
            const auto& t = shadows.timings();
            samples["cpu.skinning_ms"].push_back(skinning.stats().ms);
            samples["cpu.silhouettes_ms"].push_back(t.silhouette_ms);
            samples["cpu.wedges_ms"].push_back(t.wedge_ms);
            samples["cpu.shadow_wall_ms"].push_back(t.wall_ms);
            samples["cpu.upload_ms"].push_back((*renderer)->stats().upload_ms +
                                               wedge_pass.upload_ms());
            samples["count.silhouette_edges"].push_back(t.silhouette_edges);
            samples["count.wedges"].push_back(t.wedges);
            samples["count.triangles"].push_back(double((*renderer)->stats().triangles));
            for (const auto& p : (*renderer)->timer().latest())
                samples["gpu." + p.name + "_ms (" + p.source + ")"].push_back(p.ms);
        });
        if (!alive) break;
    }
    glFinish();
    if (!opt.quiet) {
        std::printf("%s, %dx%d, method %s, %d frames, renderer: %s\n", opt.scene.string().c_str(),
                    opt.width, opt.height, opt.method.c_str(), opt.frames,
                    (*app)->context().renderer_string().c_str());
        for (const auto& [name, v] : samples)
            std::printf("  %-40s median %10.3f\n", name.c_str(), median(v));
    }
    if (!opt.dump_li.empty()) {
        size_t lights = (*renderer)->lights().size();
        if (auto s = dump_li(opt.dump_li, **renderer, lights); !s) {
            std::fprintf(stderr, "penumbra-flythrough: %s\n", s.error().message.c_str());
            return 1;
        }
        log::info("flythrough", "wrote LI of {} light(s) to {}", lights, opt.dump_li.string());
    }
    if (!opt.screenshot.empty()) {
        if (auto s = write_png(opt.screenshot, (*renderer)->read_color()); !s) {
            std::fprintf(stderr, "penumbra-flythrough: %s\n", s.error().message.c_str());
            return 1;
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    flythrough::Options opt;
    opt.content_dir = default_content_dir();
    CLI::App cli{"penumbra-flythrough: render a scene headless (or in a window) and measure it"};
    cli.add_option("--scene", opt.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
    cli.add_option("--camera", opt.camera, "camera node name; framed from bounds when absent")
        ->capture_default_str();
    cli.add_option(
           "--size",
           [&](const std::vector<std::string>& v) {
               opt.width = std::stoi(v.at(0));
               opt.height = std::stoi(v.at(1));
               return opt.width > 0 && opt.height > 0;
           },
           "image width and height in pixels")
        ->expected(2)
        ->type_name("W H");
    cli.add_option("--frames", opt.frames, "frames to render (fixed simulation step each)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cli.add_option("--warmup", opt.warmup, "frames rendered before the measured ones")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--dt", opt.dt, "simulation step per frame, seconds")->capture_default_str();
    cli.add_option("--method", opt.method,
                   "shadow method: wedges (penumbra wedges) | hard (stencil shadow volumes from "
                   "each light's centre) | none")
        ->check(CLI::IsMember({"wedges", "hard", "none"}))
        ->capture_default_str();
    cli.add_option("--li-mode", opt.li_mode, "mix (255/n single buffer) | per-light")
        ->check(CLI::IsMember({"mix", "per-light"}))
        ->capture_default_str();
    cli.add_option("--lights", opt.light_count, "use N lights (adds default lights if needed)")
        ->check(CLI::Range(1, 8));
    cli.add_option("--radius", opt.light_radius, "override every light's sphere radius")
        ->check(CLI::NonNegativeNumber);
    cli.add_option("--dump-li", opt.dump_li,
                   "after the last frame write light<k>.png, mix.png (16-bit, 65535 = lit) and "
                   "mask.png into DIR");
    cli.add_option("--screenshot", opt.screenshot, "write the last frame as PNG");
    cli.add_option("--content", opt.content_dir, "content directory (shaders/)");
    cli.add_flag("--window", opt.window, "open a window instead of rendering headless");
    cli.add_flag("--falloff", opt.falloff, "use s' = 3s^2 - 2s^3");
    cli.add_flag("--quiet", opt.quiet, "log warnings and errors only");
    cli.add_flag("--verbose", opt.verbose, "log debug messages too");
    cli.add_flag("--debug-wedges", opt.debug_wedges, "draw wedge hulls and silhouette edges");
    cli.add_flag("--debug-li", opt.debug_li, "show the LI buffer instead of the shaded image");
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e);
    }
    if (opt.quiet) log::set_level(log::Level::Warn);
    if (opt.verbose) log::set_level(log::Level::Debug);
    return run(opt);
}
