// The animation module on the real glTF sample files (../shared/assets/gltf), loaded by the
// importer: keyframed cubes, two small skins checked against double-precision math written
// here, two characters skinned over their whole clip, node animation and morph weights.
#include <penumbra/animation/blend.hpp>
#include <penumbra/animation/morph.hpp>
#include <penumbra/animation/palette.hpp>
#include <penumbra/animation/pose.hpp>
#include <penumbra/animation/skinning.hpp>
#include <penumbra/assets/gltf.hpp>

#include "gltf_double.hpp"
#include "testing/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

using namespace penumbra;
using namespace penumbra::animation;
using assets::ChannelPath;
using assets::Interpolation;
using assets::Model;

// Each file is imported once per test binary.
const Model& model(const std::string& rel) {
    static std::map<std::string, Model> cache;
    auto it = cache.find(rel);
    if (it == cache.end()) {
        assets::LoadOptions o;
        o.load_images = false;
        auto r = assets::load_gltf(test::shared_gltf(rel), o);
        EXPECT_TRUE(r) << r.error().message;
        it = cache.emplace(rel, r ? std::move(r).value() : Model{}).first;
    }
    return it->second;
}

int animation_named(const Model& m, const std::string& name) {
    for (size_t i = 0; i < m.animations.size(); ++i)
        if (m.animations[i].name == name) return int(i);
    return -1;
}

// The model's world matrices for a pose, and its double-precision twin.
std::vector<glm::mat4> world_of(const Model& m, const Pose& pose) {
    std::vector<glm::mat4> w(m.nodes.size());
    world_matrices(build_hierarchy(m), pose, w);
    return w;
}

// ---- InterpolationTest: nine cubes, one channel each ----

struct CubeCase {
    const char* animation;
    ChannelPath path;
};

class InterpolationTestCubes : public testing::TestWithParam<CubeCase> {};

TEST_P(InterpolationTestCubes, AreWhereTheirKeyframesSay) {
    PENUMBRA_REQUIRE_SHARED();
    const Model& m = model("InterpolationTest/InterpolationTest.glb");
    const int a = animation_named(m, GetParam().animation);
    ASSERT_GE(a, 0) << GetParam().animation;
    const assets::Animation& anim = m.animations[size_t(a)];
    ASSERT_EQ(anim.channels.size(), 1u);
    const assets::AnimationChannel& ch = anim.channels[0];
    ASSERT_EQ(ch.path, GetParam().path);
    const assets::AnimationSampler& s = anim.samplers[size_t(ch.sampler)];
    const bool rotation = ch.path == ChannelPath::Rotation;

    // Chosen times: every key, the middle and a quarter of every interval, before and after.
    std::vector<double> times = {-1.0, double(s.times.back()) + 1.0};
    for (size_t k = 0; k < s.times.size(); ++k) {
        times.push_back(s.times[k]);
        if (k + 1 < s.times.size()) {
            times.push_back(0.5 * (double(s.times[k]) + s.times[k + 1]));
            times.push_back(0.75 * double(s.times[k]) + 0.25 * s.times[k + 1]);
        }
    }
    Pose pose = rest_pose(m);
    for (const double t : times) {
        sample_clip(m, a, float(t), pose);
        const std::vector<double> want = test::dbl::sample(s, t, rotation);
        const assets::Transform& got = pose.local[size_t(ch.node)];
        SCOPED_TRACE(testing::Message() << GetParam().animation << " at t = " << t);
        if (rotation) {
            const double dot = got.rotation.x * want[0] + got.rotation.y * want[1] +
                               got.rotation.z * want[2] + got.rotation.w * want[3];
            EXPECT_NEAR(std::abs(dot), 1.0, 1e-6);
        } else {
            const glm::vec3 v = ch.path == ChannelPath::Translation ? got.translation : got.scale;
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(v[i], want[size_t(i)], 1e-5);
        }
        // And the cube itself, in the world.
        const auto world = world_of(m, pose);
        const auto wd = test::dbl::world(m, test::dbl::sample_pose(m, a, t));
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r)
                EXPECT_NEAR(world[size_t(ch.node)][c][r], wd[size_t(ch.node)][c][r], 1e-5);
    }
}

