#include "session.hpp"

#include "progress.hpp"
#include "scene_setup.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace penumbra::flythrough {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};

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

void append_bytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(ctx);
    auto* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

} // namespace

void request_stop() {
    g_stop = true;
}

std::vector<uint8_t> encode_thumbnail(const Image8& rgba, int width, int& out_w, int& out_h) {
    std::vector<uint8_t> png;
    if (rgba.empty() || rgba.channels != 4) return png;
    int f = std::max(1, (rgba.width + width - 1) / std::max(1, width)); // integer box factor
    out_w = rgba.width / f;
    out_h = rgba.height / f;
    Image8 small(out_w, out_h, 4);
    for (int y = 0; y < out_h; ++y)
        for (int x = 0; x < out_w; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int dy = 0; dy < f; ++dy)
                    for (int dx = 0; dx < f; ++dx)
                        sum += rgba.at(x * f + dx, y * f + dy, c);
                small.at(x, y, c) = uint8_t(sum / (f * f));
            }
    stbi_write_png_to_func(append_bytes, &png, out_w, out_h, 4, small.pixels.data(), out_w * 4);
    return png;
}

Result<std::unique_ptr<Session>> Session::create(const SessionOptions& options) {
    std::unique_ptr<Session> s(new Session());
    s->options_ = options;
    app::AppDesc desc;
    desc.context.headless = !options.window;
    desc.context.width = options.width;
    desc.context.height = options.height;
    desc.context.title = "Penumbra flythrough";
    desc.context.vsync = false;
    desc.fixed_frame_time = true; // one fixed step per frame: repeatable runs
    desc.retain_heap = true;      // as the game: measure what it runs
    auto app = app::App::create(desc);
    if (!app) return app.error();
    s->app_ = std::move(*app);
    render::RendererOptions ro;
    ro.width = options.width;
    ro.height = options.height;
    ro.shader_dirs = {options.content_dir / "shaders"};
    ro.timing = options.profile_finish ? gpu::TimingMode::Finish : gpu::TimingMode::TimerQuery;
    ro.hot_reload = options.window;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return renderer.error();
    s->renderer_ = std::move(*renderer);
    s->info_ = query_system_info();
    // Animation at the fixed step, advanced by what the current run asks (anim_dt_), timed.
    Session* self = s.get();
    if (auto st =
            s->app_->fixed_schedule().add_system({"animate",
                                                  "animate",
                                                  {},
                                                  {},
                                                  [self](ecs::Registry& r, double) {
                                                      Stopwatch sw;
                                                      animation::animate(r, float(self->anim_dt_));
                                                      self->anim_ms_ = sw.elapsed_ms();
                                                  }});
        !st)
        return st.error();
    return s;
}

Session::~Session() = default;

