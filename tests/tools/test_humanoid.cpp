// The humanoid: skeleton, closed skinned mesh, smooth weights, and plausible looping clips,
// checked through forward kinematics and skinning rather than by inspecting constants.
#include "penumbra/contentgen/humanoid.hpp"
#include "penumbra/meshgen/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace penumbra::contentgen;
using penumbra::meshgen::analyse;
using penumbra::meshgen::bounds;

namespace {

const Humanoid& humanoid() {
    static const Humanoid h = build_humanoid();
    return h;
}

// Model-space joint positions of a clip at key k.
std::vector<glm::vec3> joints_at(const Humanoid& h, const Clip& c, size_t k) {
    auto g = pose_joints(h, clip_key(c, k, h.joints.size()), c.root_translation[k]);
    std::vector<glm::vec3> out;
    for (const auto& m : g)
        out.emplace_back(m[3]);
    return out;
}

// Range of the z coordinate of joint j over a clip.
float z_range(const Humanoid& h, const Clip& c, int j) {
    float lo = 1e9f, hi = -1e9f;
    for (size_t k = 0; k < c.times.size(); ++k) {
        float z = joints_at(h, c, k)[size_t(j)].z;
        lo = std::min(lo, z);
        hi = std::max(hi, z);
    }
    return hi - lo;
}

} // namespace

TEST(ToolsHumanoid, SkeletonHasTheNamedJoints) {
    const auto& h = humanoid();
    EXPECT_EQ(h.joints.size(), 21u);
    for (const char* name :
         {"hips",        "spine",       "chest",       "neck",       "head",        "shoulder_L",
          "upper_arm_L", "lower_arm_L", "hand_L",      "shoulder_R", "upper_arm_R", "lower_arm_R",
          "hand_R",      "upper_leg_L", "lower_leg_L", "foot_L",     "toes_L",      "upper_leg_R",
          "lower_leg_R", "foot_R",      "toes_R"})
        EXPECT_GE(h.joint_index(name), 0) << name;
    EXPECT_EQ(h.joints[0].parent, -1);
    for (size_t j = 1; j < h.joints.size(); ++j) {
        EXPECT_GE(h.joints[j].parent, 0);
        EXPECT_LT(h.joints[j].parent, int(j)) << "parents come first";
    }
    // Left is +x, mirrored on the right.
    for (const char* side : {"upper_arm", "hand", "upper_leg", "foot"}) {
        glm::vec3 l = h.joints[size_t(h.joint_index(std::string(side) + "_L"))].bind_position;
        glm::vec3 r = h.joints[size_t(h.joint_index(std::string(side) + "_R"))].bind_position;
        EXPECT_GT(l.x, 0.0f);
        EXPECT_NEAR(l.x, -r.x, 1e-6f);
        EXPECT_NEAR(l.y, r.y, 1e-6f);
    }
}

TEST(ToolsHumanoid, BindPoseStandsOnTheGroundFacingPlusZ) {
    const auto& h = humanoid();
    auto b = bounds(h.mesh);
    EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);
    EXPECT_GT(b.max.y, 1.75f);
    EXPECT_LT(b.max.y, 1.85f);
    EXPECT_NEAR(b.min.x, -b.max.x, 1e-3f);
    // The toes point to +z: the feet reach further forward than back.
    EXPECT_GT(b.max.z, 0.18f);
    EXPECT_GT(b.max.z, -b.min.z);
    EXPECT_GT(h.joints[size_t(h.joint_index("toes_L"))].bind_position.z,
              h.joints[size_t(h.joint_index("foot_L"))].bind_position.z);
    size_t tris = h.mesh.triangle_count();
    EXPECT_GT(tris, 2000u);
    EXPECT_LT(tris, 10000u);
}

TEST(ToolsHumanoid, MeshIsClosedWeldedSeparateParts) {
    auto r = analyse(humanoid().mesh);
    EXPECT_TRUE(r.watertight());
    EXPECT_EQ(r.open_edges, 0u);
    EXPECT_EQ(r.duplicate_positions, 0u);
    EXPECT_EQ(r.components, 7u); // torso+head, two arms, two legs, two feet
}

