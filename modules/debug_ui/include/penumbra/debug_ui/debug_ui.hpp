// A Dear ImGui context drawn after the renderer, straight into the window's framebuffer (why:
// modules/debug_ui/README.md). With a GLFW window it takes input through ImGui's GLFW backend
// (chained after the platform's own callbacks, so the game still sees every key); headless
// (window == nullptr) it draws with the OpenGL3 backend alone into whatever framebuffer is
// bound, which lets tests and screenshots include the HUD.
// One DebugUi per process: ImGui's backends keep global state.
#pragma once

#include "penumbra/core/error.hpp"

#include <memory>

struct GLFWwindow;
struct ImGuiContext;

namespace penumbra::debug_ui {

struct DebugUiOptions {
    bool install_callbacks = true; // window only: chain ImGui's GLFW callbacks
    float font_scale = 1.0f;
    bool ini_file = false; // false: do not write imgui.ini into the working directory
};

class DebugUi {
public:
    static Result<std::unique_ptr<DebugUi>> create(GLFWwindow* window,
                                                   const DebugUiOptions& options = {});
    ~DebugUi();
    DebugUi(const DebugUi&) = delete;
    DebugUi& operator=(const DebugUi&) = delete;

    // Starts a frame of `width` × `height` pixels (the framebuffer), dt seconds after the last.
    void begin_frame(int width, int height, double dt);
    // Renders what was built since begin_frame() into the bound draw framebuffer.
    void end_frame();

    // ImGui wants the keyboard / mouse this frame (a text field or a window under the cursor):
    // the game should not also act on them.
    bool wants_keyboard() const;
    bool wants_mouse() const;
    bool headless() const { return window_ == nullptr; }

private:
    DebugUi() = default;
    GLFWwindow* window_ = nullptr;
    ImGuiContext* context_ = nullptr;
    bool glfw_backend_ = false, gl_backend_ = false;
    bool in_frame_ = false;
};

} // namespace penumbra::debug_ui
