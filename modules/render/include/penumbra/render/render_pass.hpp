// The renderer's pass interface. The shadow module plugs its light-intensity (LI) pass in here
// (DESIGN: the renderer exposes passes; shadows plug in, not the reverse). A VisibilityPass runs
// after the depth pre-pass and before shading and writes LI values (255 = lit) into the
// renderer's LI array: layer k for light k, layer kMixLayer for the 255/n mix.
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/pass_timer.hpp"
#include "penumbra/gpu/shader_library.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/render/frame_uniforms.hpp"
#include "penumbra/render/gpu_scene.hpp"
#include "penumbra/scene/camera.hpp"
#include "penumbra/scene/lights.hpp"

#include <span>
#include <string_view>

namespace penumbra::render {

struct FrameContext {
    const scene::CameraView& camera;
    std::span<const scene::FrameLight> lights; // scene::frame_lights: file order, radius scaled
    const gpu::Texture& depth;                 // D32F, reversed-Z (1 near, 0 far / empty)
    const gpu::Buffer& frame_ubo;              // FrameUniforms, bound at 0
    gpu::Texture& li;                          // R32F array, kLiLayers layers, viewport-sized
    std::span<gpu::Framebuffer> li_fbos; // one per LI layer: that layer as colour 0 + the depth
    gpu::PassTimer& timer;
    gpu::ShaderLibrary& shaders;
    const GpuScene& scene;
};

class VisibilityPass {
public:
    virtual ~VisibilityPass() = default;
    virtual std::string_view name() const = 0;
    // What the shading pass should read from the LI array this frame.
    virtual VisibilityMode mode() const = 0;
    virtual void execute(FrameContext& ctx) = 0;
};

// Drawn after shading into the frame's colour target (sRGB encoding on, depth test against the
// scene, no depth writes): debug views such as wedge wireframes and silhouettes.
class OverlayPass {
public:
    virtual ~OverlayPass() = default;
    virtual std::string_view name() const = 0;
    virtual void execute(FrameContext& ctx) = 0;
};

} // namespace penumbra::render
