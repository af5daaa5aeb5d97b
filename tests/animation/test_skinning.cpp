// Skinning: reference vs fast vs parallel on random data, hand-computed influences (none, one,
// eight), the normal matrix, input packing and its errors.
#include <penumbra/animation/skinning.hpp>
#include <penumbra/core/check.hpp>
#include <penumbra/core/jobs.hpp>
#include <penumbra/core/limits.hpp>

#include "hand_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace penumbra;
using namespace penumbra::animation;

// |a - b| <= rel * max(1, |b|) per component.
void expect_close(std::span<const glm::vec3> a, std::span<const glm::vec3> b, float rel,
                  const char* what) {
    ASSERT_EQ(a.size(), b.size());
    size_t bad = 0;
    for (size_t v = 0; v < a.size(); ++v)
        for (int i = 0; i < 3; ++i) {
            const float tol = rel * std::max(1.0f, std::abs(b[v][i]));
            if (!(std::abs(a[v][i] - b[v][i]) <= tol) && bad++ < 5)
                ADD_FAILURE() << what << " vertex " << v << " component " << i << ": " << a[v][i]
                              << " vs " << b[v][i];
        }
    EXPECT_EQ(bad, 0u) << what;
}

struct Outputs {
    std::vector<glm::vec3> pos, nrm;
    explicit Outputs(size_t n) : pos(n, glm::vec3(NAN)), nrm(n, glm::vec3(NAN)) {}
    SkinOutput span() { return {pos, nrm}; }
};

std::vector<glm::mat4> random_palette(std::mt19937& rng, size_t joints) {
    std::vector<glm::mat4> p;
    for (size_t j = 0; j < joints; ++j)
        p.push_back(test::random_joint(rng, j % 7 == 3));
    return p;
}

TEST(AnimationSkinning, FastMatchesReferenceOnRandomData) {
    std::mt19937 rng(1234);
    for (int influences : {1, 2, 3, 4, 5, 8}) {
        for (size_t vertices : {size_t(1), size_t(7), size_t(1001)}) {
            const size_t joints = 64;
            const assets::Primitive p = test::random_skinned(rng, vertices, joints, influences);
            const auto palette = random_palette(rng, joints);
            auto input = build_skinning_input(p, joints);
            ASSERT_TRUE(input) << input.error().message;
            for (NormalMode mode : {NormalMode::InverseTranspose, NormalMode::Blended3x3})
                for (bool avx2 : {false, true}) { // both kernels (AVX2 only where the CPU has it)
                    SkinningOptions o;
                    o.normal_mode = mode;
                    o.allow_avx2 = avx2;
                    Outputs ref(vertices), fast(vertices);
                    skin_reference(p, palette, {p.positions, p.normals}, ref.span(), o);
                    skin_fast(*input, palette, {p.positions, p.normals}, fast.span(), o);
                    SCOPED_TRACE(testing::Message()
                                 << influences << " influences, " << vertices << " vertices, mode "
                                 << int(mode) << (avx2 ? ", AVX2" : ", SSE2"));
                    expect_close(fast.pos, ref.pos, 1e-5f, "position");
                    expect_close(fast.nrm, ref.nrm, 1e-5f, "normal");
                }
        }
    }
}

TEST(AnimationSkinning, ParallelMatchesFast) {
    std::mt19937 rng(99);
    const size_t n = 10003;
    const assets::Primitive p = test::random_skinned(rng, n, 40, 4);
    const auto palette = random_palette(rng, 40);
    auto input = build_skinning_input(p, 40);
    ASSERT_TRUE(input);
    JobSystem jobs(2);
    SkinningOptions o;
    o.grain_vertices = 256; // many jobs
    Outputs fast(n), par(n);
    skin_fast(*input, palette, {p.positions, p.normals}, fast.span(), o);
    skin_parallel(jobs, *input, palette, {p.positions, p.normals}, par.span(), o);
    // Same kernel on the same blocks: bit-identical.
    EXPECT_EQ(fast.pos, par.pos);
    EXPECT_EQ(fast.nrm, par.nrm);
}

