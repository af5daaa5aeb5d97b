// Penumbra wedges [§4.1] of closed silhouette loops for one spherical light (centre c, radius r),
// packed for the GPU; their bounding hulls are in hull.hpp. Contract:
//  - Silhouette edge A -> B (loop direction, silhouette.hpp): quad normal
//    n = normalize(cross(A - c, B - A)), out of the shadow volume; front and back planes through
//    the edge and c - r·n, c + r·n; every plane as gpu_wedge.hpp defines it.
//  - Two consecutive wedges of a loop share one side plane, bit for bit (the second uses it
//    negated, or as is at a fold), and one side direction (Eq. 3's C0 continuity).
//  - Radius 0 gives exactly the hard shadow volume's quads: back == -front bit for bit, no corner
//    wedges.
//  - Edges (nearly) parallel to the light are removed (§8), acute corners get fans (Fig. 7),
//    crossed side planes give Fig. 6's hull. Whatever is removed or dropped is counted in
//    WedgeStats.
// Why each policy is what it is, with the measurements: modules/shadow/README.md, "Policies".
#pragma once

#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/gpu_wedge.hpp"
#include "penumbra/shadow/limits.hpp"
#include "penumbra/shadow/silhouette.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

struct ShadowLight {
    glm::vec3 centre{0.0f};
    float radius = 0.0f; // sphere radius in scene units; 0 = point light (hard shadows)
};

struct WedgeOptions {
    // Extra wedges around acute convex silhouette vertices (Fig. 7).
    bool corner_wedges = true;
    float corner_step_deg = 20.0f;     // one extra wedge per this much turning
    float corner_min_turn_deg = 40.0f; // vertices turning less get none
    uint32_t max_corner_wedges = 8;    // per vertex (clamped to kMaxCornerWedgesPerVertex)
    bool reflex_corner_wedges = false; // also at reflex vertices (rounds the umbra's corners)
    // Remove edges (nearly) parallel to the light direction and join their neighbours (§8).
    bool remove_parallel_edges = true;
    float parallel_threshold_deg = 0.5f;
    // Build each wedge's bounding polyhedron as triangles for the LI pass.
    bool build_hulls = true;
    // Cut each hull just beyond `receivers` (every receiver and the eye, set per frame by the
    // caller) instead of extruding it to infinity: hull area where no scene point can lie costs
    // the LI pass rasterization and depth tests for nothing. Off, or with an empty box, the hulls
    // stay infinite. The LI evaluation does not change (it never reads the hull).
    bool clip_hulls = true;
    glm::vec3 receivers_min{1.0f}, receivers_max{-1.0f};
    // Wedges per build_wedges output (one caster seen from one light) beyond this many are
    // dropped (and counted); clamped to kMaxWedgesPerLight.
    size_t max_wedges = limits::kMaxWedgesPerLight;
};

// The CPU form of a wedge. Planes are (n, d), n unit and pointing out of the wedge.
struct Wedge {
    glm::vec3 a{0.0f}, b{0.0f};  // edge endpoints (equal for a corner wedge)
    glm::vec3 edge_dir{0.0f};    // unit A -> B (a corner wedge's virtual edge direction)
    glm::vec3 quad_normal{0.0f}; // n, out of the shadow volume
    glm::vec4 front{0.0f}, back{0.0f}, left{0.0f}, right{0.0f};
    glm::vec4 quad{0.0f}; // the hard shadow-volume quad's plane (through c and the edge, n)
    glm::vec4 edge{0.0f}; // through the edge, square to the quad, normal towards the light
    glm::vec4 cut_left = kNoCut, cut_right = kNoCut; // inner cuts next to corner fans
    // Side directions in the side planes (Eq. 2), each shared with the neighbour: the two quad
    // normals' average projected into the plane [§4.1].
    glm::vec3 left_dir{0.0f}, right_dir{0.0f};
    WedgeKind kind = WedgeKind::Edge;
    uint32_t loop = 0;           // loop index within this light's output
    bool crossed_front = false;  // Fig. 6: the side planes cross on the front plane
    bool crossed_back = false;   // ... on the back plane
    bool left_fallback = false;  // the left side plane used the fallback construction
    bool right_fallback = false; // ... the right one
};

