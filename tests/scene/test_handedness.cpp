// Mirrored nodes: glTF defines a primitive's winding by the sign of its node's world determinant,
// so a mesh under a negative scale keeps its outward faces only if the baked world-space indices
// are reversed. Checked by the signed volume of the world triangles of a closed cube: positive
// (counter-clockwise seen from outside) under every transform, and still after the node's
// handedness changes while running.
#include <penumbra/assets/model.hpp>
#include <penumbra/ecs/registry.hpp>
#include <penumbra/scene/components.hpp>
#include <penumbra/scene/instantiate.hpp>

#include "testing/closed_cube.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace {

using namespace penumbra;
using namespace penumbra::scene;

// The test cube, off the origin so a mirror moves it.
assets::Primitive cube() {
    return test::closed_cube({2.0f, 0.0f, 0.0f});
}

double signed_volume(const WorldGeometry& g) {
    return test::signed_volume(g.positions, g.indices);
}

std::shared_ptr<assets::Model> model_with_scales(std::initializer_list<glm::vec3> scales) {
    auto m = std::make_shared<assets::Model>();
    m->meshes.resize(1);
    m->meshes[0].primitives.push_back(cube());
    for (const glm::vec3& s : scales) {
        assets::Node n;
        n.mesh = 0;
        n.local.scale = s;
        m->roots.push_back(int(m->nodes.size()));
        m->nodes.push_back(n);
    }
    return m;
}

TEST(Handedness, TheCubeIsOrientedOutwardsUnderEveryScale) {
    ASSERT_GT(signed_volume([] {
                  WorldGeometry g;
                  g.positions = cube().positions;
                  g.indices = cube().indices;
                  return g;
              }()),
              0.99); // the fixture itself: volume 1
    ecs::Registry reg;
    instantiate(reg,
                model_with_scales({{1, 1, 1}, {-1, 1, 1}, {1, -2, 1}, {-1, -1, 1}, {-1, -1, -1}}));
    std::vector<bool> mirrored;
    reg.view<WorldGeometry>().each([&](const WorldGeometry& g) {
        mirrored.push_back(g.mirrored);
        EXPECT_GT(signed_volume(g), 0.0) << "mirrored " << g.mirrored;
    });
    ASSERT_EQ(mirrored.size(), 5u);
    EXPECT_EQ(std::count(mirrored.begin(), mirrored.end(), true), 3); // odd number of negatives
}

TEST(Handedness, ANodeTurningMirroredRewindsItsGeometryAndBumpsTheTopology) {
    ecs::Registry reg;
    ecs::Entity root = instantiate(reg, model_with_scales({{1, 1, 1}}));
    ecs::Entity node = reg.get<SceneInstance>(root).nodes[0];
    ecs::Entity geo = reg.get<SceneInstance>(root).geometry[0];
    const uint64_t before = reg.get<WorldGeometry>(geo).topology_version;
    EXPECT_FALSE(reg.get<WorldGeometry>(geo).mirrored);

    reg.get<LocalTransform>(node).value.scale = {1, 1, -3};
    update_world_transforms(reg);
    const WorldGeometry& g = reg.get<WorldGeometry>(geo);
    EXPECT_TRUE(g.mirrored);
    EXPECT_GT(g.topology_version, before); // the shadow module rebuilds its adjacency
    EXPECT_NEAR(signed_volume(g), 3.0, 1e-4);

    const uint64_t mirrored_version = g.topology_version;
    reg.get<LocalTransform>(node).value.translation = {0, 5, 0}; // a move keeps the winding
    update_world_transforms(reg);
    EXPECT_EQ(reg.get<WorldGeometry>(geo).topology_version, mirrored_version);

    reg.get<LocalTransform>(node).value.scale = {2, 1, 1};
    update_world_transforms(reg);
    EXPECT_FALSE(reg.get<WorldGeometry>(geo).mirrored);
    EXPECT_NEAR(signed_volume(reg.get<WorldGeometry>(geo)), 2.0, 1e-4);
}

TEST(Handedness, AFlatMatrixKeepsTheWindingItHad) {
    // Scaled to zero on one axis (hidden) and rotating: the determinant is rounding noise of
    // either sign, and must not flip the winding (and rebuild the shadow adjacency) frame by frame.
    ecs::Registry reg;
    ecs::Entity root = instantiate(reg, model_with_scales({{1, 1, 1}}));
    ecs::Entity node = reg.get<SceneInstance>(root).nodes[0];
    ecs::Entity geo = reg.get<SceneInstance>(root).geometry[0];
    for (bool mirrored : {false, true}) {
        reg.get<LocalTransform>(node).value.scale = {mirrored ? -1.0f : 1.0f, 1, 1};
        update_world_transforms(reg);
        const uint64_t version = reg.get<WorldGeometry>(geo).topology_version;
        for (int frame = 0; frame < 50; ++frame) {
            auto& t = reg.get<LocalTransform>(node).value;
            t.scale = {0.0f, 1.0f + 0.01f * float(frame), 1.0f};
            t.rotation = glm::angleAxis(0.37f * float(frame), glm::normalize(glm::vec3(1, 2, 3)));
            update_world_transforms(reg);
            EXPECT_EQ(reg.get<WorldGeometry>(geo).mirrored, mirrored) << frame;
        }
        EXPECT_EQ(reg.get<WorldGeometry>(geo).topology_version, version);
    }
}

} // namespace