INSTANTIATE_TEST_SUITE_P(AnimationFiles, InterpolationTestCubes,
                         testing::Values(CubeCase{"Step Translation", ChannelPath::Translation},
                                         CubeCase{"Linear Translation", ChannelPath::Translation},
                                         CubeCase{"CubicSpline Translation",
                                                  ChannelPath::Translation},
                                         CubeCase{"Step Rotation", ChannelPath::Rotation},
                                         CubeCase{"Linear Rotation", ChannelPath::Rotation},
                                         CubeCase{"CubicSpline Rotation", ChannelPath::Rotation},
                                         CubeCase{"Step Scale", ChannelPath::Scale},
                                         CubeCase{"Linear Scale", ChannelPath::Scale},
                                         CubeCase{"CubicSpline Scale", ChannelPath::Scale}),
                         [](const auto& info) {
                             std::string n = info.param.animation;
                             n.erase(std::remove(n.begin(), n.end(), ' '), n.end());
                             return n;
                         });

TEST(AnimationFiles, InterpolationTestHandPickedValues) {
    // Numbers read off the file's keyframes (see the accessors of InterpolationTest.glb).
    PENUMBRA_REQUIRE_SHARED();
    const Model& m = model("InterpolationTest/InterpolationTest.glb");
    Pose pose = rest_pose(m);
    auto y_at = [&](const char* name, float t) {
        const int a = animation_named(m, name);
        EXPECT_GE(a, 0) << name;
        if (a < 0) return NAN;
        sample_clip(m, a, t, pose);
        return pose.local[size_t(m.animations[size_t(a)].channels[0].node)].translation.y;
    };
    // STEP keys (0, 6.665), (0.4583, 10), (0.8333, 6): hold the earlier key.
    EXPECT_NEAR(y_at("Step Translation", 0.3f), 6.665226f, 1e-5f);
    EXPECT_NEAR(y_at("Step Translation", 0.6f), 10.0f, 1e-5f);
    // LINEAR keys (0, 6.621), (0.41667, 10): halfway is their mean.
    EXPECT_NEAR(y_at("Linear Translation", 0.2083333f), 0.5f * (6.621015f + 10.0f), 1e-4f);
    // CUBICSPLINE on its keys: the key values, not the (zero) tangents.
    EXPECT_NEAR(y_at("CubicSpline Translation", 0.0f), 6.640117f, 1e-5f);
    EXPECT_NEAR(y_at("CubicSpline Translation", 0.4166667f), 10.0f, 1e-4f);
    // LINEAR rotation from 0 to -45 degrees about z: halfway is -22.5 degrees.
    const int lr = animation_named(m, "Linear Rotation");
    ASSERT_GE(lr, 0);
    sample_clip(m, lr, 0.2083333f, pose);
    const glm::quat q = pose.local[size_t(m.animations[size_t(lr)].channels[0].node)].rotation;
    EXPECT_NEAR(std::abs(q.z), 0.19509032f, 1e-5f);
    EXPECT_NEAR(std::abs(q.w), 0.98078528f, 1e-5f);
}

// ---- Skins checked against double precision ----

