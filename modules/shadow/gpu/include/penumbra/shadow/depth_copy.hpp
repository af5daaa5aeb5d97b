// The scene depth for passes whose fragments read it while the same depth buffer depth-tests
// them: a sampled copy (a depth blit, since glCopyImageSubData of depth-stencil images is not
// dependable on every driver) bound at texture unit 2. A pass that asks for it (fetch(true))
// instead has its fragments read the depth buffer itself where the driver has
// GL_ARM_shader_framebuffer_fetch_depth_stencil (gl_LastFragDepthARM,
// content/shaders/shadow/scene_depth.glsl): no copy and no texture fetch, at the price of late
// depth tests (the extension forbids early ones).
#pragma once

#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/render/render_pass.hpp"

#include <optional>
#include <string>

namespace penumbra::shadow {

// The extension that lets a fragment read the depth buffer it is tested against.
inline constexpr const char* kDepthFetchExtension = "GL_ARM_shader_framebuffer_fetch_depth_stencil";

class DepthCopy {
public:
    // Whether fragments fetch the depth (asked of the current context once), given `want`.
    bool fetch(bool want);
    // After a fetching program failed to build: the copy from now on.
    void refuse_fetch() { supported_ = false; }
    // The copy of ctx.depth (through the LI framebuffer it is attached to), resized as needed,
    // bound at unit 2; nothing in fetch mode.
    void update(render::FrameContext& ctx, bool fetch);
    const gpu::Texture& texture() const { return copy_; }

private:
    std::optional<bool> supported_;
    gpu::Texture copy_;
    gpu::Framebuffer fbo_;
};

// The define a program reading the scene depth compiles with (scene_depth.glsl).
std::string scene_depth_define(bool fetch);

} // namespace penumbra::shadow
