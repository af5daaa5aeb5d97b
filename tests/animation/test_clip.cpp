// Clip playback: looping wraps, clamping holds, speed and direction.
#include <penumbra/animation/clip.hpp>
#include <penumbra/animation/pose.hpp>
#include <penumbra/core/check.hpp>

#include "hand_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

TEST(AnimationClip, LoopWraps) {
    ClipState c{.animation = 0, .time = 1.5f};
    c.advance(1.0f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 0.5f);
    c.advance(7.0f, 2.0f); // several laps at once: 7.5 mod 2
    EXPECT_FLOAT_EQ(c.time, 1.5f);
}

TEST(AnimationClip, SpeedScalesTime) {
    ClipState c{.animation = 0, .time = 0.0f, .speed = 2.0f};
    c.advance(0.75f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 1.5f);
    c.advance(0.75f, 2.0f); // 3.0 wraps to 1.0
    EXPECT_FLOAT_EQ(c.time, 1.0f);
}

TEST(AnimationClip, LoopBackwards) {
    ClipState c{.animation = 0, .time = 0.5f, .speed = -1.0f};
    c.advance(1.0f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 1.5f);
    EXPECT_GE(c.time, 0.0f);
}

TEST(AnimationClip, ClampHoldsTheEnds) {
    ClipState c{.animation = 0, .time = 1.5f, .speed = 1.0f, .loop = false};
    c.advance(1.0f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 2.0f);
    c.advance(1.0f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 2.0f);
    c.speed = -3.0f;
    c.advance(1.0f, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 0.0f);
}

TEST(AnimationClip, ZeroDurationAndNaN) {
    ClipState c{.animation = 0, .time = 0.3f};
    c.advance(1.0f, 0.0f);
    EXPECT_EQ(c.time, 0.0f);
    c.time = 0.5f;
    c.advance(std::nanf(""), 2.0f);
    EXPECT_EQ(c.time, 0.0f);
}

TEST(AnimationClip, AdvanceUsesTheModelsDuration) {
    assets::Model m;
    const int n = test::add_node(m, -1, test::trs({0, 0, 0}));
    test::add_channel(m, 0, n, assets::ChannelPath::Translation, assets::Interpolation::Linear,
                      {0, 4}, {0, 0, 0, 4, 0, 0}, 3);
    ClipState c{.animation = 0, .time = 3.0f};
    advance(c, m, 2.0f);
    EXPECT_FLOAT_EQ(c.time, 1.0f);
    ClipState bad{.animation = 1};
    EXPECT_THROW(advance(bad, m, 0.1f), ContractViolation);
}

TEST(AnimationClip, LoopVersusClampSampledPose) {
    // x goes 0 -> 4 over 4 s. Past the end a looping clip starts over, a clamped one holds x = 4.
    assets::Model m;
    const int n = test::add_node(m, -1, test::trs({0, 0, 0}));
    test::add_channel(m, 0, n, assets::ChannelPath::Translation, assets::Interpolation::Linear,
                      {0, 4}, {0, 0, 0, 4, 0, 0}, 3);
    Pose pose = rest_pose(m);
    ClipState loop{.animation = 0, .time = 3.0f};
    ClipState clamp{.animation = 0, .time = 3.0f, .loop = false};
    advance(loop, m, 2.0f);
    advance(clamp, m, 2.0f);
    sample_clip(m, loop, pose);
    EXPECT_NEAR(pose.local[0].translation.x, 1.0f, 1e-6f);
    sample_clip(m, clamp, pose);
    EXPECT_NEAR(pose.local[0].translation.x, 4.0f, 1e-6f);
}

} // namespace