void expect_skin_matches_double(const char* rel, std::initializer_list<double> times) {
    const Model& m = model(rel);
    ASSERT_FALSE(m.animations.empty());
    ASSERT_FALSE(m.skins.empty());
    Pose pose = rest_pose(m);
    std::vector<glm::mat4> joints;
    for (const double t : times) {
        sample_clip(m, 0, float(t), pose);
        const auto world = world_of(m, pose);
        const auto wd = test::dbl::world(m, test::dbl::sample_pose(m, 0, t));
        for (size_t n = 0; n < m.nodes.size(); ++n) {
            const assets::Node& node = m.nodes[n];
            if (node.mesh < 0 || node.skin < 0) continue;
            const assets::Skin& skin = m.skins[size_t(node.skin)];
            joints.resize(skin.joints.size());
            joint_matrices(skin, world, joints);
            const auto jd = test::dbl::joints(skin, wd);
            for (size_t j = 0; j < joints.size(); ++j) {
                double scale = 1;
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r)
                        scale = std::max(scale, std::abs(jd[j][c][r]));
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r)
                        EXPECT_NEAR(joints[j][c][r], jd[j][c][r], 1e-5 * scale)
                            << rel << " t " << t << " joint " << j;
            }
            for (const assets::Primitive& p : m.meshes[size_t(node.mesh)].primitives) {
                auto input = build_skinning_input(p, joints.size(), rel);
                ASSERT_TRUE(input) << input.error().message;
                std::vector<glm::vec3> fast(p.vertex_count()), ref(p.vertex_count());
                std::vector<glm::vec3> fn(p.normals.size()), rn(p.normals.size());
                skin_fast(*input, joints, {p.positions, p.normals}, {fast, fn});
                skin_reference(p, joints, {p.positions, p.normals}, {ref, rn});
                double extent = 1;
                for (const auto& v : p.positions)
                    extent = std::max<double>(extent, glm::length(v));
                for (size_t v = 0; v < p.vertex_count(); ++v) {
                    const glm::dvec3 want =
                        test::dbl::skin_position(p, jd, v, glm::dvec3(p.positions[v]));
                    for (int i = 0; i < 3; ++i) {
                        EXPECT_NEAR(fast[v][i], want[i], 1e-5 * extent)
                            << rel << " t " << t << " v " << v;
                        EXPECT_NEAR(ref[v][i], want[i], 1e-5 * extent)
                            << rel << " t " << t << " v " << v;
                    }
                }
            }
        }
    }
}

TEST(AnimationFiles, SimpleSkinMatchesDoublePrecision) {
    PENUMBRA_REQUIRE_SHARED();
    expect_skin_matches_double("SimpleSkin/SimpleSkin.gltf",
                               {0.0, 0.7, 1.25, 2.5, 3.3, 5.5, 100.0});
}

TEST(AnimationFiles, RiggedSimpleMatchesDoublePrecision) {
    PENUMBRA_REQUIRE_SHARED();
    expect_skin_matches_double("RiggedSimple/RiggedSimple.glb", {0.0, 0.4, 1.0, 1.9, 3.0, 4.2});
}

// ---- Characters over their whole clip ----

