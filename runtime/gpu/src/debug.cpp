// KHR_debug callback → log, and the GL error counter tests watch.
#include "penumbra/gpu/debug.hpp"

#include "penumbra/core/log.hpp"

#include <atomic>
#include <string>

namespace penumbra::gpu {
namespace {
std::atomic<uint64_t> g_errors{0};
std::atomic<uint64_t> g_messages{0};

const char* type_name(GLenum t) {
    switch (t) {
    case GL_DEBUG_TYPE_ERROR:
        return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
        return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
        return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
        return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
        return "performance";
    case GL_DEBUG_TYPE_MARKER:
        return "marker";
    case GL_DEBUG_TYPE_PUSH_GROUP:
        return "push group";
    case GL_DEBUG_TYPE_POP_GROUP:
        return "pop group";
    default:
        return "other";
    }
}

const char* source_name(GLenum s) {
    switch (s) {
    case GL_DEBUG_SOURCE_API:
        return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
        return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
        return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
        return "third party";
    case GL_DEBUG_SOURCE_APPLICATION:
        return "application";
    default:
        return "other";
    }
}

void GLAD_API_PTR on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                             const GLchar* message, const void*) {
    ++g_messages;
    if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
    const std::string text = length >= 0 ? std::string(message, size_t(length)) : message;
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        // Mesa repeats every compile failure here with raw "0:12(5)" locations; ShaderLibrary
        // reports it (mapped to file:line) as a data error, so it is neither counted nor
        // logged above Debug.
        log::debug("gl", "{} {} #{}: {}", source_name(source), type_name(type), id, text);
    } else if (type == GL_DEBUG_TYPE_ERROR) {
        ++g_errors;
        log::error("gl", "{} {} #{}: {}", source_name(source), type_name(type), id, text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        log::warn("gl", "{} {} #{}: {}", source_name(source), type_name(type), id, text);
    } else {
        log::debug("gl", "{} {} #{}: {}", source_name(source), type_name(type), id, text);
    }
}
} // namespace

bool install_debug_output() {
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS); // the message arrives inside the offending call
    glDebugMessageCallback(&on_message, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    return (flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
}

uint64_t debug_error_count() {
    return g_errors.load();
}
uint64_t debug_message_count() {
    return g_messages.load();
}

std::string_view gl_error_name(GLenum e) {
    switch (e) {
    case GL_NO_ERROR:
        return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    default:
        return "unknown GL error";
    }
}

bool check_gl_error(const char* where) {
    bool clean = true;
    // glGetError keeps one flag per kind; a bounded loop guards against a lost context.
    for (int i = 0; i < 16; ++i) {
        const GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        clean = false;
        log::error("gl", "{}: {} ({:#x})", where ? where : "?", gl_error_name(e), e);
    }
    return clean;
}

void label(GLenum identifier, GLuint name, std::string_view text) {
    glObjectLabel(identifier, name, GLsizei(text.size()), text.data());
}

DebugGroup::DebugGroup(std::string_view name) {
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, GLsizei(name.size()), name.data());
}
DebugGroup::~DebugGroup() {
    glPopDebugGroup();
}

} // namespace penumbra::gpu
