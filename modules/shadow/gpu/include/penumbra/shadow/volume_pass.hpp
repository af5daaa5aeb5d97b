// Hard stencil shadow volumes [§3] from each light's centre, as a method of their own and as the
// reference the radius-0 wedges must equal. Z-fail with both caps (Everitt & Kilgard): back faces
// increment and front faces decrement where they fail the depth test, which is correct wherever
// the camera is, and the infinite far plane keeps the far cap. ShadowSystem builds the volumes
// closed and wound outwards (side quads against their caps; tested). A pixel is lit
// for light k when its count is 0. Results go to the same LI layers the wedges use (255 lit, 0
// shadowed; the mix layer sums 255/n per lit light), so the shading pass does not know which method
// ran.
#pragma once

#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <vector>

namespace penumbra::shadow {

class VolumeLiPass : public render::VisibilityPass {
public:
    // Both outlive the pass (the ShadowSystem's frame() and li()).
    VolumeLiPass(const FrameShadows& frame, const LiSettings& li) : frame_(frame), li_(li) {}
    std::string_view name() const override { return "hard"; }
    render::VisibilityMode mode() const override;
    void execute(render::FrameContext& ctx) override;

private:
    const FrameShadows& frame_;
    const LiSettings& li_;
    gpu::ProgramHandle volume_program_, constant_program_;
    bool failed_ = false;
    gpu::Buffer vertices_;
    gpu::VertexArray vao_, empty_vao_;
};

} // namespace penumbra::shadow
