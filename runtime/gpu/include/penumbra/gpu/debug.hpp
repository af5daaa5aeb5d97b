// KHR_debug routing: GL debug messages go to the log on channel "gl" (errors at Error level,
// warnings at Warn, notifications at Debug), synchronously so a message arrives inside the call
// that caused it. debug_error_count() counts messages of type GL_DEBUG_TYPE_ERROR, so a test
// fixture can fail a test whose GL calls produced errors. Messages from the shader compiler
// (source GL_DEBUG_SOURCE_SHADER_COMPILER) are logged at Debug and not counted: a shader that
// fails to compile is a data error, reported by ShaderLibrary with file:line. check_gl_error()
// drains glGetError for code paths without a debug context.
#pragma once

#include "penumbra/gpu/gl.hpp"

#include <cstdint>
#include <string_view>

namespace penumbra::gpu {

// Enables GL_DEBUG_OUTPUT(_SYNCHRONOUS) and installs the callback on the current context.
// Returns false when the context is not a debug context (messages may still flow).
bool install_debug_output();
// Messages of type GL_DEBUG_TYPE_ERROR seen since start-up (all contexts).
uint64_t debug_error_count();
// All messages by severity, for tests.
uint64_t debug_message_count();

// Drains glGetError; logs each error with `where` at Error level. True when there was none.
bool check_gl_error(const char* where);
std::string_view gl_error_name(GLenum error);

// Names an object for debuggers and debug messages (glObjectLabel).
void label(GLenum identifier, GLuint name, std::string_view text);

// RAII debug group (glPushDebugGroup / glPopDebugGroup) around a pass.
class DebugGroup {
public:
    explicit DebugGroup(std::string_view name);
    ~DebugGroup();
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

} // namespace penumbra::gpu
