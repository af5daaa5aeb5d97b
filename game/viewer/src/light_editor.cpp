#include "light_editor.hpp"

#include "penumbra/core/limits.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace penumbra::viewer {
namespace {

glm::vec3 position(ecs::Registry& reg, ecs::Entity e) {
    return glm::vec3(reg.get<scene::WorldTransform>(e).value[3]);
}

void set_position(ecs::Registry& reg, ecs::Entity e, glm::vec3 p) {
    reg.get<scene::WorldTransform>(e).value[3] = glm::vec4(p, 1.0f);
}

// The world-space ray through window pixel `mouse`.
void mouse_ray(const scene::CameraView& v, glm::vec2 mouse, glm::vec2 size, glm::vec3& origin,
               glm::vec3& dir) {
    const glm::vec2 ndc(2.0f * mouse.x / std::max(size.x, 1.0f) - 1.0f,
                        1.0f - 2.0f * mouse.y / std::max(size.y, 1.0f));
    // Reversed-Z: depth 1 is the near plane, 0.5 twice as far.
    glm::vec4 a = v.inv_view_proj * glm::vec4(ndc, 1.0f, 1.0f);
    glm::vec4 b = v.inv_view_proj * glm::vec4(ndc, 0.5f, 1.0f);
    origin = glm::vec3(a) / a.w;
    dir = glm::normalize(glm::vec3(b) / b.w - origin);
}

} // namespace

void LightEditor::adopt(ecs::Registry& reg) {
    lights_.clear();
    selected = -1;
    for (ecs::Entity e : scene::lights_in_order(reg)) {
        if (!reg.has<scene::NodeRef>(e)) { // a default light: already free
            lights_.push_back(e);
            continue;
        }
        ecs::Entity free = reg.create();
        glm::mat4 m(1.0f);
        m[3] = glm::vec4(position(reg, e), 1.0f);
        reg.emplace<scene::WorldTransform>(free, m);
        const auto* name = reg.try_get<scene::Name>(e);
        reg.emplace<scene::Name>(free, name ? name->value : "light");
        reg.emplace<scene::SphereLight>(free, reg.get<scene::SphereLight>(e));
        reg.remove<scene::SphereLight>(e);
        lights_.push_back(free);
    }
}

bool LightEditor::add(ecs::Registry& reg, const scene::Aabb& bounds) {
    if (lights_.size() >= limits::kMaxLights) return false;
    const scene::Aabb b = bounds.empty() ? scene::Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)} : bounds;
    const float r = std::max(b.radius(), 0.5f);
    int order = 0;
    for (ecs::Entity e : lights_)
        order = std::max(order, reg.get<scene::SphereLight>(e).order + 1);
    // Spread around the top of the bounds so a new light is not on top of the last one.
    const float a = 0.8f + 2.4f * float(lights_.size());
    const glm::vec3 p =
        b.center() + glm::vec3(std::cos(a) * r * 0.6f, r * 1.5f, std::sin(a) * r * 0.6f);
    ecs::Entity e = reg.create();
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(p, 1.0f);
    reg.emplace<scene::WorldTransform>(e, m);
    reg.emplace<scene::Name>(e, "light" + std::to_string(order));
    reg.emplace<scene::SphereLight>(
        e, scene::SphereLight{glm::vec3(1.0f), 8.0f * r * r, r * 0.05f, 0.0f, order, true});
    lights_.push_back(e);
    selected = int(lights_.size()) - 1;
    return true;
}

void LightEditor::remove(ecs::Registry& reg, size_t index) {
    if (index >= lights_.size()) return;
    reg.destroy(lights_[index]);
    lights_.erase(lights_.begin() + long(index));
    if (selected >= int(lights_.size())) selected = int(lights_.size()) - 1;
}

int LightEditor::pick(ecs::Registry& reg, const scene::CameraView& v, glm::vec2 mouse,
                      glm::vec2 size) const {
    int best = -1;
    float best_depth = 0.0f;
    for (size_t i = 0; i < lights_.size(); ++i) {
        const glm::vec3 p = position(reg, lights_[i]);
        const glm::vec4 c = v.view_proj * glm::vec4(p, 1.0f);
        if (c.w <= 0.0f) continue; // behind the eye
        const glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * size.x, (0.5f - c.y / c.w * 0.5f) * size.y);
        // The sphere's radius on screen (the window's height spans yfov).
        const float r = reg.get<scene::SphereLight>(lights_[i]).radius;
        const float on_screen = r / c.w / std::tan(v.yfov * 0.5f) * size.y * 0.5f;
        if (glm::length(px - mouse) > std::max(on_screen, 12.0f)) continue;
        if (best < 0 || c.w < best_depth) best = int(i), best_depth = c.w;
    }
    return best;
}

void LightEditor::drag(ecs::Registry& reg, size_t index, const scene::CameraView& v,
                       glm::vec2 mouse, glm::vec2 size) const {
    if (index >= lights_.size()) return;
    const glm::vec3 p = position(reg, lights_[index]);
    glm::vec3 o, d;
    mouse_ray(v, mouse, size, o, d);
    const float denom = glm::dot(d, v.forward);
    if (std::abs(denom) < 1e-6f) return;
    const float t = glm::dot(p - o, v.forward) / denom;
    if (t > 0.0f) set_position(reg, lights_[index], o + d * t);
}

} // namespace penumbra::viewer
