#include "penumbra/scene/scene_file.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/limits.hpp"
#include "penumbra/core/log.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::scene {

void apply_light_overrides(ecs::Registry& reg, const std::string& what, const SceneOverrides& ov) {
    auto lights = lights_in_order(reg);
    const Aabb bounds = scene_bounds(reg);
    int want = ov.light_count.value_or(lights.empty() ? ov.lights_when_none : int(lights.size()));
    want = std::clamp(want, 1, int(limits::kMaxLights));
    if (lights.empty())
        log::info("scene", "{}: no lights: adding {} default spherical light(s)", what,
                  std::max(want, 1));
    // Default lights above the scene, spread around its centre.
    for (int i = int(lights.size()); i < want; ++i) {
        ecs::Entity e = reg.create();
        const float r = std::max(bounds.empty() ? 1.0f : bounds.radius(), 0.5f);
        const glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
        const float a = 0.8f + 2.4f * float(i);
        const glm::vec3 p = c + glm::vec3(std::cos(a) * r * 0.6f, r * 1.5f, std::sin(a) * r * 0.6f);
        glm::mat4 m(1.0f);
        m[3] = glm::vec4(p, 1.0f);
        reg.emplace<WorldTransform>(e, m);
        reg.emplace<Name>(e, "default_light" + std::to_string(i));
        reg.emplace<SphereLight>(
            e, SphereLight{glm::vec3(1.0f), 2.0f * r * r * 4.0f, r * 0.05f, 0.0f, 1000 + i, true});
    }
    lights = lights_in_order(reg);
    for (size_t i = 0; i < lights.size(); ++i) {
        auto& l = reg.get<SphereLight>(lights[i]);
        if (int(i) >= want) l.enabled = false;
        if (ov.light_radius) l.radius = *ov.light_radius;
    }
}

void pick_camera(ecs::Registry& reg, const std::string& what, const std::string& camera_name,
                 LoadedScene& s) {
    s.camera = find_camera(reg, camera_name);
    if (s.camera) {
        const auto& cam = reg.get<CameraComponent>(*s.camera).camera;
        s.camera_params = {cam.yfov, cam.znear};
    } else {
        log::info("scene", "{}: no camera named '{}': framing the scene from its bounds", what,
                  camera_name);
    }
}

Result<std::shared_ptr<const assets::Model>> import_scene_file(const std::filesystem::path& file) {
    assets::LoadReport report;
    auto model = assets::load_gltf(file, {}, &report);
    if (!model) return model.error();
    return std::make_shared<const assets::Model>(std::move(*model));
}

LoadedScene place_scene(ecs::Registry& reg, std::shared_ptr<const assets::Model> model,
                        const std::string& camera_name, const SceneOverrides& ov) {
    LoadedScene s;
    s.model = std::move(model);
    const std::string what = s.model->source.string();
    s.instance = instantiate(reg, s.model); // also attaches the nodes' AnimationHints
    update_world_transforms(reg);
    pick_camera(reg, what, camera_name, s);
    apply_light_overrides(reg, what, ov);
    return s;
}

Result<LoadedScene> load_scene_file(ecs::Registry& reg, const std::filesystem::path& file,
                                    const std::string& camera_name, const SceneOverrides& ov) {
    auto model = import_scene_file(file);
    if (!model) return model.error();
    return place_scene(reg, std::move(*model), camera_name, ov);
}

CameraView scene_view(ecs::Registry& reg, const LoadedScene& s, int width, int height) {
    if (s.camera && reg.alive(*s.camera))
        return make_view(reg.get<WorldTransform>(*s.camera).value, s.camera_params, width, height);
    return frame_bounds(scene_bounds(reg), s.camera_params, width, height);
}

} // namespace penumbra::scene
