// VertexArray: DSA attribute formats and bindings.
#include "penumbra/gpu/vertex_array.hpp"

#include "penumbra/gpu/buffer.hpp"

namespace penumbra::gpu {

VertexArray VertexArray::create() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    VertexArray v;
    v.name_ = GlName<detail::delete_vertex_array>(id);
    return v;
}

void VertexArray::attribute(GLuint location, GLuint binding, int components, GLenum type,
                            size_t relative_offset, bool normalized) {
    glEnableVertexArrayAttrib(name_.get(), location);
    glVertexArrayAttribFormat(name_.get(), location, components, type,
                              normalized ? GL_TRUE : GL_FALSE, GLuint(relative_offset));
    glVertexArrayAttribBinding(name_.get(), location, binding);
}

void VertexArray::attribute_int(GLuint location, GLuint binding, int components, GLenum type,
                                size_t relative_offset) {
    glEnableVertexArrayAttrib(name_.get(), location);
    glVertexArrayAttribIFormat(name_.get(), location, components, type, GLuint(relative_offset));
    glVertexArrayAttribBinding(name_.get(), location, binding);
}

void VertexArray::vertex_buffer(GLuint binding, const Buffer& buffer, size_t offset,
                                size_t stride) {
    glVertexArrayVertexBuffer(name_.get(), binding, buffer.id(), GLintptr(offset), GLsizei(stride));
}

void VertexArray::divisor(GLuint binding, GLuint d) {
    glVertexArrayBindingDivisor(name_.get(), binding, d);
}

void VertexArray::index_buffer(const Buffer& buffer) {
    glVertexArrayElementBuffer(name_.get(), buffer.id());
}

void VertexArray::bind() const {
    glBindVertexArray(name_.get());
}

} // namespace penumbra::gpu
