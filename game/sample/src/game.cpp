#include "game.hpp"

#include "penumbra/animation/blend.hpp"
#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/clock.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/debug_ui/frame_panels.hpp"
#include "penumbra/gpu/gl.hpp"
#include "penumbra/platform/glfw.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace penumbra::game {
namespace fs = std::filesystem;

namespace {

// Speeds (m/s) at which the humanoid's clips look right at playback rate 1 (the clips are in
// place: the game moves the character).
constexpr float kClipSpeeds[3] = {0.0f, 1.5f, 3.6f};

struct HostContext {
    const shadow::ShadowSystem* shadows = nullptr;
    const Heightfield* terrain = nullptr;
    const bool* shadows_active = nullptr;
};

float host_visibility(void* user, uint32_t light, GameVec3 p) {
    auto* h = static_cast<HostContext*>(user);
    if (!*h->shadows_active) return 1.0f; // shadows off: everything is lit
    return h->shadows->visibility(light, {p.x, p.y, p.z});
}

float host_ground(void* user, float x, float z) {
    return static_cast<HostContext*>(user)->terrain->at(x, z);
}

HostContext g_host_context;

int fail(const Error& e) {
    std::fprintf(stderr, "penumbra-game: %s\n", e.message.c_str());
    return 1;
}

} // namespace

int Game::run(const Options& options) {
    Game g(options);
    if (int rc = g.setup(); rc != 0) return rc;
    if (int rc = g.loop(); rc != 0) return rc;
    return g.finish();
}

