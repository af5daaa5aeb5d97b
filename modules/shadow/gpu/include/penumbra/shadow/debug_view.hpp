// Debug views of what the shadow system built this frame [STYLE: see the invisible]: every
// wedge hull as a wireframe (one colour per light) and the silhouette edges. An OverlayPass, so
// the renderer draws it after shading; switch each part on or off at run time.
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/frame.hpp"

namespace penumbra::shadow {

struct DebugViewOptions {
    bool wedges = true;      // hull wireframes (finite parts; faces at infinity are clipped)
    bool silhouettes = true; // silhouette edges, bright
};

class ShadowDebugView : public render::OverlayPass {
public:
    explicit ShadowDebugView(const FrameShadows& frame) : frame_(frame) {}
    std::string_view name() const override { return "shadow_debug"; }
    void execute(render::FrameContext& ctx) override;
    DebugViewOptions& options() { return options_; }

private:
    const FrameShadows& frame_;
    DebugViewOptions options_;
    gpu::ProgramHandle program_;
    bool failed_ = false;
    gpu::Buffer lines_;
    gpu::VertexArray vao_;
    std::vector<glm::vec4> scratch_;
};

} // namespace penumbra::shadow