TEST(ToolsHumanoid, DetailLevelsScaleTheMesh) {
    auto low = build_humanoid({1, 1.0f}), high = build_humanoid({3, 1.0f});
    EXPECT_LT(low.mesh.triangle_count(), humanoid().mesh.triangle_count());
    EXPECT_GT(high.mesh.triangle_count(), humanoid().mesh.triangle_count());
    EXPECT_TRUE(analyse(low.mesh).watertight());
    EXPECT_TRUE(analyse(high.mesh).watertight());
    auto tall = build_humanoid({2, 1.1f});
    EXPECT_NEAR(bounds(tall.mesh).max.y, 1.1f * bounds(humanoid().mesh).max.y, 1e-4f);
}

TEST(ToolsHumanoid, WeightsSumToOneWithAtMostFourInfluences) {
    const auto& h = humanoid();
    ASSERT_EQ(h.weights.size(), h.mesh.positions.size());
    ASSERT_EQ(h.joint_indices.size(), h.mesh.positions.size());
    std::set<int> used;
    for (size_t v = 0; v < h.weights.size(); ++v) {
        glm::vec4 w = h.weights[v];
        ASSERT_EQ(w.x + w.y + w.z + w.w, 1.0f) << "vertex " << v; // exact, not approximate
        ASSERT_GE(w.x, w.y);
        ASSERT_GE(w.y, w.z);
        ASSERT_GE(w.z, w.w);
        ASSERT_GE(w.w, 0.0f);
        for (int i = 0; i < 4; ++i) {
            ASSERT_LT(h.joint_indices[v][i], h.joints.size());
            if (w[i] == 0.0f) {
                ASSERT_EQ(h.joint_indices[v][i], 0) << "unused slots use joint 0";
            }
            if (w[i] > 0.0f) used.insert(h.joint_indices[v][i]);
        }
    }
    EXPECT_EQ(used.size(), h.joints.size()) << "every joint moves some vertex";
}

TEST(ToolsHumanoid, WeightsAreSmoothAcrossEdges) {
    // Along any mesh edge no joint's weight jumps by more than 0.5: blends, not cuts.
    const auto& h = humanoid();
    auto full = [&](size_t v) {
        std::map<int, float> m;
        for (int i = 0; i < 4; ++i)
            m[h.joint_indices[v][i]] += h.weights[v][i];
        return m;
    };
    float worst = 0.0f;
    const auto& idx = h.mesh.indices;
    for (size_t t = 0; t + 2 < idx.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            auto a = full(idx[t + e]), b = full(idx[t + (e + 1) % 3]);
            for (int j = 0; j < int(h.joints.size()); ++j)
                worst = std::max(worst, std::abs(a[j] - b[j]));
        }
    EXPECT_LT(worst, 0.5f);
}

TEST(ToolsHumanoid, SkinningTheBindPoseReturnsTheBindMesh) {
    const auto& h = humanoid();
    std::vector<glm::quat> rest(h.joints.size(), glm::quat(1, 0, 0, 0));
    auto g = pose_joints(h, rest, h.joints[0].bind_position);
    auto p = skin_positions(h, g);
    for (size_t v = 0; v < p.size(); ++v)
        ASSERT_LT(glm::distance(p[v], h.mesh.positions[v]), 1e-5f);
}

TEST(ToolsHumanoid, ClipsLoopWithUnitQuaternions) {
    const auto& h = humanoid();
    ASSERT_EQ(h.clips.size(), 3u);
    const std::map<std::string, float> durations = {{"idle", 4.0f}, {"walk", 1.0f}, {"run", 0.7f}};
    for (const auto& [name, duration] : durations) {
        SCOPED_TRACE(name);
        const Clip* c = h.clip(name);
        ASSERT_NE(c, nullptr);
        EXPECT_FLOAT_EQ(c->duration, duration);
        EXPECT_EQ(c->times.front(), 0.0f);
        EXPECT_FLOAT_EQ(c->times.back(), duration);
        for (size_t k = 1; k < c->times.size(); ++k)
            EXPECT_GT(c->times[k], c->times[k - 1]);
        EXPECT_GE(c->times.size(), 20u);
        ASSERT_EQ(c->tracks.size(), h.joints.size());
        EXPECT_EQ(c->root_translation.front(), c->root_translation.back());
        for (const auto& t : c->tracks) {
            ASSERT_EQ(t.keys.size(), c->times.size());
            EXPECT_EQ(t.keys.front(), t.keys.back()) << "loop closes on joint " << t.joint;
            for (size_t k = 0; k < t.keys.size(); ++k) {
                EXPECT_NEAR(glm::length(t.keys[k]), 1.0f, 1e-5f);
                EXPECT_GE(t.keys[k].w, 0.0f);
                // Consecutive keys are close: LINEAR playback never takes the long way round.
                if (k > 0) {
                    EXPECT_GT(glm::dot(t.keys[k], t.keys[k - 1]), std::cos(glm::radians(20.0f)));
                }
            }
        }
    }
    EXPECT_EQ(h.clip("dance"), nullptr);
}

