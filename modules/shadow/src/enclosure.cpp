// Point-in-closed-caster tests: a watertight axis ray (fast) and the solid-angle sum (reference).
#include "penumbra/shadow/enclosure.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/vec2.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow {

bool is_closed(const MeshAdjacency& adj) {
    const AdjacencyStats& s = adj.stats;
    return adj.triangle_count > 0 && s.open_edges == 0 && s.non_manifold_edges == 0 &&
           s.inconsistent_edges == 0;
}

namespace {

// Twice the signed area of (origin, a, b) in the yz plane. Swapping a and b negates it exactly
// (the same two products, subtracted the other way), so the two triangles of a shared edge see
// opposite signs and never both or neither claim a point: the ray is watertight.
double edge_function(const glm::dvec2& a, const glm::dvec2& b) {
    return a.x * b.y - a.y * b.x;
}

// Ties (the ray through an edge) go to one side only: an edge counts as covering when it runs
// "top-left", which its twin, running the other way, does not.
bool top_left(const glm::dvec2& a, const glm::dvec2& b) {
    return a.y != b.y ? a.y < b.y : a.x > b.x;
}

} // namespace

int winding_number(const MeshAdjacency& adj, std::span<const glm::vec3> pos, glm::vec3 p) {
    const glm::dvec3 o(p);
    int winding = 0;
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        const uint32_t* tri = &adj.triangles[size_t(t) * 3];
        glm::dvec3 v[3];
        glm::dvec2 q[3];
        for (int k = 0; k < 3; ++k) {
            // Exact while the two floats are within 2^29 of each other in magnitude; the products
            // below round, so a sign can only be wrong for rays within rounding of a vertex.
            v[k] = glm::dvec3(pos[tri[k]]) - o;
            q[k] = {v[k].y, v[k].z};
        }
        // Quick reject: the ray (y = z = 0) misses the projected triangle's box.
        if (std::min({q[0].x, q[1].x, q[2].x}) > 0 || std::max({q[0].x, q[1].x, q[2].x}) < 0 ||
            std::min({q[0].y, q[1].y, q[2].y}) > 0 || std::max({q[0].y, q[1].y, q[2].y}) < 0)
            continue;
        double e[3];
        for (int k = 0; k < 3; ++k)
            e[k] = edge_function(q[(k + 1) % 3], q[(k + 2) % 3]); // opposite vertex k
        const double det = e[0] + e[1] + e[2];
        if (det == 0.0) continue; // edge-on to the ray
        const double sign = det > 0 ? 1.0 : -1.0;
        bool covered = true;
        for (int k = 0; k < 3 && covered; ++k) {
            const glm::dvec2& a = q[(k + 1) % 3];
            const glm::dvec2& b = q[(k + 2) % 3];
            const double s = e[k] * sign; // > 0: inside this edge, for either orientation
            covered = s > 0 || (s == 0 && (det > 0 ? top_left(a, b) : top_left(b, a)));
        }
        if (!covered) continue;
        // Where the ray meets the plane, as barycentric weights e[k] / det: ahead of p only.
        const double x = (e[0] * v[0].x + e[1] * v[1].x + e[2] * v[2].x) * sign;
        if (x <= 0) continue;
        // det = the normal's x component (counter-clockwise front faces): the ray leaves the
        // solid through a face whose normal points along +x.
        winding += det > 0 ? 1 : -1;
    }
    return winding;
}

int winding_number_reference(const MeshAdjacency& adj, std::span<const glm::vec3> pos,
                             glm::vec3 p) {
    const glm::dvec3 o(p);
    double sum = 0.0;
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        const uint32_t* tri = &adj.triangles[size_t(t) * 3];
        const glm::dvec3 a = glm::dvec3(pos[tri[0]]) - o;
        const glm::dvec3 b = glm::dvec3(pos[tri[1]]) - o;
        const glm::dvec3 c = glm::dvec3(pos[tri[2]]) - o;
        const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        const double num = glm::dot(a, glm::cross(b, c));
        const double den =
            la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
        sum += 2.0 * std::atan2(num, den);
    }
    return int(std::lround(sum / (4.0 * glm::pi<double>())));
}

namespace {
bool inside_closed(const MeshAdjacency& adj, std::span<const glm::vec3> pos, glm::vec3 lo,
                   glm::vec3 hi, glm::vec3 p) {
    if (glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi))) return false;
    // Positive only: an inside-out caster (a room modelled with inward normals; mirrored
    // instances are rewound by the scene) winds -1 around a light in it, and its light-facing
    // caps are already right.
    return winding_number(adj, pos, p) > 0;
}
} // namespace

bool light_inside_closed(const MeshAdjacency& adj, std::span<const glm::vec3> pos, glm::vec3 p) {
    if (!is_closed(adj) || pos.empty()) return false;
    glm::vec3 lo = pos[0], hi = pos[0];
    for (const glm::vec3& v : pos)
        lo = glm::min(lo, v), hi = glm::max(hi, v);
    return inside_closed(adj, pos, lo, hi, p);
}

bool light_inside_closed(const MeshAdjacency& adj, std::span<const glm::vec3> pos,
                         const TrianglePlanes& planes, glm::vec3 p) {
    if (!is_closed(adj) || pos.empty()) return false;
    return inside_closed(adj, pos, planes.lo, planes.hi, p);
}

} // namespace penumbra::shadow
