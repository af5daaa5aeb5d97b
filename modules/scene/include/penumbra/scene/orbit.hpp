// An orbit camera: a target, a direction (yaw, pitch) and a distance. frame_orbit() is the one
// framing of a bounding box every program uses (frame_bounds() for scenes without the named
// camera, the viewer's initial view and its reset), so a framed view looks the same everywhere.
#pragma once

#include "penumbra/scene/camera.hpp"

namespace penumbra::scene {

struct Orbit {
    glm::vec3 target{0.0f};
    float yaw = 0.0f;      // radians about +Y; 0 looks from +Z towards -Z
    float pitch = 0.0f;    // radians above the horizon, kept inside (-pi/2, pi/2)
    float distance = 1.0f; // from the target to the eye, > 0

    glm::vec3 direction() const; // unit vector from the target to the eye
    glm::vec3 eye() const { return target + direction() * distance; }
    bool operator==(const Orbit&) const = default;
};

// The three-quarter view that fits `bounds` (its bounding sphere) into a W×H image.
Orbit frame_orbit(const Aabb& bounds, const CameraParams& params, int width, int height);

// The view from the orbit; the near plane shrinks with the distance (at most params.znear) so a
// close orbit still draws what it looks at.
CameraView orbit_view(const Orbit& orbit, const CameraParams& params, int width, int height);

} // namespace penumbra::scene