TEST(ToolsHumanoid, FeetStayOnTheGround) {
    // Walk and idle: at every key the lowest skinned vertex is within 1.5 cm of y = 0, never
    // far below. Run: the lowest vertex may lift off (flight) but not sink.
    const auto& h = humanoid();
    for (const Clip& c : h.clips) {
        SCOPED_TRACE(c.name);
        float highest_low = -1.0f;
        for (size_t k = 0; k < c.times.size(); ++k) {
            auto g = pose_joints(h, clip_key(c, k, h.joints.size()), c.root_translation[k]);
            auto p = skin_positions(h, g);
            float low = 1e9f;
            for (const auto& v : p)
                low = std::min(low, v.y);
            EXPECT_GT(low, -0.015f);
            highest_low = std::max(highest_low, low);
            if (c.name != "run") {
                EXPECT_LT(low, 0.015f);
            }
        }
        if (c.name == "run") {
            EXPECT_GT(highest_low, 0.005f) << "a run has flight phases";
        }
    }
}

TEST(ToolsHumanoid, GaitsArePlausible) {
    const auto& h = humanoid();
    const Clip &idle = *h.clip("idle"), &walk = *h.clip("walk"), &run = *h.clip("run");
    const int ankle_l = h.joint_index("foot_L"), ankle_r = h.joint_index("foot_R");
    const int hand_l = h.joint_index("hand_L"), head = h.joint_index("head"), hips = 0;
    // Stride: the feet travel further in a run than in a walk, and barely in idle.
    float walk_stride = z_range(h, walk, ankle_l), run_stride = z_range(h, run, ankle_l);
    EXPECT_GT(walk_stride, 0.3f);
    EXPECT_GT(run_stride, walk_stride);
    EXPECT_LT(z_range(h, idle, ankle_l), 0.05f);
    // Arm swing grows from walk to run.
    EXPECT_GT(z_range(h, run, hand_l), 1.3f * z_range(h, walk, hand_l));
    // The legs move in antiphase: the feet's forward positions are negatively correlated.
    std::vector<float> zl, zr;
    for (size_t k = 0; k + 1 < walk.times.size(); ++k) {
        auto j = joints_at(h, walk, k);
        zl.push_back(j[size_t(ankle_l)].z);
        zr.push_back(j[size_t(ankle_r)].z);
    }
    auto mean = [](const std::vector<float>& v) {
        float s = 0.0f;
        for (float x : v)
            s += x;
        return s / float(v.size());
    };
    float ml = mean(zl), mr = mean(zr), cov = 0.0f, vl = 0.0f, vr = 0.0f;
    for (size_t k = 0; k < zl.size(); ++k) {
        cov += (zl[k] - ml) * (zr[k] - mr);
        vl += (zl[k] - ml) * (zl[k] - ml);
        vr += (zr[k] - mr) * (zr[k] - mr);
    }
    EXPECT_LT(cov / std::sqrt(vl * vr), -0.8f);
    // A run leans forward more than a walk: the head is further ahead of the hips.
    auto lean = [&](const Clip& c) {
        float sum = 0.0f;
        for (size_t k = 0; k < c.times.size(); ++k) {
            auto j = joints_at(h, c, k);
            sum += j[size_t(head)].z - j[size_t(hips)].z;
        }
        return sum / float(c.times.size());
    };
    EXPECT_GT(lean(run), lean(walk) + 0.03f);
    // Walking bobs the hips; the cycle is about 1 s and a run's 0.7 s.
    float lo = 1e9f, hi = -1e9f;
    for (const auto& t : walk.root_translation) {
        lo = std::min(lo, t.y);
        hi = std::max(hi, t.y);
    }
    EXPECT_GT(hi - lo, 0.01f);
    EXPECT_LT(hi - lo, 0.12f);
}
