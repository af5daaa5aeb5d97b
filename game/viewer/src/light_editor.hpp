// The viewer's lights. When a model loads, its KHR_lights_punctual lights (or the two defaults
// the scene loader adds) become free entities outside the node hierarchy, so a light stays where
// it is dragged. They can be picked on screen, dragged in the plane through them facing the
// camera, added (up to limits::kMaxLights, the engine's maximum) and removed. Registry work only,
// no GL: tests drive it with a camera view and pixel positions.
#pragma once

#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/bounds.hpp"
#include "penumbra/scene/camera.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace penumbra::viewer {

class LightEditor {
public:
    // Takes every SphereLight of the registry, in file order, out of its node (world position
    // kept). Call once after a model was placed.
    void adopt(ecs::Registry& reg);
    const std::vector<ecs::Entity>& lights() const { return lights_; }
    // A light above `bounds` (white, sized like the defaults); false at the engine's maximum.
    bool add(ecs::Registry& reg, const scene::Aabb& bounds);
    void remove(ecs::Registry& reg, size_t index);

    // The light under window pixel `mouse` (top-left origin, window `size`): within its sphere
    // on screen or 12 pixels of its centre, the nearest to the eye first. -1: none.
    int pick(ecs::Registry& reg, const scene::CameraView& view, glm::vec2 mouse,
             glm::vec2 size) const;
    // Moves light `index` under `mouse`, keeping its distance along the view direction.
    void drag(ecs::Registry& reg, size_t index, const scene::CameraView& view, glm::vec2 mouse,
              glm::vec2 size) const;

    int selected = -1;

private:
    std::vector<ecs::Entity> lights_;
};

} // namespace penumbra::viewer