int Game::setup() {
    if (!opt_.replay.empty()) {
        auto r = load_replay(opt_.replay);
        if (!r) return fail(r.error());
        replay_ = std::move(*r);
        opt_.dt = replay_->dt;
    }
    app::AppDesc desc;
    desc.quit_on_signals = true;
    desc.retain_heap = true;
    desc.context.headless = opt_.headless;
    desc.context.width = opt_.width;
    desc.context.height = opt_.height;
    desc.context.title = "Penumbra - cross the field in the shadows";
    desc.context.vsync = opt_.vsync;
    desc.context.fullscreen = opt_.fullscreen;
    desc.context.resizable = true;
    desc.context.debug = false;
    desc.fixed_dt = opt_.dt;
    // A slow frame (llvmpipe: a few hundred ms) still simulates its wall time, up to 0.2 s.
    desc.max_steps_per_frame = 12;
    // Headless and replayed runs advance exactly one App step per frame: repeatable.
    desc.fixed_frame_time = opt_.headless || replay_.has_value();
    auto app = app::App::create(desc);
    if (!app) {
        if (app.error().code == Errc::NoDisplay) {
            std::fprintf(stderr,
                         "penumbra-game: no display: %s\n"
                         "penumbra-game: run under a display, or `xvfb-run -a -s '-screen 0 "
                         "1280x720x24' penumbra-game`, or replay headless: penumbra-game "
                         "--headless --replay FILE\n",
                         app.error().message.c_str());
            return 3;
        }
        return fail(app.error());
    }
    app_ = std::move(*app);
    vsync_ = opt_.vsync;
    // Auto (0): half resolution on a software rasterizer, full on a GPU.
    bool software = app_->context().renderer_string().find("llvmpipe") != std::string::npos;
    render_scale_ = opt_.render_scale > 0.0f ? std::clamp(opt_.render_scale, 0.25f, 1.0f)
                                             : (software ? 0.5f : 1.0f);

    // Level data, the level's glTF and the character.
    auto level = load_level(opt_.content_dir / "game_level.json");
    if (!level) return fail(level.error());
    level_ = std::move(*level);
    auto lm = assets::load_gltf(opt_.content_dir / "game_level.gltf");
    if (!lm) return fail(lm.error());
    level_model_ = std::make_shared<const assets::Model>(std::move(*lm));
    // The low-detail character penumbra-gen-level writes (fewer wedges), else the project's.
    fs::path hero_file = opt_.content_dir / "game_hero.gltf";
    if (!fs::exists(hero_file)) hero_file = opt_.content_dir / "humanoid.gltf";
    auto hm = assets::load_gltf(hero_file);
    if (!hm) return fail(hm.error());
    hero_model_ = std::make_shared<const assets::Model>(std::move(*hm));
    clip_idle_ = animation::find_animation(*hero_model_, "idle");
    clip_walk_ = animation::find_animation(*hero_model_, "walk");
    clip_run_ = animation::find_animation(*hero_model_, "run");
    if (clip_idle_ < 0 || clip_walk_ < 0 || clip_run_ < 0)
        return fail(Error::make(Errc::InvalidData, "{}: needs clips idle, walk and run",
                                hero_model_->source.string()));

    auto& reg = app_->registry();
    scene::instantiate(reg, level_model_);
    hero_ = scene::instantiate(reg, hero_model_);
    // A cool moonlit rim keeps the hero readable on the dark field, in shadow too.
    for (ecs::Entity g : reg.get<scene::SceneInstance>(hero_).geometry)
        reg.get<scene::WorldGeometry>(g).rim = glm::vec3(0.35f, 0.45f, 0.6f);
    animation::Animator anim;
    for (int c : {clip_idle_, clip_walk_, clip_run_})
        anim.clips.push_back(animation::ClipState{c, 0.0f, 1.0f, true});
    anim.weights = {1.0f, 0.0f, 0.0f};
    reg.emplace<animation::Animator>(hero_, std::move(anim));

    light_nodes_ = scene::lights_in_order(reg);
    if (light_nodes_.size() != level_.light_names.size())
        return fail(Error::make(
            Errc::InvalidData, "{}: {} lights in the glTF but {} in game_level.json",
            level_model_->source.string(), light_nodes_.size(), level_.light_names.size()));
    reg.view<scene::RigidMesh, scene::WorldGeometry>().each(
        [&](ecs::Entity e, scene::RigidMesh& rm, scene::WorldGeometry&) {
            const auto* n = reg.try_get<scene::Name>(rm.node);
            if (n && n->value == "terrain") terrain_geometry_ = e;
        });

    // Rendering.
    render::RendererOptions ro;
    ro.width = opt_.width;
    ro.height = opt_.height;
    ro.shader_dirs = {opt_.shader_dir};
    ro.hot_reload = !opt_.headless;
    ro.ambient = glm::vec3(0.05f, 0.055f, 0.07f);
    ro.clear_color = glm::vec3(0.01f, 0.012f, 0.02f);
    // A night sky: deep blue overhead, a faint glow at the horizon, stars.
    ro.sky = render::Sky{.zenith = {0.004f, 0.006f, 0.022f},
                         .horizon = {0.035f, 0.04f, 0.075f},
                         .nadir = {0.01f, 0.012f, 0.02f},
                         .stars = 0.07f};
    // The orbs: what burns the player, as wide as their penumbrae (never casters).
    ro.light_spheres.enabled = true;
    finish_timing_ = app_->context().renderer_string().find("llvmpipe") != std::string::npos;
    ro.timing = finish_timing_ ? gpu::TimingMode::Finish : gpu::TimingMode::TimerQuery;
    auto renderer = render::Renderer::create(ro);
    if (!renderer) return fail(renderer.error());
    renderer_ = std::move(*renderer);
    frame_ = std::make_unique<pipeline::FramePipeline>(*renderer_);

    // The logic and its state.
    logic_loader_.start(opt_.logic_module); // hot-reloaded module, or the built-in logic
    logic_ = &logic_loader_.api();
    if (!logic_ || logic_->abi_version != PENUMBRA_GAME_LOGIC_ABI ||
        logic_->state_size != sizeof(GameState))
        return fail(Error::make(Errc::ModuleLoad, "game logic: ABI mismatch"));
    state_.level = level_.level;
    state_.level.light_count = uint32_t(std::clamp(opt_.lights, 1, int(light_nodes_.size())));
    logic_->default_tuning(&state_.tuning);
    g_host_context = {&frame_->shadows(), &level_.terrain, &shadows_active_};
    host_ = {&g_host_context, host_visibility, host_ground};
    logic_->reset(&state_, &host_);

    controls_.light_count = int(state_.level.light_count);
    controls_.max_lights = int(light_nodes_.size());
    if (auto m = shadow::parse_shadow_method(opt_.method); !m)
        return fail(m.error());
    else if (std::find(controls_.methods.begin(), controls_.methods.end(), m->name()) ==
             controls_.methods.end())
        return fail(Error::make(Errc::InvalidArgument, "--method {}: the game plays with {}",
                                opt_.method, fmt::join(controls_.methods, ", ")));
    controls_.method = opt_.method;
    controls_.li_half = opt_.li_half;
    if (terrain_geometry_.valid())
        reg.get<scene::WorldGeometry>(terrain_geometry_).casts_shadows = opt_.terrain_casts;
    apply_controls();
    place_world();
    last_config_ = current_config();

    if (!opt_.headless) {
        auto ui = debug_ui::DebugUi::create(app_->context().glfw_window());
        if (!ui) return fail(ui.error());
        ui_ = std::move(*ui);
    }
    show_overlay_ = opt_.debug;
    if (!opt_.record.empty()) {
        recorder_.emplace(opt_.dt);
        recorder_->config(0, last_config_);
    }

    auto s = app_->fixed_schedule().add_system(
        {"game_logic", "simulate", {}, {}, [this](ecs::Registry&, double dt) {
             steps_system(dt);
         }});
    if (!s) return fail(s.error());
    log::info("game", "level {}: {} lights, {} colliders; logic '{}' (ABI {})",
              level_model_->source.string(), light_nodes_.size(), state_.level.collider_count,
              logic_->name, logic_->abi_version);
    return 0;
}

