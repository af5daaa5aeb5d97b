// Framebuffer: DSA attachments; draw buffers track the attached colour indices.
#include "penumbra/gpu/framebuffer.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/gpu/texture.hpp"

#include <algorithm>

namespace penumbra::gpu {
namespace {
const char* status_name(GLenum s) {
    switch (s) {
    case GL_FRAMEBUFFER_UNDEFINED:
        return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
        return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
        return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
        return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
        return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    default:
        return "unknown framebuffer status";
    }
}
GLenum depth_point(const Texture& t) {
    return t.has_stencil() ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
}
} // namespace

Framebuffer Framebuffer::create() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    Framebuffer f;
    f.name_ = GlName<detail::delete_framebuffer>(id);
    return f;
}

void Framebuffer::note_size(const Texture& tex, int level) {
    w_ = std::max(1, tex.width() >> level);
    h_ = std::max(1, tex.height() >> level);
}

void Framebuffer::attach_color(int index, const Texture& tex, int level) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor, "colour attachment index out of range");
    PENUMBRA_CHECK(!tex.is_depth(), "attach_color needs a colour texture");
    glNamedFramebufferTexture(name_.get(), GLenum(GL_COLOR_ATTACHMENT0 + index), tex.id(), level);
    color_[size_t(index)] = true;
    note_size(tex, level);
    update_draw_buffers();
}

void Framebuffer::attach_color_layer(int index, const Texture& tex, int layer, int level) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor, "colour attachment index out of range");
    PENUMBRA_CHECK(layer >= 0 && layer < tex.layers(), "layer out of range");
    glNamedFramebufferTextureLayer(name_.get(), GLenum(GL_COLOR_ATTACHMENT0 + index), tex.id(),
                                   level, layer);
    color_[size_t(index)] = true;
    note_size(tex, level);
    update_draw_buffers();
}

void Framebuffer::detach_color(int index) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor, "colour attachment index out of range");
    glNamedFramebufferTexture(name_.get(), GLenum(GL_COLOR_ATTACHMENT0 + index), 0, 0);
    color_[size_t(index)] = false;
    update_draw_buffers();
}

void Framebuffer::attach_depth(const Texture& tex, int level) {
    PENUMBRA_CHECK(tex.is_depth(), "attach_depth needs a depth texture");
    glNamedFramebufferTexture(name_.get(), depth_point(tex), tex.id(), level);
    note_size(tex, level);
}

void Framebuffer::attach_depth_layer(const Texture& tex, int layer, int level) {
    PENUMBRA_CHECK(tex.is_depth(), "attach_depth_layer needs a depth texture");
    PENUMBRA_CHECK(layer >= 0 && layer < tex.layers(), "layer out of range");
    glNamedFramebufferTextureLayer(name_.get(), depth_point(tex), tex.id(), level, layer);
    note_size(tex, level);
}

void Framebuffer::update_draw_buffers() {
    GLenum bufs[kMaxColor];
    int n = 0;
    for (int i = 0; i < kMaxColor; ++i)
        if (color_[size_t(i)]) n = i + 1;
    for (int i = 0; i < n; ++i)
        bufs[i] = color_[size_t(i)] ? GLenum(GL_COLOR_ATTACHMENT0 + i) : GLenum(GL_NONE);
    if (n == 0) {
        glNamedFramebufferDrawBuffer(name_.get(), GL_NONE); // depth-only pass
        glNamedFramebufferReadBuffer(name_.get(), GL_NONE);
    } else {
        glNamedFramebufferDrawBuffers(name_.get(), n, bufs);
        for (int i = 0; i < n; ++i)
            if (color_[size_t(i)]) {
                glNamedFramebufferReadBuffer(name_.get(), GLenum(GL_COLOR_ATTACHMENT0 + i));
                break;
            }
    }
}

Status Framebuffer::check() const {
    PENUMBRA_CHECK(name_, "check of an empty framebuffer");
    const GLenum s = glCheckNamedFramebufferStatus(name_.get(), GL_DRAW_FRAMEBUFFER);
    if (s == GL_FRAMEBUFFER_COMPLETE) return {};
    return Error::make(Errc::GpuError, "framebuffer {} is incomplete: {} ({:#x})", name_.get(),
                       status_name(s), s);
}

void Framebuffer::bind(GLenum target) const {
    glBindFramebuffer(target, name_.get());
}
void Framebuffer::bind_default(GLenum target) {
    glBindFramebuffer(target, 0);
}
void Framebuffer::bind_and_viewport() const {
    bind();
    glViewport(0, 0, w_, h_);
}

void Framebuffer::clear_color(int index, glm::vec4 v) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor && color_[size_t(index)],
                   "clear of an unattached colour index");
    glClearNamedFramebufferfv(name_.get(), GL_COLOR, index, &v.x);
}
void Framebuffer::clear_color_int(int index, glm::ivec4 v) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor && color_[size_t(index)],
                   "clear of an unattached colour index");
    glClearNamedFramebufferiv(name_.get(), GL_COLOR, index, &v.x);
}
void Framebuffer::clear_color_uint(int index, glm::uvec4 v) {
    PENUMBRA_CHECK(index >= 0 && index < kMaxColor && color_[size_t(index)],
                   "clear of an unattached colour index");
    glClearNamedFramebufferuiv(name_.get(), GL_COLOR, index, &v.x);
}
void Framebuffer::clear_depth(float depth) {
    glClearNamedFramebufferfv(name_.get(), GL_DEPTH, 0, &depth);
}
void Framebuffer::clear_depth_stencil(float depth, int stencil) {
    glClearNamedFramebufferfi(name_.get(), GL_DEPTH_STENCIL, 0, depth, stencil);
}

void Framebuffer::read_pixels(int index, int x, int y, int w, int h, GLenum format, GLenum type,
                              void* out) const {
    PENUMBRA_CHECK(index == -1 || (index >= 0 && index < kMaxColor && color_[size_t(index)]),
                   "read of an unattached colour index");
    PENUMBRA_CHECK(out != nullptr, "read_pixels needs memory");
    GLint prev = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &prev);
    if (index >= 0) glNamedFramebufferReadBuffer(name_.get(), GLenum(GL_COLOR_ATTACHMENT0 + index));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, name_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, format, type, out);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(prev));
}

} // namespace penumbra::gpu
