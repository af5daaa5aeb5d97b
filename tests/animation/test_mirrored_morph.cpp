// The skinning system re-places a morph-only mesh by its node's matrix every frame: when that
// node turns mirrored the triangles must be rewound (outward, as the scene bakes rigid meshes),
// and frames that do not change the handedness must not touch the topology.
#include <penumbra/animation/animation_system.hpp>
#include <penumbra/core/jobs.hpp>
#include <penumbra/scene/components.hpp>
#include <penumbra/scene/instantiate.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace {

using namespace penumbra;

// A closed unit cube with outward, counter-clockwise faces and one morph target (a stretch).
std::shared_ptr<assets::Model> morphing_cube_model(glm::vec3 node_scale) {
    assets::Primitive p;
    for (int i = 0; i < 8; ++i)
        p.positions.push_back(glm::vec3(float(i & 1), float((i >> 1) & 1), float(i >> 2)));
    p.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    for (const glm::vec3& v : p.positions)
        p.normals.push_back(glm::normalize(v - glm::vec3(0.5f)));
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
    double v = 0.0;
    for (size_t t = 0; t + 2 < g.indices.size(); t += 3) {
        const glm::dvec3 a(g.positions[g.indices[t]]), b(g.positions[g.indices[t + 1]]),
            c(g.positions[g.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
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
