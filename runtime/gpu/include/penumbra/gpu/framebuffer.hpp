// GL framebuffer object (direct state access): colour textures or single layers of arrays, a
// depth (or depth-stencil) texture, completeness as a Status, typed clears and read-back.
// Draw buffers follow the attached colour indices automatically.
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/gpu/gl_object.hpp"

#include <glm/vec4.hpp>

#include <array>

namespace penumbra::gpu {

class Texture;

class Framebuffer {
public:
    static constexpr int kMaxColor = 8;

    Framebuffer() = default;
    static Framebuffer create();

    void attach_color(int index, const Texture& tex, int level = 0); // layered for arrays
    void attach_color_layer(int index, const Texture& tex, int layer, int level = 0);
    void detach_color(int index);
    // Depth or depth-stencil by the texture's format.
    void attach_depth(const Texture& tex, int level = 0);
    void attach_depth_layer(const Texture& tex, int layer, int level = 0);

    // GpuError naming the incompleteness reason (e.g. GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT).
    Status check() const;

    void bind(GLenum target = GL_FRAMEBUFFER) const;
    static void bind_default(GLenum target = GL_FRAMEBUFFER);
    // Binds and sets the viewport to the attachments' size.
    void bind_and_viewport() const;

    // Clears of one colour attachment by its sampled type (float, signed or unsigned integer).
    void clear_color(int index, glm::vec4 value);
    void clear_color_int(int index, glm::ivec4 value);
    void clear_color_uint(int index, glm::uvec4 value);
    void clear_depth(float depth = 1.0f);
    void clear_depth_stencil(float depth, int stencil);

    // glReadPixels of a colour attachment (or depth with index -1), rows bottom first as GL
    // gives them; `out` must hold w*h*pixel_size(format, type) bytes. Stalls.
    void read_pixels(int index, int x, int y, int w, int h, GLenum format, GLenum type,
                     void* out) const;

    GLuint id() const { return name_.get(); }
    int width() const { return w_; }
    int height() const { return h_; }
    explicit operator bool() const { return bool(name_); }

private:
    void update_draw_buffers();
    void note_size(const Texture& tex, int level);

    GlName<detail::delete_framebuffer> name_;
    std::array<bool, kMaxColor> color_{};
    int w_ = 0, h_ = 0;
};

} // namespace penumbra::gpu