struct WedgeStats {
    uint32_t loops = 0;            // loops that produced wedges
    uint32_t loops_dropped = 0;    // loops reduced below 3 vertices
    uint32_t edges_in = 0;         // silhouette edges received
    uint32_t parallel_removed = 0; // edges removed as parallel to the light (§8)
    uint32_t edge_wedges = 0;
    uint32_t corner_wedges = 0;   // extra wedges at acute vertices (Fig. 7)
    uint32_t corners_dropped = 0; // corner wedges with an empty cone (a folded fan), removed
    uint32_t crossed = 0;         // wedges whose side planes cross (Fig. 6)
    uint32_t side_fallbacks = 0;  // side planes that needed the fallback construction
    uint32_t dropped_non_finite = 0;
    uint32_t dropped_over_budget = 0;
    uint32_t hull_failures = 0; // wedges left without a hull (degenerate geometry)
    uint32_t hull_triangles = 0;
    uint32_t hulls_clipped = 0; // hulls cut at the receivers' far plane
    WedgeStats& operator+=(const WedgeStats& o);
};

// Everything one light produces, kept between frames so vectors keep their storage.
struct WedgeOutput {
    std::vector<Wedge> wedges;
    std::vector<GpuWedge> gpu_wedges;          // same order as wedges
    std::vector<GpuWedgeVertex> hull_vertices; // the hulls' vertices, grouped by wedge
    std::vector<uint32_t> hull_indices;        // 3 per hull triangle, into hull_vertices
    std::vector<uint8_t> hull_faces;           // WedgeFace per hull triangle
    WedgeStats stats;
    uint32_t loop_count = 0;
    void clear() {
        wedges.clear();
        gpu_wedges.clear();
        hull_vertices.clear();
        hull_indices.clear();
        hull_faces.clear();
        stats = {};
        loop_count = 0;
    }
};

namespace detail {
struct WedgeElement;
struct WedgeJoint;
struct InnerCuts;
} // namespace detail

// Per-light working memory of the wedge builder, kept between frames so that a steady frame does
// not allocate. The element types of `elements`, `joints` and `cuts` are private to the builder
// (src/wedge_internal.hpp), so the special members are defined where they are complete.
struct WedgeScratch {
    WedgeScratch();
    ~WedgeScratch();
    WedgeScratch(const WedgeScratch&);
    WedgeScratch(WedgeScratch&&) noexcept;
    WedgeScratch& operator=(const WedgeScratch&);
    WedgeScratch& operator=(WedgeScratch&&) noexcept;

    std::vector<glm::vec3> loop_points;     // one loop's positions (build_wedges)
    std::vector<glm::dvec3> points, joined; // the loop without its parallel edges, and a spare
    std::vector<uint8_t> removed;           // per edge of `points`: parallel to the light
    std::vector<detail::WedgeElement> elements;
    std::vector<detail::WedgeJoint> joints; // joint j: between elements j and j + 1
    std::vector<detail::InnerCuts> cuts;    // per element
};

// Appends the wedges of one closed loop given by its vertex positions (edge i runs from
// points[i] to points[(i + 1) % size]) to `out`. Lower-level entry point, used by tests to build
// wedges of arbitrary outlines.
void build_loop_wedges(std::span<const glm::vec3> points, const ShadowLight& light,
                       const WedgeOptions& options, WedgeScratch& scratch, WedgeOutput& out);

// Appends the wedges of every loop of one caster to `out`.
void build_wedges(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                  const SilhouetteLoops& loops, const ShadowLight& light,
                  const WedgeOptions& options, WedgeScratch& scratch, WedgeOutput& out);

} // namespace penumbra::shadow
