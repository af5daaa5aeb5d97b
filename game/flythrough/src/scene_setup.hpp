// Loading a scene for the runners: import, instantiate, pick the camera (or frame the bounds and
// say so), add a default spherical light when the file has none, apply light overrides.
#pragma once

#include "procedural.hpp"

#include "penumbra/assets/model.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/camera.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace penumbra::flythrough {

struct LoadedScene {
    std::shared_ptr<const assets::Model> model;
    ecs::Entity instance;
    std::optional<ecs::Entity> camera; // the named camera's entity, if found
    scene::CameraParams camera_params;
    size_t procedural_triangles = 0; // the generated caster's (procedural scenes)
};

struct SceneOverrides {
    std::optional<int> light_count;
    std::optional<float> light_radius;
};

Result<LoadedScene> load_scene(ecs::Registry& reg, const std::filesystem::path& file,
                               const std::string& camera_name, const SceneOverrides& overrides);

// The triangle-sweep scene (procedural.hpp) with the same light overrides.
Result<LoadedScene> load_procedural(ecs::Registry& reg, const ProceduralScene& desc,
                                    const SceneOverrides& overrides);

// Keeps the first N lights (adding default ones above the scene when there are fewer) and
// overrides every radius; `what` names the scene in messages.
void apply_light_overrides(ecs::Registry& reg, const std::string& what,
                           const SceneOverrides& overrides);

// The view of the loaded scene's camera (or the framed fallback) at this frame.
scene::CameraView scene_camera(ecs::Registry& reg, const LoadedScene& s, int width, int height);

} // namespace penumbra::flythrough
