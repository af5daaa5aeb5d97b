// Closed forms of the analytic straight-edge check [§4.2, Fig. 8-9], shared by the CPU test
// (tests/shadow/test_analytic.cpp) and the rendered one (tests/shadow_gpu/test_analytic_row.cpp).
// Seen from a receiver point, a large flat occluder's straight edge cuts the light's disk and the
// visible part is a circular segment.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <numbers>

namespace penumbra::test {

// The visible fraction of a unit disk cut by a line at signed distance d (in radii) from its
// centre, d > 0 towards the occluded side: (acos(d) - d sqrt(1 - d^2)) / pi.
inline double segment_fraction(double d) {
    if (d <= -1.0) return 1.0;
    if (d >= 1.0) return 0.0;
    return (std::acos(d) - d * std::sqrt(1.0 - d * d)) / std::numbers::pi;
}

// Signed distance, in radii, of the light disk's centre (the disk square to c - p) from the
// line where the plane through p and the occluder's edge cuts it; positive towards the occluder
// (the side of inside_point).
inline double disk_offset(glm::dvec3 p, glm::dvec3 c, double r, glm::dvec3 edge_point,
                          glm::dvec3 edge_dir, glm::dvec3 inside_point) {
    glm::dvec3 n = glm::normalize(glm::cross(edge_point - p, edge_dir));
    if (glm::dot(n, inside_point - p) < 0.0) n = -n;
    const glm::dvec3 m = glm::normalize(c - p);
    const glm::dvec3 n_in_disk = n - m * glm::dot(n, m);
    return glm::dot(n, c - p) / glm::length(n_in_disk) / r;
}

} // namespace penumbra::test
