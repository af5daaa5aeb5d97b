// The exact method's GPU pass (exact.hpp is the model): per light, the hard count h from the
// light's centre by the edge wedges' quads (additive ±1 against the scene depth, cleared to the
// camera's count); then each pixel's list of the edges that matter there: the edges' influence
// hulls rasterized against the scene depth, each fragment whose point the edge can change
// pushing the edge onto the pixel's linked list (edges without a hull: their region's screen
// rectangle); then a full-screen resolve, gated by the stencil to the pixels with a list, that
// counts each light sample's depth complexity over the pixel's list. README.md ("Beyond the
// paper: exact") has the accumulations measured. Writes the same LI layers as every method:
// layer k = 255·V of light k, the mix layer the sum of 255/n·V (each light clamped on its own, no
// cross-light subtraction).
#pragma once

#include "penumbra/core/limits.hpp"
#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/query.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/depth_copy.hpp"
#include "penumbra/shadow/exact.hpp"
#include "penumbra/shadow/frame.hpp"
#include "penumbra/shadow/hull_faces.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <array>
#include <vector>

namespace penumbra::shadow {

// The samples and the closed form are LiSettings' (the point query reads them too).
// Diagnostic: how much of the pass runs, so that frames measure each stage's cost by difference
// (the flythrough's `--sweep exact-stages`). Anything but All leaves the LI wrong.
enum class ExactStages {
    All,        // hard count, lists, resolve
    NoResolve,  // hard count and lists; the layers stay cleared
    HullRaster, // hard count and the hulls rasterized with an empty shader: no lists
    HardCount,  // the hard count alone
};

struct ExactPassOptions {
    // List nodes to begin with; 0: 8 per pixel. The store grows after a frame that overflows it.
    uint32_t initial_nodes = 0;
    // The far hulls' faces the list pass draws (hull_faces.hpp): the same lists every way.
    HullFaces far_faces = HullFaces::Adaptive;
    ExactStages stages = ExactStages::All;
};

// Per frame: the pass's CPU time and how much its lists hold.
struct ExactPassStats {
    double upload_ms = 0.0;  // edges, quads, hulls
    size_t edges = 0;        // potential silhouette edges, every light
    uint32_t list_nodes = 0; // the largest light's (pixel, edge) pairs in the previous frame
    uint32_t back_faces = 0; // bit k: light k's far hulls drawn by their back faces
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
    void build_lists(render::FrameContext& ctx, const LightShadowRange& r, size_t k);
    bool far_faces_back(size_t k); // light k's far hulls by their back faces this frame
    void resolve(render::FrameContext& ctx, const LightShadowRange& r, gpu::Framebuffer& target,
                 float scale, float mix_scale);
    void ensure_targets(render::FrameContext& ctx);
    void check_list_overflow(); // the last frame's peak list size; grows the store after overflow

    const FrameShadows& frame_;
    const LiSettings& li_;
    ExactPassOptions options_;
    ExactPassStats stats_;
    gpu::ProgramHandle quad_program_, list_program_, resolve_program_, base_program_, mark_program_;
    gpu::ProgramHandle raster_program_; // the list pass's hulls with an empty shader (stages)
    int program_words_ = 0;             // the resolve's EXACT_WORDS
    bool program_failed_ = false;
    gpu::Buffer edges_, quads_, hull_vertices_, hull_indices_, unbounded_, nodes_;
    // Each light's node count, copied on the GPU after its list pass and read the next frame
    // (a copy instead of an atomic max in every list fragment).
    gpu::Buffer light_counts_;
    size_t counted_lights_ = 0;
    uint32_t node_capacity_ = 0, allocated_nodes_ = 0;
    gpu::VertexArray quad_vao_, hull_vao_, rect_vao_, empty_vao_;
    gpu::Buffer rects_;
    std::vector<GpuWedgeVertex> rect_vertices_; // unbounded edges' screen rectangles
    std::vector<uint32_t> everywhere_;          // edges no rectangle bounds (light-local)
    uint32_t everywhere_count_ = 0;
    gpu::Texture heads_;
    DepthCopy depth_copy_;
    gpu::Texture hard_;
    gpu::Framebuffer hard_fbo_;
    std::vector<gpu::Framebuffer> both_fbos_; // light k's layer + the mix layer (LiMode::Both)
    // Per light: the adaptive face choice and the occlusion query of its last measured draw.
    struct FaceProbe {
        HullFaceChooser chooser;
        gpu::Query samples;
        bool back = false;    // the faces `samples` measured
        bool pending = false; // issued, result not read yet
    };
    std::array<FaceProbe, penumbra::limits::kMaxLights> faces_;
};

} // namespace penumbra::shadow
