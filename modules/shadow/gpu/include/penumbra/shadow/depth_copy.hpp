// The scene depth for passes whose fragments read it while the same depth buffer depth-tests
// them. Where the driver has GL_ARM_shader_framebuffer_fetch_depth_stencil the fragment reads
// the depth buffer itself (gl_LastFragDepthARM, content/shaders/shadow/scene_depth.glsl): no
// copy and no texture fetch, at the price of late depth tests (the extension forbids early
// ones). Elsewhere, or with fetch off, a sampled copy (a depth blit, since glCopyImageSubData of
// depth-stencil images is not dependable on every driver) bound at texture unit 2.
#pragma once

#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/render/render_pass.hpp"

#include <optional>

namespace penumbra::shadow {

class DepthCopy {
public:
    // Whether fragments fetch the depth (asked of the current context once), given `want`.
    bool fetch(bool want);
    // The copy of ctx.depth (through the LI framebuffer it is attached to), resized as needed,
    // bound at unit 2; nothing in fetch mode.
    void update(render::FrameContext& ctx, bool fetch);
    // Binds the copy at unit 2 (after another pass's bindings); nothing in fetch mode.
    void bind(bool fetch) const;
    const gpu::Texture& texture() const { return copy_; }

private:
    std::optional<bool> supported_;
    gpu::Texture copy_;
    gpu::Framebuffer fbo_;
};

// The define a program reading the scene depth compiles with (scene_depth.glsl).
std::string scene_depth_define(bool fetch);

} // namespace penumbra::shadow
