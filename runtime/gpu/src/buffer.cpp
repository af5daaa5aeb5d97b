// Buffer: immutable storage through DSA; checks are contract checks (sizes are the caller's).
#include "penumbra/gpu/buffer.hpp"

#include "penumbra/core/check.hpp"

namespace penumbra::gpu {

Buffer Buffer::create(size_t bytes, const void* data, GLbitfield flags) {
    PENUMBRA_CHECK(bytes > 0, "a buffer needs at least one byte");
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, GLsizeiptr(bytes), data, flags);
    Buffer b;
    b.name_ = GlName<detail::delete_buffer>(id);
    b.size_ = bytes;
    b.flags_ = flags;
    return b;
}

void Buffer::update(size_t offset, std::span<const std::byte> bytes) {
    PENUMBRA_CHECK(name_, "update of an empty buffer");
    PENUMBRA_CHECK(flags_ & GL_DYNAMIC_STORAGE_BIT, "update needs GL_DYNAMIC_STORAGE_BIT");
    PENUMBRA_CHECK(offset <= size_ && bytes.size() <= size_ - offset, "update past the end");
    if (bytes.empty()) return;
    glNamedBufferSubData(name_.get(), GLintptr(offset), GLsizeiptr(bytes.size()), bytes.data());
}

bool Buffer::ensure_capacity(size_t bytes) {
    if (name_ && bytes <= size_) return false;
    const size_t grown = std::max(bytes, size_ + size_ / 2);
    const GLbitfield flags = name_ ? flags_ : GLbitfield(GL_DYNAMIC_STORAGE_BIT);
    *this = create(std::max<size_t>(grown, 1), nullptr, flags);
    return true;
}

void Buffer::clear_zero() {
    PENUMBRA_CHECK(name_, "clear of an empty buffer");
    glClearNamedBufferData(name_.get(), GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE, nullptr);
}

void* Buffer::map_range(size_t offset, size_t length, GLbitfield access) {
    PENUMBRA_CHECK(name_, "map of an empty buffer");
    PENUMBRA_CHECK(offset <= size_ && length <= size_ - offset, "map past the end");
    return glMapNamedBufferRange(name_.get(), GLintptr(offset), GLsizeiptr(length), access);
}

void Buffer::unmap() {
    glUnmapNamedBuffer(name_.get());
}

void Buffer::read(size_t offset, std::span<std::byte> out) const {
    PENUMBRA_CHECK(name_, "read of an empty buffer");
    PENUMBRA_CHECK(offset <= size_ && out.size() <= size_ - offset, "read past the end");
    glGetNamedBufferSubData(name_.get(), GLintptr(offset), GLsizeiptr(out.size()), out.data());
}

void Buffer::bind_base(GLenum target, GLuint index) const {
    glBindBufferBase(target, index, name_.get());
}
void Buffer::bind_range(GLenum target, GLuint index, size_t offset, size_t size) const {
    PENUMBRA_CHECK(offset <= size_ && size <= size_ - offset, "bind_range past the end");
    glBindBufferRange(target, index, name_.get(), GLintptr(offset), GLsizeiptr(size));
}
void Buffer::bind(GLenum target) const {
    glBindBuffer(target, name_.get());
}

} // namespace penumbra::gpu
