// The sample game's host: owns the App (window or headless context, registry, schedulers), the
// level and character instances, the renderer and shadow passes, the debug UI and the GameState,
// and calls the logic (GameLogicApi) once per fixed step with the input of that step (devices or
// a replay). Frame order: input → logic steps and animation (fixed, App) → the frame pipeline
// (transforms → skinning → shadows → render) → HUD/overlay → present.
#pragma once

#include "options.hpp"

#include "logic_loader.hpp"
#include "penumbra/animation/animation_system.hpp"
#include "penumbra/app/app.hpp"
#include "penumbra/debug_ui/debug_ui.hpp"
#include "penumbra/debug_ui/panels.hpp"
#include "penumbra/game/input_map.hpp"
#include "penumbra/game/level.hpp"
#include "penumbra/game/logic.hpp"
#include "penumbra/game/replay.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace penumbra::game {

class Game {
public:
    // Exit codes: 0 ok, 1 data/setup error, 3 no display.
    static int run(const Options& options);

private:
    explicit Game(const Options& o) : opt_(o) {}
    int setup();
    int loop();
    int finish();

    void steps_system(double dt); // one App fixed step (live: one logic step)
    void run_logic_step(const GameInput& in, double dt);
    void apply_controls(); // ShadowControls → the frame pipeline, level
    void collect_input();  // the devices' input of this frame, once
    void place_world();    // GameState → character root, light nodes, animator
    scene::CameraView camera(int w, int h) const;
    void draw_ui(int w, int h);
    void hud();
    void overlay();
    void handle_keys();
    void screenshot();
    ReplayConfig current_config() const;

    Options opt_;
    std::unique_ptr<app::App> app_;
    LogicLoader logic_loader_;            // hot reload of logic/
    const GameLogicApi* logic_ = nullptr; // logic_loader_.api(), refreshed every frame
    GameState state_{};
    GameHost host_{};
    LevelData level_;
    std::shared_ptr<const assets::Model> level_model_, hero_model_;
    ecs::Entity hero_;
    std::vector<ecs::Entity> light_nodes_; // the glTF light entities, file order
    ecs::Entity terrain_geometry_;
    int clip_idle_ = -1, clip_walk_ = -1, clip_run_ = -1;

    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<pipeline::FramePipeline> frame_;
    std::unique_ptr<debug_ui::DebugUi> ui_;
    debug_ui::FrameHistory frames_;
    debug_ui::ShadowControls controls_;
    bool shadows_active_ = true;
    bool show_overlay_ = false, show_help_ = true;
    bool vsync_ = true;
    bool finish_timing_ = false;
    float render_scale_ = 1.0f;

    InputMap input_;
    uint64_t collected_frame_ = ~uint64_t(0);
    std::optional<ReplayRecorder> recorder_;
    std::optional<Replay> replay_;
    size_t replay_pos_ = 0;
    bool replay_done_ = false;
    int frames_after_replay_ = 0;
    ReplayConfig last_config_;
    int screenshot_count_ = 0;
    std::string status_line_; // last screenshot / reload message for the HUD
    double status_time_ = 0.0;
};

} // namespace penumbra::game
