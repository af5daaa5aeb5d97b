// Samplers against hand-computed values: STEP, LINEAR (slerp and nlerp, shortest path),
// CUBICSPLINE (with the tangents scaled by a non-unit key interval) and morph weights.
#include <penumbra/animation/sampler.hpp>
#include <penumbra/core/check.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace penumbra;
using namespace penumbra::animation;
using assets::AnimationSampler;
using assets::Interpolation;

AnimationSampler make(Interpolation i, std::vector<float> times, std::vector<float> values,
                      int components) {
    AnimationSampler s;
    s.interpolation = i;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = components;
    return s;
}

void expect_vec3(const glm::vec3& got, float x, float y, float z, float eps = 1e-6f) {
    EXPECT_NEAR(got.x, x, eps);
    EXPECT_NEAR(got.y, y, eps);
    EXPECT_NEAR(got.z, z, eps);
}

// Same rotation (q and -q are equal rotations).
void expect_rotation(const glm::quat& got, float x, float y, float z, float w, float eps = 1e-6f) {
    const float sign = (got.x * x + got.y * y + got.z * z + got.w * w) < 0 ? -1.0f : 1.0f;
    EXPECT_NEAR(sign * got.x, x, eps);
    EXPECT_NEAR(sign * got.y, y, eps);
    EXPECT_NEAR(sign * got.z, z, eps);
    EXPECT_NEAR(sign * got.w, w, eps);
}

const float kS45 = std::sqrt(0.5f); // sin 45 = cos 45

TEST(AnimationSampler, StepHoldsPreviousKey) {
    const auto s = make(Interpolation::Step, {0, 1, 3}, {1, 2, 3, 4, 5, 6, 7, 8, 9}, 3);
    expect_vec3(sample_vec3(s, -1.0f), 1, 2, 3); // before the first key: first value
    expect_vec3(sample_vec3(s, 0.0f), 1, 2, 3);
    expect_vec3(sample_vec3(s, 0.999f), 1, 2, 3);
    expect_vec3(sample_vec3(s, 1.0f), 4, 5, 6);
    expect_vec3(sample_vec3(s, 2.5f), 4, 5, 6);
    expect_vec3(sample_vec3(s, 3.0f), 7, 8, 9);
    expect_vec3(sample_vec3(s, 10.0f), 7, 8, 9); // after the last key: last value
}

TEST(AnimationSampler, LinearTranslation) {
    const auto s = make(Interpolation::Linear, {0, 1, 3}, {1, 2, 3, 4, 5, 6, 7, 8, 9}, 3);
    expect_vec3(sample_vec3(s, -5.0f), 1, 2, 3);
    expect_vec3(sample_vec3(s, 0.25f), 1.75f, 2.75f, 3.75f);
    expect_vec3(sample_vec3(s, 1.0f), 4, 5, 6);
    expect_vec3(sample_vec3(s, 2.0f), 5.5f, 6.5f, 7.5f); // half of the 2 s interval
    expect_vec3(sample_vec3(s, 4.0f), 7, 8, 9);
}

TEST(AnimationSampler, SingleKeyIsConstant) {
    const auto s = make(Interpolation::Linear, {2}, {1, 2, 3}, 3);
    expect_vec3(sample_vec3(s, 0.0f), 1, 2, 3);
    expect_vec3(sample_vec3(s, 2.0f), 1, 2, 3);
    expect_vec3(sample_vec3(s, 7.0f), 1, 2, 3);
}

TEST(AnimationSampler, LinearRotationSlerp) {
    // Identity to 90 degrees about +z over 2 s; at t = 0.5 (u = 1/4) slerp gives 22.5 degrees.
    const auto s = make(Interpolation::Linear, {0, 2}, {0, 0, 0, 1, 0, 0, kS45, kS45}, 4);
    expect_rotation(sample_rotation(s, 0.5f), 0, 0, 0.19509032f, 0.98078528f);
    expect_rotation(sample_rotation(s, 1.0f), 0, 0, 0.38268343f, 0.92387953f);
    expect_rotation(sample_rotation(s, 2.0f), 0, 0, kS45, kS45);
}

TEST(AnimationSampler, LinearRotationNlerpOption) {
    const auto s = make(Interpolation::Linear, {0, 2}, {0, 0, 0, 1, 0, 0, kS45, kS45}, 4);
    SampleOptions nlerp;
    nlerp.rotation = RotationInterp::Nlerp;
    // normalize(0.75 * (0,0,0,1) + 0.25 * (0,0,s,s)), s = sqrt(1/2).
    const float z = 0.25f * kS45, w = 0.75f + 0.25f * kS45;
    const float len = std::sqrt(z * z + w * w);
    const glm::quat q = sample_rotation(s, 0.5f, nlerp);
    expect_rotation(q, 0, 0, z / len, w / len);
    EXPECT_GT(std::abs(q.z - 0.19509032f), 1e-3f) << "nlerp should differ from slerp off-centre";
    // At the middle of an interval nlerp and slerp agree (symmetry).
    expect_rotation(sample_rotation(s, 1.0f, nlerp), 0, 0, 0.38268343f, 0.92387953f);
}

