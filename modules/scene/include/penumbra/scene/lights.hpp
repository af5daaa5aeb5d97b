// The lights one frame shades and shadows, built once per frame so every shadow method and the
// shading read the same list: each enabled SphereLight in file order (SphereLight::order), at
// most limits::kMaxLights, its radius multiplied by the frame's radius scale.
#pragma once

#include "penumbra/ecs/registry.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace penumbra::scene {

struct FrameLight {
    glm::vec3 position{0.0f};
    float radius = 0.0f;   // sphere radius (scene units) × the radius scale, never negative
    glm::vec3 color{1.0f}; // colour × intensity
    float range = 0.0f;    // 0 = infinite
};

// Lights past kMaxLights are left out, with a warning. The second form refills `out`, keeping its
// storage (what a frame loop calls).
std::vector<FrameLight> frame_lights(ecs::Registry& reg, float radius_scale = 1.0f);
void frame_lights(ecs::Registry& reg, float radius_scale, std::vector<FrameLight>& out);

} // namespace penumbra::scene
