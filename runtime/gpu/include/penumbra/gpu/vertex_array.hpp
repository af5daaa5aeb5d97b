// GL vertex array object (direct state access): attribute formats, buffer bindings, an index
// buffer. Core profile needs one bound even for attribute-less draws (full-screen triangles).
#pragma once

#include "penumbra/gpu/gl_object.hpp"

#include <cstddef>

namespace penumbra::gpu {

class Buffer;

class VertexArray {
public:
    VertexArray() = default;
    static VertexArray create();

    // A float attribute (integers converted, optionally normalized) read from `binding`.
    void attribute(GLuint location, GLuint binding, int components, GLenum type,
                   size_t relative_offset = 0, bool normalized = false);
    // An integer attribute (ivec/uvec in the shader: joint indices).
    void attribute_int(GLuint location, GLuint binding, int components, GLenum type,
                       size_t relative_offset = 0);
    void vertex_buffer(GLuint binding, const Buffer& buffer, size_t offset, size_t stride);
    void divisor(GLuint binding, GLuint divisor); // instancing
    void index_buffer(const Buffer& buffer);
    void bind() const;

    GLuint id() const { return name_.get(); }
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::delete_vertex_array> name_;
};

} // namespace penumbra::gpu
