#include "penumbra/gpu/caps.hpp"

#include "penumbra/gpu/gl.hpp"

namespace penumbra::gpu {

bool has_extension(std::string_view name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* ext = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (ext && name == ext) return true;
    }
    return false;
}

} // namespace penumbra::gpu
