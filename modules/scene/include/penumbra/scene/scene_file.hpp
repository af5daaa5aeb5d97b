// Loading a scene file for the programs that render one (flythrough, comparison, soak, viewer):
// import, instantiate, pick the named camera (or frame the bounds and say so), add default
// spherical lights when the file has too few, apply light overrides (DESIGN's conventions).
#pragma once

#include "penumbra/assets/model.hpp"
#include "penumbra/core/error.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/scene/camera.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace penumbra::scene {

struct LoadedScene {
    std::shared_ptr<const assets::Model> model; // null for scenes built in code
    ecs::Entity instance;
    std::optional<ecs::Entity> camera; // the named camera's entity, if found
    CameraParams camera_params;
};

struct SceneOverrides {
    std::optional<int> light_count;    // use the first N lights (adding defaults up to N)
    std::optional<float> light_radius; // every light's sphere radius
    int lights_when_none = 1;          // default lights added to a file that has none
};

// Keeps the first N lights (adding default ones above the scene when there are fewer) and
// overrides every radius; `what` names the scene in messages.
void apply_light_overrides(ecs::Registry& reg, const std::string& what,
                           const SceneOverrides& overrides);

// The camera named `camera_name` of the registry's scene (none: framed from bounds, said once).
void pick_camera(ecs::Registry& reg, const std::string& what, const std::string& camera_name,
                 LoadedScene& s);

// Reads the file into a model (nothing is touched on failure: a viewer keeps what it shows).
Result<std::shared_ptr<const assets::Model>> import_scene_file(const std::filesystem::path& file);

// Instantiates an imported model into the registry with its camera and lights.
LoadedScene place_scene(ecs::Registry& reg, std::shared_ptr<const assets::Model> model,
                        const std::string& camera_name, const SceneOverrides& overrides);

// import_scene_file() then place_scene().
Result<LoadedScene> load_scene_file(ecs::Registry& reg, const std::filesystem::path& file,
                                    const std::string& camera_name,
                                    const SceneOverrides& overrides);

// The view of the loaded scene's camera (or the framed fallback) at this frame.
CameraView scene_view(ecs::Registry& reg, const LoadedScene& s, int width, int height);

} // namespace penumbra::scene
