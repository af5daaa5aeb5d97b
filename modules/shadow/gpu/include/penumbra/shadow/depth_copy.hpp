// A sampled copy of the scene depth for passes whose fragments read the depth while the same
// depth buffer depth-tests them (no feedback loop). A depth blit, since glCopyImageSubData of
// depth-stencil images is not dependable on every driver.
#pragma once

#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/render/render_pass.hpp"

namespace penumbra::shadow {

class DepthCopy {
public:
    // Copies ctx.depth (through the LI framebuffer it is attached to), resizing as needed.
    void update(render::FrameContext& ctx);
    const gpu::Texture& texture() const { return copy_; }

private:
    gpu::Texture copy_;
    gpu::Framebuffer fbo_;
};

} // namespace penumbra::shadow
