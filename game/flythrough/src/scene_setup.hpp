// The runners' scenes: a glTF file through the scene module's loader (scene_file.hpp), or the
// triangle sweep's procedural scene (procedural.hpp), with the same light overrides.
#pragma once

#include "procedural.hpp"

#include "penumbra/scene/scene_file.hpp"

namespace penumbra::flythrough {

using scene::SceneOverrides;

struct LoadedScene : scene::LoadedScene {
    size_t procedural_triangles = 0; // the generated caster's (procedural scenes)
};

Result<LoadedScene> load_scene(ecs::Registry& reg, const std::filesystem::path& file,
                               const std::string& camera_name, const SceneOverrides& overrides);

Result<LoadedScene> load_procedural(ecs::Registry& reg, const ProceduralScene& desc,
                                    const SceneOverrides& overrides);

inline scene::CameraView scene_camera(ecs::Registry& reg, const LoadedScene& s, int width,
                                      int height) {
    return scene::scene_view(reg, s, width, height);
}

} // namespace penumbra::flythrough
