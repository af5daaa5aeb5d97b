// scene::frame_lights: the one light list of a frame (file order, enabled only, at most
// kMaxLights, radius scaled and never negative, colour times intensity).
#include "penumbra/core/limits.hpp"
#include "penumbra/scene/components.hpp"
#include "penumbra/scene/lights.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace penumbra;

namespace {

ecs::Entity add_light(ecs::Registry& reg, int order, glm::vec3 at, float radius, bool enabled) {
    ecs::Entity e = reg.create();
    reg.emplace<scene::WorldTransform>(e, scene::WorldTransform{glm::translate(glm::mat4(1), at)});
    scene::SphereLight l;
    l.order = order;
    l.radius = radius;
    l.color = {1.0f, 0.5f, 0.25f};
    l.intensity = 2.0f;
    l.enabled = enabled;
    reg.emplace<scene::SphereLight>(e, l);
    return e;
}

TEST(SceneLights, FileOrderEnabledOnlyRadiusScaled) {
    ecs::Registry reg;
    add_light(reg, 2, {2, 0, 0}, 0.5f, true);
    add_light(reg, 0, {0, 0, 0}, 1.0f, true);
    add_light(reg, 1, {1, 0, 0}, 1.0f, false);
    const auto lights = scene::frame_lights(reg, 1.5f);
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_EQ(lights[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(lights[1].position, glm::vec3(2, 0, 0));
    EXPECT_FLOAT_EQ(lights[0].radius, 1.5f);
    EXPECT_FLOAT_EQ(lights[1].radius, 0.75f);
    EXPECT_EQ(lights[0].color, glm::vec3(2.0f, 1.0f, 0.5f));
    EXPECT_EQ(scene::frame_lights(reg, -1.0f)[0].radius, 0.0f); // never negative
    EXPECT_EQ(scene::frame_lights(reg)[0].radius, 1.0f);
}

TEST(SceneLights, AtMostTheEngineLimit) {
    ecs::Registry reg;
    for (size_t i = 0; i < limits::kMaxLights + 3; ++i)
        add_light(reg, int(i), {float(i), 0, 0}, 0.1f, true);
    const auto lights = scene::frame_lights(reg);
    ASSERT_EQ(lights.size(), limits::kMaxLights);
    EXPECT_EQ(lights.back().position.x, float(limits::kMaxLights - 1));
}

} // namespace