ReplayConfig Game::current_config() const {
    return {controls_.light_count, controls_.radius_scale, controls_.method, controls_.falloff};
}

void Game::apply_controls() {
    if (auto s = debug_ui::apply_shadow_controls(controls_, *frame_); !s) {
        // A replay names a method this build does not know: keep the current one.
        log::warn("game", "{}", s.error().message);
        controls_.method = frame_->method().name();
        if (auto again = debug_ui::apply_shadow_controls(controls_, *frame_); !again)
            log::warn("game", "{}", again.error().message);
    }
    shadows_active_ = frame_->method().kind != shadow::MethodKind::None;
    state_.level.light_count =
        uint32_t(std::clamp(controls_.light_count, 0, int(light_nodes_.size())));
    auto& reg = app_->registry();
    for (size_t k = 0; k < light_nodes_.size(); ++k)
        reg.get<scene::SphereLight>(light_nodes_[k]).enabled = k < state_.level.light_count;
}

void Game::run_logic_step(const GameInput& in, double dt) {
    logic_loader_.step(state_, in, host_, dt);
}

void Game::steps_system(double dt) {
    uint64_t frame = app_->last_frame().index;
    auto& reg = app_->registry();
    if (replay_) {
        // One App step per frame (fixed_frame_time): run the recorded frame's steps.
        double anim_dt = 0.0;
        if (replay_pos_ < replay_->frames.size()) {
            const ReplayFrame& f = replay_->frames[replay_pos_++];
            if (f.config) {
                controls_.light_count = f.config->light_count;
                controls_.radius_scale = f.config->radius_scale;
                controls_.method = f.config->method;
                controls_.falloff = f.config->falloff;
                apply_controls();
            }
            for (const GameInput& in : f.steps) {
                bool playing = state_.phase == kGamePlaying;
                run_logic_step(in, replay_->dt);
                if (playing) anim_dt += replay_->dt;
            }
        } else {
            replay_done_ = true;
        }
        place_world();
        animation::animate(reg, float(anim_dt));
        return;
    }
    collect_input();
    GameInput in = input_.next_step(app_->context().input(), dt);
    if (recorder_) recorder_->step(frame, in);
    bool playing = state_.phase == kGamePlaying;
    run_logic_step(in, dt);
    place_world();
    animation::animate(reg, playing ? float(dt) : 0.0f);
}

void Game::collect_input() {
    if (collected_frame_ == app_->last_frame().index) return;
    input_.collect_frame(app_->context().input(), ui_ && ui_->wants_mouse(),
                         ui_ && ui_->wants_keyboard());
    collected_frame_ = app_->last_frame().index;
}

