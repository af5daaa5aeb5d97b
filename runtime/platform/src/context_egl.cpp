// Headless context: EGL on Mesa's surfaceless platform (no display, no window system), falling
// back to the EGL device platform (drivers without surfaceless, e.g. NVIDIA). No surface is
// created: the context is made current with EGL_NO_SURFACE and renders into FBOs.
#include "backends.hpp"
#include "penumbra/core/log.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <glad/gl.h>

#include <cstring>
#include <string_view>

namespace penumbra::platform::detail {
namespace {

const char* egl_error_name(EGLint e) {
    switch (e) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default:
        return "unknown EGL error";
    }
}

bool has_extension(const char* list, std::string_view ext) {
    if (!list) return false;
    std::string_view s(list);
    size_t pos = 0;
    while ((pos = s.find(ext, pos)) != std::string_view::npos) {
        const size_t end = pos + ext.size();
        const bool starts = pos == 0 || s[pos - 1] == ' ';
        const bool ends = end == s.size() || s[end] == ' ';
        if (starts && ends) return true;
        pos = end;
    }
    return false;
}

void* egl_loader(const char* name) {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

class EglContext final : public Context {
public:
    EglContext(const ContextDesc& desc, EGLDisplay dpy, EGLContext ctx)
        : Context(desc, true), dpy_(dpy), ctx_(ctx) {}
    ~EglContext() override {
        if (eglGetCurrentContext() == ctx_)
            eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(dpy_, ctx_);
    }
    glm::ivec2 framebuffer_size() const override { return {desc_.width, desc_.height}; }
    void poll_events() override { input_.begin_frame(); }
    void swap_buffers() override {}
    void set_vsync(bool) override {}
    void set_fullscreen(bool) override {}
    bool fullscreen() const override { return false; }
    GLFWwindow* glfw_window() const override { return nullptr; }
    void make_current() override { eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_); }

private:
    EGLDisplay dpy_;
    EGLContext ctx_;
};

Error unavailable(std::string_view what) {
    return Error::make(Errc::ContextUnavailable,
                       "headless EGL context unavailable: {} (EGL error {}); is Mesa's EGL "
                       "(libegl-mesa0) installed?",
                       what, egl_error_name(eglGetError()));
}

// The surfaceless Mesa display, else the first EGL device.
EGLDisplay open_display(std::string& platform) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) return EGL_NO_DISPLAY;
    if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d =
            get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY) {
            platform = "surfaceless";
            return d;
        }
    }
    if (has_extension(client, "EGL_EXT_platform_device")) {
        auto query_devices =
            reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (query_devices && query_devices(8, devices, &count) && count > 0) {
            EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            if (d != EGL_NO_DISPLAY) {
                platform = "device";
                return d;
            }
        }
    }
    return EGL_NO_DISPLAY;
}

} // namespace

Result<std::unique_ptr<Context>> create_egl_context(const ContextDesc& desc) {
    std::string platform;
    EGLDisplay dpy = open_display(platform);
    if (dpy == EGL_NO_DISPLAY)
        return unavailable("neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device "
                           "gave a display");
    EGLint major = 0, minor = 0;
    // The display is a process singleton, initialized once and never terminated (why:
    // runtime/platform/README.md, "The EGL display is never terminated").
    if (!eglInitialize(dpy, &major, &minor)) return unavailable("eglInitialize failed");
    auto fail = [&](std::string_view what) { return unavailable(what); };
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");
    const char* exts = eglQueryString(dpy, EGL_EXTENSIONS);
    if (!has_extension(exts, "EGL_KHR_surfaceless_context"))
        return fail("the display lacks EGL_KHR_surfaceless_context");

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(exts, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(dpy, want, &config, 1, &n) || n < 1)
            return fail("no EGL config renders OpenGL");
    }

    const bool egl15 = major > 1 || (major == 1 && minor >= 5);
    EGLint attribs[16];
    int i = 0;
    attribs[i++] = EGL_CONTEXT_MAJOR_VERSION;
    attribs[i++] = 4;
    attribs[i++] = EGL_CONTEXT_MINOR_VERSION;
    attribs[i++] = 5;
    attribs[i++] = EGL_CONTEXT_OPENGL_PROFILE_MASK;
    attribs[i++] = EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
    if (desc.debug) {
        if (egl15) {
            attribs[i++] = EGL_CONTEXT_OPENGL_DEBUG;
            attribs[i++] = EGL_TRUE;
        } else {
            attribs[i++] = EGL_CONTEXT_FLAGS_KHR;
            attribs[i++] = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;
        }
    }
    attribs[i++] = EGL_NONE;
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) return fail("eglCreateContext for OpenGL 4.5 core failed");
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        eglDestroyContext(dpy, ctx);
        return fail("eglMakeCurrent without a surface failed");
    }
    auto context = std::make_unique<EglContext>(desc, dpy, ctx);
    const std::string what = "headless EGL (" + platform + ")";
    if (Status s = load_gl(&egl_loader, what.c_str()); !s) return s.error();
    return std::unique_ptr<Context>(std::move(context));
}

} // namespace penumbra::platform::detail
