// Brute-force references. Per query point the triangles are first culled against the cone from
// the point to the light (bounding spheres), then every ray is tested against the survivors.
#include "penumbra/shadow/reference.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace penumbra::shadow {
namespace {

// Hit at t in (t_min, t_max) along o + t * d (d need not be unit).
bool ray_hits(const RayOccluders::Triangle& tri, const glm::dvec3& o, const glm::dvec3& d,
              double t_min, double t_max) {
    glm::dvec3 pv = glm::cross(d, tri.e2);
    double det = glm::dot(tri.e1, pv);
    if (det == 0.0) return false;
    double inv = 1.0 / det;
    glm::dvec3 tv = o - tri.a;
    double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    glm::dvec3 qv = glm::cross(tv, tri.e1);
    double v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    double t = glm::dot(tri.e2, qv) * inv;
    return t > t_min && t < t_max;
}

// A small deterministic generator (splitmix64) for the jitter.
struct SplitMix {
    uint64_t s;
    uint64_t next() {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
};

uint64_t hash_point(glm::vec3 p, uint32_t seed) {
    uint32_t b[3];
    static_assert(sizeof b == sizeof p);
    std::memcpy(b, &p, sizeof b);
    uint64_t h = seed * 0x9E3779B97F4A7C15ull;
    for (uint32_t x : b)
        h = (h ^ x) * 0x100000001B3ull;
    return h;
}

} // namespace

void RayOccluders::add(std::span<const glm::vec3> positions, std::span<const uint32_t> indices) {
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        if (indices[i] >= positions.size() || indices[i + 1] >= positions.size() ||
            indices[i + 2] >= positions.size())
            continue; // a reference is no place for data errors; bad triangles block nothing
        glm::dvec3 a(positions[indices[i]]), b(positions[indices[i + 1]]),
            c(positions[indices[i + 2]]);
        Triangle t;
        t.a = a;
        t.e1 = b - a;
        t.e2 = c - a;
        t.centre = (a + b + c) / 3.0;
        t.radius = std::max(
            {glm::length(a - t.centre), glm::length(b - t.centre), glm::length(c - t.centre)});
        tris_.push_back(t);
    }
}

bool RayOccluders::segment_blocked(const glm::dvec3& a, const glm::dvec3& b) const {
    glm::dvec3 d = b - a;
    for (const Triangle& t : tris_)
        if (ray_hits(t, a, d, 0.0, 1.0)) return true;
    return false;
}

float hard_visibility(const RayOccluders& occ, glm::vec3 light_centre, glm::vec3 p) {
    return occ.segment_blocked(glm::dvec3(p), glm::dvec3(light_centre)) ? 0.0f : 1.0f;
}

float reference_visibility(const RayOccluders& occ, const ShadowLight& light, glm::vec3 p,
                           const ReferenceOptions& options) {
    const glm::dvec3 o(p), c(light.centre);
    const double r = std::max(0.0, double(light.radius));
    glm::dvec3 axis = c - o;
    const double dist = glm::length(axis);
    if (!(dist > r)) return 1.0f; // inside (or on) the light
    axis /= dist;
    if (r == 0.0) return hard_visibility(occ, light.centre, p);
    const double sin_a = r / dist;
    const double cos_a = std::sqrt(std::max(0.0, 1.0 - sin_a * sin_a));

    // Cull: triangles whose bounding sphere misses the cone (apex o, half-angle a, length dist).
    std::vector<const RayOccluders::Triangle*> near;
    near.reserve(64);
    for (const RayOccluders::Triangle& t : occ.triangles()) {
        glm::dvec3 v = t.centre - o;
        double along = glm::dot(v, axis);
        if (along < -t.radius || along > dist + t.radius) continue;
        double perp = glm::length(v - along * axis);
        if (perp * cos_a - along * sin_a > t.radius) continue;
        near.push_back(&t);
    }

    glm::dvec3 bx = std::abs(axis.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    bx = glm::normalize(bx - axis * glm::dot(bx, axis));
    glm::dvec3 by = glm::cross(axis, bx);
    const uint32_t n = std::max(1u, options.samples_per_axis);
    SplitMix rng{hash_point(p, options.seed)};
    uint32_t visible = 0;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < n; ++j) {
            // Uniform in solid angle over the cap: cos(theta) uniform in [cos_a, 1].
            double u = (double(i) + rng.uniform()) / double(n);
            double v = (double(j) + rng.uniform()) / double(n);
            double cos_t = 1.0 - u * (1.0 - cos_a);
            double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
            double phi = 2.0 * std::numbers::pi * v;
            glm::dvec3 d = axis * cos_t + (bx * std::cos(phi) + by * std::sin(phi)) * sin_t;
            // Distance to the sphere's near surface along d.
            double b = glm::dot(d, c - o);
            double disc = b * b - (dist * dist - r * r);
            double t_max = b - std::sqrt(std::max(0.0, disc));
            bool blocked = false;
            for (const RayOccluders::Triangle* t : near)
                if (ray_hits(*t, o, d, 0.0, t_max)) {
                    blocked = true;
                    break;
                }
            visible += blocked ? 0u : 1u;
        }
    return float(double(visible) / double(n * n));
}

} // namespace penumbra::shadow
