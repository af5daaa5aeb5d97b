// Joint matrices of a hand-made two-joint skin against an independent double-precision
// computation, and skinned positions through the whole chain (the mesh node is ignored).
#include <penumbra/animation/palette.hpp>
#include <penumbra/animation/pose.hpp>
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>

#include "gltf_double.hpp"
#include "hand_models.hpp"

#include <gtest/gtest.h>

namespace {

using namespace penumbra;
using namespace penumbra::animation;
using assets::ChannelPath;
using assets::Interpolation;

// Node 0: the skinned mesh node, with a transform of its own that glTF says to ignore.
// Node 1: root joint; node 2: its child joint. Inverse bind matrices from the rest pose.
assets::Model two_joint_skin() {
    assets::Model m;
    test::add_node(m, -1, test::trs({100, 0, 0}, test::axis_angle(70, {1, 1, 0}), {5, 5, 5}));
    test::add_node(m, -1, test::trs({0, 1, 0}, test::axis_angle(15, {0, 0, 1})));
    test::add_node(m, 1, test::trs({0, 2, 0}, glm::quat(1, 0, 0, 0), {1, 1.5f, 1}));
    m.nodes[0].mesh = 0;
    m.nodes[0].skin = 0;
    assets::Skin skin;
    skin.joints = {1, 2};
    const auto rest = test::dbl::world(m, test::dbl::sample_pose(m, -1, 0));
    for (int j : skin.joints)
        skin.inverse_bind.push_back(glm::mat4(glm::inverse(rest[size_t(j)])));
    m.skins.push_back(skin);

    assets::Primitive p;
    p.positions = {{0, 1, 0}, {0.5f, 2, 0}, {0, 3, 0.5f}, {1, 4, 0}};
    p.normals = {{1, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    p.joints[0] = {{0, 1, 0, 0}, {0, 1, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}};
    p.weights[0] = {{1, 0, 0, 0}, {0.3f, 0.7f, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
    p.indices = {0, 1, 2, 1, 2, 3};
    m.meshes.resize(1);
    m.meshes[0].primitives.push_back(p);

    const glm::quat bend = test::axis_angle(60, {1, 0, 0});
    test::add_channel(m, 0, 2, ChannelPath::Rotation, Interpolation::Linear, {0, 1},
                      {0, 0, 0, 1, bend.x, bend.y, bend.z, bend.w}, 4);
    test::add_channel(m, 0, 1, ChannelPath::Translation, Interpolation::Linear, {0, 1},
                      {0, 1, 0, 0.5f, 1, -1}, 3);
    return m;
}

TEST(AnimationPalette, RestPoseJointsAreIdentity) {
    const assets::Model m = two_joint_skin();
    std::vector<glm::mat4> world(m.nodes.size()), joints(2);
    world_matrices(build_hierarchy(m), rest_pose(m), world);
    joint_matrices(m.skins[0], world, joints);
    for (const auto& j : joints)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(j[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
}

TEST(AnimationPalette, TwoJointSkinMatchesDoublePrecision) {
    const assets::Model m = two_joint_skin();
    const assets::Primitive& prim = m.meshes[0].primitives[0];
    const Hierarchy h = build_hierarchy(m);
    Pose pose = rest_pose(m);
    std::vector<glm::mat4> world(m.nodes.size()), joints(2);
    std::vector<glm::vec3> pos(prim.vertex_count()), nrm(prim.vertex_count());
    for (float t : {0.0f, 0.25f, 0.5f, 1.0f}) {
        sample_clip(m, 0, t, pose);
        world_matrices(h, pose, world);
        joint_matrices(m.skins[0], world, joints);
        const auto wd = test::dbl::world(m, test::dbl::sample_pose(m, 0, t));
        const auto jd = test::dbl::joints(m.skins[0], wd);
        for (size_t j = 0; j < 2; ++j)
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    EXPECT_NEAR(joints[j][c][r], jd[j][c][r], 1e-5) << "t " << t << " joint " << j;

        skin_reference(prim, joints, {prim.positions, prim.normals}, {pos, nrm});
        for (size_t v = 0; v < prim.vertex_count(); ++v) {
            const glm::dvec3 want =
                test::dbl::skin_position(prim, jd, v, glm::dvec3(prim.positions[v]));
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(pos[v][i], want[i], 1e-5) << "t " << t << " v " << v;
        }
    }
}

TEST(AnimationPalette, MissingInverseBindMeansIdentity) {
    assets::Skin skin;
    skin.joints = {0};
    std::vector<glm::mat4> world = {glm::mat4(2.0f)};
    std::vector<glm::mat4> out(1);
    joint_matrices(skin, world, out);
    EXPECT_EQ(out[0], world[0]);
}

TEST(AnimationPalette, BadSpansAreContractViolations) {
    const assets::Model m = two_joint_skin();
    std::vector<glm::mat4> world(m.nodes.size()), small(1), world_short(2);
    EXPECT_THROW(joint_matrices(m.skins[0], world, small), ContractViolation);
    std::vector<glm::mat4> joints(2);
    EXPECT_THROW(joint_matrices(m.skins[0], world_short, joints), ContractViolation);
}

} // namespace
