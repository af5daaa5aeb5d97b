// One OpenGL 4.5 core context, current on the thread that created it: a GLFW window (players) or
// a surfaceless EGL context (benchmarks, tests, CI; render into framebuffer objects). create()
// loads the GL entry points (glad) and reports missing displays or drivers as errors, never
// crashes: Errc::NoDisplay when a window was asked for without a display (try headless), and
// Errc::ContextUnavailable when EGL or GL 4.5 core cannot be had.
//
// What it does not do: several windows sharing objects, contexts on other threads, Wayland-
// specific features, a default framebuffer for headless contexts (there is none: bind an FBO).
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/platform/input.hpp"

#include <glm/vec2.hpp>

#include <memory>
#include <string>

struct GLFWwindow;

namespace penumbra::platform {

struct ContextDesc {
    int width = 1280, height = 720; // window size, or the nominal size of a headless context
    std::string title = "Penumbra";
    bool headless = true; // true: EGL surfaceless; false: GLFW window
    bool vsync = true;
    bool debug = true; // a debug context, so KHR_debug messages flow (gpu::install_debug_output)
    bool resizable = true;
    bool fullscreen = false; // window only: start on the primary monitor
    bool visible = true;     // window only: false creates a hidden window (tests)
};

class Context {
public:
    static Result<std::unique_ptr<Context>> create(const ContextDesc& desc);
    virtual ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    bool headless() const { return headless_; }
    // Window: the current drawable size in pixels; headless: the desc size.
    virtual glm::ivec2 framebuffer_size() const = 0;
    // Window: processes events and refreshes input(); headless: no-op.
    virtual void poll_events() = 0;
    bool should_close() const;
    void request_close();
    // Window: presents the back buffer; headless: no-op.
    virtual void swap_buffers() = 0;
    virtual void set_vsync(bool on) = 0;
    virtual void set_fullscreen(bool on) = 0;
    virtual bool fullscreen() const = 0;
    const Input& input() const { return input_; }
    Input& input_mut() { return input_; } // for scripted input (replays, tests)
    // nullptr when headless (the ImGui GLFW backend needs the window).
    virtual GLFWwindow* glfw_window() const = 0;
    // Makes this context current on the calling thread again (after another was made current).
    virtual void make_current() = 0;

    std::string renderer_string() const; // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version_string() const;  // GL_VERSION
    std::string vendor_string() const;   // GL_VENDOR
    const ContextDesc& desc() const { return desc_; }

protected:
    Context(const ContextDesc& desc, bool headless) : desc_(desc), headless_(headless) {}
    ContextDesc desc_;
    bool headless_;
    bool close_requested_ = false;
    Input input_;
};

} // namespace penumbra::platform
