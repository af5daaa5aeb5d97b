// The `exact` method's CPU half: the fraction of a spherical light's solid angle a point sees
// (DESIGN's V), up to the sampling of the light, from the light's potential silhouette edges —
// depth-complexity counting after Laine et al. 2005 ("Soft Shadow Volumes for Ray Tracing").
// README.md ("Beyond the paper: exact") gives the derivation and the decisions.
//
// Occluders. The occluders of a light sample q are the triangles facing q (the hard method's and
// the wedges' caps, taken per sample): D(q), q's depth complexity at p, is the number of them the
// segment p -> q crosses. q is visible when D(q) = 0; V is the solid-angle weight of those samples.
//
// Counting. D(centre) is the hard count from the light's centre, which the LI pass already has
// (the quads' crossings). Walking from the centre's projection to q's in the projection from p,
// D changes only where the path crosses the projection of an edge that is a silhouette as seen
// from p (one of its triangles faces p, the other not: k = ±1), or an open edge whose triangle
// faces away from p. Every such edge whose projection reaches the light is a potential
// silhouette of the light sphere: an edge whose two triangles do not both face the whole sphere
// the same way (open edges included). Those are what potential_silhouette_edges keeps.
//
// Samples. A fixed pattern in the unit disk (a Fibonacci spiral, equal area) scaled to the
// light's disk in the gnomonic projection from p (planes through p become lines), weighted to
// solid angle (cos³ of the angle off the axis), oriented by a frame that turns smoothly with the
// direction p -> centre: animated casters and a moving camera change V smoothly.
//
// Closed form. Where one edge alone crosses the light, fully, the fraction behind it is the
// spherical cap's segment beyond a plane through p (exact_segment_fraction): no sampling error on
// straight shadow boundaries.
#pragma once

#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/li_settings.hpp"
#include "penumbra/shadow/silhouette.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

struct ShadowCaster; // frame.hpp

// One potential silhouette edge for the GPU, std430 (64 bytes). An edge used by two triangles
// carries both planes; an open edge, or one incidence of an edge with more than two triangles,
// has a zero plane for the missing one (a zero plane never counts as facing away from p).
//   struct GpuExactEdge { vec4 a, b, plane_fwd, plane_back; };
// plane_fwd is the unit plane of the triangle traversing a -> b, plane_back of the one
// traversing b -> a; a.w and b.w are 0.
struct alignas(16) GpuExactEdge {
    glm::vec4 a{0.0f};
    glm::vec4 b{0.0f};
    glm::vec4 plane_fwd{0.0f};
    glm::vec4 plane_back{0.0f};
};
static_assert(sizeof(GpuExactEdge) == 64);

// Appends the potential silhouette edges of one caster for one light (centre c, radius r): every
// edge unless both its triangles face the whole sphere the same way; an open edge unless its
// triangle faces away from the whole sphere. Planes from the caster's positions (unit normals).
void potential_silhouette_edges(const MeshAdjacency& adjacency,
                                std::span<const glm::vec3> positions, const TrianglePlanes& planes,
                                const ShadowLight& light, std::vector<GpuExactEdge>& out);

// Sample k of n in the unit disk: equal-area Fibonacci spiral (radius sqrt((k + 0.5) / n), angle
// k times the golden angle). The GLSL resolve has the same values compiled in as constants.
glm::vec2 exact_disk_sample(int k, int n);

// For a cone of half-angle `theta` and a plane through its apex at angular distance `delta` from
// the axis (delta >= 0): the fraction of the cone's solid angle beyond the plane, away from the
// axis. 0.5 at delta = 0, 0 at delta >= theta. Below kExactPlanarTheta (the GLSL port too) the
// flat disk's segment, which the cone's is to O(theta^2).
inline constexpr double kExactPlanarTheta = 0.01;
double exact_segment_fraction(double delta, double theta);

struct ExactOptions {
    int samples = kExactDefaultSamples;
    bool closed_form = true; // one edge fully across the light: the exact segment
};

// V at p for light `light`: h is the hard count at p from the light's centre (caps crossed by
// the segment p -> centre); `edges` the light's potential silhouette edges. The model the GPU pass
// implements (exact_resolve.frag), in plain loops over integer counters.
float exact_visibility(glm::vec3 p, const ShadowLight& light, std::span<const GpuExactEdge> edges,
                       int h, const ExactOptions& options = {});

