#include "penumbra/scene/lights.hpp"

#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>

namespace penumbra::scene {

std::vector<FrameLight> frame_lights(ecs::Registry& reg, float radius_scale) {
    std::vector<FrameLight> out;
    frame_lights(reg, radius_scale, out);
    return out;
}

void frame_lights(ecs::Registry& reg, float radius_scale, std::vector<FrameLight>& out) {
    out.clear();
    for (ecs::Entity e : lights_in_order(reg)) {
        const auto& l = reg.get<SphereLight>(e);
        if (!l.enabled) continue;
        if (out.size() == limits::kMaxLights) {
            log::warn("scene", "more than {} lights: the rest are ignored", limits::kMaxLights);
            break;
        }
        out.push_back({glm::vec3(reg.get<WorldTransform>(e).value[3]),
                       std::max(0.0f, l.radius * radius_scale), l.color * l.intensity, l.range});
    }
}

} // namespace penumbra::scene
