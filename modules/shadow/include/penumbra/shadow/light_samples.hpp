// Sample points on a spherical light for the Heckbert/Herf reference, and the per-point weights
// that make their average the quantity DESIGN defines: the fraction of the light sphere's solid
// angle a point sees.
//
// Why points on the sphere and not on one disk. The disk a receiver sees turns with the receiver:
// a fixed disk through the centre seen 30° off its axis is an ellipse 13 % too narrow, so its
// average is not the solid-angle fraction. Points spread evenly over the sphere's surface are
// right for every receiver at once when each counts with the solid angle its patch subtends from
// the receiver, dΩ = cos α dA / d² (0 on the far side): a visible patch of the near cap is a
// visible cone of directions, because nothing sits inside the light. The points are a spherical
// Fibonacci lattice over the cap of the sphere that any receiver can see: one point per
// equal-area band, turning by the golden angle, deterministic (a stratified set: its error on an
// edge falls much faster than 1/sqrt(N) and a 1024-point set stays under one 8-bit step).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace penumbra::shadow {

struct LightSamples {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    std::vector<glm::vec3> normals; // unit; sample k is centre + radius · normals[k]
    glm::vec3 position(size_t k) const { return centre + radius * normals[k]; }
};

// n points over the cap of the sphere around `axis` (unit) of half-angle `cap_angle` (radians,
// up to π for the whole sphere), equal area each.
LightSamples fibonacci_cap_samples(glm::vec3 centre, float radius, glm::vec3 axis, float cap_angle,
                                   uint32_t n);

// The cap of a light that receivers inside the sphere (bounds_centre, bounds_radius) can see:
// axis towards the bounds, half-angle asin(R / D) + 90° (the whole sphere when the light is
// inside the bounds sphere). Returns the half-angle and writes the axis.
float visible_cap(glm::vec3 light_centre, glm::vec3 bounds_centre, float bounds_radius,
                  glm::vec3& axis);

// Solid-angle weight of sample point x (outward unit normal n) seen from p: cos α / d², 0 when
// the patch faces away from p.
double sample_weight(glm::vec3 x, glm::vec3 n, glm::vec3 p);

} // namespace penumbra::shadow