// Reference: the same light samples, each by a ray cast against every triangle of `casters`
// facing the sample (their positions and topology), counting crossings. No edges, no h: what
// exact_visibility must equal (closed_form off) up to ties on edges.
float exact_visibility_reference(glm::vec3 p, const ShadowLight& light,
                                 std::span<const ShadowCaster> casters, int samples);

// The region from which edge a -> b can hide part of the light, as a wedge [§4.1's planes]: the
// two planes through the edge tangent to the sphere, and at each end a plane through the end that
// leaves the sphere outside and the other end inside (every point y + t(y - q), y on the edge, q
// on the sphere, t > 0, lies inside all four). False where the edge's line passes through the
// light (no tangent planes: the edge may matter anywhere); an end the edge leaves towards the
// light has no side plane and gets kNoCut (every point inside).
bool exact_influence_wedge(glm::vec3 a, glm::vec3 b, const ShadowLight& light, Wedge& wedge);

// Each potential silhouette edge's influence region, for the exact pass's list pass (one caster
// seen from one light; edge indices local to `edges`):
//  - the region inside the receivers' box as triangles: the influence wedge's hull cut to the box,
//    whole (one convex hull per edge, kAnyFacing), or with `dihedral_pieces` cut to the two
//    pieces where the edge's k is not 0 ({fwd(p) < 0 <= back(p)} and the reverse), each
//    vertex's `facing` the k its piece is for. An edge whose line passes through the light gets
//    its region box cut to a square pyramid around the cone from its end that holds its region
//    (exact.cpp: through_light_hull). Hulls the eye may be inside (within near_radius of every
//    plane) go to near_indices, drawn with back faces behind the scene point; edges with no
//    bounded hull to `unbounded`.
//  - a world box of that region per edge (boxes[2i], boxes[2i + 1]: min and max; min.w = 1 where
//    no box bounds it, min > max where it misses the receivers' box): the screen rectangles of
//    the edges with no hull.
struct ExactHulls {
    std::vector<GpuWedgeVertex> vertices; // wedge = the edge's index
    std::vector<uint32_t> far_indices, near_indices;
    std::vector<uint32_t> unbounded;
    std::vector<glm::vec4> boxes;
    void clear() {
        vertices.clear();
        far_indices.clear();
        near_indices.clear();
        unbounded.clear();
        boxes.clear();
    }
};

void build_exact_hulls(std::span<const GpuExactEdge> edges, const ShadowLight& light,
                       glm::vec3 receivers_min, glm::vec3 receivers_max, glm::vec3 eye,
                       float near_radius, bool dihedral_pieces, ExactHulls& out);

// A world box of an edge's influence region inside the receivers' box without its hull (for the
// edges exact_influence_wedge cannot bound): every point y + t(y - q) in the box has t <= T =
// (the box's farthest corner from the edge) / (the edge's distance from the light's centre - r),
// so the region lies in the box of a, b, a + T(a - c), b + T(b - c) grown by T·r. False when no
// box bounds it (the edge passes through the light, or the receivers' box is unknown); lo > hi
// when it misses the receivers' box.
bool exact_region_box(const GpuExactEdge& edge, const ShadowLight& light, glm::vec3 receivers_min,
                      glm::vec3 receivers_max, glm::vec3& lo, glm::vec3& hi);

// The NDC rectangle of a world box's part in front of the eye (clip w > 1e-4, nearer than
// anything drawn): the projections of its corners there and of its edges' crossings of that
// plane. An empty rectangle (min > max) when all of it is behind.
void exact_box_ndc(glm::vec3 lo, glm::vec3 hi, const glm::mat4& view_proj, glm::vec2& ndc_min,
                   glm::vec2& ndc_max);

// The reversed-Z NDC depths of a world box's nearest and farthest points (view_proj from
// perspective_reversed_infinite: depth grows towards the eye, 1 at the near plane): the depth
// range any point inside it can have. near is 1 when part of the box reaches the near plane.
void exact_box_depth(glm::vec3 lo, glm::vec3 hi, const glm::mat4& view_proj, float& near,
                     float& far);

} // namespace penumbra::shadow
