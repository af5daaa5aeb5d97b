// Penumbra wedges [§4.1] of closed silhouette loops for one spherical light, their GPU packing
// and their bounding polyhedra for rasterization. README.md gives the reasoning and the numbers.
//
// Per silhouette edge A -> B (loop direction, see silhouette.hpp) and light (centre c, radius r):
//   n      the shadow-volume quad's normal, normalize(cross(A - c, B - A)), out of the volume
//   front  the plane through the edge and f = c - r*n (outer boundary, s = 1)
//   back   the plane through the edge and b = c + r*n (inner boundary, s = 0)
//   sides  at each loop vertex v, one plane shared by the two wedges that meet there, stored
//          once and used negated (or, at a fold, as is) by the second wedge, so both test the
//          very same plane. It contains the light ray through v (radial), steered towards the
//          paper's construction through the front planes' and back planes' intersection lines
//          (Fig. 5): the plane through the ray and the direction from the back line to the front
//          line. Radial planes keep a wedge's two side planes from crossing inside it and let
//          the hard/soft split of li_eval.hpp agree on both sides of every seam.
//   dirs   the side direction: the two quad normals' average projected into the side plane and
//          normalised, shared by both wedges (C0 continuity of Eq. 3)
// Radius 0 gives front = back = the quad plane (back is front negated, bit for bit), so the
// wedges are exactly the hard shadow volume's quads.
//
// Policies:
//  - Side-plane fallback: the bisector of the two edges seen from the light (radial), when the
//    front or back planes are (nearly) parallel (collinear edges; always for radius 0), inside
//    corner fans (steering could reorder the fan), or when steering would meet an edge much more
//    obliquely than the bisector. Counted in WedgeStats::side_fallbacks.
//  - Folds: seen from the light, a joint turning by more than 150 degrees (a Z-shaped zig-zag, a
//    thin spike) gets a side plane square to the arriving edge with both wedges on its same side.
//  - Crossed side planes (Fig. 6). Where a wedge's side planes still cross inside its sector
//    (the umbra of a convex occluder closes when the light is larger than it), the wedge is
//    exactly the intersection of its four half-spaces: the back (or front) quadrilateral becomes
//    the triangle up to the crossing point and the crossing line an edge of the polyhedron (the
//    right-hand wedge of Fig. 6). The planes, and so the LI evaluation, are unchanged.
//  - Acute corners (Fig. 7). At a convex silhouette vertex (a left turn seen from the light)
//    turning by at least corner_min_turn_deg and less than the fold threshold,
//    floor(turn / corner_step_deg) extra wedges (at most max_corner_wedges) with zero-length
//    edges at the vertex are inserted, their quad normals rotating evenly from one edge's to the
//    next around the light ray: the Haines cone, sampled. A corner wedge whose cone comes out
//    empty (the fan folded over: a large light, a coarse step) is dropped and its neighbours are
//    joined directly. The fan covers the outer side; the two edge wedges' inner halves get the
//    edges' bisector as cut planes so they do not overlap opposite it. Reflex corners get none
//    unless reflex_corner_wedges. Never for radius 0.
//  - Front and back planes pass through the edge and f = c - r·n, b = c + r·n (§4.1). Where the
//    edge's line passes through the light sphere (distance d < r from c) no plane through it is
//    tangent to the light and those planes would open towards a half-space: r is bounded by d
//    there (the grazing case, 45° from the quad plane), for corner wedges' virtual edges too.
//    The quad is unchanged (README).
//  - Edges (nearly) parallel to the light direction (§8): an edge within
//    parallel_threshold_deg of the light ray through it is removed and its two neighbours are
//    joined at the removed edge's endpoint nearer the light (both endpoints lie on almost the
//    same light ray, so the hard shadow moves by less than the threshold angle). Exactly
//    degenerate edges (zero length or exactly along the ray) are always removed. A loop left
//    with fewer than 3 vertices encloses no area seen from the light and is dropped.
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
    // Wedges beyond this many are dropped (and counted); clamped to kMaxWedgesPerLight.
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

// A wedge's bounding polyhedron: the exact intersection of its four half-spaces (every case of
// Fig. 6), vertices homogeneous (w = 0 at infinity), triangles counter-clockwise seen from
// outside, each tagged with the face (plane) it lies on.
struct WedgeHull {
    glm::vec4 vertices[limits::kMaxHullVertices];
    uint32_t vertex_count = 0;
    uint8_t triangles[limits::kMaxHullTriangles][3];
    WedgeFace faces[limits::kMaxHullTriangles];
    uint32_t triangle_count = 0;
    bool crossed_front = false, crossed_back = false;
};

// Computes the hull of a wedge from its (float) planes. False when the wedge is too degenerate
// to bound (for example an edge wedge whose endpoint lies outside its own side plane).
bool build_wedge_hull(const Wedge& wedge, WedgeHull& hull);

// Keeps the part of a convex hull on the negative side of `plane` (n, d) and closes it with a cap
// face (WedgeFace::Far), counter-clockwise seen from outside like the rest. Consecutive triangles
// of one fan with the same face tag other than Far are taken as one planar face (how
// build_wedge_hull and this function write them). Applies only when
// every vertex at infinity lies strictly outside (each ray leaves through the plane, so the cut
// hull is finite); otherwise, or when nothing is outside, or the result would not fit, the hull
// is left as it was and the function returns false.
bool clip_wedge_hull(WedgeHull& hull, glm::vec4 plane);

// The plane clip_wedge_hull cuts a hull at so that the box [lo, hi] stays whole: square to the
// mean direction of the hull's rays, just beyond the box's farthest corner along it. False when
// the hull has no vertex at infinity or its rays spread too wide for one plane.
bool hull_clip_plane(const WedgeHull& hull, glm::vec3 lo, glm::vec3 hi, glm::vec4& plane);

// Cuts a hull down to (about) the box [lo, hi]: first at hull_clip_plane (which makes it finite),
// then at each face of the box, expanded by a small margin, that it crosses. A cut that would
// not fit the polygon form's limits is skipped (a valid, larger bound). False, and the hull
// unchanged, when it could not be made finite or its cut form would not fit WedgeHull.
bool clip_hull_to_box(WedgeHull& hull, glm::vec3 lo, glm::vec3 hi);

GpuWedge pack_gpu_wedge(const Wedge& wedge);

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
// One wedge of a loop before its side planes are known (double precision).
struct WedgeElement {
    glm::dvec3 a, b, e, n; // endpoints, unit edge direction, quad normal
    glm::dvec4 front, back;
    WedgeKind kind;
};
// The side plane shared by two consecutive elements, and its side direction.
struct WedgeJoint {
    glm::dvec4 plane; // the first element's right plane (its edge on the negative side)
    glm::dvec3 dir;
    bool fallback;       // not steered by the front/back lines (radius 0, hairpins, degenerate)
    bool same_side;      // the outline folds back: the second element is on the negative side too
    glm::dvec4 bisector; // the radial bisector plane of the two edges (inner cuts use it)
    bool hairpin;        // a fold: the plane is square to the arriving edge
};
} // namespace detail

// Per-light working memory of the wedge builder, kept between frames.
struct WedgeScratch {
    struct Cuts {
        glm::dvec4 left{0.0}, right{0.0};
        bool has_left = false, has_right = false;
    };
    std::vector<Cuts> cuts;
    std::vector<glm::dvec3> points, joined;
    std::vector<uint8_t> removed;
    std::vector<double> turn;
    std::vector<detail::WedgeElement> elements;
    std::vector<detail::WedgeJoint> joints;
    std::vector<glm::vec3> loop_points;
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
