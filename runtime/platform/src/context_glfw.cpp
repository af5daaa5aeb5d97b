// Windowed context: a GLFW 3.3 window with a GL 4.5 core context, and its input callbacks.
// GLFW is initialized with the first window and terminated with the last.
#include "backends.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/platform/glfw.hpp"

#include <cstdlib>
#include <string>

namespace penumbra::platform::detail {
namespace {

thread_local int g_glfw_error_code = 0;
thread_local std::string g_glfw_error;
int g_windows = 0; // live windows; GLFW is main-thread only anyway

void on_glfw_error(int code, const char* text) {
    g_glfw_error_code = code;
    g_glfw_error = text ? text : "";
    log::debug("platform", "GLFW error {:#x}: {}", code, g_glfw_error);
}

bool env_set(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

void* glfw_loader(const char* name) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

class GlfwContext final : public Context {
public:
    GlfwContext(const ContextDesc& desc, GLFWwindow* w) : Context(desc, false), window_(w) {
        ++g_windows;
        glfwSetWindowUserPointer(w, this);
        glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int) {
            if (action == GLFW_REPEAT) return;
            self(win)->input_.on_key(key, action == GLFW_PRESS);
        });
        glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int) {
            self(win)->input_.on_mouse_button(button, action == GLFW_PRESS);
        });
        glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
            self(win)->input_.on_cursor({x, y});
        });
        glfwSetScrollCallback(w, [](GLFWwindow* win, double x, double y) {
            self(win)->input_.on_scroll({x, y});
        });
        glfwSetCharCallback(
            w, [](GLFWwindow* win, unsigned c) { self(win)->input_.on_char(char32_t(c)); });
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        input_.on_cursor({x, y});
        fullscreen_ = glfwGetWindowMonitor(w) != nullptr;
        set_vsync(desc.vsync);
    }
    ~GlfwContext() override {
        glfwDestroyWindow(window_);
        if (--g_windows == 0) glfwTerminate();
    }

    glm::ivec2 framebuffer_size() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        return {w, h};
    }
    void poll_events() override {
        input_.begin_frame();
        glfwPollEvents();
        int pad = 0;
        for (int jid = GLFW_JOYSTICK_1; jid <= GLFW_JOYSTICK_LAST && pad < Input::kMaxGamepads;
             ++jid) {
            GLFWgamepadstate state;
            if (glfwJoystickIsGamepad(jid) && glfwGetGamepadState(jid, &state))
                input_.set_gamepad(pad++, true, state.axes, state.buttons);
        }
        for (; pad < Input::kMaxGamepads; ++pad)
            input_.set_gamepad(pad, false, nullptr, nullptr);
        if (glfwWindowShouldClose(window_)) close_requested_ = true;
    }
    void swap_buffers() override { glfwSwapBuffers(window_); }
    void set_vsync(bool on) override {
        vsync_ = on;
        glfwSwapInterval(on ? 1 : 0);
    }
    void set_fullscreen(bool on) override {
        if (on == fullscreen_) return;
        if (on) {
            GLFWmonitor* monitor = glfwGetPrimaryMonitor();
            const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
            if (!mode) {
                log::warn("platform", "no monitor for fullscreen; staying windowed");
                return;
            }
            glfwGetWindowPos(window_, &windowed_pos_.x, &windowed_pos_.y);
            glfwGetWindowSize(window_, &windowed_size_.x, &windowed_size_.y);
            glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height,
                                 mode->refreshRate);
        } else {
            glfwSetWindowMonitor(window_, nullptr, windowed_pos_.x, windowed_pos_.y,
                                 windowed_size_.x, windowed_size_.y, 0);
        }
        fullscreen_ = on;
        set_vsync(vsync_); // some drivers reset the swap interval with the mode
    }
    bool fullscreen() const override { return fullscreen_; }
    GLFWwindow* glfw_window() const override { return window_; }
    void make_current() override { glfwMakeContextCurrent(window_); }

private:
    static GlfwContext* self(GLFWwindow* w) {
        return static_cast<GlfwContext*>(glfwGetWindowUserPointer(w));
    }
    GLFWwindow* window_;
    bool fullscreen_ = false, vsync_ = true;
    glm::ivec2 windowed_pos_{0}, windowed_size_{0};
};

} // namespace

Result<std::unique_ptr<Context>> create_glfw_context(const ContextDesc& desc) {
    // GLFW 3.3 has no headless platform: without a display glfwInit fails, so say why first.
    if (!env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY"))
        return Error::make(Errc::NoDisplay,
                           "cannot open a window: neither DISPLAY nor WAYLAND_DISPLAY is set; run "
                           "headless (ContextDesc::headless = true, --headless) or under "
                           "xvfb-run");
    glfwSetErrorCallback(&on_glfw_error);
    if (g_windows == 0 && !glfwInit())
        return Error::make(Errc::NoDisplay,
                           "cannot open a window: glfwInit failed ({}); check DISPLAY or run "
                           "headless (--headless)",
                           g_glfw_error);
    auto terminate_if_unused = [] {
        if (g_windows == 0) glfwTerminate();
    };
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, desc.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, desc.visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWmonitor* monitor = desc.fullscreen ? glfwGetPrimaryMonitor() : nullptr;
    g_glfw_error_code = 0;
    GLFWwindow* w = glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), monitor, nullptr);
    if (!w) {
        const int code = g_glfw_error_code;
        const std::string text = g_glfw_error;
        terminate_if_unused();
        if (code == GLFW_VERSION_UNAVAILABLE || code == GLFW_API_UNAVAILABLE)
            return Error::make(Errc::ContextUnavailable,
                               "cannot create an OpenGL 4.5 core window context: {}", text);
        return Error::make(Errc::NoDisplay,
                           "cannot open a {}x{} window: {}; check DISPLAY or run headless "
                           "(--headless)",
                           desc.width, desc.height, text);
    }
    glfwMakeContextCurrent(w);
    auto ctx = std::make_unique<GlfwContext>(desc, w);
    if (Status s = load_gl(&glfw_loader, "GLFW window"); !s) return s.error();
    return std::unique_ptr<Context>(std::move(ctx));
}

} // namespace penumbra::platform::detail
