// penumbra-view: any glTF's soft shadows. Owns the App (window or headless context), the
// renderer and one FramePipeline (the frame every program runs), the model on show, its ground,
// lights and camera, and the overlay. A model is read before anything is replaced, so a file
// that does not load leaves the current model on screen and the reason in message().
// Frame order: input (drops, mouse, keys) -> animation (fixed step, App) -> FramePipeline::run
// from the orbit camera -> present -> overlay.
#pragma once

#include "light_editor.hpp"
#include "options.hpp"
#include "orbit_control.hpp"

#include "penumbra/app/app.hpp"
#include "penumbra/debug_ui/debug_ui.hpp"
#include "penumbra/debug_ui/panels.hpp"
#include "penumbra/pipeline/frame_pipeline.hpp"
#include "penumbra/render/renderer.hpp"
#include "penumbra/scene/scene_file.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <string>

namespace penumbra::viewer {

class Viewer {
public:
    static Result<std::unique_ptr<Viewer>> create(const ViewerOptions& options);
    ~Viewer();

    // Shows `file` in place of the current model. On failure nothing changes but message(),
    // which names the file and the problem.
    Status open(const std::filesystem::path& file);
    // Frames until the window closes, SIGTERM / SIGINT or options.frames; then the screenshot
    // and the state file. Returns the exit code (0, or 1 when an output could not be written).
    int run();
    // One frame (false once the window asked to close).
    bool frame();

    // The ground receiver the viewer added (the switch), under the model's bounds.
    void set_ground(bool on);
    bool ground() const { return ground_.valid(); }
    // Applies controls() to the frame (method, LI mode, falloff, radius scale, debug views).
    Status apply_controls();

    const std::string& message() const { return message_; }
    const std::filesystem::path& file() const { return file_; }
    const scene::LoadedScene& scene() const { return scene_; }
    OrbitControl& camera() { return camera_; }
    LightEditor& lights() { return lights_; }
    debug_ui::ShadowControls& controls() { return controls_; }
    pipeline::FramePipeline& pipeline() { return *frame_; }
    render::Renderer& renderer() { return *renderer_; }
    ecs::Registry& registry() { return app_->registry(); }
    const scene::Aabb& model_bounds() const { return bounds_; }
    // The camera view of the last frame.
    const scene::CameraView& view() const { return view_; }
    Status write_state(const std::filesystem::path& file) const;

private:
    explicit Viewer(const ViewerOptions& o) : opt_(o) {}
    Status setup();
    void handle_input();
    void draw_ui(int w, int h);
    void main_menu();
    void message_window(int w);
    void model_panel();
    void lights_panel();
    void animation_panel();

    ViewerOptions opt_;
    std::unique_ptr<app::App> app_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<pipeline::FramePipeline> frame_;
    std::unique_ptr<debug_ui::DebugUi> ui_;
    debug_ui::FrameHistory frames_;
    debug_ui::ShadowControls controls_;

    std::filesystem::path file_;
    scene::LoadedScene scene_;
    scene::Aabb bounds_; // the model's, without the ground
    ecs::Entity ground_;
    OrbitControl camera_;
    LightEditor lights_;
    scene::CameraView view_;
    bool dragging_light_ = false;
    bool show_overlay_ = true, open_popup_ = false;
    std::array<char, 1024> path_buf_{};
    std::string message_;
};

} // namespace penumbra::viewer
