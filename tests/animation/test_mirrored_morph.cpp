// The skinning system re-places a morph-only mesh by its node's matrix every frame: when that
// node turns mirrored the triangles must be rewound (outward, as the scene bakes rigid meshes),
// and frames that do not change the handedness must not touch the topology.
#include <penumbra/animation/animation_system.hpp>
#include <penumbra/core/jobs.hpp>
#include <penumbra/scene/components.hpp>
#include <penumbra/scene/instantiate.hpp>

#include "testing/closed_cube.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace {

using namespace penumbra;

// The closed test cube with one morph target (a stretch), under a node of scale `node_scale`.
std::shared_ptr<assets::Model> morphing_cube_model(glm::vec3 node_scale) {
    assets::Primitive p = test::closed_cube();
    assets::MorphTarget stretch;
    for (const glm::vec3& v : p.positions)
        stretch.position_deltas.push_back({0.0f, v.y, 0.0f}); // doubles the height at weight 1
    p.morph_targets = {stretch};
    auto m = std::make_shared<assets::Model>();
    m->meshes.resize(1);
    m->meshes[0].primitives.push_back(p);
    assets::Node n;
    n.mesh = 0;
    n.local.scale = node_scale;
    n.morph_weights = {1.0f};
    m->nodes.push_back(n);
    m->roots = {0};
    return m;
}

double signed_volume(const scene::WorldGeometry& g) {
    return test::signed_volume(g.positions, g.indices);
}

TEST(MirroredMorph, FollowsItsNodeTurningMirroredAndStaysOutward) {
    ecs::Registry reg;
    ecs::Entity root = scene::instantiate(reg, morphing_cube_model({1.0f, 1.0f, 1.0f}));
    ecs::Entity node = reg.get<scene::SceneInstance>(root).nodes[0];
    ecs::Entity geo = reg.get<scene::SceneInstance>(root).geometry[0];
    ASSERT_TRUE(reg.has<scene::DeformedMesh>(geo));
    JobSystem jobs(0);
    animation::SkinningSystem skinning;
    uint64_t version = reg.get<scene::WorldGeometry>(geo).topology_version;
    int bumps = 0;
    for (int frame = 0; frame < 6; ++frame) {
        // Frames 0-2 plain, 3-5 mirrored: only the skinning system re-places this mesh.
        const bool mirrored = frame >= 3;
        reg.get<scene::LocalTransform>(node).value.scale = {mirrored ? -1.0f : 1.0f, 1.0f, 1.0f};
        scene::update_world_transforms(reg);
        skinning.update(reg, jobs);
        const auto& g = reg.get<scene::WorldGeometry>(geo);
        EXPECT_EQ(g.mirrored, mirrored) << frame;
        EXPECT_NEAR(signed_volume(g), 2.0, 1e-4) << frame; // morphed to height 2, outward
        bumps += g.topology_version != version;
        version = g.topology_version;
    }
    EXPECT_EQ(bumps, 1); // once, at the turn
}

} // namespace