TEST(AnimationSampler, ShortestPathWhenDotIsNegative) {
    // The second key is stored as -q (dot with the first key < 0): still a 90 degree turn, so
    // the middle must be +45 degrees about z, not the long way round.
    const auto s = make(Interpolation::Linear, {0, 1}, {0, 0, 0, 1, 0, 0, -kS45, -kS45}, 4);
    for (RotationInterp mode : {RotationInterp::Slerp, RotationInterp::Nlerp}) {
        SampleOptions o;
        o.rotation = mode;
        const glm::quat q = sample_rotation(s, 0.5f, o);
        expect_rotation(q, 0, 0, 0.38268343f, 0.92387953f);
        const glm::vec3 x = q * glm::vec3(1, 0, 0);
        expect_vec3(x, kS45, kS45, 0);
    }
}

TEST(AnimationSampler, CubicSplineScalesTangentsByInterval) {
    // Keys at t = 1 and t = 3 (interval 2 s); per key (in-tangent, value, out-tangent).
    const auto s = make(Interpolation::CubicSpline, {1, 3},
                        {9, 9, 9, 0, 0, 0, 1, 0, -2, // key 0: a0 (unused), v0, b0
                         3, 1, 0, 2, 4, 6, 9, 9, 9}, // key 1: a1, v1, b1 (unused)
                        3);
    // u = 1/2: h00 = 1/2, h10 = 1/8, h01 = 1/2, h11 = -1/8; tangents times dt = 2:
    // 0.25 * (1,0,-2) + 0.5 * (2,4,6) - 0.25 * (3,1,0) = (0.5, 1.75, 2.5).
    // (Without the dt scaling it would be (0.75, 1.875, 2.75).)
    expect_vec3(sample_vec3(s, 2.0f), 0.5f, 1.75f, 2.5f);
    // u = 1/4: h10 dt = 0.28125, h01 = 0.15625, h11 dt = -0.09375.
    expect_vec3(sample_vec3(s, 1.5f), 0.3125f, 0.53125f, 0.375f);
    // On the keys and outside them: the key values, never a tangent.
    expect_vec3(sample_vec3(s, 1.0f), 0, 0, 0);
    expect_vec3(sample_vec3(s, 3.0f), 2, 4, 6);
    expect_vec3(sample_vec3(s, 0.0f), 0, 0, 0);
    expect_vec3(sample_vec3(s, 5.0f), 2, 4, 6);
}

TEST(AnimationSampler, CubicSplineRotationIsNormalised) {
    // Zero tangents: at u = 1/2 the curve is (q0 + q1) / 2, normalised to 45 degrees about z.
    const auto s =
        make(Interpolation::CubicSpline, {0, 1},
             {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, kS45, kS45, 0, 0, 0, 0}, 4);
    const glm::quat q = sample_rotation(s, 0.5f);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    expect_rotation(q, 0, 0, 0.38268343f, 0.92387953f);
}

TEST(AnimationSampler, StepRotation) {
    const auto s = make(Interpolation::Step, {0, 1}, {0, 0, 0, 1, 0, 0, kS45, kS45}, 4);
    expect_rotation(sample_rotation(s, 0.99f), 0, 0, 0, 1);
    expect_rotation(sample_rotation(s, 1.0f), 0, 0, kS45, kS45);
}

TEST(AnimationSampler, WeightsChannel) {
    const auto s = make(Interpolation::Linear, {0, 1}, {0, 1, 1, 0.5f}, 2);
    float w[2] = {-1, -1};
    sample_weights(s, 0.25f, w);
    EXPECT_NEAR(w[0], 0.25f, 1e-7f);
    EXPECT_NEAR(w[1], 0.875f, 1e-7f);
    float one[1] = {-1};
    sample_weights(s, 1.0f, one); // a shorter span gets the first weights only
    EXPECT_FLOAT_EQ(one[0], 1.0f);
    const auto st = make(Interpolation::Step, {0, 1}, {0, 1, 1, 0.5f}, 2);
    sample_weights(st, 0.75f, w);
    EXPECT_FLOAT_EQ(w[0], 0.0f);
    EXPECT_FLOAT_EQ(w[1], 1.0f);
}

TEST(AnimationSampler, NaNTimeGivesFirstValue) {
    const auto s = make(Interpolation::Linear, {0, 1}, {1, 2, 3, 4, 5, 6}, 3);
    expect_vec3(sample_vec3(s, std::nanf("")), 1, 2, 3);
}

TEST(AnimationSampler, MalformedSamplerIsAContractViolation) {
    auto s = make(Interpolation::Linear, {0, 1}, {1, 2, 3}, 3); // one value for two keys
    EXPECT_THROW(sample_vec3(s, 0.5f), ContractViolation);
    auto r = make(Interpolation::Linear, {0, 1}, {1, 2, 3, 4, 5, 6}, 3);
    EXPECT_THROW(sample_rotation(r, 0.5f), ContractViolation); // 3 components for a rotation
}

TEST(AnimationSampler, SlerpHelpersEndpoints) {
    const glm::quat a(1, 0, 0, 0), b(kS45, 0, kS45, 0);
    for (float u : {0.0f, 1.0f}) {
        const glm::quat want = u == 0 ? a : b;
        const glm::quat s = slerp_shortest(a, b, u), n = nlerp_shortest(a, b, u);
        expect_rotation(s, want.x, want.y, want.z, want.w);
        expect_rotation(n, want.x, want.y, want.z, want.w);
    }
}

} // namespace
