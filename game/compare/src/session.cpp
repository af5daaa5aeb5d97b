#include "session.hpp"

#include "penumbra/core/clock.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/scene/instantiate.hpp"
#include "penumbra/shadow/method.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

namespace penumbra::compare {

namespace fs = std::filesystem;

shadow::PcssOptions tuned_pcss() {
    shadow::PcssOptions o;
    // Chosen by `penumbra-compare --pcss-sweep` on fig13_cylinders and fig12_spheres_logo against
    // hh:1024 (README "PCSS tuning"); the pass's own defaults are the textbook ones.
    o.map_size = 1024;
    o.bias = 0.01f;
    o.search_scale = 0.5f;
    o.filter_scale = 0.75f;
    return o;
}

std::string layer_name(size_t layer, size_t layers) {
    return layer + 1 == layers ? std::string("mix") : fmt::format("light{}", layer);
}

Result<std::unique_ptr<Session>> Session::create(const SessionDesc& desc) {
    std::unique_ptr<Session> s(new Session());
    s->desc_ = desc;
    app::AppDesc ad;
    ad.retain_heap = true;
    ad.context.headless = true;
    ad.context.width = desc.width, ad.context.height = desc.height;
    auto app = app::App::create(ad);
    if (!app) return app.error();
    s->app_ = std::move(*app);
    auto& reg = s->app_->registry();
    auto scene = scene::load_scene_file(reg, desc.scene, desc.camera, desc.overrides);
    if (!scene) return scene.error();
    s->scene_ = std::move(*scene);
    render::RendererOptions ro;
    ro.width = desc.width, ro.height = desc.height;
    ro.shader_dirs = {fs::path(PENUMBRA_CONTENT_DIR) / "shaders"};
    if (const char* env = std::getenv("PENUMBRA_CONTENT_DIR"); env && *env)
        ro.shader_dirs = {fs::path(env) / "shaders"};
    ro.timing = gpu::TimingMode::Finish;
    ro.hot_reload = false;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return renderer.error();
    s->renderer_ = std::move(*renderer);
    s->frame_ = std::make_unique<pipeline::FramePipeline>(*s->renderer_);
    scene::update_world_transforms(reg);
    s->view_ = scene::scene_view(reg, s->scene_, desc.width, desc.height);
    s->frame_->li().mode = shadow::LiMode::Both;
    return s;
}

std::string Session::renderer_string() {
    return app_->context().renderer_string();
}

Result<Rendered> Session::render(const std::string& m, const MethodConfig& cfg) {
    auto method = shadow::parse_shadow_method(m);
    if (!method) return method.error();
    frame_->shadows().settings().wedges.corner_wedges = cfg.corner_wedges;
    // wedges:falloff turns falloff on [§4.2] (closer to the circular segment of a straight edge
    // than the linear s: tests/shadow/test_analytic.cpp, mean 0.025 instead of 0.037); every
    // other method renders with the linear s.
    frame_->li().falloff = false;
    // none still fills the LI layers (fully lit), so its images and errors mean something.
    if (auto s = frame_->set_method(*method, {.pcss = cfg.pcss, .lit_li = true}); !s)
        return s.error();
    auto& reg = app_->registry();
    auto frame = [&] { frame_->run(reg, app_->jobs(), view_); };
    Rendered r;
    r.method = m;
    if (cfg.frames <= 0) {
        frame();
        glFinish();
    } else {
        std::vector<double> ms;
        for (int f = 0; f <= cfg.frames; ++f) { // frame 0 is the warm-up
            glFinish();
            Stopwatch sw;
            frame();
            glFinish();
            if (f > 0) ms.push_back(sw.elapsed_ms());
        }
        // More frames so the timer ring (latency 3) hands back a completed one.
        for (int f = 0; f < 4; ++f)
            frame();
        for (const auto& p : renderer_->timer().latest())
            if (p.name.starts_with("li_") || p.name.starts_with("sv_") ||
                p.name.starts_with("hh_") || p.name.starts_with("pcss_"))
                r.shadow_ms += p.median_ms > 0 ? p.median_ms : p.ms;
        std::sort(ms.begin(), ms.end());
        r.frame_ms = ms[ms.size() / 2];
    }
    size_t n = renderer_->lights().size();
    for (size_t k = 0; k <= n; ++k) {
        auto li = renderer_->read_li(k == n ? render::kMixLayer : int(k));
        for (float& v : li)
            v /= 255.0f;
        r.li.push_back(std::move(li));
    }
    if (cfg.read_color) r.color = renderer_->read_color();
    auto depth = renderer_->read_depth();
    mask_.assign(depth.size(), 0);
    for (size_t i = 0; i < depth.size(); ++i)
        mask_[i] = depth[i] > 0.0f;
    return r;
}

} // namespace penumbra::compare