TEST(AnimationSkinning, NormalsCanBeSwitchedOff) {
    std::mt19937 rng(5);
    const assets::Primitive p = test::random_skinned(rng, 9, 4, 2);
    const auto palette = random_palette(rng, 4);
    auto input = build_skinning_input(p, 4);
    ASSERT_TRUE(input);
    SkinningOptions o;
    o.normals = false;
    Outputs ref(9), fast(9);
    skin_reference(p, palette, {p.positions, {}}, ref.span(), o);
    skin_fast(*input, palette, {p.positions, {}}, fast.span(), o);
    expect_close(fast.pos, ref.pos, 1e-5f, "position");
    for (const auto& nn : fast.nrm)
        EXPECT_TRUE(std::isnan(nn.x)) << "normals must not be written";
}

TEST(AnimationSkinning, ZeroInfluencesKeepTheBindPose) {
    // A primitive without JOINTS/WEIGHTS, and a vertex whose weights are all zero, stay put.
    assets::Primitive none;
    none.positions = {{1, 2, 3}, {-1, 0, 4}};
    none.normals = {{0, 1, 0}, {0, 0, 2}};
    glm::mat4 far(1.0f);
    far[3] = glm::vec4(50, 50, 50, 1);
    const glm::mat4 palette[] = {far};
    auto input = build_skinning_input(none, 1);
    ASSERT_TRUE(input);
    Outputs ref(2), fast(2);
    skin_reference(none, palette, {none.positions, none.normals}, ref.span());
    skin_fast(*input, palette, {none.positions, none.normals}, fast.span());
    for (const Outputs* o : {&ref, &fast}) {
        EXPECT_EQ(o->pos[0], glm::vec3(1, 2, 3));
        EXPECT_EQ(o->pos[1], glm::vec3(-1, 0, 4));
        EXPECT_EQ(o->nrm[1], glm::vec3(0, 0, 1));
    }

    assets::Primitive some = none;
    some.joints[0] = {glm::u16vec4(0), glm::u16vec4(0)};
    some.weights[0] = {glm::vec4(1, 0, 0, 0), glm::vec4(0)};
    auto in2 = build_skinning_input(some, 1);
    ASSERT_TRUE(in2);
    skin_fast(*in2, palette, {some.positions, some.normals}, fast.span());
    EXPECT_EQ(fast.pos[0], glm::vec3(51, 52, 53));
    EXPECT_EQ(fast.pos[1], glm::vec3(-1, 0, 4));
}

TEST(AnimationSkinning, EightInfluencesByHand) {
    // Joint k translates by t_k; with weights w_k the vertex moves by sum w_k t_k.
    assets::Primitive p;
    p.positions = {{1, 1, 1}};
    p.normals = {{0, 0, 1}};
    p.joints[0] = {{0, 1, 2, 3}};
    p.joints[1] = {{4, 5, 6, 7}};
    p.weights[0] = {{0.05f, 0.1f, 0.15f, 0.2f}};
    p.weights[1] = {{0.1f, 0.1f, 0.1f, 0.2f}};
    std::vector<glm::mat4> palette;
    glm::vec3 want(1, 1, 1);
    for (int k = 0; k < 8; ++k) {
        glm::mat4 m(1.0f);
        m[3] = glm::vec4(float(k), float(k * k), -1.0f, 1.0f);
        palette.push_back(m);
        const float w = k < 4 ? p.weights[0][0][k] : p.weights[1][0][k - 4];
        want += w * glm::vec3(m[3]);
    }
    auto input = build_skinning_input(p, 8);
    ASSERT_TRUE(input);
    EXPECT_EQ(input->block_slots[0], 8);
    Outputs ref(1), fast(1);
    skin_reference(p, palette, {p.positions, p.normals}, ref.span());
    skin_fast(*input, palette, {p.positions, p.normals}, fast.span());
    for (const Outputs* o : {&ref, &fast}) {
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(o->pos[0][i], want[i], 1e-5f);
        EXPECT_NEAR(o->nrm[0].z, 1.0f, 1e-6f);
    }
}

