#include "scene_setup.hpp"

namespace penumbra::flythrough {

Result<LoadedScene> load_procedural(ecs::Registry& reg, const ProceduralScene& desc,
                                    const SceneOverrides& ov) {
    LoadedScene s;
    s.procedural_triangles = build_procedural_scene(reg, desc);
    scene::pick_camera(reg, "procedural scene", "main", s);
    scene::apply_light_overrides(reg, "procedural scene", ov);
    return s;
}

Result<LoadedScene> load_scene(ecs::Registry& reg, const std::filesystem::path& file,
                               const std::string& camera_name, const SceneOverrides& ov) {
    auto s = scene::load_scene_file(reg, file, camera_name, ov);
    if (!s) return s.error();
    LoadedScene out;
    static_cast<scene::LoadedScene&>(out) = std::move(*s);
    return out;
}

} // namespace penumbra::flythrough
