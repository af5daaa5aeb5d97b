// The exact method's GPU pass (exact.hpp is the model): per light, the hard count h from the
// light's centre by the edge wedges' quads (additive ±1 against the scene depth, cleared to the
// camera's count), then one full-screen resolve that walks the potential silhouette edges binned
// into the pixel's screen tile (bin_exact_edges, on the CPU) and counts each light sample's
// depth complexity. Writes the same LI layers as every method: layer k = 255·V of light k, the
// mix layer the sum of 255/n·V (each light clamped on its own, no cross-light subtraction).
#pragma once

#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/depth_copy.hpp"
#include "penumbra/shadow/exact.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <vector>

namespace penumbra::shadow {

// The samples and the closed form are LiSettings' (the point query reads them too).
struct ExactPassOptions {
    int tile = 16; // screen tile size of the edge bins, pixels
};

// Per frame: where the pass's CPU time went and how much work the bins hold.
struct ExactPassStats {
    double bin_ms = 0.0;     // binning, every light
    double upload_ms = 0.0;  // edges, quads, bins
    size_t edges = 0;        // potential silhouette edges, every light
    size_t bin_entries = 0;  // (tile, edge) pairs, every light
};

class ExactLiPass : public render::VisibilityPass {
public:
    // Both outlive the pass (the ShadowSystem's frame() and li()).
    ExactLiPass(const FrameShadows& frame, const LiSettings& li, ExactPassOptions options = {});
    std::string_view name() const override { return "exact"; }
    render::VisibilityMode mode() const override;
    void execute(render::FrameContext& ctx) override;
    ExactPassOptions& options() { return options_; }
    const ExactPassStats& stats() const { return stats_; }

private:
    Status ensure_programs(gpu::ShaderLibrary& shaders);
    void upload();
    void hard_count(render::FrameContext& ctx, const LightShadowRange& r);
    void resolve(render::FrameContext& ctx, const LightShadowRange& r, gpu::Framebuffer& target,
                 float scale, float mix_scale);

    const FrameShadows& frame_;
    const LiSettings& li_;
    ExactPassOptions options_;
    ExactPassStats stats_;
    gpu::ProgramHandle quad_program_, resolve_program_;
    bool program_failed_ = false;
    gpu::Buffer edges_, quads_, tile_first_, tile_items_, pattern_;
    int pattern_samples_ = 0;
    gpu::VertexArray quad_vao_, empty_vao_;
    DepthCopy depth_copy_;
    gpu::Texture hard_;
    gpu::Framebuffer hard_fbo_;
    std::vector<gpu::Framebuffer> both_fbos_; // light k's layer + the mix layer (LiMode::Both)
    ExactTiles tiles_;
};

} // namespace penumbra::shadow
