// Point queries: the header-only LI evaluation plus cap crossings by brute-force segment tests.
#include "penumbra/shadow/visibility.hpp"

#include "penumbra/core/check.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow {
namespace {

// Segment from + t * d, t in (0, 1), against a triangle (Moller-Trumbore, double). Returns the
// signed crossing: +1 entering the triangle's back side, -1 its front side, 0 no hit.
int segment_crosses(const glm::dvec3& from, const glm::dvec3& d, const glm::dvec3& a,
                    const glm::dvec3& b, const glm::dvec3& c) {
    glm::dvec3 e1 = b - a, e2 = c - a;
    glm::dvec3 pv = glm::cross(d, e2);
    double det = glm::dot(e1, pv);
    if (det == 0.0) return 0;
    double inv = 1.0 / det;
    glm::dvec3 tv = from - a;
    double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return 0;
    glm::dvec3 qv = glm::cross(tv, e1);
    double v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return 0;
    double t = glm::dot(e2, qv) * inv;
    if (!(t > 0.0 && t < 1.0)) return 0;
    // det = dot(e1, cross(d, e2)) = -dot(d, cross(e1, e2)): det > 0 means d against the normal,
    // i.e. front to back.
    return det > 0.0 ? 1 : -1;
}

bool segment_hits_box(glm::vec3 a, glm::vec3 b, glm::vec3 lo, glm::vec3 hi) {
    glm::vec3 d = b - a;
    float t0 = 0.0f, t1 = 1.0f;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-30f) {
            if (a[i] < lo[i] || a[i] > hi[i]) return false;
            continue;
        }
        float ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

} // namespace

int cap_crossings(const ShadowCaster& caster, std::span<const uint8_t> lit, bool light_inside,
                  glm::vec3 from, glm::vec3 to) {
    PENUMBRA_CHECK(caster.adjacency != nullptr, "caster without adjacency");
    const MeshAdjacency& adj = *caster.adjacency;
    PENUMBRA_CHECK(lit.size() == size_t(adj.triangle_count) + 1, "facing does not match caster");
    PENUMBRA_CHECK(caster.positions.size() == adj.vertex_count, "positions do not match caster");
    const bool has_bounds = caster.bounds_min.x <= caster.bounds_max.x;
    if (has_bounds && !segment_hits_box(from, to, caster.bounds_min, caster.bounds_max)) return 0;
    const glm::dvec3 o(from), d = glm::dvec3(to) - glm::dvec3(from);
    // Inside: the faces away from the light are the caps, reversed (crossing one from its back
    // counts +1).
    const uint8_t cap = light_inside ? 0 : 1;
    const int sign = light_inside ? -1 : 1;
    int sum = 0;
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        if ((lit[t] != 0) != (cap != 0)) continue;
        const uint32_t* v = &adj.triangles[3 * t];
        sum += sign * segment_crosses(o, d, glm::dvec3(caster.positions[v[0]]),
                                      glm::dvec3(caster.positions[v[1]]),
                                      glm::dvec3(caster.positions[v[2]]));
    }
    return sum;
}

int cap_crossings(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 from,
                  glm::vec3 to) {
    PENUMBRA_CHECK(light.casters.size() == casters.size(), "light output does not match casters");
    int sum = 0;
    for (size_t c = 0; c < casters.size(); ++c)
        sum += cap_crossings(casters[c], light.casters[c].lit, light.casters[c].light_inside, from,
                             to);
    return sum;
}

float eye_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 p,
                     bool falloff) {
    const int caps = cap_crossings(light, casters, light.light.centre, p);
    // li::eye_visibility over every caster's wedges in turn: the same sum, in the same order, as
    // over the frame's concatenated array.
    float li = 1.0f - float(caps);
    for (const CasterShadow& cs : light.casters)
        for (const GpuWedge& w : cs.wedges.gpu_wedges)
            li += li::wedge_correction(w, p, falloff);
    return li;
}

float point_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, glm::vec3 p,
                       bool falloff) {
    return li::clamp01(eye_visibility(light, casters, p, falloff));
}

float path_visibility(const LightShadow& light, std::span<const ShadowCaster> casters, float li_e,
                      glm::vec3 e, glm::vec3 p, bool falloff) {
    const int caps = cap_crossings(light, casters, e, p);
    float sum = 0.0f;
    for (const CasterShadow& cs : light.casters)
        for (const GpuWedge& w : cs.wedges.gpu_wedges)
            sum += li::wedge_contribution(w, e, p, falloff);
    return li_e - float(caps) + sum;
}

} // namespace penumbra::shadow
