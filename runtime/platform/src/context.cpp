// Context: picks the back end and answers the GL strings.
#include "backends.hpp"
#include "penumbra/core/log.hpp"

#include <glad/gl.h>

namespace penumbra::platform {
namespace {
std::string gl_string(GLenum what) {
    if (!glad_glGetString) return {};
    const auto* s = reinterpret_cast<const char*>(glGetString(what));
    return s ? s : "";
}
} // namespace

Result<std::unique_ptr<Context>> Context::create(const ContextDesc& desc) {
    if (desc.width <= 0 || desc.height <= 0)
        return Error::make(Errc::InvalidArgument, "context size {}x{} must be positive", desc.width,
                           desc.height);
    auto ctx = desc.headless ? detail::create_egl_context(desc) : detail::create_glfw_context(desc);
    if (ctx)
        log::info("platform", "{} context: {} | {}", desc.headless ? "headless EGL" : "GLFW window",
                  (*ctx)->renderer_string(), (*ctx)->version_string());
    return ctx;
}

Context::~Context() = default;

bool Context::should_close() const {
    return close_requested_;
}
void Context::request_close() {
    close_requested_ = true;
}

std::string Context::renderer_string() const {
    return gl_string(GL_RENDERER);
}
std::string Context::version_string() const {
    return gl_string(GL_VERSION);
}
std::string Context::vendor_string() const {
    return gl_string(GL_VENDOR);
}

namespace detail {

Status load_gl(void* (*loader)(const char*), const char* what) {
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
    if (version == 0)
        return Error::make(Errc::ContextUnavailable,
                           "{}: could not load OpenGL entry points (glad)", what);
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major * 10 + minor < 45)
        return Error::make(Errc::ContextUnavailable,
                           "{}: got OpenGL {}.{}, need 4.5 core (renderer: {})", what, major, minor,
                           gl_string(GL_RENDERER));
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    if (!(profile & GL_CONTEXT_CORE_PROFILE_BIT))
        return Error::make(Errc::ContextUnavailable, "{}: the context is not a core profile", what);
    return {};
}

} // namespace detail
} // namespace penumbra::platform
