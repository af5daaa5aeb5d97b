// Blending: cross-fade endpoints and middle, N-way blends, the speed blend space.
#include <penumbra/animation/blend.hpp>
#include <penumbra/core/check.hpp>

#include "hand_models.hpp"

#include <gtest/gtest.h>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

Pose pose_of(std::vector<assets::Transform> t, std::vector<std::vector<float>> w = {}) {
    Pose p;
    p.local = std::move(t);
    p.weights = w.empty() ? std::vector<std::vector<float>>(p.local.size()) : std::move(w);
    return p;
}

void expect_same(const assets::Transform& a, const assets::Transform& b, float eps = 1e-6f) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.translation[i], b.translation[i], eps);
        EXPECT_NEAR(a.scale[i], b.scale[i], eps);
    }
    EXPECT_NEAR(std::abs(glm::dot(a.rotation, b.rotation)), 1.0f, eps); // same rotation
}

const Pose kA = pose_of({test::trs({0, 0, 0}, glm::quat(1, 0, 0, 0), {1, 1, 1}),
                         test::trs({1, 1, 1}, test::axis_angle(10, {1, 0, 0}))},
                        {{0.0f, 1.0f}, {}});
const Pose kB = pose_of({test::trs({2, 4, 6}, test::axis_angle(90, {0, 0, 1}), {3, 3, 3}),
                         test::trs({-1, 1, 1}, test::axis_angle(-80, {1, 0, 0}))},
                        {{1.0f, 0.0f}, {}});

TEST(AnimationBlend, CrossFadeEndpoints) {
    Pose out;
    cross_fade(kA, kB, 0.0f, out);
    for (size_t i = 0; i < 2; ++i)
        expect_same(out.local[i], kA.local[i]);
    EXPECT_EQ(out.weights[0], kA.weights[0]);
    cross_fade(kA, kB, 1.0f, out);
    for (size_t i = 0; i < 2; ++i)
        expect_same(out.local[i], kB.local[i]);
    EXPECT_EQ(out.weights[0], kB.weights[0]);
    cross_fade(kA, kB, 7.0f, out); // clamped to 1
    expect_same(out.local[0], kB.local[0]);
}

TEST(AnimationBlend, CrossFadeMiddle) {
    Pose out;
    cross_fade(kA, kB, 0.5f, out);
    // Lerped T and S, slerped R: half of 90 degrees about z is 45 degrees.
    expect_same(out.local[0], test::trs({1, 2, 3}, test::axis_angle(45, {0, 0, 1}), {2, 2, 2}));
    expect_same(out.local[1], test::trs({0, 1, 1}, test::axis_angle(-35, {1, 0, 0})));
    EXPECT_NEAR(out.weights[0][0], 0.5f, 1e-7f);
    EXPECT_NEAR(out.weights[0][1], 0.5f, 1e-7f);
}

TEST(AnimationBlend, CrossFadeTakesTheShortArc) {
    Pose a = pose_of({test::trs({0, 0, 0})});
    Pose b = pose_of({test::trs({0, 0, 0}, -test::axis_angle(90, {0, 0, 1}))}); // stored as -q
    Pose out;
    cross_fade(a, b, 0.5f, out);
    expect_same(out.local[0], test::trs({0, 0, 0}, test::axis_angle(45, {0, 0, 1})));
}

TEST(AnimationBlend, CrossFadeMayWriteIntoAnInput) {
    Pose a = kA;
    Pose want;
    cross_fade(kA, kB, 0.25f, want);
    cross_fade(a, kB, 0.25f, a);
    for (size_t i = 0; i < 2; ++i) { // the same arithmetic, so bit-identical
        EXPECT_EQ(a.local[i].translation, want.local[i].translation);
        EXPECT_EQ(a.local[i].rotation, want.local[i].rotation);
        EXPECT_EQ(a.local[i].scale, want.local[i].scale);
    }
    EXPECT_EQ(a.weights, want.weights);
}

TEST(AnimationBlend, TwoWayBlendIsCrossFade) {
    const Pose* poses[] = {&kA, &kB};
    const float w[] = {3.0f, 1.0f}; // normalised: 0.75 / 0.25
    Pose out, want;
    blend_poses(poses, w, out);
    cross_fade(kA, kB, 0.25f, want);
    for (size_t i = 0; i < 2; ++i)
        expect_same(out.local[i], want.local[i]);
}

TEST(AnimationBlend, OneHotAndZeroWeights) {
    const Pose c = pose_of({test::trs({9, 9, 9}), test::trs({8, 8, 8})}, {{0.3f, 0.3f}, {}});
    const Pose* poses[] = {&kA, &kB, &c};
    Pose out;
    const float only_c[] = {0, 0, 1};
    blend_poses(poses, only_c, out);
    for (size_t i = 0; i < 2; ++i)
        expect_same(out.local[i], c.local[i]);
    const float only_a[] = {2, 0, 0};
    blend_poses(poses, only_a, out);
    for (size_t i = 0; i < 2; ++i)
        expect_same(out.local[i], kA.local[i]);
    const float none[] = {0, 0, 0};
    EXPECT_THROW(blend_poses(poses, none, out), ContractViolation);
    const float negative[] = {1, -1, 1};
    EXPECT_THROW(blend_poses(poses, negative, out), ContractViolation);
}

TEST(AnimationBlend, ThreeWayTranslationsAreTheWeightedMean) {
    const Pose c = pose_of({test::trs({9, 9, 9}), test::trs({8, 8, 8})}, {{0.3f, 0.3f}, {}});
    const Pose* poses[] = {&kA, &kB, &c};
    const float w[] = {0.2f, 0.3f, 0.5f};
    Pose out;
    blend_poses(poses, w, out);
    const glm::vec3 want = 0.2f * kA.local[0].translation + 0.3f * kB.local[0].translation +
                           0.5f * c.local[0].translation;
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(out.local[0].translation[i], want[i], 1e-5f);
    EXPECT_NEAR(out.weights[0][0], 0.2f * 0.0f + 0.3f * 1.0f + 0.5f * 0.3f, 1e-6f);
    EXPECT_NEAR(glm::length(out.local[0].rotation), 1.0f, 1e-6f);
}

TEST(AnimationBlend, SpeedBlendWeights) {
    const float speeds[] = {0.0f, 1.4f, 4.0f}; // idle, walk, run
    float w[3];
    speed_blend_weights(speeds, 0.7f, w);
    EXPECT_NEAR(w[0], 0.5f, 1e-6f);
    EXPECT_NEAR(w[1], 0.5f, 1e-6f);
    EXPECT_EQ(w[2], 0.0f);
    speed_blend_weights(speeds, 2.7f, w);
    EXPECT_EQ(w[0], 0.0f);
    EXPECT_NEAR(w[1], 0.5f, 1e-6f);
    EXPECT_NEAR(w[2], 0.5f, 1e-6f);
    speed_blend_weights(speeds, 1.4f, w);
    EXPECT_NEAR(w[1], 1.0f, 1e-6f);
    speed_blend_weights(speeds, -1.0f, w);
    EXPECT_EQ(w[0], 1.0f);
    speed_blend_weights(speeds, 10.0f, w);
    EXPECT_EQ(w[2], 1.0f);
    EXPECT_EQ(w[0] + w[1], 0.0f);
}

} // namespace
