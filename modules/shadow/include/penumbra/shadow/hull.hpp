// A wedge's bounding polyhedron, the triangles the LI pass rasterizes, and its cut to the
// receivers' box. README.md ("Hulls") gives the reasoning.
#pragma once

#include "penumbra/shadow/gpu_wedge.hpp"
#include "penumbra/shadow/limits.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

// The exact intersection of a wedge's four half-spaces (every case of Fig. 6), vertices
// homogeneous (w = 0 at infinity), triangles counter-clockwise seen from outside, each tagged
// with the face (plane) it lies on.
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
// build_wedge_hull and this function write them). Applies only when every vertex at infinity
// lies strictly outside (each ray leaves through the plane, so the cut hull is finite);
// otherwise, or when nothing is outside, or the result would not fit, the hull is left as it was
// and the function returns false.
bool clip_wedge_hull(WedgeHull& hull, glm::vec4 plane);

// Keeps the part of a convex hull on the negative side of every plane, cut in one polygon form:
// caps stay whole from cut to cut and dead vertices are dropped, so a box takes a dozen cuts
// where clip_wedge_hull, one at a time, would overflow the limits. Planes nothing lies outside
// of are skipped. Empty when everything lies outside one plane; Failed, and the hull as it was,
// when a cut does not apply (as clip_wedge_hull's) or the result would not fit: the caller must
// then not take the hull for its cut form.
enum class HullCut { Cut, Empty, Failed };
HullCut cut_hull(WedgeHull& hull, std::span<const glm::vec4> planes);

// The box [lo, hi] as a hull clip_wedge_hull can cut: 8 vertices and 12 triangles,
// counter-clockwise seen from outside, each its own face (WedgeFace::Far).
void box_hull(glm::vec3 lo, glm::vec3 hi, WedgeHull& hull);

// The plane clip_wedge_hull cuts a hull at so that the box [lo, hi] stays whole: square to the
// mean direction of the hull's rays, just beyond the box's farthest corner along it. False when
// the hull has no vertex at infinity or its rays spread too wide for one plane.
bool hull_clip_plane(const WedgeHull& hull, glm::vec3 lo, glm::vec3 hi, glm::vec4& plane);

// Cuts a hull down to (about) the box [lo, hi]: first at hull_clip_plane (which makes it finite),
// then at each face of the box, expanded by a small margin, that it crosses. A cut that would
// not fit the polygon form's limits is skipped (a valid, larger bound). False, and the hull
// unchanged, when it could not be made finite or its cut form would not fit WedgeHull.
bool clip_hull_to_box(WedgeHull& hull, glm::vec3 lo, glm::vec3 hi);

// Appends the convex polygon `quad` (homogeneous points, w = 0 at infinity, w >= 0) cut to the
// box [lo, hi] expanded by clip_hull_to_box's margin, as a fan of triangles in the polygon's
// winding (finite points, w = 1). A z-pass count from an eye inside the box to a point inside it
// crosses the cut quads exactly where it crosses the whole ones: such a segment never leaves the
// box. An empty box appends the quad whole. Returns the vertices appended (0: wholly outside).
uint32_t append_quad_in_box(std::span<const glm::vec4, 4> quad, glm::vec3 lo, glm::vec3 hi,
                            std::vector<glm::vec4>& out);

} // namespace penumbra::shadow
