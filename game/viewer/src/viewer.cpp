#include "viewer.hpp"

#include "penumbra/animation/animation_system.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/debug_ui/frame_panels.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/platform/glfw.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/ground.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

namespace penumbra::viewer {
namespace fs = std::filesystem;

namespace {

// Files dropped on the window since the last frame (GLFW calls back from poll_events).
std::vector<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i)
        g_dropped.emplace_back(paths[i]);
}

constexpr scene::CameraParams kCamera{0.8f, 0.05f};

nlohmann::json orbit_json(const scene::Orbit& o) {
    return {{"yaw", o.yaw},
            {"pitch", o.pitch},
            {"distance", o.distance},
            {"target", {o.target.x, o.target.y, o.target.z}}};
}

} // namespace

Result<std::unique_ptr<Viewer>> Viewer::create(const ViewerOptions& options) {
    std::unique_ptr<Viewer> v(new Viewer(options));
    if (auto s = v->setup(); !s) return s.error();
    return v;
}

Viewer::~Viewer() {
    ui_.reset();
}

Status Viewer::setup() {
    app::AppDesc desc;
    desc.quit_on_signals = true;
    desc.retain_heap = true;
    desc.context.headless = opt_.headless;
    desc.context.width = opt_.width;
    desc.context.height = opt_.height;
    desc.context.title = "Penumbra viewer";
    desc.context.vsync = opt_.vsync;
    desc.context.resizable = true;
    desc.fixed_frame_time = opt_.headless; // headless: one step a frame, repeatable screenshots
    auto app = app::App::create(desc);
    if (!app) return app.error();
    app_ = std::move(*app);

    render::RendererOptions ro;
    ro.width = opt_.width;
    ro.height = opt_.height;
    ro.shader_dirs = {opt_.shader_dir};
    ro.hot_reload = !opt_.headless;
    ro.ambient = glm::vec3(0.06f);
    // A neutral studio backdrop: light grey above, darker towards the floor.
    ro.sky = render::Sky{.zenith = {0.16f, 0.17f, 0.19f},
                         .horizon = {0.30f, 0.30f, 0.31f},
                         .nadir = {0.10f, 0.10f, 0.10f}};
    ro.light_spheres.enabled = true; // the lights are what the user moves: show them
    ro.light_spheres.glow_size = 1.0f;
    const bool software = app_->context().renderer_string().find("llvmpipe") != std::string::npos;
    ro.timing = software ? gpu::TimingMode::Finish : gpu::TimingMode::TimerQuery;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return renderer.error();
    renderer_ = std::move(*renderer);
    frame_ = std::make_unique<pipeline::FramePipeline>(*renderer_);

    controls_.methods = debug_ui::shadow_method_choices();
    controls_.method = opt_.method;
    controls_.li_mode =
        opt_.per_light ? debug_ui::LiModeChoice::PerLight : debug_ui::LiModeChoice::Mix;
    controls_.falloff = opt_.falloff;
    controls_.light_count_slider = false; // the lights panel adds and removes them
    if (auto s = apply_controls(); !s) return s;

    auto animate = app_->fixed_schedule().add_system(
        {"animate", "animate", {}, {}, [](ecs::Registry& r, double dt) {
             animation::animate(r, float(dt));
         }});
    if (!animate) return animate.error();
    if (!opt_.headless) {
        glfwSetDropCallback(app_->context().glfw_window(), on_drop);
        auto ui = debug_ui::DebugUi::create(app_->context().glfw_window());
        if (!ui) return ui.error();
        ui_ = std::move(*ui);
    }
    return {};
}

Status Viewer::apply_controls() {
    return debug_ui::apply_shadow_controls(controls_, *frame_);
}

Status Viewer::open(const fs::path& file) {
    // Read first: a file that does not load changes nothing on screen.
    auto model = scene::import_scene_file(file);
    if (!model) {
        message_ = model.error().message;
        log::error("viewer", "{}", message_);
        return model.error();
    }
    auto& reg = app_->registry();
    reg.clear();
    renderer_->gpu_scene().clear(); // textures are keyed by model address
    // A fresh pipeline: the shadow system's per-caster caches belong to the old entities.
    frame_.reset();
    frame_ = std::make_unique<pipeline::FramePipeline>(*renderer_);
    if (auto s = apply_controls(); !s) log::warn("viewer", "{}", s.error().message);
    ground_ = {};

    scene::SceneOverrides overrides;
    overrides.lights_when_none = 2;
    scene_ = scene::place_scene(reg, std::move(*model), "", overrides);
    animation::add_default_animators(reg);
    bounds_ = scene::scene_bounds(reg);
    lights_.adopt(reg);
    const bool want_ground = opt_.ground == GroundMode::On ||
                             (opt_.ground == GroundMode::Auto && !scene::has_ground(reg));
    set_ground(want_ground);
    renderer_->options().light_spheres.min_radius = std::max(bounds_.radius(), 1e-3f) * 0.01f;
    camera_.set_home(scene::frame_orbit(bounds_, kCamera, renderer_->width(), renderer_->height()));
    file_ = file;
    message_.clear();
    log::info("viewer", "{}: {} meshes, {} lights, {} clips{}", file.string(),
              scene_.model->meshes.size(), lights_.lights().size(), scene_.model->animations.size(),
              ground() ? ", ground added" : "");
    return {};
}