void skin_whole_clip(const char* rel) {
    const Model& m = model(rel);
    ASSERT_FALSE(m.animations.empty());
    const float duration = m.animations[0].duration;
    ASSERT_GT(duration, 0.0f);
    const Hierarchy h = build_hierarchy(m);
    Pose pose = rest_pose(m);
    std::vector<glm::mat4> world(m.nodes.size()), joints;

    struct Target {
        const assets::Primitive* prim;
        const assets::Skin* skin;
        SkinningInput input;
        std::vector<glm::vec3> pos, nrm, ref_pos, ref_nrm;
    };
    std::vector<Target> targets;
    for (const assets::Node& node : m.nodes) {
        if (node.mesh < 0 || node.skin < 0) continue;
        for (const auto& p : m.meshes[size_t(node.mesh)].primitives) {
            const assets::Skin& skin = m.skins[size_t(node.skin)];
            auto input = build_skinning_input(p, skin.joints.size(), rel);
            ASSERT_TRUE(input) << input.error().message;
            const size_t n = p.vertex_count();
            targets.push_back({&p, &skin, std::move(input).value(), std::vector<glm::vec3>(n),
                               std::vector<glm::vec3>(p.normals.size()), std::vector<glm::vec3>(n),
                               std::vector<glm::vec3>(p.normals.size())});
        }
    }
    ASSERT_FALSE(targets.empty()) << rel << " has no skinned mesh";

    // The rest pose's skinned bounds set what "plausible" means.
    auto skin_at = [&](float t) {
        sample_clip(m, 0, t, pose);
        world_matrices(h, pose, world);
        for (Target& tg : targets) {
            joints.resize(tg.skin->joints.size());
            joint_matrices(*tg.skin, world, joints);
            skin_fast(tg.input, joints, {tg.prim->positions, tg.prim->normals}, {tg.pos, tg.nrm});
            skin_reference(*tg.prim, joints, {tg.prim->positions, tg.prim->normals},
                           {tg.ref_pos, tg.ref_nrm});
        }
    };
    skin_at(0.0f);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const Target& tg : targets)
        for (const auto& v : tg.pos)
            lo = glm::min(lo, v), hi = glm::max(hi, v);
    const float diag = glm::length(hi - lo);
    ASSERT_GT(diag, 0.0f);
    const glm::vec3 margin(diag);

    int frames = 0;
    for (float t = 0.0f; t <= duration + 1e-4f; t += 1.0f / 30.0f, ++frames) {
        skin_at(t);
        glm::vec3 flo(INFINITY), fhi(-INFINITY);
        size_t bad = 0;
        for (const Target& tg : targets) {
            for (size_t v = 0; v < tg.pos.size(); ++v) {
                const glm::vec3 p = tg.pos[v];
                const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
                const bool inside = glm::all(glm::greaterThanEqual(p, lo - margin)) &&
                                    glm::all(glm::lessThanEqual(p, hi + margin));
                if ((!finite || !inside) && bad++ < 3)
                    ADD_FAILURE() << rel << " t " << t << " vertex " << v << " at " << p.x << ", "
                                  << p.y << ", " << p.z;
                flo = glm::min(flo, p), fhi = glm::max(fhi, p);
                for (int i = 0; i < 3; ++i)
                    if (!(std::abs(p[i] - tg.ref_pos[v][i]) <= 1e-5f * std::max(1.0f, diag)) &&
                        bad++ < 3)
                        ADD_FAILURE() << rel << " t " << t << " vertex " << v
                                      << ": fast and reference differ";
            }
            for (size_t v = 0; v < tg.nrm.size(); ++v) {
                const float len = glm::length(tg.nrm[v]);
                if (!(std::abs(len - 1.0f) < 1e-4f) && bad++ < 3)
                    ADD_FAILURE() << rel << " t " << t << " normal " << v << " has length " << len;
            }
        }
        EXPECT_EQ(bad, 0u) << rel << " t " << t;
        // The figure neither collapses nor explodes.
        const float fdiag = glm::length(fhi - flo);
        EXPECT_GT(fdiag, 0.3f * diag) << rel << " t " << t;
        EXPECT_LT(fdiag, 3.0f * diag) << rel << " t " << t;
    }
    EXPECT_GE(frames, int(duration * 30.0f));
}

TEST(AnimationFiles, CesiumManSkinsOverTheWholeClip) {
    PENUMBRA_REQUIRE_SHARED();
    skin_whole_clip("CesiumMan/CesiumMan.glb");
}

TEST(AnimationFiles, RiggedFigureSkinsOverTheWholeClip) {
    PENUMBRA_REQUIRE_SHARED();
    skin_whole_clip("RiggedFigure/RiggedFigure.glb");
}

// ---- Node animation and morph weights ----