TEST(AnimationSkinning, InverseTransposeKeepsNormalsPerpendicular) {
    // Non-uniform scale with rotation: the surface's tangents go through M, its normal must
    // stay perpendicular to them. The blended 3x3 alone would not keep it so.
    const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
    const glm::vec3 t1 = glm::normalize(glm::vec3(1, -1, 0)), t2(0, 0, 1);
    glm::mat4 m = glm::mat4_cast(test::axis_angle(30, {0, 0, 1}));
    m[0] *= 4.0f; // stretch local x
    assets::Primitive p;
    p.positions = {{0, 0, 0}};
    p.normals = {n};
    p.joints[0] = {glm::u16vec4(0)};
    p.weights[0] = {glm::vec4(1, 0, 0, 0)};
    const glm::mat4 palette[] = {m};
    auto input = build_skinning_input(p, 1);
    ASSERT_TRUE(input);
    Outputs it(1), bl(1);
    SkinningOptions blended;
    blended.normal_mode = NormalMode::Blended3x3;
    skin_fast(*input, palette, {p.positions, p.normals}, it.span());
    skin_fast(*input, palette, {p.positions, p.normals}, bl.span(), blended);
    const glm::mat3 a(m);
    EXPECT_NEAR(glm::dot(it.nrm[0], a * t1), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(it.nrm[0], a * t2), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(it.nrm[0]), 1.0f, 1e-6f);
    EXPECT_GT(std::abs(glm::dot(bl.nrm[0], a * t1)), 0.1f);
}

TEST(AnimationSkinning, UniformScaleModesAgree) {
    std::mt19937 rng(7);
    const assets::Primitive p = test::random_skinned(rng, 64, 3, 1, false); // one joint each
    std::vector<glm::mat4> palette;
    for (int j = 0; j < 3; ++j)
        palette.push_back(glm::mat4_cast(test::axis_angle(40.0f * float(j + 1), {1, 2, 3})) * 2.5f);
    for (auto& m : palette)
        m[3] = glm::vec4(1, 2, 3, 1);
    auto input = build_skinning_input(p, 3);
    ASSERT_TRUE(input);
    Outputs it(64), bl(64);
    SkinningOptions blended;
    blended.normal_mode = NormalMode::Blended3x3;
    skin_fast(*input, palette, {p.positions, p.normals}, it.span());
    skin_fast(*input, palette, {p.positions, p.normals}, bl.span(), blended);
    expect_close(bl.nrm, it.nrm, 1e-5f, "normal");
}

TEST(AnimationSkinning, MirroredJointFlipsNormalsTheRightWay) {
    // A reflection (det < 0): the inverse-transpose of diag(-1, 1, 1) maps +x normals to -x.
    glm::mat4 mirror(1.0f);
    mirror[0][0] = -1.0f;
    assets::Primitive p;
    p.positions = {{1, 0, 0}};
    p.normals = {{1, 0, 0}};
    p.joints[0] = {glm::u16vec4(0)};
    p.weights[0] = {glm::vec4(1, 0, 0, 0)};
    const glm::mat4 palette[] = {mirror};
    auto input = build_skinning_input(p, 1);
    ASSERT_TRUE(input);
    Outputs ref(1), fast(1);
    skin_reference(p, palette, {p.positions, p.normals}, ref.span());
    skin_fast(*input, palette, {p.positions, p.normals}, fast.span());
    EXPECT_EQ(ref.nrm[0], glm::vec3(-1, 0, 0));
    EXPECT_EQ(fast.nrm[0], glm::vec3(-1, 0, 0));
}

TEST(AnimationSkinning, SingularMatrixGivesZeroNormals) {
    assets::Primitive p;
    p.positions = {{1, 2, 3}};
    p.normals = {{0, 1, 0}};
    p.joints[0] = {glm::u16vec4(0)};
    p.weights[0] = {glm::vec4(1, 0, 0, 0)};
    glm::mat4 flat(1.0f);
    flat[1] = glm::vec4(0); // squashes y
    const glm::mat4 palette[] = {flat};
    auto input = build_skinning_input(p, 1);
    ASSERT_TRUE(input);
    Outputs ref(1), fast(1);
    skin_reference(p, palette, {p.positions, p.normals}, ref.span());
    skin_fast(*input, palette, {p.positions, p.normals}, fast.span());
    EXPECT_EQ(ref.nrm[0], glm::vec3(0));
    EXPECT_EQ(fast.nrm[0], glm::vec3(0));
    EXPECT_EQ(fast.pos[0], glm::vec3(1, 0, 3));
}

