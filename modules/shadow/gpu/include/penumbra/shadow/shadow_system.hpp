// The shadow module's per-frame driver over the ECS: for every caster (WorldGeometry with
// casts_shadows) it keeps the mesh adjacency (rebuilt when the topology changes), and each frame,
// for every light, finds silhouettes from the deformed positions, builds the penumbra wedges and
// the light's LI value at the camera, all on the job system (casters × lights in parallel). The
// result is one FrameShadows of GPU-ready arrays that the LI pass uploads as they are. No GL here.
#pragma once

#include "penumbra/core/jobs.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/silhouette.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <unordered_map>
#include <vector>

namespace penumbra::shadow {

enum class LiMode {
    Mix,      // the paper's single buffer, each light × 255/n [§7]
    PerLight, // one LI layer per light
    Both,     // both (LI dumps, comparisons)
};

struct ShadowSettings {
    bool enabled = true;
    LiMode li_mode = LiMode::PerLight;
    bool falloff = false; // s' = 3s^2 - 2s^3 [§4.2]
    bool round_li = true; // add round(k * (s_i - s_f)) as the paper's integer buffer does
    bool parallel = true; // casters × lights on the job system
    WedgeOptions wedges;
    AdjacencyOptions adjacency;
    float radius_scale = 1.0f;  // multiplies every light's radius (debug UI slider)
    bool build_wedges = true;   // penumbra wedges (the product)
    bool build_volumes = false; // hard stencil shadow volumes from each light's centre (reference)
};

// Per light: where its wedges and hull triangles are in the frame arrays.
struct LightShadowRange {
    ShadowLight light;
    uint32_t wedge_first = 0, wedge_count = 0;
    uint32_t far_first = 0, far_count = 0;       // indices: hulls rasterized front faces, z-tested
    uint32_t near_first = 0, near_count = 0;     // indices: hulls near the camera, back faces
    uint32_t volume_first = 0, volume_count = 0; // hard shadow volume triangles (z-fail, capped)
    float eye_li = 1.0f; // LI at the camera (unclamped), the LI buffer's clear value
    WedgeStats stats;
    uint32_t silhouette_edges = 0;
};

struct FrameShadows {
    std::vector<GpuWedge> wedges;         // every light's, concatenated
    std::vector<GpuWedgeVertex> vertices; // hull vertices, each wedge's own, wedge indices global
    // Hull triangles into `vertices`, three per triangle. Indexed, so the LI pass shades each
    // hull vertex once (its vertex shader fetches the wedge for the fragments: the costly part).
    std::vector<uint32_t> indices;
    std::vector<LightShadowRange> lights; // in file order
    // Hard shadow volumes: silhouette quads extruded to infinity (w = 0) plus both caps, wound
    // counter-clockwise seen from outside the volume (Everitt & Kilgard z-fail).
    std::vector<glm::vec4> volume_vertices;
    std::vector<glm::vec3> silhouette_lines; // 2 points per silhouette edge (debug view)
    glm::vec3 eye{0.0f};
};

struct ShadowTimings {
    double adjacency_ms = 0.0;  // topology changes only
    double silhouette_ms = 0.0; // facing + edges + loops, summed over jobs (CPU time)
    double wedge_ms = 0.0;      // wedge construction + hulls, summed over jobs
    double merge_ms = 0.0;      // packing into the frame arrays
    double wall_ms = 0.0;       // the whole update, wall clock
    uint32_t casters = 0, triangles = 0, silhouette_edges = 0, wedges = 0;
};

class ShadowSystem {
public:
    ShadowSystem();
    ~ShadowSystem();

    // Rebuilds this frame's wedges for every light. `near_radius` is the distance from the eye to
    // the near plane's corners: wedges whose hull comes that close to the eye are drawn with
    // back faces and no depth test.
    void update(ecs::Registry& reg, JobSystem& jobs, glm::vec3 eye, float near_radius);

    const FrameShadows& frame() const { return frame_; }
    const ShadowTimings& timings() const { return timings_; }
    ShadowSettings& settings() { return settings_; }
    const ShadowSettings& settings() const { return settings_; }

    // The fraction of light `light` (file order) that point p sees, from this frame's wedges:
    // the CPU query the game uses (umbra 0, lit 1).
    float visibility(size_t light, glm::vec3 p) const;

private:
    struct Caster;
    struct PairWork;
    std::unordered_map<ecs::Entity, std::unique_ptr<Caster>> casters_;
    std::vector<std::unique_ptr<PairWork>> pairs_;
    ShadowSettings settings_;
    FrameShadows frame_;
    ShadowTimings timings_;
    std::vector<uint8_t> near_flags_; // per-frame scratch, kept so a steady frame allocates nothing
    std::vector<uint32_t> vertex_base_;
    size_t pair_casters_ = 0; // casters per light in this frame's pairs_ (0: none this frame)
};

} // namespace penumbra::shadow
