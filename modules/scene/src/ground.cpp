#include "penumbra/scene/ground.hpp"

#include "penumbra/scene/components.hpp"
#include "penumbra/scene/instantiate.hpp"

#include <algorithm>

namespace penumbra::scene {

bool has_ground(ecs::Registry& reg) {
    const Aabb scene = scene_bounds(reg);
    if (scene.empty()) return false;
    const glm::vec3 se = scene.extent();
    bool found = false;
    reg.view<WorldGeometry>().each([&](WorldGeometry& g) {
        if (found || g.bounds.empty()) return;
        const glm::vec3 e = g.bounds.extent();
        const float width = std::max(e.x, e.z);
        const bool flat = e.y <= 0.05f * width;
        const bool wide = e.x >= 0.8f * se.x && e.z >= 0.8f * se.z;
        const bool bottom = g.bounds.max.y <= scene.min.y + 0.1f * std::max(se.y, 1e-6f);
        found = flat && wide && bottom && width > 0.0f;
    });
    return found;
}

ecs::Entity add_ground(ecs::Registry& reg, const Aabb& model, float size_factor) {
    const Aabb b = model.empty() ? Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)} : model;
    const float r = std::max(b.radius(), 1e-3f);
    const float half = r * size_factor;
    // Just below the lowest point: a model standing on y = min keeps its soles off the ground's
    // depth (no z-fighting) while its contact shadow stays tight.
    const float y = b.min.y - r * 1e-3f;
    const glm::vec3 c = b.center();
    WorldGeometry g;
    g.positions = {{c.x - half, y, c.z + half},
                   {c.x + half, y, c.z + half},
                   {c.x + half, y, c.z - half},
                   {c.x - half, y, c.z - half}};
    g.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
    g.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    g.indices = {0, 1, 2, 0, 2, 3}; // counter-clockwise seen from above
    g.bounds = Aabb::of(g.positions);
    g.casts_shadows = false;
    ecs::Entity e = reg.create();
    reg.emplace<Name>(e, "ground");
    reg.emplace<WorldGeometry>(e, std::move(g));
    return e;
}

} // namespace penumbra::scene
