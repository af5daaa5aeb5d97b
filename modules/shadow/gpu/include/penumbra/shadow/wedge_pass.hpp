// The GPU half of the penumbra wedges [§4]: a render::VisibilityPass that uploads the frame's
// wedges (SSBO) and hull triangles (VBO) and, per light, rasterizes them into the renderer's LI
// array with additive blending. The LI layer is cleared to 255·LI(eye) (the camera may be in a
// penumbra or umbra: no capping, [§8]); each fragment adds round(k·(s_i − s_f)) for the segment
// eye → scene point, clipped analytically against its wedge. Hulls near the camera are drawn
// with back faces and no depth test (their front faces may be behind the eye or clipped by the
// near plane), the rest with front faces against the depth pre-pass. In LiMode::Both each light's
// wedges are rasterized once into two targets: its own layer (x255) and the mix (x255/n).
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/depth_copy.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <array>

namespace penumbra::shadow {

// Fill switches of the LI pass (README "Fill switches"). None but the raster_only diagnostic
// changes what a pixel adds up to beyond float rounding; each changes how much of the heavy
// shader runs, or what it costs.
struct WedgePassOptions {
    // The hard part apart: the quads' crossings counted by rasterizing FrameShadows'
    // quad_vertices with a constant shader (±k, z-pass against the scene, depth clamp), the wedge
    // shader adding only the correction s − h, which is 0 (discarded) outside its wedge.
    bool split_hard = false;
    // With split_hard: the wedge shader runs only where a hull's back face lies behind the scene
    // point (marked in the stencil by a trivial pass), §5's depth-bounds culling in stencil form.
    bool gate = false;
    // Fragments read the scene depth from the depth buffer itself where the driver allows it
    // (DepthCopy): no copy and no texture fetch, but late depth tests. Not with the gate, which
    // needs early stencil tests to save anything.
    bool depth_fetch = true;
    // Diagnostic, not a shadow: the hulls drawn as they are with a fragment shader that adds 0
    // and reads nothing, so a frame shows what rasterizing, testing and blending them costs
    // alone, the floor under the pass (`--sweep fill` value 5). It overrides split_hard and the
    // gate (no quads, no marking pass): the LI is the eye's everywhere.
    bool raster_only = false;
};

class WedgeLiPass : public render::VisibilityPass {
public:
    // Both outlive the pass (the ShadowSystem's frame() and li()).
    WedgeLiPass(const FrameShadows& frame, const LiSettings& li) : frame_(frame), li_(li) {}
    std::string_view name() const override { return "wedges"; }
    render::VisibilityMode mode() const override;
    void execute(render::FrameContext& ctx) override;
    double upload_ms() const { return upload_ms_; }
    WedgePassOptions& options() { return options_; }
    // Whether the last frame's program read the depth buffer itself (DepthCopy::fetch).
    bool depth_fetch() const { return fetch_; }

private:
    Status ensure_programs(gpu::ShaderLibrary& shaders);
    // Whether the quads count the hard part (raster_only draws no quads).
    bool split_hard() const { return options_.split_hard && !options_.raster_only; }
    void upload();                               // the frame's wedges, hull vertices, indices
    void draw_layers(render::FrameContext& ctx); // per light, mix or both, as li_.mode asks
    void draw_light(render::FrameContext& ctx, const LightShadowRange& r, float scale,
                    float mix_scale);

    const FrameShadows& frame_;
    const LiSettings& li_;
    gpu::ProgramHandle program_, quad_program_, gate_program_; // program_: this frame's variant
    // falloff | round << 1 | split_hard << 2 | depth fetch << 3 | raster_only << 4
    std::array<gpu::ProgramHandle, 32> programs_;
    bool fetch_ = false; // this frame's program reads the depth buffer (DepthCopy::fetch)
    WedgePassOptions options_;
    bool program_failed_ = false;
    gpu::Buffer wedges_, vertices_, indices_, quads_;
    gpu::VertexArray vao_, quad_vao_;
    DepthCopy depth_copy_;
    std::vector<gpu::Framebuffer> both_fbos_; // light k's layer + the mix layer (LiMode::Both)
    double upload_ms_ = 0.0;
};

} // namespace penumbra::shadow
