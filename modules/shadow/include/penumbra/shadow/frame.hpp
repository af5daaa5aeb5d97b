// One frame of the CPU shadow pipeline for several lights [§3, §4.1, §7]: per caster the
// triangle planes of its deformed positions (shared by every light), then per light, in
// parallel on the job system, facing -> silhouette edges -> loops -> wedges -> GPU packing.
//
// DOOM-3-BFG job style: a light's whole contract is LightShadowJob (input / temp / output) and
// one free function over it, run inline or on penumbra::JobSystem. ShadowFrame owns every buffer
// and keeps it between frames, so a steady frame grows no heap storage (vectors are cleared,
// never shrunk).
#pragma once

#include "penumbra/core/jobs.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/silhouette.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace penumbra::shadow {

// A shadow caster this frame: its topology and its world-space (deformed) positions, which the
// skinning job or the importer wrote into the scene's caster-geometry component.
struct ShadowCaster {
    const MeshAdjacency* adjacency = nullptr;
    std::span<const glm::vec3> positions; // adjacency->vertex_count entries
};

struct ShadowOptions {
    WedgeOptions wedges;
    // Use the reference silhouette (plain loops and a map) instead of the fast pass: for
    // debugging and for the benchmark's comparison. Same result, slower.
    bool reference_silhouettes = false;
};

// What one light keeps per caster.
struct CasterShadow {
    std::vector<uint8_t> lit;  // facing per triangle (+ sentinel): the caps for visibility queries
    bool light_inside = false; // the light centre is inside this closed caster (enclosure.hpp)
    std::vector<SilhouetteEdge> silhouette;
    SilhouetteLoops loops;
    uint32_t first_wedge = 0; // this caster's wedges in LightShadow::wedges
    uint32_t wedge_count = 0;
};

struct LightShadowTimings {
    double silhouette_ms = 0.0; // facing + edges + loops, all casters
    double wedge_ms = 0.0;      // wedges + packing + hulls, all casters
};

// The output for one light.
struct LightShadow {
    ShadowLight light;
    std::vector<CasterShadow> casters;
    WedgeOutput wedges; // CPU wedges, GPU wedges, hull triangles, stats
    LightShadowTimings timings;
    uint32_t silhouette_edges = 0;
};

// Per-light working memory.
struct LightScratch {
    LoopScratch loops;
    WedgeScratch wedges;
};

// One light's job.
struct LightShadowJob {
    // input
    std::span<const ShadowCaster> casters;
    std::span<const TrianglePlanes> planes; // one per caster, this frame
    ShadowLight light;
    const ShadowOptions* options = nullptr;
    // temp
    LightScratch* scratch = nullptr;
    // output
    LightShadow* output = nullptr;
};

void run_light_shadow_job(const LightShadowJob& job);

// One caster seen from one light [§3, §8], into reused buffers: facing per triangle, whether the
// light is inside it (enclosure.hpp), the silhouette edges (`edges` is overwritten; the plain
// reference pass when `reference`) and their loops. What run_light_shadow_job and the
// ShadowSystem's per-(light, caster) work both do before the wedges.
void caster_silhouette(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                       const TrianglePlanes& planes, glm::vec3 light, bool reference,
                       LoopScratch& scratch, std::vector<uint8_t>& lit, bool& light_inside,
                       std::vector<SilhouetteEdge>& edges, SilhouetteLoops& loops);

// Everything a frame reuses.
struct ShadowFrame {
    std::vector<TrianglePlanes> planes; // per caster
    std::vector<LightScratch> scratch;  // per light
    std::vector<LightShadow> lights;    // per light: the outputs
    double planes_ms = 0.0;             // wall time of the shared triangle-plane stage
};

// Builds every light's wedges: triangle planes per caster in parallel, then lights in parallel.
void build_shadow_frame(JobSystem& jobs, std::span<const ShadowCaster> casters,
                        std::span<const ShadowLight> lights, const ShadowOptions& options,
                        ShadowFrame& frame);

} // namespace penumbra::shadow
