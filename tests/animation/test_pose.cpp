// Poses: rest pose, clip sampling over it, hierarchy order and world matrices.
#include <penumbra/animation/pose.hpp>
#include <penumbra/core/check.hpp>

#include "gltf_double.hpp"
#include "hand_models.hpp"

#include <gtest/gtest.h>

namespace {

using namespace penumbra;
using namespace penumbra::animation;
using assets::ChannelPath;
using assets::Interpolation;

void expect_mat_near(const glm::mat4& got, const glm::dmat4& want, double rel) {
    double scale = 1;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            scale = std::max(scale, std::abs(want[c][r]));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(got[c][r], want[c][r], rel * scale) << "column " << c << " row " << r;
}

// Three nodes; node 1 is animated in clip 0 (T and R), node 2 in clip 1 (S), node 0 never.
assets::Model three_nodes() {
    assets::Model m;
    test::add_node(m, -1, test::trs({1, 2, 3}, test::axis_angle(30, {0, 1, 0})));
    test::add_node(m, 0, test::trs({0, 1, 0}));
    test::add_node(m, 1, test::trs({0, 0, 1}, glm::quat(1, 0, 0, 0), {2, 2, 2}));
    test::add_channel(m, 0, 1, ChannelPath::Translation, Interpolation::Linear, {0, 1},
                      {0, 0, 0, 2, 0, 0}, 3);
    const glm::quat q = test::axis_angle(90, {0, 0, 1});
    test::add_channel(m, 0, 1, ChannelPath::Rotation, Interpolation::Step, {0, 0.5f},
                      {0, 0, 0, 1, q.x, q.y, q.z, q.w}, 4);
    test::add_channel(m, 1, 2, ChannelPath::Scale, Interpolation::Linear, {0, 1},
                      {1, 1, 1, 3, 3, 3}, 3);
    return m;
}

TEST(AnimationPose, RestPoseIsTheNodesTransforms) {
    const assets::Model m = three_nodes();
    const Pose p = rest_pose(m);
    ASSERT_EQ(p.local.size(), 3u);
    EXPECT_EQ(p.local[0].translation, glm::vec3(1, 2, 3));
    EXPECT_EQ(p.local[2].scale, glm::vec3(2));
}

TEST(AnimationPose, NodesWithoutChannelsKeepTheirRestTransform) {
    const assets::Model m = three_nodes();
    Pose p = rest_pose(m);
    sample_clip(m, 0, 0.75f, p);
    EXPECT_EQ(p.local[0].translation, m.nodes[0].local.translation);
    EXPECT_EQ(p.local[0].rotation, m.nodes[0].local.rotation);
    EXPECT_EQ(p.local[2].scale, glm::vec3(2));
    EXPECT_NEAR(p.local[1].translation.x, 1.5f, 1e-6f);
    const glm::quat q = test::axis_angle(90, {0, 0, 1});
    EXPECT_NEAR(std::abs(glm::dot(p.local[1].rotation, q)), 1.0f, 1e-6f);
}

TEST(AnimationPose, SamplingResetsWhatTheLastClipMoved) {
    const assets::Model m = three_nodes();
    Pose p = rest_pose(m);
    sample_clip(m, 0, 1.0f, p);
    sample_clip(m, 1, 0.5f, p);
    EXPECT_EQ(p.local[1].translation, m.nodes[1].local.translation); // clip 1 leaves node 1 alone
    EXPECT_NEAR(p.local[2].scale.y, 2.0f, 1e-6f);
}

TEST(AnimationPose, WeightsChannelAnimatesMorphWeights) {
    assets::Model m;
    const int n = test::add_node(m, -1, test::trs({0, 0, 0}));
    m.nodes[size_t(n)].morph_weights = {0.5f, 0.5f};
    test::add_channel(m, 0, n, ChannelPath::Weights, Interpolation::Linear, {0, 2}, {0, 1, 1, 0},
                      2);
    Pose p = rest_pose(m);
    EXPECT_EQ(p.weights[0], (std::vector<float>{0.5f, 0.5f}));
    sample_clip(m, 0, 0.5f, p);
    EXPECT_NEAR(p.weights[0][0], 0.25f, 1e-6f);
    EXPECT_NEAR(p.weights[0][1], 0.75f, 1e-6f);
}

TEST(AnimationPose, MeshTargetsWithoutDefaultWeightsStartAtZero) {
    assets::Model m;
    m.meshes.resize(1);
    m.meshes[0].primitives.resize(1);
    m.meshes[0].primitives[0].morph_targets.resize(3);
    const int n = test::add_node(m, -1, test::trs({0, 0, 0}));
    m.nodes[size_t(n)].mesh = 0;
    const Pose p = rest_pose(m);
    EXPECT_EQ(p.weights[0], (std::vector<float>{0, 0, 0}));
}

TEST(AnimationPose, WrongPoseShapeIsAContractViolation) {
    const assets::Model m = three_nodes();
    Pose p;
    EXPECT_THROW(sample_clip(m, 0, 0.0f, p), ContractViolation);
    Pose ok = rest_pose(m);
    EXPECT_THROW(sample_clip(m, 5, 0.0f, ok), ContractViolation);
}

TEST(AnimationPose, LocalMatrixIsTRS) {
    const assets::Transform t =
        test::trs({1, -2, 3}, test::axis_angle(40, {1, 2, 3}), {2, 0.5f, -1});
    expect_mat_near(local_matrix(t), test::dbl::matrix(test::dbl::from(t)), 1e-6);
}

TEST(AnimationPose, WorldMatricesFollowParentsStoredAfterChildren) {
    // Node 0's parent is node 2, node 2's parent is node 1: storage order is not parents-first.
    assets::Model m;
    for (int i = 0; i < 3; ++i)
        m.nodes.emplace_back();
    m.nodes[0].parent = 2;
    m.nodes[2].parent = 1;
    m.nodes[1].children = {2};
    m.nodes[2].children = {0};
    m.roots = {1};
    m.nodes[0].local = test::trs({0, 1, 0}, test::axis_angle(20, {1, 0, 0}), {1, 2, 1});
    m.nodes[1].local = test::trs({5, 0, 0}, test::axis_angle(90, {0, 0, 1}));
    m.nodes[2].local = test::trs({0, 0, 2}, test::axis_angle(-45, {0, 1, 0}), {3, 3, 3});
    const Hierarchy h = build_hierarchy(m);
    ASSERT_EQ(h.order.size(), 3u);
    EXPECT_EQ(h.order[0], 1);
    EXPECT_EQ(h.order[1], 2);
    EXPECT_EQ(h.order[2], 0);
    std::vector<glm::mat4> world(3);
    world_matrices(h, rest_pose(m), world);
    const auto want = test::dbl::world(m, test::dbl::sample_pose(m, -1, 0));
    for (size_t i = 0; i < 3; ++i)
        expect_mat_near(world[i], want[i], 1e-6);
}

TEST(AnimationPose, CyclicHierarchyIsAContractViolation) {
    assets::Model m;
    for (int i = 0; i < 2; ++i)
        m.nodes.emplace_back();
    m.nodes[0].parent = 1;
    m.nodes[1].parent = 0;
    EXPECT_THROW(build_hierarchy(m), ContractViolation);
}

TEST(AnimationPose, AnimatedWorldMatricesMatchDoublePrecision) {
    const assets::Model m = three_nodes();
    const Hierarchy h = build_hierarchy(m);
    Pose p = rest_pose(m);
    std::vector<glm::mat4> world(m.nodes.size());
    for (float t : {0.0f, 0.3f, 0.5f, 0.9f, 2.0f}) {
        sample_clip(m, 0, t, p);
        world_matrices(h, p, world);
        const auto want = test::dbl::world(m, test::dbl::sample_pose(m, 0, t));
        for (size_t i = 0; i < m.nodes.size(); ++i)
            expect_mat_near(world[i], want[i], 1e-6);
    }
}

} // namespace
