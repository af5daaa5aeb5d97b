// Brute-force CPU references the wedge model is measured against: the exact fraction of a
// spherical light a point sees, by many stratified rays against every triangle (the quantity
// DESIGN.md defines: solid-angle fraction of the light sphere, no cosine), and the hard
// point-light answer by one ray. Slow by design: tests and the lead's comparison tool only.
#pragma once

#include "penumbra/shadow/wedge.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

// A triangle soup prepared for ray casting (double precision, both sides block).
class RayOccluders {
public:
    void add(std::span<const glm::vec3> positions, std::span<const uint32_t> indices);
    void clear() { tris_.clear(); }
    size_t size() const { return tris_.size(); }

    // True when a triangle crosses the open segment a -> b.
    bool segment_blocked(const glm::dvec3& a, const glm::dvec3& b) const;

    struct Triangle {
        glm::dvec3 a, e1, e2;
        glm::dvec3 centre;
        double radius;
    };
    const std::vector<Triangle>& triangles() const { return tris_; }

private:
    std::vector<Triangle> tris_;
};

struct ReferenceOptions {
    uint32_t samples_per_axis = 32; // samples_per_axis^2 stratified rays over the light's cap
    uint32_t seed = 1;              // jitter; the same point and seed give the same answer
};

// Fraction of the light sphere's solid angle that p sees unoccluded, in [0, 1]. Rays are
// stratified (jittered grid) in solid angle over the spherical cap the sphere subtends and go
// from p to the sphere's near surface. A point inside the light sees all of it.
float reference_visibility(const RayOccluders& occluders, const ShadowLight& light, glm::vec3 p,
                           const ReferenceOptions& options = {});

// 1 when the segment p -> light centre is unobstructed, else 0 (the hard shadow).
float hard_visibility(const RayOccluders& occluders, glm::vec3 light_centre, glm::vec3 p);

} // namespace penumbra::shadow