void Game::place_world() {
    auto& reg = app_->registry();
    const GamePlayer& p = state_.player;
    auto& inst = reg.get<scene::SceneInstance>(hero_);
    // The model faces +z; yaw 0 faces -z.
    inst.root_transform =
        glm::rotate(glm::translate(glm::mat4(1.0f), {p.position.x, p.position.y, p.position.z}),
                    p.yaw + 3.14159265f, glm::vec3(0, 1, 0));
    auto& a = reg.get<animation::Animator>(hero_);
    float w[3];
    animation::speed_blend_weights(kClipSpeeds, p.speed, w);
    a.weights.assign(w, w + 3);
    a.clips[1].speed = std::clamp(p.speed / kClipSpeeds[1], 0.6f, 1.8f);
    a.clips[2].speed = std::clamp(p.speed / kClipSpeeds[2], 0.7f, 1.6f);
    a.playing = state_.phase == kGamePlaying;
    for (size_t k = 0; k < light_nodes_.size() && k < kGameMaxLights; ++k) {
        const GameVec3& lp = state_.level.lights[k].position;
        reg.get<scene::LocalTransform>(light_nodes_[k]).value.translation = {lp.x, lp.y, lp.z};
    }
}

scene::CameraView Game::camera(int w, int h) const {
    const GamePlayer& p = state_.player;
    glm::vec3 target{p.position.x, p.position.y + 1.4f, p.position.z};
    float cy = state_.camera_yaw, cp = state_.camera_pitch;
    glm::vec3 back{std::sin(cy) * std::cos(cp), std::sin(cp), std::cos(cy) * std::cos(cp)};
    glm::vec3 eye = target + back * 5.0f;
    eye.y = std::max(eye.y, level_.terrain.at(eye.x, eye.z) + 0.4f);
    return scene::look_at(eye, target, {0.95f, 0.1f}, w, h);
}

void Game::handle_keys() {
    if (!ui_ || ui_->wants_keyboard()) return;
    const auto& in = app_->context().input();
    if (in.key_pressed(GLFW_KEY_F1) || in.key_pressed(GLFW_KEY_GRAVE_ACCENT))
        show_overlay_ = !show_overlay_;
    if (in.key_pressed(GLFW_KEY_H)) show_help_ = !show_help_;
    if (in.key_pressed(GLFW_KEY_F11)) app_->context().set_fullscreen(!app_->context().fullscreen());
    if (in.key_pressed(GLFW_KEY_V)) {
        vsync_ = !vsync_;
        app_->context().set_vsync(vsync_);
    }
    if (in.key_pressed(GLFW_KEY_F5)) {
        int n = renderer_->shaders().reload_all();
        status_line_ = fmt::format("reloaded {} shader program(s)", n);
        status_time_ = now_ms();
    }
    if (in.key_pressed(GLFW_KEY_F12) || in.key_pressed(GLFW_KEY_F2)) screenshot();
}

void Game::screenshot() {
    std::error_code ec;
    fs::create_directories(opt_.screenshot_dir, ec);
    fs::path file;
    do {
        file = opt_.screenshot_dir / fmt::format("penumbra-{:04d}.png", screenshot_count_++);
    } while (fs::exists(file) && screenshot_count_ < 10000);
    auto s = write_png(file, renderer_->read_color());
    status_line_ = s ? "screenshot: " + file.string() : s.error().message;
    status_time_ = now_ms();
    log::info("game", "{}", status_line_);
}