Result<RunResult> Session::run(const RunSpec& spec) {
    auto& reg = app_->registry();
    auto& renderer = *renderer_;
    reg.clear();
    renderer.gpu_scene().clear(); // textures are keyed by model address: never reuse them
    renderer.set_visibility_pass(nullptr);
    renderer.options().half_res_visibility = spec.li_half;
    renderer.set_debug_view(spec.debug_li ? render::DebugView::LiBuffer : render::DebugView::None);
    if (renderer.width() != spec.width || renderer.height() != spec.height)
        renderer.resize(spec.width, spec.height);

    // A fresh shadow system per run; its pass and overlay leave the renderer with it.
    pipeline::FramePipeline frame(renderer);
    frame.li().falloff = spec.falloff;
    frame.li().mode = spec.li_per_light ? shadow::LiMode::PerLight : shadow::LiMode::Mix;
    if (!spec.dump_li.empty()) frame.li().mode = shadow::LiMode::Both;
    // lit_li: with method none, --dump-li still fills every LI layer with 255 ("fully lit").
    if (auto s = frame.set_method(spec.method, {.wedge_pass = spec.wedge_pass,
                                                .exact_pass = {.far_faces = spec.exact_faces,
                                                               .stages = spec.exact_stages},
                                                .exact_clip_quads = spec.exact_clip_quads,
                                                .exact_dihedral_pieces = spec.exact_dihedral_pieces,
                                                .lit_li = !spec.dump_li.empty()});
        !s)
        return s.error(); // before loading the scene
    SceneOverrides ov{spec.light_count, spec.light_radius};
    auto loaded = spec.procedural_triangles > 0
                      ? load_procedural(reg, {spec.procedural_triangles, 0.3f}, ov)
                      : load_scene(reg, spec.scene, spec.camera, ov);
    if (!loaded) return loaded.error();
    animation::add_default_animators(reg);
    if (spec.debug_wedges) frame.set_debug_overlay(true, true);

    // The path, mapped into this scene's world space.
    std::optional<scene::CameraPath> path;
    if (spec.path) {
        scene::update_world_transforms(reg);
        scene::Aabb b = scene::scene_bounds(reg);
        path = spec.path->to_world(b.empty() ? glm::vec3(0) : b.center(),
                                   b.empty() ? 1.0f : b.radius());
    }
    double dt =
        spec.dt.value_or(path && spec.frames > 1 ? path->duration / (spec.frames - 1) : 1.0 / 60.0);
    auto lights = scene::lights_in_order(reg);

    RunResult res;
    res.label = spec.label;
    res.scene = spec.procedural_triangles > 0
                    ? fmt::format("procedural sphere ({} triangles)", loaded->procedural_triangles)
                    : spec.scene.string();
    res.method = spec.method.name();
    res.width = spec.width;
    res.height = spec.height;
    res.warmup = spec.warmup;
    res.repeats = spec.repeats;
    res.dt = dt;
    res.path = spec.path ? spec.path->source : "";
    res.gpu_source = std::string(renderer.timer().source());
    for (ecs::Entity e : lights) {
        const auto& l = reg.get<scene::SphereLight>(e);
        if (!l.enabled) continue;
        if (res.lights == 0) res.light_radius = l.radius;
        ++res.lights;
    }

    std::vector<scene::PathMark> marks;
    if (path) marks = path->marks;
    std::sort(marks.begin(), marks.end(), [](auto& a, auto& b) { return a.time < b.time; });
    size_t next_mark = 0;

    Progress progress(options_.progress, fmt::format("{} {}", spec.label, res.method),
                      spec.repeats * (spec.warmup + spec.frames));
    int done = 0;
    bool alive = true;
    for (int rep = 0; rep < spec.repeats && alive; ++rep) {
        for (int f = 0; f < spec.warmup + spec.frames && alive; ++f) {
            bool measured = f >= spec.warmup;
            int i = measured ? f - spec.warmup : 0;
            double t = double(i) * dt;
            anim_dt_ = (measured && i > 0) ? dt * (path ? path->animation_rate(t) : 1.0) : 0.0;
            anim_ms_ = 0.0;
            FrameRecord rec;
            bool capture = false;
            if (g_stop) app_->request_quit();
            alive = app_->frame([&](const app::FrameInfo&) {
                Stopwatch sw;
                auto path_lights = [&](ecs::Registry& r) {
                    if (!path) return;
                    for (size_t k = 0; k < lights.size(); ++k) {
                        if (auto p = path->light_position(int(k), t))
                            r.get<scene::WorldTransform>(lights[k]).value[3] = glm::vec4(*p, 1.0f);
                        if (auto rad = path->light_radius(int(k), t))
                            r.get<scene::SphereLight>(lights[k]).radius = *rad;
                    }
                };
                auto size = app_->context().framebuffer_size();
                int w = options_.window ? size.x : spec.width;
                int h = options_.window ? size.y : spec.height;
                if (options_.window && (w != renderer.width() || h != renderer.height()) && w > 0 &&
                    h > 0)
                    renderer.resize(w, h);
                auto camera = [&] {
                    if (!path) return scene_camera(reg, *loaded, w, h);
                    scene::CameraPose pose = path->sample(t);
                    scene::CameraParams params = loaded->camera_params;
                    if (pose.yfov) params.yfov = *pose.yfov;
                    return scene::make_view(pose.world(), params, w, h);
                };
                frame.run(reg, app_->jobs(), camera, path_lights);
                if (options_.window) renderer.present(size.x, size.y);
                glFinish();
                rec.frame_ms = anim_ms_ + sw.elapsed_ms();
                if (!measured) return;
                const auto& st = frame.shadows().timings();
                const bool sh = frame.shadow_update();
                rec.repeat = rep;
                rec.index = i;
                rec.time = t;
                rec.cpu_ms["animation"] = anim_ms_;
                rec.cpu_ms["skinning"] = frame.skinning().stats().ms;
                rec.cpu_ms["silhouettes"] = sh ? st.silhouette_ms : 0.0;
                rec.cpu_ms["wedges"] = sh ? st.wedge_ms : 0.0;
                rec.cpu_ms["shadow_wall"] = sh ? st.wall_ms : 0.0;
                rec.cpu_ms["upload"] = renderer.stats().upload_ms + frame.method_upload_ms();
                rec.cpu_ms["submit"] = renderer.stats().submit_ms;
                for (const auto& p : renderer.timer().latest())
                    rec.gpu_ms.emplace_back(p.name, p.ms);
                rec.triangles = renderer.stats().triangles;
                rec.silhouette_edges = sh ? st.silhouette_edges : 0;
                rec.wedges = sh ? st.wedges : 0;
                rec.list_nodes = frame.method_list_nodes();
                // Thumbnails at the path's marks (first repeat), else of the last frame.
                if (rep == 0 && spec.thumbnails) {
                    if (next_mark < marks.size() && marks[next_mark].time <= t + dt * 0.5)
                        capture = true;
                    if (marks.empty() && i == spec.frames - 1) capture = true;
                }
            });
            if (capture) {
                Thumbnail th;
                th.time = t;
                th.label = marks.empty() ? "last frame" : marks[next_mark].label;
                while (next_mark < marks.size() && marks[next_mark].time <= t + dt * 0.5)
                    ++next_mark;
                th.png = encode_thumbnail(renderer.read_color(), spec.thumbnail_width, th.width,
                                          th.height);
                res.thumbnails.push_back(std::move(th));
            }
            if (measured) res.frames.push_back(std::move(rec));
            progress.update(++done);
        }
    }
    progress.finish();
    glFinish();
    if (!spec.dump_li.empty()) {
        size_t n = renderer.lights().size();
        if (auto s = dump_li(spec.dump_li, renderer, n); !s) return s.error();
        log::info("flythrough", "wrote LI of {} light(s) to {}", n, spec.dump_li.string());
    }
    if (!spec.screenshot.empty())
        if (auto s = write_png(spec.screenshot, renderer.read_color()); !s) return s.error();
    return res;
}

} // namespace penumbra::flythrough
