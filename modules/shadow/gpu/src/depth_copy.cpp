#include "penumbra/shadow/depth_copy.hpp"

#include "penumbra/gpu/caps.hpp"
#include "penumbra/gpu/gl.hpp"

#include <fmt/format.h>

namespace penumbra::shadow {

bool DepthCopy::fetch(bool want) {
    if (!want) return false;
    if (!supported_) supported_ = gpu::has_extension(kDepthFetchExtension);
    return *supported_;
}

void DepthCopy::update(render::FrameContext& ctx, bool fetch) {
    if (fetch) return;
    const int w = ctx.depth.width(), h = ctx.depth.height();
    if (!copy_ || copy_.width() != w || copy_.height() != h) {
        copy_ = gpu::Texture::create_2d(ctx.depth.internal_format(), w, h);
        copy_.set_filter(GL_NEAREST, GL_NEAREST);
        // A depth-stencil texture samples its depth only when asked to.
        glTextureParameteri(copy_.id(), GL_DEPTH_STENCIL_TEXTURE_MODE, GL_DEPTH_COMPONENT);
        fbo_ = gpu::Framebuffer::create();
        fbo_.attach_depth(copy_);
    }
    glBlitNamedFramebuffer(ctx.li_fbos[0].id(), fbo_.id(), 0, 0, w, h, 0, 0, w, h,
                           GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    copy_.bind(2);
}

std::string scene_depth_define(bool fetch) {
    return fmt::format("SCENE_DEPTH_FETCH {}", int(fetch));
}

} // namespace penumbra::shadow
