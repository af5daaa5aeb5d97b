// GL buffer object with immutable storage (glNamedBufferStorage, direct state access).
// update() needs GL_DYNAMIC_STORAGE_BIT, which is the default flag; persistent mapping is
// available through map_range() with the matching flags.
#pragma once

#include "penumbra/gpu/gl_object.hpp"

#include <cstddef>
#include <span>

namespace penumbra::gpu {

class Buffer {
public:
    Buffer() = default; // empty (id 0)
    // bytes > 0; data may be null (contents undefined). flags: glNamedBufferStorage flags.
    static Buffer create(size_t bytes, const void* data = nullptr,
                         GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
    template <class T>
    static Buffer create(std::span<const T> data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT) {
        return create(data.size_bytes(), data.data(), flags);
    }

    // Copies bytes to [offset, offset + bytes.size()); must fit and the buffer must be dynamic.
    void update(size_t offset, std::span<const std::byte> bytes);
    template <class T>
    void update(size_t offset, std::span<const T> data) {
        update(offset, std::as_bytes(data));
    }
    // Makes room for at least `bytes` (a new store, contents lost, grows by 1.5x). Returns true
    // when the store was replaced. For per-frame uploads whose size varies (wedges).
    bool ensure_capacity(size_t bytes);
    // glClearNamedBufferData to zero.
    void clear_zero();
    void* map_range(size_t offset, size_t length, GLbitfield access);
    void unmap();
    // Reads back [offset, offset + out.size()) (glGetNamedBufferSubData; stalls: tests, tools).
    void read(size_t offset, std::span<std::byte> out) const;

    void bind_base(GLenum target, GLuint index) const; // SSBO / UBO binding points
    void bind_range(GLenum target, GLuint index, size_t offset, size_t size) const;
    void bind(GLenum target) const; // e.g. GL_DRAW_INDIRECT_BUFFER

    GLuint id() const { return name_.get(); }
    size_t size() const { return size_; }
    GLbitfield flags() const { return flags_; }
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::delete_buffer> name_;
    size_t size_ = 0;
    GLbitfield flags_ = 0;
};

} // namespace penumbra::gpu
