// A move-only owner of one GL object name. Each wrapper (Buffer, Texture, ...) holds one, so
// moves transfer ownership, moved-from objects hold 0 and destruction deletes exactly once.
#pragma once

#include "penumbra/gpu/gl.hpp"

#include <utility>

namespace penumbra::gpu {

template <void (*Delete)(GLuint)>
class GlName {
public:
    GlName() = default;
    explicit GlName(GLuint id) : id_(id) {}
    ~GlName() { reset(); }
    GlName(GlName&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    GlName& operator=(GlName&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    GlName(const GlName&) = delete;
    GlName& operator=(const GlName&) = delete;

    GLuint get() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }
    GLuint release() { return std::exchange(id_, 0); }

private:
    GLuint id_ = 0;
};

namespace detail {
void delete_buffer(GLuint id);
void delete_texture(GLuint id);
void delete_framebuffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_query(GLuint id);
void delete_program(GLuint id);
void delete_shader(GLuint id);
void delete_sampler(GLuint id);
} // namespace detail

} // namespace penumbra::gpu
