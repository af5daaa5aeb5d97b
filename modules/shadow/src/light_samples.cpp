// Spherical Fibonacci samples over a light's visible cap and their solid-angle weights.
#include "penumbra/shadow/light_samples.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow {

LightSamples fibonacci_cap_samples(glm::vec3 centre, float radius, glm::vec3 axis, float cap_angle,
                                   uint32_t n) {
    LightSamples s;
    s.centre = centre;
    s.radius = radius;
    glm::dvec3 w = glm::normalize(glm::dvec3(axis));
    glm::dvec3 helper = std::abs(w.x) < 0.7 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 u = glm::normalize(glm::cross(helper, w)), v = glm::cross(w, u);
    double zmin = std::cos(std::clamp(double(cap_angle), 0.0, M_PI));
    const double golden = M_PI * (3.0 - std::sqrt(5.0)); // the golden angle
    s.normals.reserve(n);
    for (uint32_t i = 0; i < n; ++i) {
        // Band i of n equal-area bands (Archimedes: area is linear in z), at its middle.
        double z = 1.0 - (1.0 - zmin) * (double(i) + 0.5) / double(n);
        double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        double phi = golden * double(i);
        s.normals.push_back(glm::vec3(rho * std::cos(phi) * u + rho * std::sin(phi) * v + z * w));
    }
    return s;
}

float visible_cap(glm::vec3 c, glm::vec3 bc, float br, glm::vec3& axis) {
    glm::vec3 d = bc - c;
    float dist = glm::length(d);
    axis = dist > 0.0f ? d / dist : glm::vec3(0, -1, 0);
    if (dist <= br) return float(M_PI);
    return std::min(float(M_PI), std::asin(br / dist) + float(M_PI) * 0.5f);
}

double sample_weight(glm::vec3 x, glm::vec3 n, glm::vec3 p) {
    glm::dvec3 d = glm::dvec3(p) - glm::dvec3(x);
    double len2 = glm::dot(d, d);
    double c = glm::dot(glm::dvec3(n), d);
    if (c <= 0.0 || len2 <= 0.0) return 0.0;
    return c / (len2 * std::sqrt(len2));
}

} // namespace penumbra::shadow
