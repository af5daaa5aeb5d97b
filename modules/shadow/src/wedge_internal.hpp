// Private to the wedge builder (wedge.cpp) and the hull builder (hull.cpp): the double-precision
// stages between a silhouette loop and its float wedges. Tests that need them include this file
// by a relative path.
#pragma once

#include "penumbra/shadow/gpu_wedge.hpp"
#include "penumbra/shadow/wedge.hpp"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>

namespace penumbra::shadow {

namespace detail {

// One wedge of a loop before its side planes are known: a silhouette edge, or a corner wedge's
// zero-length virtual edge (a == b) [Fig. 7].
struct WedgeElement {
    glm::dvec3 a, b;
    glm::dvec3 edge_dir;    // unit a -> b (a corner wedge's virtual edge direction)
    glm::dvec3 quad_normal; // out of the shadow volume
    glm::dvec4 front, back; // [§4.1]
    WedgeKind kind;
};

// The side plane shared by two consecutive elements [Fig. 5] and its side direction.
struct WedgeJoint {
    glm::dvec4 plane; // the first element's right plane (that element on its negative side)
    glm::dvec3 side_dir;
    bool fallback;       // not steered by the front and back lines (radius 0, fans, folds)
    bool same_side;      // a fold: the second element lies on the negative side too
    bool fold;           // the plane is square to the arriving edge
    glm::dvec4 bisector; // the radial bisector plane of the two edges (inner cuts use it)
};

// The cut planes of an edge wedge next to a corner fan (GpuWedge::cut_left, cut_right).
struct InnerCuts {
    glm::dvec4 left{0.0}, right{0.0};
    bool has_left = false, has_right = false;
};

// Below this, the cross product of two unit normals is rounding noise and its line undefined.
inline constexpr double kLineTiny = 1e-9;

// One square root and one division (glm's v / l divides each component).
inline glm::dvec3 normalize_or_zero(glm::dvec3 v) {
    const double l2 = glm::dot(v, v);
    return l2 > 0.0 ? v * (1.0 / std::sqrt(l2)) : glm::dvec3(0.0);
}

// An extreme ray of the polyhedral cone {d : dot(normals[k], d) <= 0, k < 4}: a line where two of
// the planes (first, second) meet that satisfies the other two.
struct ConeRay {
    glm::dvec3 dir;
    int first, second;
};
// The cone's extreme rays, without duplicates; fewer than 3 means the cone has no interior.
int cone_rays(const glm::dvec3 (&normals)[4], ConeRay (&rays)[12]);

} // namespace detail

// The GPU form of a float wedge, its reciprocals [§5] computed from the stored planes.
GpuWedge pack_gpu_wedge(const Wedge& wedge);

} // namespace penumbra::shadow
