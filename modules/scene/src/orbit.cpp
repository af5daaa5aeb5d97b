#include "penumbra/scene/orbit.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::scene {

glm::vec3 Orbit::direction() const {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

Orbit frame_orbit(const Aabb& bounds, const CameraParams& params, int width, int height) {
    Aabb b = bounds.empty() ? Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)} : bounds;
    float radius = std::max(b.radius(), 1e-3f);
    float aspect = float(std::max(width, 1)) / float(std::max(height, 1));
    // The smaller of the vertical and horizontal half angles holds the bounding sphere.
    float half =
        0.5f * std::min(params.yfov, 2.0f * std::atan(std::tan(params.yfov * 0.5f) * aspect));
    Orbit o;
    o.target = b.center();
    o.distance = radius / std::sin(half) * 1.05f;
    // From (0.6, 0.55, 1) normalised: above and to the right of the +Z side.
    o.yaw = std::atan2(0.6f, 1.0f);
    o.pitch = std::atan2(0.55f, std::sqrt(0.6f * 0.6f + 1.0f));
    return o;
}

CameraView orbit_view(const Orbit& orbit, const CameraParams& params, int width, int height) {
    CameraParams p = params;
    p.znear = std::max(1e-4f, std::min(params.znear, orbit.distance * 0.01f));
    return look_at(orbit.eye(), orbit.target, p, width, height);
}

} // namespace penumbra::scene
