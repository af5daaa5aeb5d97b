// One frame of the CPU shadow pipeline for several lights [§3, §4.1, §7]: what the game, the
// tools, the benchmarks and the fuzzer all run. Per caster the triangle planes of its deformed
// positions (shared by every light); then one job per (light, caster) pair: facing -> silhouette
// edges -> loops -> wedges and hulls (and the hard volume when asked); then a serial merge into
// the GPU-ready arrays of FrameShadows. README.md ("The frame") gives the reasoning and figures.
//
// ShadowFrame owns every buffer and keeps it between frames, so a steady frame grows no heap
// storage (vectors are cleared, never shrunk).
#pragma once

#include "penumbra/core/jobs.hpp"
#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/exact.hpp"
#include "penumbra/shadow/silhouette.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>
#include <vector>

namespace penumbra::shadow {

// A shadow caster this frame: its topology and its world-space (deformed) positions, which the
// skinning job or the importer wrote into the scene's caster-geometry component.
struct ShadowCaster {
    const MeshAdjacency* adjacency = nullptr;
    std::span<const glm::vec3> positions; // adjacency->vertex_count entries
    // Bounds of the positions; an empty box (min > max) means unknown. Point queries skip a caster
    // whose box their segment misses.
    glm::vec3 bounds_min{1.0f}, bounds_max{-1.0f};
};

// How jobs are cut. Pairs parallelise a one-light scene with many casters; lights keep one
// light's casters on one thread (README "The frame": measured, both give the same bytes).
enum class JobSplit { Pairs, Lights };

// What the CPU stage builds each frame.
struct BuildSettings {
    WedgeOptions wedges;
    AdjacencyOptions adjacency;
    bool build_wedges = true;   // penumbra wedges (the product)
    bool build_volumes = false; // hard stencil shadow volumes from each light's centre
    bool build_exact = false;   // potential silhouette edges for the exact method (exact.hpp)
    // The quads cut to the receivers' box (append_quad_in_box): the same z-pass counts, less
    // fill. The exact method's hard count is raster only; the wedges' split_hard needs the
    // quads whole, since its shader's analytic crossing must agree with their coverage.
    bool clip_quads = false;
    // exact's influence hulls cut to their two dihedral pieces (build_exact_hulls): fewer list
    // fragments, about three times the triangles. Off: on llvmpipe the triangles cost more
    // (shadow/gpu/README.md "ExactLiPass").
    bool exact_dihedral_pieces = false;
    // The plain silhouette pass (loops and a map) instead of the fast one: same result, slower.
    bool reference_silhouettes = false;
    bool parallel = true; // jobs on the job system; off: inline on the calling thread
    JobSplit split = JobSplit::Pairs;
};

// Where the frame is seen from: the LI buffer's clear value is the hard count at the eye, and
// hulls that come within near_radius of it (the distance from the eye to the near plane's
// corners) are drawn with back faces and no depth test.
struct ShadowView {
    glm::vec3 eye{0.0f};
    float near_radius = 0.0f;
};

// One caster seen from one light: the pair job's output, kept between frames.
struct CasterShadow {
    std::vector<uint8_t> lit;  // facing per triangle (+ sentinel): the caps for visibility queries
    bool light_inside = false; // the light centre is inside this closed caster (enclosure.hpp)
    std::vector<SilhouetteEdge> silhouette;
    SilhouetteLoops loops;
    WedgeOutput wedges;                    // wedges, GPU wedges, hulls (indices local to this pair)
    std::vector<glm::vec4> volume;         // the hard shadow volume (BuildSettings::build_volumes)
    std::vector<GpuExactEdge> exact_edges; // potential silhouette edges (build_exact)
    ExactHulls exact_hulls;                // their influence hulls (edge indices local)
    int eye_caps = 0;                      // caps crossed by the segment light -> eye
    double silhouette_ms = 0.0;            // facing + edges + loops
    double wedge_ms = 0.0;                 // wedges + packing + hulls + volume
};

// Working memory of one pair job.
struct PairScratch {
    LoopScratch loops;
    WedgeScratch wedges;
};

// One (light, caster) pair's job: input, temp, output.
struct PairShadowJob {
    const ShadowCaster* caster = nullptr;
    const TrianglePlanes* planes = nullptr; // the caster's, this frame
    ShadowLight light;
    glm::vec3 eye{0.0f};
    const BuildSettings* settings = nullptr;
    PairScratch* scratch = nullptr;
    CasterShadow* output = nullptr;
    float near_radius = 0.0f; // ShadowView's: hulls the eye may be inside (build_exact)
};

void run_pair_shadow_job(const PairShadowJob& job);

// One caster seen from one light [§3, §8], into reused buffers: facing per triangle, whether the
// light is inside it (enclosure.hpp), the silhouette edges (`edges` is overwritten; the plain
// reference pass when `reference`) and their loops.
void caster_silhouette(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                       const TrianglePlanes& planes, glm::vec3 light, bool reference,
                       LoopScratch& scratch, std::vector<uint8_t>& lit, bool& light_inside,
                       std::vector<SilhouetteEdge>& edges, SilhouetteLoops& loops);

// One light's outputs, one per caster (in caster order).
struct LightShadow {
    ShadowLight light;
    std::vector<CasterShadow> casters;
};

// Per light: where its wedges and hull triangles are in the frame arrays.
struct LightShadowRange {
    ShadowLight light;
    uint32_t wedge_first = 0, wedge_count = 0;
    uint32_t far_first = 0, far_count = 0;       // indices: hulls rasterized front faces, z-tested
    uint32_t near_first = 0, near_count = 0;     // indices: hulls near the camera, back faces
    uint32_t volume_first = 0, volume_count = 0; // hard shadow volume triangles (z-fail, capped)
    uint32_t quad_first = 0, quad_count = 0;     // the edge wedges' quads, vertices (6 per quad)
    uint32_t exact_first = 0, exact_count = 0;   // potential silhouette edges (build_exact)
    // Their influence hulls' triangles (exact_indices, as far_/near_ above) and the edges with no
    // bounded hull (exact_unbounded); edge indices local to the light's exact_first.
    uint32_t exact_far_first = 0, exact_far_count = 0;
    uint32_t exact_near_first = 0, exact_near_count = 0;
    uint32_t exact_unbounded_first = 0, exact_unbounded_count = 0;
    float eye_li = 1.0f; // LI at the camera (unclamped), the LI buffer's clear value
    WedgeStats stats;
    uint32_t silhouette_edges = 0;
};

// Every light's GPU-ready arrays, what the LI passes upload as they are.
struct FrameShadows {
    std::vector<GpuWedge> wedges;         // every light's, concatenated
    std::vector<GpuWedgeVertex> vertices; // hull vertices, each wedge's own, wedge indices global
    // Hull triangles into `vertices`, three per triangle. Indexed, so the LI pass shades each
    // hull vertex once (its vertex shader fetches the wedge for the fragments: the costly part).
    std::vector<uint32_t> indices;
    std::vector<LightShadowRange> lights; // in the order given
    // Hard shadow volumes: silhouette quads extruded to infinity (w = 0) plus both caps, wound
    // counter-clockwise seen from outside the volume (Everitt & Kilgard z-fail).
    std::vector<glm::vec4> volume_vertices;
    // Every edge wedge's hard shadow-volume quad (its edge extruded away from the light to
    // infinity, w = 0), two triangles wound counter-clockwise seen from outside the volume: the
    // LI pass can count the hard part by rasterizing them (WedgePassOptions::split_hard). With
    // BuildSettings::clip_quads, cut to the receivers' box and fanned (any count of vertices).
    std::vector<glm::vec4> quad_vertices;
    std::vector<glm::vec3> silhouette_lines;    // 2 points per silhouette edge (debug view)
    std::vector<GpuExactEdge> exact_edges;      // every light's potential silhouette edges
    std::vector<GpuWedgeVertex> exact_vertices; // their hulls' vertices (wedge = local edge)
    std::vector<uint32_t> exact_indices;        // hull triangles into exact_vertices
    std::vector<uint32_t> exact_unbounded;      // per light, local edge indices
    std::vector<glm::vec4> exact_boxes;         // 2 per edge, as exact_edges (ExactHulls::boxes)
    glm::vec3 eye{0.0f};
    // Bounds every receiver and the eye (BuildSettings::wedges.receivers_*; empty: unknown).
    glm::vec3 receivers_min{1.0f}, receivers_max{-1.0f};
};

struct ShadowTimings {
    double adjacency_ms = 0.0;  // topology changes only (the ShadowSystem's cache)
    double planes_ms = 0.0;     // triangle planes, wall clock
    double silhouette_ms = 0.0; // facing + edges + loops, summed over jobs (CPU time)
    double wedge_ms = 0.0;      // wedge construction + hulls, summed over jobs
    double merge_ms = 0.0;      // packing into the frame arrays
    double wall_ms = 0.0;       // the whole update, wall clock
    uint32_t casters = 0, triangles = 0, silhouette_edges = 0, wedges = 0;
};

// Everything a frame reuses, and its results.
struct ShadowFrame {
    std::vector<TrianglePlanes> planes; // per caster
    std::vector<LightShadow> lights;    // per light: one CasterShadow per caster
    std::vector<PairScratch> scratch;   // per pair, light-major
    FrameShadows merged;
    ShadowTimings timings;
    std::vector<uint8_t> near_flags; // merge scratch
    std::vector<uint32_t> vertex_base;
};

// Builds every light's wedges (and volumes) and merges them into frame.merged: triangle planes
// per caster in parallel, then the pairs in parallel, then the merge in light order.
void build_shadow_frame(JobSystem& jobs, std::span<const ShadowCaster> casters,
                        std::span<const ShadowLight> lights, const ShadowView& view,
                        const BuildSettings& settings, ShadowFrame& frame);

} // namespace penumbra::shadow
