// Node scopes and clip bindings: a clip driving part of a model. The whole-model scope must give
// exactly sample_clip (the plain reference), a character's scope exactly the reference restricted
// to the character, and no binding may hold a channel whose target is outside its scope.
#include <penumbra/animation/pose.hpp>
#include <penumbra/animation/scope.hpp>
#include <penumbra/core/check.hpp>

#include "hand_models.hpp"
#include "two_characters.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace penumbra;
using namespace penumbra::animation;
using assets::ChannelPath;
using assets::Interpolation;

void expect_same(const assets::Transform& got, const assets::Transform& want, const char* what) {
    EXPECT_EQ(got.translation, want.translation) << what;
    EXPECT_EQ(got.rotation, want.rotation) << what;
    EXPECT_EQ(got.scale, want.scale) << what;
}

TEST(Scope, SubtreeIsParentsFirstAndOnlyTheSubtree) {
    const auto c = test::two_characters();
    EXPECT_EQ(subtree_nodes(c.model, c.a_root), (std::vector<int>{c.a_root, c.a_hip, c.a_knee}));
    EXPECT_EQ(subtree_nodes(c.model, c.b_hip), (std::vector<int>{c.b_hip, c.b_knee}));
    EXPECT_THROW(subtree_nodes(c.model, int(c.model.nodes.size())), ContractViolation);
}

TEST(Scope, PartitionGivesNestedRootsTheirOwnSubtree) {
    const auto c = test::two_characters();
    // B's hip is a root inside B's subtree: it takes hip and knee away from B.
    const std::vector<int> roots{c.a_root, c.b_root, c.b_hip};
    const NodePartition p = partition_nodes(c.model, roots);
    ASSERT_EQ(p.parts.size(), 3u);
    EXPECT_EQ(p.parts[0], (std::vector<int>{c.a_root, c.a_hip, c.a_knee}));
    EXPECT_EQ(p.parts[1], (std::vector<int>{c.b_root}));
    EXPECT_EQ(p.parts[2], (std::vector<int>{c.b_hip, c.b_knee}));
    EXPECT_EQ(p.rest, (std::vector<int>{c.prop, c.a_mesh, c.b_mesh}));
    const std::vector<int> twice{c.a_root, c.a_root};
    EXPECT_THROW(partition_nodes(c.model, twice), ContractViolation);
}

TEST(Scope, SlotsAndContracts) {
    const auto c = test::two_characters();
    const NodeScope s = make_scope(c.model, {c.b_knee, c.b_root});
    EXPECT_EQ(s.slot_of(c.b_knee), 0);
    EXPECT_EQ(s.slot_of(c.b_root), 1);
    EXPECT_EQ(s.slot_of(c.a_root), -1);
    EXPECT_EQ(s.slot_of(-5), -1);
    EXPECT_THROW(make_scope(c.model, {c.a_hip, c.a_hip}), ContractViolation);
    EXPECT_THROW(make_scope(c.model, {int(c.model.nodes.size())}), ContractViolation);
    Pose wrong = rest_pose(c.model); // whole-model shape, not the scope's
    const ClipBinding b = bind_clip(c.model, c.walk, s);
    EXPECT_THROW(sample_clip(c.model, b, s, 0.1f, wrong), ContractViolation);
}

TEST(Scope, BindingHoldsOnlyChannelsIntoTheScope) {
    const auto c = test::two_characters();
    const NodeScope a = make_scope(c.model, subtree_nodes(c.model, c.a_root));
    for (int anim : {c.idle, c.walk}) {
        const ClipBinding b = bind_clip(c.model, anim, a);
        const auto& channels = c.model.animations[size_t(anim)].channels;
        size_t into_a = 0;
        for (const auto& ch : channels)
            into_a += a.slot_of(ch.node) >= 0;
        EXPECT_EQ(b.channels.size(), into_a);
        for (size_t k = 0; k < b.channels.size(); ++k) {
            const int node = channels[size_t(b.channels[k])].node;
            EXPECT_EQ(a.nodes[size_t(b.slots[k])], node);
            EXPECT_TRUE(node == c.a_hip || node == c.a_knee) << "channel into node " << node;
        }
    }
}

// Random clips over random hierarchies: the scoped path against the plain reference.
TEST(Scope, MatchesReferenceOnWholeModelAndOnSubtrees) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int round = 0; round < 20; ++round) {
        assets::Model m;
        const int n = 3 + int(rng() % 12);
        for (int i = 0; i < n; ++i) {
            const int parent = i == 0 || rng() % 4 == 0 ? -1 : int(rng() % unsigned(i));
            test::add_node(m, parent, test::trs({u(rng), u(rng), u(rng)}));
        }
        for (int k = 0; k < 2 * n; ++k) {
            const int node = int(rng() % unsigned(n));
            const auto path = ChannelPath(rng() % 3);
            const int comps = path == ChannelPath::Rotation ? 4 : 3;
            std::vector<float> values;
            for (int key = 0; key < 3 * comps; ++key)
                values.push_back(u(rng));
            test::add_channel(m, 0, node, path, Interpolation::Linear, {0.0f, 0.4f, 1.0f},
                              std::move(values), comps);
        }
        const float t = 0.05f * float(round);
        Pose ref = rest_pose(m);
        sample_clip(m, 0, t, ref);

        const NodeScope whole = whole_model_scope(m);
        Pose got = rest_pose(m, whole);
        sample_clip(m, bind_clip(m, 0, whole), whole, t, got);
        ASSERT_EQ(got.local.size(), ref.local.size());
        for (size_t i = 0; i < ref.local.size(); ++i)
            expect_same(got.local[i], ref.local[i], "whole-model scope");

        const int root = int(rng() % unsigned(n));
        const NodeScope sub = make_scope(m, subtree_nodes(m, root));
        Pose part = rest_pose(m, sub);
        sample_clip(m, bind_clip(m, 0, sub), sub, t, part);
        for (size_t s = 0; s < sub.size(); ++s)
            expect_same(part.local[s], ref.local[size_t(sub.nodes[s])], "subtree scope");
    }
}

} // namespace
