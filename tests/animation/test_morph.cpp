// Morph targets: weighted deltas by hand, then skinning of the morphed attributes.
#include <penumbra/animation/morph.hpp>
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>

#include <gtest/gtest.h>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

assets::Primitive morph_triangle() {
    assets::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    p.indices = {0, 1, 2};
    assets::MorphTarget up, side;
    up.position_deltas = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
    up.normal_deltas = {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
    side.position_deltas = {{1, 0, 0}, {1, 0, 0}, {-1, 0, 0}}; // no normal deltas
    p.morph_targets = {up, side};
    return p;
}

TEST(AnimationMorph, WeightedDeltas) {
    const assets::Primitive p = morph_triangle();
    std::vector<glm::vec3> pos(3), nrm(3);
    const float w[] = {0.5f, -2.0f};
    apply_morph(p, w, pos, nrm);
    // base + 0.5 * up - 2 * side
    EXPECT_EQ(pos[0], glm::vec3(-2, 0, 0.5f));
    EXPECT_EQ(pos[1], glm::vec3(-1, 0, 1));
    EXPECT_EQ(pos[2], glm::vec3(2, 1, 1.5f));
    EXPECT_EQ(nrm[0], glm::vec3(0.5f, 0, 1));
    EXPECT_EQ(nrm[1], glm::vec3(0, 0, 1));
    EXPECT_EQ(nrm[2], glm::vec3(0, 0.5f, 1));
}

TEST(AnimationMorph, MissingWeightsCountAsZero) {
    const assets::Primitive p = morph_triangle();
    std::vector<glm::vec3> pos(3);
    const float w[] = {1.0f};
    apply_morph(p, w, pos, {});
    EXPECT_EQ(pos[2], glm::vec3(0, 1, 3));
    apply_morph(p, {}, pos, {});
    EXPECT_EQ(pos[2], p.positions[2]);
}

TEST(AnimationMorph, ThenSkin) {
    assets::Primitive p = morph_triangle();
    p.joints[0].assign(3, glm::u16vec4(0));
    p.weights[0].assign(3, glm::vec4(1, 0, 0, 0));
    std::vector<glm::vec3> mp(3), mn(3), out(3), on(3);
    const float w[] = {1.0f, 0.0f};
    apply_morph(p, w, mp, mn);
    glm::mat4 j(1.0f);
    j[3] = glm::vec4(10, 0, 0, 1); // translate by +10 x
    const glm::mat4 joints[] = {j};
    auto input = build_skinning_input(p, 1);
    ASSERT_TRUE(input) << input.error().message;
    skin_fast(*input, joints, {mp, mn}, {out, on});
    EXPECT_NEAR(out[1].x, 11.0f, 1e-6f);
    EXPECT_NEAR(out[1].z, 2.0f, 1e-6f);
    const glm::vec3 n0 = glm::normalize(glm::vec3(1, 0, 1));
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(on[0][i], n0[i], 1e-6f);
}

TEST(AnimationMorph, WrongSpanIsAContractViolation) {
    const assets::Primitive p = morph_triangle();
    std::vector<glm::vec3> pos(2);
    EXPECT_THROW(apply_morph(p, {}, pos, {}), ContractViolation);
}

} // namespace