void Viewer::set_ground(bool on) {
    auto& reg = app_->registry();
    if (on == ground()) return;
    if (on)
        ground_ = scene::add_ground(reg, bounds_);
    else
        reg.destroy(ground_), ground_ = {};
}

void Viewer::handle_input() {
    if (opt_.headless) return;
    if (!g_dropped.empty()) { // the last file dropped wins
        (void)open(g_dropped.back());
        g_dropped.clear();
    }
    const auto& in = app_->context().input();
    const bool ui_mouse = ui_ && ui_->wants_mouse();
    const bool ui_keys = ui_ && ui_->wants_keyboard();
    glm::ivec2 win = app_->context().framebuffer_size();
    const glm::vec2 size(win);
    auto& reg = app_->registry();
    if (!ui_mouse && in.mouse_pressed(GLFW_MOUSE_BUTTON_LEFT)) {
        const int hit = lights_.pick(reg, view_, glm::vec2(in.mouse_pos()), size);
        if (hit >= 0) lights_.selected = hit;
        dragging_light_ = hit >= 0;
    }
    if (!in.mouse_down(GLFW_MOUSE_BUTTON_LEFT)) dragging_light_ = false;
    if (dragging_light_ && lights_.selected >= 0)
        lights_.drag(reg, size_t(lights_.selected), view_, glm::vec2(in.mouse_pos()), size);
    camera_.handle(in, !ui_mouse && !dragging_light_, !ui_keys, win.y, app_->last_frame().frame_dt);
    if (ui_keys) return;
    if (in.key_pressed(GLFW_KEY_F1)) show_overlay_ = !show_overlay_;
    if (in.key_pressed(GLFW_KEY_O)) open_popup_ = true;
    if (in.key_pressed(GLFW_KEY_N) || in.key_pressed(GLFW_KEY_INSERT)) lights_.add(reg, bounds_);
    if ((in.key_pressed(GLFW_KEY_DELETE) || in.key_pressed(GLFW_KEY_BACKSPACE)) &&
        lights_.selected >= 0)
        lights_.remove(reg, size_t(lights_.selected));
    if (in.key_pressed(GLFW_KEY_SPACE))
        if (auto* a = reg.try_get<animation::Animator>(scene_.instance)) a->playing = !a->playing;
    if (in.key_pressed(GLFW_KEY_ESCAPE)) lights_.selected = -1;
}

bool Viewer::frame() {
    return app_->frame([&](const app::FrameInfo&) {
        handle_input();
        glm::ivec2 win = app_->context().framebuffer_size();
        const int w = opt_.headless ? opt_.width : std::max(1, win.x);
        const int h = opt_.headless ? opt_.height : std::max(1, win.y);
        view_ = scene::orbit_view(camera_.orbit(), kCamera, w, h);
        renderer_->options().light_spheres.highlight = lights_.selected;
        frame_->run(app_->registry(), app_->jobs(), view_);
        if (!opt_.headless) {
            renderer_->present(w, h);
            glViewport(0, 0, w, h);
            draw_ui(w, h);
        }
        frames_.push(app_->last_frame().frame_dt * 1000.0);
    });
}

int Viewer::run() {
    const int limit = opt_.frames > 0 ? opt_.frames : (opt_.headless ? 3 : 0);
    for (int f = 0; limit == 0 || f < limit; ++f) {
        if (!frame()) break;
    }
    glFinish();
    int rc = 0;
    if (!opt_.screenshot.empty())
        if (auto s = write_png(opt_.screenshot, renderer_->read_color()); !s) {
            log::error("viewer", "{}", s.error().message);
            rc = 1;
        }
    if (!opt_.state_out.empty())
        if (auto s = write_state(opt_.state_out); !s) {
            log::error("viewer", "{}", s.error().message);
            rc = 1;
        }
    return rc;
}

Status Viewer::write_state(const fs::path& file) const {
    nlohmann::json j;
    j["file"] = file_.string();
    j["message"] = message_;
    j["orbit"] = orbit_json(camera_.orbit());
    j["home"] = orbit_json(camera_.home());
    j["lights"] = lights_.lights().size();
    j["ground"] = ground();
    j["method"] = frame_->method().name();
    j["frames"] = app_->last_frame().index;
    j["size"] = {renderer_->width(), renderer_->height()};
    j["renderer"] = app_->context().renderer_string();
    return file::write_atomic(file, j.dump(1) + "\n");
}

} // namespace penumbra::viewer
