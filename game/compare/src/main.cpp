// penumbra-compare: renders one scene and camera with every shadow method at one resolution and
// measures each against the Heckbert/Herf reference: per light and for the 255/n mix, the LI
// images, |method − reference| heat maps, a table (JSON + Markdown) of the image_metrics.hpp
// statistics, and each method's frame and shadow-pass time, all in the same run.
#include "scene_setup.hpp"

#include "penumbra/app/app.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/image.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/hh_pass.hpp"
#include "penumbra/shadow/image_metrics.hpp"
#include "penumbra/shadow/pcss_pass.hpp"
#include "penumbra/shadow/shadow_system.hpp"
#include "penumbra/shadow/volume_pass.hpp"
#include "penumbra/shadow/wedge_pass.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

struct Options {
    fs::path scene, out = "compare-out";
    std::string camera = "main";
    int width = 512, height = 512;
    int reference_samples = 1024;
    std::vector<std::string> methods{"wedges", "hard", "hh:16", "hh:64", "pcss"};
    int frames = 3; // timed frames per method (after one warm-up)
};

struct Result_ {
    std::string method;
    std::vector<std::vector<float>> li; // per layer in [0,1]: lights..., mix last
    double frame_ms = 0.0, shadow_ms = 0.0;
};

// A heat map of |error|: black 0, through red, to yellow-white at `full` and above.
Image8 heat(const std::vector<float>& err, const std::vector<uint8_t>& mask, int w, int h,
            float full) {
    Image8 img(w, h, 3);
    for (size_t i = 0; i < err.size(); ++i) {
        float t = std::clamp(err[i] / full, 0.0f, 1.0f);
        uint8_t* p = &img.pixels[i * 3];
        if (!mask[i]) {
            p[0] = p[1] = p[2] = 40;
            continue;
        }
        p[0] = uint8_t(255 * std::min(1.0f, 3 * t));
        p[1] = uint8_t(255 * std::clamp(3 * t - 1, 0.0f, 1.0f));
        p[2] = uint8_t(255 * std::clamp(3 * t - 2, 0.0f, 1.0f));
    }
    return img;
}

Image16 to16(const std::vector<float>& v, const std::vector<uint8_t>& mask, int w, int h) {
    Image16 img(w, h, 1);
    for (size_t i = 0; i < v.size(); ++i)
        img.pixels[i] = mask[i] ? uint16_t(std::lround(std::clamp(v[i], 0.0f, 1.0f) * 65535)) : 0;
    return img;
}

nlohmann::json stats_json(const shadow::ErrorStats& s) {
    return {{"pixels", s.pixels},
            {"mae", s.mae},
            {"p95", s.p95},
            {"max", s.max},
            {"over_1_255", s.over_1_255},
            {"over_5pct", s.over_5pct}};
}

