// A copy of penumbra-flythrough's scene loading (game/ executables do not share code).
// Loading a scene for the runners: import, instantiate, pick the camera (or frame the bounds and
// say so), add a default spherical light when the file has none, apply light overrides.
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/camera.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace penumbra::compare {

struct LoadedScene {
    std::shared_ptr<const assets::Model> model;
    ecs::Entity instance;
    std::optional<ecs::Entity> camera; // the named camera's entity, if found
    scene::CameraParams camera_params;
};

struct SceneOverrides {
    std::optional<int> light_count;
    std::optional<float> light_radius;
};

Result<LoadedScene> load_scene(ecs::Registry& reg, const std::filesystem::path& file,
                               const std::string& camera_name, const SceneOverrides& overrides);

// The view of the loaded scene's camera (or the framed fallback) at this frame.
scene::CameraView scene_camera(ecs::Registry& reg, const LoadedScene& s, int width, int height);

} // namespace penumbra::compare
