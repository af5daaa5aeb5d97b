// Heckbert/Herf accumulation: the in-engine reference for soft shadows. Per light, N hard shadow
// renderings (stencil shadow volumes, point_volume.hpp) from points spread evenly over the part
// of the light sphere the scene can see (light_samples.hpp), each lit pixel adding the solid angle
// its sample's patch subtends from the pixel's surface point; a resolve divides by the total, so
// the result is the fraction of the light sphere's solid angle visible (DESIGN). Written into the
// same LI layers as the wedges (layer k = light k, the mix layer sums 255/n per light), so
// Renderer::read_li and --dump-li work unchanged. Slow by design (N × volumes + full-screen).
#pragma once

#include "penumbra/core/limits.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/gpu/buffer.hpp"
#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/scene/bounds.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/depth_copy.hpp"
#include "penumbra/shadow/li_settings.hpp"
#include "penumbra/shadow/method.hpp"

#include <glm/vec4.hpp>

#include <array>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

namespace penumbra::shadow {

struct HhOptions {
    uint32_t samples = 256; // per light, up to kMaxSamples; a radius-0 light takes 1
    LiMode li_mode = LiMode::Both;
    bool zpass_when_outside = true; // z-pass for samples whose volumes miss the eye (E&K)
    static constexpr uint32_t kMaxSamples = uint32_t(kMaxHhSamples);
};

struct HhStats {
    double cpu_volume_ms = 0.0; // silhouettes + volumes for every sample, CPU
    uint32_t samples = 0, zfail_samples = 0;
    size_t volume_vertices = 0; // summed over samples
};

class HeckbertHerfPass : public render::VisibilityPass {
public:
    // Casters are the renderer's meshes with casts_shadows (GpuScene), read back when changed.
    explicit HeckbertHerfPass(HhOptions options = {});
    ~HeckbertHerfPass() override;
    std::string_view name() const override { return "hh"; }
    render::VisibilityMode mode() const override;
    void execute(render::FrameContext& ctx) override;

    HhOptions& options() { return options_; }
    const HhStats& stats() const { return stats_; }

private:
    struct Caster;
    bool ensure_resources(render::FrameContext& ctx);
    void sync_casters(const render::GpuScene& scene);
    // Sample i's volumes of every caster into soup_ and the VBO; true when the eye is inside one
    // of them (z-fail needed).
    bool upload_sample_volumes(glm::vec3 sample, glm::vec3 eye);
    // Light k's samples accumulated into layer k of accum_; its samples appended to `packed`.
    void accumulate_light(render::FrameContext& ctx, size_t k, std::vector<glm::vec4>& packed);
    // The accumulated layers divided by their totals into the LI layers (and the 255/n mix).
    void resolve(render::FrameContext& ctx, std::span<const int> first, std::span<const int> count);

    HhOptions options_;
    HhStats stats_;
    std::unordered_map<ecs::Entity, std::unique_ptr<Caster>> casters_;
    gpu::ProgramHandle volume_program_, accumulate_program_, resolve_program_;
    bool failed_ = false;
    gpu::Texture accum_;
    DepthCopy depth_copy_;
    std::array<gpu::Framebuffer, penumbra::limits::kMaxLights>
        accum_fbos_; // layer k of accum_ + the scene depth-stencil
    gpu::Buffer vertices_, samples_;
    gpu::VertexArray vao_, empty_vao_;
    std::vector<glm::vec4> soup_;
    scene::Aabb bounds_; // every mesh this frame: which part of each light can matter
};

} // namespace penumbra::shadow
