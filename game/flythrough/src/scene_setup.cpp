#include "scene_setup.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>

namespace penumbra::flythrough {

void apply_light_overrides(ecs::Registry& reg, const std::string& what, const SceneOverrides& ov) {
    auto lights = scene::lights_in_order(reg);
    scene::Aabb bounds = scene::scene_bounds(reg);
    int want = ov.light_count.value_or(std::max<int>(1, int(lights.size())));
    want = std::clamp(want, 1, int(limits::kMaxLights));
    if (lights.empty())
        log::info("flythrough", "{}: no lights: adding a default spherical light", what);
    // Default lights above the scene, spread around its centre.
    for (int i = int(lights.size()); i < want; ++i) {
        ecs::Entity e = reg.create();
        float r = std::max(bounds.empty() ? 1.0f : bounds.radius(), 0.5f);
        glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
        float a = 0.8f + 2.4f * float(i);
        glm::vec3 p = c + glm::vec3(std::cos(a) * r * 0.6f, r * 1.5f, std::sin(a) * r * 0.6f);
        glm::mat4 m(1.0f);
        m[3] = glm::vec4(p, 1.0f);
        reg.emplace<scene::WorldTransform>(e, m);
        reg.emplace<scene::Name>(e, "default_light" + std::to_string(i));
        reg.emplace<scene::SphereLight>(e, scene::SphereLight{glm::vec3(1.0f), 2.0f * r * r * 4.0f,
                                                              r * 0.05f, 0.0f, 1000 + i, true});
    }
    lights = scene::lights_in_order(reg);
    for (size_t i = 0; i < lights.size(); ++i) {
        auto& l = reg.get<scene::SphereLight>(lights[i]);
        if (int(i) >= want) l.enabled = false;
        if (ov.light_radius) l.radius = *ov.light_radius;
    }
}

Result<LoadedScene> load_procedural(ecs::Registry& reg, const ProceduralScene& desc,
                                    const SceneOverrides& ov) {
    LoadedScene s;
    s.procedural_triangles = build_procedural_scene(reg, desc);
    s.camera = scene::find_camera(reg, "main");
    if (s.camera) {
        const auto& cam = reg.get<scene::CameraComponent>(*s.camera).camera;
        s.camera_params = {cam.yfov, cam.znear};
    }
    apply_light_overrides(reg, "procedural scene", ov);
    return s;
}

Result<LoadedScene> load_scene(ecs::Registry& reg, const std::filesystem::path& file,
                               const std::string& camera_name, const SceneOverrides& ov) {
    assets::LoadReport report;
    auto model = assets::load_gltf(file, {}, &report);
    if (!model) return model.error();
    LoadedScene s;
    s.model = std::make_shared<const assets::Model>(std::move(*model));
    s.instance = scene::instantiate(reg, s.model);
    scene::update_world_transforms(reg);
    s.camera = scene::find_camera(reg, camera_name);
    if (s.camera) {
        const auto& cam = reg.get<scene::CameraComponent>(*s.camera).camera;
        s.camera_params = {cam.yfov, cam.znear};
    } else {
        log::info("flythrough", "{}: no camera named '{}': framing the scene from its bounds",
                  file.string(), camera_name);
    }

    apply_light_overrides(reg, file.string(), ov);
    return s;
}

scene::CameraView scene_camera(ecs::Registry& reg, const LoadedScene& s, int width, int height) {
    if (s.camera && reg.alive(*s.camera))
        return scene::make_view(reg.get<scene::WorldTransform>(*s.camera).value, s.camera_params,
                                width, height);
    return scene::frame_bounds(scene::scene_bounds(reg), s.camera_params, width, height);
}

} // namespace penumbra::flythrough