int Game::loop() {
    int limit = opt_.frames > 0 ? opt_.frames : (opt_.headless && !replay_ ? 600 : 0);
    Stopwatch frame_clock;
    for (int f = 0; limit == 0 || f < limit; ++f) {
        // A rebuilt logic module goes live here, between frames; the state stays as it is.
        if (std::string msg = logic_loader_.update(state_); !msg.empty()) {
            status_line_ = std::move(msg);
            status_time_ = now_ms();
        }
        logic_ = &logic_loader_.api();
        bool alive = app_->frame([&](const app::FrameInfo&) {
            if (!replay_) collect_input(); // a frame without a step still reads the devices
            handle_keys();
            if (!replay_) {
                ReplayConfig c = current_config();
                if (c != last_config_) {
                    last_config_ = c;
                    if (recorder_) recorder_->config(app_->last_frame().index, c);
                }
            }
            glm::ivec2 win = app_->context().framebuffer_size();
            int ww = opt_.headless ? opt_.width : std::max(1, win.x);
            int wh = opt_.headless ? opt_.height : std::max(1, win.y);
            float scale = opt_.headless ? 1.0f : render_scale_;
            int rw = std::max(16, int(std::lround(ww * scale)));
            int rh = std::max(16, int(std::lround(wh * scale)));
            frame_->run(app_->registry(), app_->jobs(), [&] { return camera(rw, rh); });
            if (!opt_.headless) {
                renderer_->present(ww, wh);
                glViewport(0, 0, ww, wh);
                draw_ui(ww, wh);
            } else {
                glFinish(); // so the frame time below is the frame's real cost
            }
            frames_.push(frame_clock.elapsed_ms());
            frame_clock = Stopwatch();
        });
        if (!alive) break;
        if (replay_done_ && ++frames_after_replay_ > opt_.extra_frames) break;
    }
    return 0;
}

int Game::finish() {
    glFinish();
    int rc = 0;
    if (recorder_) {
        if (auto s = save_replay(opt_.record, recorder_->replay()); !s)
            rc = fail(s.error());
        else
            log::info("game", "recorded {} steps to {}", recorder_->replay().step_count(),
                      opt_.record.string());
    }
    if (!opt_.screenshot.empty())
        if (auto s = write_png(opt_.screenshot, renderer_->read_color()); !s) rc = fail(s.error());
    auto v = frames_.ordered();
    std::vector<float> sorted(v.begin() + std::min<size_t>(v.size(), 5), v.end());
    std::sort(sorted.begin(), sorted.end());
    double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
    const GamePlayer& p = state_.player;
    float dx = p.position.x - state_.level.start.x, dz = p.position.z - state_.level.start.z;
    if (!opt_.state_out.empty()) {
        nlohmann::json j;
        j["phase"] = logic_->phase_name(state_.phase);
        j["position"] = {p.position.x, p.position.y, p.position.z};
        j["energy"] = p.energy;
        j["burned"] = state_.burned;
        j["time"] = state_.time;
        j["steps"] = state_.steps;
        j["restarts"] = state_.restarts;
        j["distance_from_start"] = std::sqrt(dx * dx + dz * dz);
        j["distance_to_goal"] =
            std::hypot(p.position.x - state_.level.goal.x, p.position.z - state_.level.goal.z);
        j["frames"] = app_->last_frame().index;
        j["frame_ms_median"] = median;
        j["size"] = {renderer_->width(), renderer_->height()};
        j["renderer"] = app_->context().renderer_string();
        if (auto s = file::write_atomic(opt_.state_out, j.dump(1) + "\n"); !s) rc = fail(s.error());
    }
    if (!opt_.quiet)
        std::printf("penumbra-game: %s after %.2f s (%llu steps): position (%.2f, %.2f, %.2f), "
                    "energy %.1f; %llu frames at %dx%d, median frame %.2f ms (%s)\n",
                    logic_->phase_name(state_.phase), state_.time, (unsigned long long)state_.steps,
                    p.position.x, p.position.y, p.position.z, p.energy,
                    (unsigned long long)app_->last_frame().index, renderer_->width(),
                    renderer_->height(), median, app_->context().renderer_string().c_str());
    if (!opt_.quiet) {
        const auto& t = frame_->shadows().timings();
        std::printf(
            "  cpu: shadow update %.2f ms (silhouettes %.2f, wedges %.2f summed over jobs), "
            "skinning %.2f ms; %u wedges, %u silhouette edges\n",
            t.wall_ms, t.silhouette_ms, t.wedge_ms, frame_->skinning().stats().ms, t.wedges,
            t.silhouette_edges);
        for (const auto& pt : renderer_->timer().latest())
            std::printf("  gpu: %-12s %8.2f ms (median of %d, %s)\n", pt.name.c_str(), pt.median_ms,
                        pt.samples, pt.source.c_str());
    }
    ui_.reset();
    return rc;
}

} // namespace penumbra::game