TEST(AnimationSkinning, PackingDropsZeroWeights) {
    assets::Primitive p;
    p.positions.assign(5, glm::vec3(0));
    p.joints[0] = {{0, 1, 2, 3}, {3, 2, 1, 0}, {1, 1, 1, 1}, {2, 0, 0, 0}, {0, 1, 0, 0}};
    p.weights[0] = {
        {1, 0, 0, 0}, {0, 0.5f, 0, 0.5f}, {0, 0, 0, 1}, {1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}};
    auto in = build_skinning_input(p, 4);
    ASSERT_TRUE(in);
    ASSERT_EQ(in->block_count(), 2u);
    EXPECT_EQ(in->block_slots[0], 2); // the busiest of vertices 0..3 has two influences
    EXPECT_EQ(in->block_slots[1], 2); // vertex 4
    // Slot 0 of block 0: each vertex's first non-zero influence.
    EXPECT_EQ(in->joints[0], 0);
    EXPECT_EQ(in->joints[1], 2);
    EXPECT_EQ(in->joints[2], 1);
    EXPECT_EQ(in->joints[3], 2);
    EXPECT_EQ(in->weights[4 + 0], 0.0f); // vertex 0 has no second influence: padding
    EXPECT_EQ(in->joints[4 + 1], 0);
    EXPECT_EQ(in->weights[4 + 1], 0.5f);
}

TEST(AnimationSkinning, BadInfluencesAreDataErrors) {
    assets::Primitive p;
    p.positions.assign(2, glm::vec3(0));
    p.joints[0] = {{0, 9, 0, 0}, {40, 0, 0, 0}};
    p.weights[0] = {{1, 0, 0, 0}, {1, 0, 0, 0}};
    auto r = build_skinning_input(p, 10, "CesiumMan.glb mesh 0");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, Errc::InvalidData);
    EXPECT_NE(r.error().message.find("CesiumMan.glb mesh 0"), std::string::npos);
    EXPECT_NE(r.error().message.find("joint 40"), std::string::npos);

    p.joints[0][1] = {1, 0, 0, 0};
    EXPECT_TRUE(build_skinning_input(p, 10)) << "zero-weight index 9 < 10 is fine";
    p.joints[0][0] = {0, 200, 0, 0}; // out of range but weight 0: dropped, not an error
    EXPECT_TRUE(build_skinning_input(p, 10));

    auto big = build_skinning_input(p, limits::kMaxJoints + 1);
    ASSERT_FALSE(big);
    EXPECT_EQ(big.error().code, Errc::Unsupported);

    assets::Primitive unweighted = p;
    unweighted.weights[0][1] = glm::vec4(0);
    EXPECT_TRUE(build_skinning_input(unweighted, limits::kMaxJoints - 1));
    auto full = build_skinning_input(unweighted, limits::kMaxJoints);
    ASSERT_FALSE(full);
    EXPECT_EQ(full.error().code, Errc::Unsupported);

    assets::Primitive short_arrays = p;
    short_arrays.weights[0].pop_back();
    auto s = build_skinning_input(short_arrays, 10);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, Errc::InvalidData);
}

TEST(AnimationSkinning, ContractViolations) {
    std::mt19937 rng(3);
    const assets::Primitive p = test::random_skinned(rng, 8, 4, 2);
    auto input = build_skinning_input(p, 4);
    ASSERT_TRUE(input);
    const auto palette = random_palette(rng, 3); // one joint short
    Outputs o(8), small(7);
    EXPECT_THROW(skin_fast(*input, palette, {p.positions, p.normals}, o.span()), ContractViolation);
    const auto full = random_palette(rng, 4);
    EXPECT_THROW(skin_fast(*input, full, {p.positions, p.normals}, small.span()),
                 ContractViolation);
    EXPECT_THROW(skin_reference(p, palette, {p.positions, p.normals}, o.span()), ContractViolation);
}

TEST(AnimationSkinning, RigidTransform) {
    glm::mat4 m = glm::mat4_cast(test::axis_angle(90, {0, 0, 1}));
    m[0] *= 2.0f;
    m[3] = glm::vec4(1, 0, 0, 1);
    const std::vector<glm::vec3> pos = {{1, 0, 0}}, nrm = {{1, 0, 0}};
    Outputs o(1);
    transform_rigid(m, {pos, nrm}, o.span());
    EXPECT_NEAR(o.pos[0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(o.pos[0].y, 2.0f, 1e-6f);
    EXPECT_NEAR(o.nrm[0].y, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(o.nrm[0]), 1.0f, 1e-6f);
}

} // namespace