int run(const Options& opt) {
    app::AppDesc desc;
    desc.context.headless = true;
    desc.context.width = opt.width, desc.context.height = opt.height;
    auto app = app::App::create(desc);
    if (!app) return std::fprintf(stderr, "penumbra-compare: %s\n", app.error().message.c_str()), 2;
    auto& reg = (*app)->registry();
    auto scene = compare::load_scene(reg, opt.scene, opt.camera, {});
    if (!scene)
        return std::fprintf(stderr, "penumbra-compare: %s\n", scene.error().message.c_str()), 1;
    render::RendererOptions ro;
    ro.width = opt.width, ro.height = opt.height;
    ro.shader_dirs = {fs::path(PENUMBRA_CONTENT_DIR) / "shaders"};
    if (const char* env = std::getenv("PENUMBRA_CONTENT_DIR"); env && *env)
        ro.shader_dirs = {fs::path(env) / "shaders"};
    ro.timing = gpu::TimingMode::Finish;
    ro.hot_reload = false;
    auto renderer = render::Renderer::create(ro);
    if (!renderer)
        return std::fprintf(stderr, "penumbra-compare: %s\n", renderer.error().message.c_str()), 1;
    scene::update_world_transforms(reg);
    auto view = compare::scene_camera(reg, *scene, opt.width, opt.height);
    float near_radius = view.znear * 2.0f;
    shadow::ShadowSystem shadows;
    shadows.settings().li_mode = shadow::LiMode::Both;

    auto render_method = [&](const std::string& m) -> std::optional<Result_> {
        std::unique_ptr<render::VisibilityPass> pass;
        bool uses_system = false;
        auto& st = shadows.settings();
        if (m == "wedges") {
            st.build_wedges = true, st.build_volumes = false, uses_system = true;
            pass = std::make_unique<shadow::WedgeLiPass>(shadows);
        } else if (m == "hard") {
            st.build_wedges = false, st.build_volumes = true, uses_system = true;
            pass = std::make_unique<shadow::VolumeLiPass>(shadows);
        } else if (m.starts_with("hh:")) {
            pass = std::make_unique<shadow::HeckbertHerfPass>(
                shadow::HhOptions{.samples = uint32_t(std::stoi(m.substr(3)))});
        } else if (m == "pcss") {
            pass = std::make_unique<shadow::PcssLiPass>();
        } else {
            std::fprintf(stderr, "penumbra-compare: unknown method '%s'\n", m.c_str());
            return std::nullopt;
        }
        (*renderer)->set_visibility_pass(pass.get());
        std::vector<double> frame, shadow_ms;
        bool reference = m == fmt::format("hh:{}", opt.reference_samples);
        int frames = reference ? 1 : opt.frames;
        for (int f = 0; f < frames + (reference ? 0 : 1); ++f) {
            glFinish();
            Stopwatch sw;
            if (uses_system) shadows.update(reg, (*app)->jobs(), view.position, near_radius);
            (*renderer)->render(reg, view);
            glFinish();
            double ms = sw.elapsed_ms();
            if (!reference && f == 0) continue; // warm-up
            frame.push_back(ms);
        }
        // Several frames more so the timer ring (latency 3) hands back a completed frame.
        for (int f = 0; f < 4 && !reference; ++f) {
            if (uses_system) shadows.update(reg, (*app)->jobs(), view.position, near_radius);
            (*renderer)->render(reg, view);
        }
        double pass_ms = 0.0;
        for (const auto& p : (*renderer)->timer().latest())
            if (p.name.starts_with("li_") || p.name.starts_with("sv_") ||
                p.name.starts_with("hh_") || p.name.starts_with("pcss_"))
                pass_ms += p.median_ms > 0 ? p.median_ms : p.ms;
        if (reference) pass_ms = frame.empty() ? 0.0 : frame[0];
        std::sort(frame.begin(), frame.end());
        Result_ r;
        r.method = m;
        r.frame_ms = frame.empty() ? 0.0 : frame[frame.size() / 2];
        r.shadow_ms = pass_ms;
        size_t n = (*renderer)->lights().size();
        for (size_t k = 0; k < n; ++k) {
            auto li = (*renderer)->read_li(int(k));
            for (float& v : li)
                v /= 255.0f;
            r.li.push_back(std::move(li));
        }
        auto mix = (*renderer)->read_li(render::kMixLayer);
        for (float& v : mix)
            v /= 255.0f;
        r.li.push_back(std::move(mix));
        (*renderer)->set_visibility_pass(nullptr);
        return r;
    };

    std::error_code ec;
    fs::create_directories(opt.out, ec);
    if (ec)
        return std::fprintf(stderr, "penumbra-compare: %s: %s\n", opt.out.string().c_str(),
                            ec.message().c_str()),
               1;
    auto ref = render_method(fmt::format("hh:{}", opt.reference_samples));
    if (!ref) return 1;
    auto depth = (*renderer)->read_depth();
    std::vector<uint8_t> mask(depth.size());
    for (size_t i = 0; i < depth.size(); ++i)
        mask[i] = depth[i] > 0.0f;
    size_t layers = ref->li.size();
    auto layer_name = [&](size_t l) {
        return l + 1 == layers ? std::string("mix") : fmt::format("light{}", l);
    };
    for (size_t l = 0; l < layers; ++l)
        (void)write_png16(opt.out / fmt::format("reference_{}.png", layer_name(l)),
                          to16(ref->li[l], mask, opt.width, opt.height));

    nlohmann::json table;
    table["scene"] = opt.scene.string();
    table["camera"] = opt.camera;
    table["size"] = {opt.width, opt.height};
    table["reference"] = fmt::format("hh:{}", opt.reference_samples);
    table["reference_ms"] = ref->frame_ms;
    table["renderer"] = (*app)->context().renderer_string();
    std::string md =
        fmt::format("# {} — {}×{}, reference hh:{} ({:.0f} ms), {}\n\n",
                    opt.scene.filename().string(), opt.width, opt.height, opt.reference_samples,
                    ref->frame_ms, (*app)->context().renderer_string());
    md += "| method | layer | penumbra MAE | p95 | max | >1/255 | >5% | receivers MAE | p95 | max "
          "| >1/255 | >5% | frame ms | shadow ms |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& m : opt.methods) {
        auto r = render_method(m);
        if (!r) return 1;
        std::string safe = m;
        std::replace(safe.begin(), safe.end(), ':', '_');
        for (size_t l = 0; l < layers && l < r->li.size(); ++l) {
            auto e = shadow::compare_images(r->li[l], ref->li[l], mask);
            auto d = shadow::abs_difference(r->li[l], ref->li[l], mask);
            (void)write_png16(opt.out / fmt::format("{}_{}.png", safe, layer_name(l)),
                              to16(r->li[l], mask, opt.width, opt.height));
            (void)write_png(opt.out / fmt::format("{}_{}_diff.png", safe, layer_name(l)),
                            heat(d, mask, opt.width, opt.height, 0.1f));
            table["methods"][m][layer_name(l)] = {{"penumbra", stats_json(e.penumbra)},
                                                  {"receivers", stats_json(e.receivers)}};
            md += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.3f} | {:.1f}% | {:.1f}% | {:.4f} | "
                              "{:.4f} | {:.3f} | {:.1f}% | {:.1f}% | {:.1f} | {:.1f} |\n",
                              m, layer_name(l), e.penumbra.mae, e.penumbra.p95, e.penumbra.max,
                              100 * e.penumbra.over_1_255, 100 * e.penumbra.over_5pct,
                              e.receivers.mae, e.receivers.p95, e.receivers.max,
                              100 * e.receivers.over_1_255, 100 * e.receivers.over_5pct,
                              r->frame_ms, r->shadow_ms);
        }
        table["methods"][m]["frame_ms"] = r->frame_ms;
        table["methods"][m]["shadow_ms"] = r->shadow_ms;
    }
    std::ofstream(opt.out / "table.json") << table.dump(2) << "\n";
    std::ofstream(opt.out / "table.md") << md;
    std::fputs(md.c_str(), stdout);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App cli{"penumbra-compare: every shadow method against the Heckbert/Herf reference"};
    cli.add_option("--scene", opt.scene, "glTF 2.0 scene")->required();
    cli.add_option("--camera", opt.camera, "camera node name (framed from bounds when absent)");
    cli.add_option(
           "--size",
           [&](const std::vector<std::string>& v) {
               opt.width = std::stoi(v.at(0)), opt.height = std::stoi(v.at(1));
               return opt.width > 0 && opt.height > 0;
           },
           "width height")
        ->expected(2);
    cli.add_option("--reference-samples", opt.reference_samples,
                   "Heckbert/Herf reference samples per light")
        ->check(CLI::Range(1, 4096));
    cli.add_option("--methods", opt.methods, "methods to compare (wedges hard hh:N pcss)");
    cli.add_option("--frames", opt.frames, "timed frames per method")->check(CLI::Range(1, 1000));
    cli.add_option("--out", opt.out, "output directory");
    CLI11_PARSE(cli, argc, argv);
    try {
        return run(opt);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "penumbra-compare: %s\n", e.what());
        return 1;
    }
}
