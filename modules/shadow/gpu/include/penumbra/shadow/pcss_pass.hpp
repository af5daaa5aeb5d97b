// Percentage-closer soft shadows (Fernando 2005) with a cube shadow map per point light: what a
// game engine ships instead of wedges (Godot, Bevy, Filament). Per light, six 90° faces of
// linear distance to the light centre (a 6-layer array, the face picked from the major axis in
// the shader, so the lookup uses exactly the matrices that rendered it); per pixel a blocker
// search over a cone of directions around light → point, the penumbra width from the average
// blocker distance for the light's radius, w = r·(d_receiver − d_blocker)/d_blocker, then PCF over
// that cone. Same LI layers as the wedges (layer k, mix 255/n).
#pragma once

#include "penumbra/gpu/framebuffer.hpp"
#include "penumbra/gpu/texture.hpp"
#include "penumbra/gpu/vertex_array.hpp"
#include "penumbra/render/render_pass.hpp"
#include "penumbra/shadow/depth_copy.hpp"
#include "penumbra/shadow/li_settings.hpp"

#include <glm/mat4x4.hpp>

#include <array>

namespace penumbra::shadow {

struct PcssOptions {
    int map_size = 512;       // per cube face
    int blocker_samples = 32; // blocker-search taps
    int pcf_samples = 64;     // filter taps
    // Blocker search cone: atan(search_scale · r / d_receiver) (2 finds blockers down to a third
    // of the way to the receiver).
    float search_scale = 2.0f;
    float filter_scale = 1.0f; // × the physical penumbra half-width
    float bias = 0.04f;        // depth bias, fraction of the receiver's distance to the light
    float near = 0.02f;        // cube faces' near plane
    bool rotate = true;        // per-pixel rotation of the tap pattern (noise instead of bands)
    LiMode li_mode = LiMode::Both;
};

class PcssLiPass : public render::VisibilityPass {
public:
    explicit PcssLiPass(PcssOptions options = {}) : options_(options) {}
    std::string_view name() const override { return "pcss"; }
    render::VisibilityMode mode() const override;
    void execute(render::FrameContext& ctx) override;
    PcssOptions& options() { return options_; }

private:
    bool ensure_resources(render::FrameContext& ctx);

    PcssOptions options_;
    gpu::ProgramHandle cube_program_, filter_program_;
    bool failed_ = false;
    int size_ = 0;
    gpu::Texture distance_, depth_;
    DepthCopy depth_copy_;
    std::array<gpu::Framebuffer, 6> face_fbos_;
    gpu::VertexArray empty_vao_;
};

// The view-projection of cube face f (0..5: +X, −X, +Y, −Y, +Z, −Z) around `centre`.
glm::mat4 cube_face_view_proj(glm::vec3 centre, int face, float near, float far);

} // namespace penumbra::shadow