TEST(AnimationFiles, BoxAnimatedMovesItsNode) {
    PENUMBRA_REQUIRE_SHARED();
    const Model& m = model("BoxAnimated/BoxAnimated.glb");
    ASSERT_FALSE(m.animations.empty());
    const auto& anim = m.animations[0];
    Pose pose = rest_pose(m);
    const float duration = anim.duration;
    ASSERT_GT(duration, 0.0f);
    for (const auto& ch : anim.channels) {
        if (ch.path != ChannelPath::Translation && ch.path != ChannelPath::Rotation) continue;
        const size_t node = size_t(ch.node);
        // The node's world matrix at a few times: as the double-precision twin says, and moving.
        std::vector<glm::mat4> seen;
        for (double t : {0.0, 0.25 * duration, 0.5 * duration, 0.75 * duration, double(duration)}) {
            sample_clip(m, 0, float(t), pose);
            const auto world = world_of(m, pose);
            const auto wd = test::dbl::world(m, test::dbl::sample_pose(m, 0, t));
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    EXPECT_NEAR(world[node][c][r], wd[node][c][r], 1e-5);
            seen.push_back(world[node]);
        }
        bool moved = false;
        for (const auto& w : seen)
            moved = moved || w != seen[0];
        EXPECT_TRUE(moved) << "node " << node << " is animated but never moves";
    }
    // Each mesh placed rigidly by its world matrix is where the double-precision twin says, and
    // moves when it or an ancestor is animated (BoxAnimated's outer box is static).
    auto animated = [&](size_t n) {
        for (int q = int(n); q >= 0; q = m.nodes[size_t(q)].parent)
            for (const auto& ch : anim.channels)
                if (ch.node == q) return true;
        return false;
    };
    int moving_meshes = 0;
    for (size_t n = 0; n < m.nodes.size(); ++n) {
        if (m.nodes[n].mesh < 0) continue;
        const auto& p = m.meshes[size_t(m.nodes[n].mesh)].primitives[0];
        std::vector<glm::vec3> a(p.vertex_count()), b(p.vertex_count()), an(p.normals.size()),
            bn(p.normals.size());
        sample_clip(m, 0, 0.0f, pose);
        transform_rigid(world_of(m, pose)[n], {p.positions, p.normals}, {a, an});
        sample_clip(m, 0, 0.5f * duration, pose);
        transform_rigid(world_of(m, pose)[n], {p.positions, p.normals}, {b, bn});
        const auto wd = test::dbl::world(m, test::dbl::sample_pose(m, 0, 0.5 * duration));
        for (size_t v = 0; v < p.vertex_count(); ++v) {
            const glm::dvec3 want = glm::dvec3(wd[n] * glm::dvec4(glm::dvec3(p.positions[v]), 1.0));
            for (int i = 0; i < 3; ++i)
                EXPECT_NEAR(b[v][i], want[i], 1e-4);
        }
        bool moved = false;
        for (size_t v = 0; v < a.size(); ++v)
            moved = moved || glm::length(a[v] - b[v]) > 1e-3f;
        EXPECT_EQ(moved, animated(n)) << "mesh node " << n;
        moving_meshes += moved;
    }
    EXPECT_GE(moving_meshes, 1);
}

TEST(AnimationFiles, SimpleMorphWeightsAnimatePositions) {
    PENUMBRA_REQUIRE_SHARED();
    const Model& m = model("SimpleMorph/SimpleMorph.gltf");
    ASSERT_FALSE(m.animations.empty());
    ASSERT_EQ(m.nodes.size(), 1u);
    const assets::Primitive& p = m.meshes[size_t(m.nodes[0].mesh)].primitives[0];
    ASSERT_EQ(p.morph_targets.size(), 2u);
    Pose pose = rest_pose(m);
    std::vector<glm::vec3> pos(p.vertex_count()), first;
    const float duration = m.animations[0].duration;
    bool moved = false;
    for (int i = 0; i <= 8; ++i) {
        const double t = duration * i / 8.0;
        sample_clip(m, 0, float(t), pose);
        const auto wd = test::dbl::sample_pose(m, 0, t).weights[0];
        ASSERT_EQ(pose.weights[0].size(), 2u);
        for (size_t k = 0; k < 2; ++k)
            EXPECT_NEAR(pose.weights[0][k], wd[k], 1e-6);
        apply_morph(p, pose.weights[0], pos, {});
        for (size_t v = 0; v < p.vertex_count(); ++v) {
            glm::dvec3 want(p.positions[v]);
            for (size_t k = 0; k < 2; ++k)
                if (!p.morph_targets[k].position_deltas.empty())
                    want += wd[k] * glm::dvec3(p.morph_targets[k].position_deltas[v]);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(pos[v][c], want[c], 1e-5) << "t " << t << " v " << v;
        }
        if (first.empty())
            first = pos;
        else
            for (size_t v = 0; v < pos.size(); ++v)
                moved = moved || glm::length(pos[v] - first[v]) > 1e-3f;
    }
    EXPECT_TRUE(moved) << "morph weights never moved a vertex";
}

} // namespace
