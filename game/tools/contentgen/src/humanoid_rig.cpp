// Skeleton, mesh and skin weights of the procedural humanoid.
#include "humanoid_internal.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace penumbra::contentgen {
using namespace detail;
using meshgen::LoftRing;
using meshgen::Mesh;

namespace {

constexpr float kArmAngle = glm::radians(25.0f); // A-pose: arms 25 degrees out from vertical
constexpr float kUpperArm = 0.29f, kForearm = 0.26f, kHand = 0.18f;

// One key of a loft profile: parameter along the axis, two radii, an offset across the axis.
struct Key {
    float s, ru, rv, offset;
};

float catmull_rom(float p0, float p1, float p2, float p3, float t) {
    return 0.5f * (2.0f * p1 + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t * t +
                   (3.0f * p1 - p0 - 3.0f * p2 + p3) * t * t * t);
}

// Smoothly interpolated rings through the keys (sub rings per key interval). The first and last
// keys are the poles.
std::vector<Key> resample(const std::vector<Key>& keys, int sub) {
    std::vector<Key> out;
    const int n = int(keys.size());
    auto at = [&](int i) { return keys[size_t(std::clamp(i, 0, n - 1))]; };
    for (int i = 0; i + 1 < n; ++i)
        for (int k = 0; k < sub; ++k) {
            float t = float(k) / float(sub);
            Key a = at(i - 1), b = at(i), c = at(i + 1), d = at(i + 2);
            Key r;
            r.s = b.s + (c.s - b.s) * t; // the axis parameter is interpolated linearly
            r.ru = catmull_rom(a.ru, b.ru, c.ru, d.ru, t);
            r.rv = catmull_rom(a.rv, b.rv, c.rv, d.rv, t);
            r.offset = catmull_rom(a.offset, b.offset, c.offset, d.offset, t);
            if (i > 0 || k > 0) { // only the ends may be poles
                r.ru = std::max(r.ru, 0.004f);
                r.rv = std::max(r.rv, 0.004f);
            }
            out.push_back(r);
        }
    out.push_back(keys.back());
    return out;
}

// A loft along `axis` from `origin`; `across` is the direction of the key offset and of ru.
Mesh loft_along(const std::vector<Key>& keys, int sub, int segments, glm::vec3 origin,
                glm::vec3 axis, glm::vec3 across) {
    glm::vec3 other = glm::normalize(glm::cross(axis, across));
    std::vector<LoftRing> rings;
    for (const Key& k : resample(keys, sub))
        rings.push_back(
            LoftRing{origin + k.s * axis + k.offset * across, across, other, k.ru, k.rv});
    rings.front().ru = rings.front().rv = 0.0f;
    rings.back().ru = rings.back().rv = 0.0f;
    return meshgen::loft(rings, segments);
}

float smoothstep(float e0, float e1, float x) {
    float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Joints along a limb, split at boundaries with a blend zone of +-half_width around each.
struct Chain {
    std::vector<int> joints;       // n joints
    std::vector<float> boundaries; // n - 1 parameters, increasing
    std::vector<float> half_widths;
};

using Weights = std::array<float, JointCount>;

void chain_weights(const Chain& c, float s, float scale, Weights& w) {
    // Each boundary hands weight from the joint before it to the joint after it.
    std::vector<float> part(c.joints.size(), 0.0f);
    part[0] = 1.0f;
    for (size_t b = 0; b < c.boundaries.size(); ++b) {
        float t =
            smoothstep(c.boundaries[b] - c.half_widths[b], c.boundaries[b] + c.half_widths[b], s);
        float moved = part[b] * t;
        part[b] -= moved;
        part[b + 1] += moved;
    }
    for (size_t i = 0; i < c.joints.size(); ++i)
        w[size_t(c.joints[i])] += scale * part[i];
}

// Keeps the 4 largest influences, quantised to multiples of 2^-16 so they sum to exactly 1.
void pack_weights(const Weights& w, glm::u16vec4& joints, glm::vec4& weights) {
    std::array<int, JointCount> order{};
    for (int i = 0; i < JointCount; ++i)
        order[size_t(i)] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return w[size_t(a)] > w[size_t(b)]; });
    float total = 0.0f;
    for (int i = 0; i < 4; ++i)
        total += w[size_t(order[size_t(i)])];
    PENUMBRA_CHECK(total > 0.0f, "every vertex needs an influence");
    std::array<uint32_t, 4> q{};
    uint32_t sum = 0;
    for (int i = 1; i < 4; ++i) {
        q[size_t(i)] = uint32_t(std::lround(65536.0f * w[size_t(order[size_t(i)])] / total));
        sum += q[size_t(i)];
    }
    q[0] = 65536u - sum;
    for (int i = 0; i < 4; ++i) {
        // Unused slots point at joint 0 with zero weight, as glTF validators expect.
        joints[i] = q[size_t(i)] > 0 ? uint16_t(order[size_t(i)]) : uint16_t(0);
        weights[i] = float(q[size_t(i)]) / 65536.0f;
    }
}

} // namespace

namespace detail {

glm::vec3 arm_direction(float side) {
    return glm::vec3(side * std::sin(kArmAngle), -std::cos(kArmAngle), 0.0f);
}

glm::vec3 elbow_axis(float side) {
    return glm::vec3(std::cos(kArmAngle), side * std::sin(kArmAngle), 0.0f);
}

} // namespace detail

int Humanoid::joint_index(std::string_view name) const {
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return int(i);
    return -1;
}

const Clip* Humanoid::clip(std::string_view name) const {
    for (const Clip& c : clips)
        if (c.name == name) return &c;
    return nullptr;
}

glm::vec3 Humanoid::local_translation(int j) const {
    const Joint& joint = joints[size_t(j)];
    return joint.parent < 0 ? joint.bind_position
                            : joint.bind_position - joints[size_t(joint.parent)].bind_position;
}

std::vector<glm::mat4> Humanoid::inverse_bind_matrices() const {
    std::vector<glm::mat4> out;
    for (const Joint& j : joints) {
        glm::mat4 m(1.0f);
        m[3] = glm::vec4(-j.bind_position, 1.0f);
        out.push_back(m);
    }
    return out;
}

std::vector<glm::mat4> pose_joints(const Humanoid& h, std::span<const glm::quat> rot,
                                   const glm::vec3& root_translation) {
    PENUMBRA_CHECK(rot.size() == h.joints.size(), "one local rotation per joint");
    std::vector<glm::mat4> g(h.joints.size());
    for (size_t j = 0; j < h.joints.size(); ++j) {
        glm::mat4 local = glm::mat4_cast(rot[j]);
        local[3] = glm::vec4(j == 0 ? root_translation : h.local_translation(int(j)), 1.0f);
        int p = h.joints[j].parent;
        PENUMBRA_CHECK(p < int(j), "parents come before children");
        g[j] = p < 0 ? local : g[size_t(p)] * local;
    }
    return g;
}

std::vector<glm::quat> clip_key(const Clip& clip, size_t k, size_t joint_count) {
    std::vector<glm::quat> r(joint_count, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
    for (const RotationTrack& t : clip.tracks)
        r[size_t(t.joint)] = t.keys[k];
    return r;
}

std::vector<glm::vec3> skin_positions(const Humanoid& h, std::span<const glm::mat4> joints) {
    auto ibm = h.inverse_bind_matrices();
    std::vector<glm::vec3> out(h.mesh.positions.size());
    for (size_t v = 0; v < out.size(); ++v) {
        glm::vec4 p(h.mesh.positions[v], 1.0f), acc(0.0f);
        for (int i = 0; i < 4; ++i) {
            float w = h.weights[v][i];
            if (w > 0.0f)
                acc += w * (joints[h.joint_indices[v][i]] * ibm[h.joint_indices[v][i]] * p);
        }
        out[v] = glm::vec3(acc);
    }
    return out;
}

Humanoid build_humanoid(const HumanoidOptions& opt) {
    PENUMBRA_CHECK(opt.detail >= 1 && opt.detail <= 3, "humanoid detail is 1, 2 or 3");
    PENUMBRA_CHECK(opt.height_scale > 0.0f, "humanoid scale must be positive");
    Humanoid h;
    h.joints.resize(JointCount);
    auto set = [&](int j, const char* name, int parent, glm::vec3 p) {
        h.joints[size_t(j)] = Joint{name, parent, p};
    };
    set(Hips, "hips", -1, {0, 0.95f, 0});
    set(Spine, "spine", Hips, {0, 1.07f, -0.005f});
    set(Chest, "chest", Spine, {0, 1.25f, 0});
    set(Neck, "neck", Chest, {0, 1.49f, -0.01f});
    set(Head, "head", Neck, {0, 1.59f, 0});
    for (float side : {1.0f, -1.0f}) {
        bool left = side > 0.0f;
        glm::vec3 d = arm_direction(side);
        glm::vec3 shoulder{side * 0.04f, 1.43f, 0.0f}, upper{side * 0.18f, 1.42f, 0.0f};
        glm::vec3 elbow = upper + kUpperArm * d, wrist = elbow + kForearm * d;
        set(left ? ShoulderL : ShoulderR, left ? "shoulder_L" : "shoulder_R", Chest, shoulder);
        set(left ? UpperArmL : UpperArmR, left ? "upper_arm_L" : "upper_arm_R",
            left ? ShoulderL : ShoulderR, upper);
        set(left ? LowerArmL : LowerArmR, left ? "lower_arm_L" : "lower_arm_R",
            left ? UpperArmL : UpperArmR, elbow);
        set(left ? HandL : HandR, left ? "hand_L" : "hand_R", left ? LowerArmL : LowerArmR, wrist);
        float x = side * 0.09f;
        set(left ? UpperLegL : UpperLegR, left ? "upper_leg_L" : "upper_leg_R", Hips,
            {x, 0.92f, 0});
        set(left ? LowerLegL : LowerLegR, left ? "lower_leg_L" : "lower_leg_R",
            left ? UpperLegL : UpperLegR, {x, 0.50f, 0.0f});
        set(left ? FootL : FootR, left ? "foot_L" : "foot_R", left ? LowerLegL : LowerLegR,
            {x, 0.09f, -0.01f});
        set(left ? ToesL : ToesR, left ? "toes_L" : "toes_R", left ? FootL : FootR,
            {x, 0.025f, 0.13f});
    }

    // Ring density per detail level: (sub rings per profile key, segments around).
    const int sub = opt.detail;
    const int body_seg = 8 + 8 * opt.detail, limb_seg = 6 + 5 * opt.detail;
    const glm::vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

    // Parts with the weight function of their vertices.
    std::vector<Mesh> parts;
    std::vector<std::function<void(const glm::vec3&, Weights&)>> weighers;

    { // Torso, neck and head: one loft up the spine. Keys: height, half width, half depth, z.
        std::vector<Key> k = {{0.80f, 0, 0, -0.01f},
                              {0.815f, 0.075f, 0.06f, -0.01f},
                              {0.845f, 0.125f, 0.095f, -0.01f},
                              {0.89f, 0.155f, 0.112f, -0.012f},
                              {0.95f, 0.165f, 0.115f, -0.012f},
                              {1.04f, 0.142f, 0.1f, -0.005f},
                              {1.14f, 0.148f, 0.104f, 0.0f},
                              {1.25f, 0.168f, 0.114f, 0.008f},
                              {1.34f, 0.178f, 0.114f, 0.006f},
                              {1.41f, 0.168f, 0.098f, 0.0f},
                              {1.455f, 0.13f, 0.082f, -0.006f},
                              {1.485f, 0.07f, 0.062f, -0.01f},
                              {1.51f, 0.054f, 0.056f, -0.008f},
                              {1.56f, 0.056f, 0.06f, 0.0f},
                              {1.60f, 0.074f, 0.086f, 0.012f},
                              {1.66f, 0.088f, 0.103f, 0.014f},
                              {1.72f, 0.089f, 0.1f, 0.008f},
                              {1.765f, 0.07f, 0.08f, 0.0f},
                              {1.79f, 0.04f, 0.045f, -0.004f},
                              {1.80f, 0, 0, -0.006f}};
        // `across` is z (the offset moves a section forward), so ru is the depth: swap.
        for (Key& key : k)
            std::swap(key.ru, key.rv);
        parts.push_back(loft_along(k, sub, body_seg, glm::vec3(0.0f), Y, Z));
        Chain spine{{Hips, Spine, Chest, Neck, Head},
                    {1.02f, 1.22f, 1.48f, 1.585f},
                    {0.09f, 0.09f, 0.04f, 0.04f}};
        weighers.push_back([spine](const glm::vec3& p, Weights& w) {
            float side = p.x >= 0.0f ? 1.0f : -1.0f;
            // Shoulder tops follow the shoulders; the lower belly and buttocks the thighs.
            float sh = 0.6f * smoothstep(0.09f, 0.16f, std::abs(p.x)) *
                       smoothstep(1.32f, 1.40f, p.y) * (1.0f - smoothstep(1.46f, 1.50f, p.y));
            float leg = 0.5f * smoothstep(0.03f, 0.10f, std::abs(p.x)) *
                        (1.0f - smoothstep(0.86f, 0.96f, p.y));
            chain_weights(spine, p.y, 1.0f - sh - leg, w);
            w[size_t(side > 0 ? ShoulderL : ShoulderR)] += sh;
            w[size_t(side > 0 ? UpperLegL : UpperLegR)] += leg;
        });
    }
    for (float side : {1.0f, -1.0f}) {
        bool left = side > 0.0f;
        const int sh = left ? ShoulderL : ShoulderR, ua = left ? UpperArmL : UpperArmR,
                  la = left ? LowerArmL : LowerArmR, ha = left ? HandL : HandR;
        const int ul = left ? UpperLegL : UpperLegR, ll = left ? LowerLegL : LowerLegR,
                  ft = left ? FootL : FootR, to = left ? ToesL : ToesR;
        { // Arm and hand: a loft along the arm; ru is the front-back radius (palm width).
            glm::vec3 d = arm_direction(side), origin = h.joints[size_t(ua)].bind_position;
            std::vector<Key> k = {{-0.06f, 0, 0, 0},
                                  {-0.047f, 0.032f, 0.032f, 0},
                                  {-0.012f, 0.054f, 0.054f, 0},
                                  {0.05f, 0.052f, 0.05f, 0},
                                  {0.15f, 0.045f, 0.042f, 0},
                                  {0.27f, 0.038f, 0.036f, 0},
                                  {0.33f, 0.041f, 0.038f, 0},
                                  {0.42f, 0.037f, 0.032f, 0},
                                  {0.53f, 0.028f, 0.024f, 0},
                                  {0.575f, 0.04f, 0.019f, 0},
                                  {0.65f, 0.046f, 0.017f, 0},
                                  {0.70f, 0.036f, 0.014f, 0},
                                  {0.728f, 0.018f, 0.01f, 0},
                                  {0.74f, 0, 0, 0}};
            parts.push_back(loft_along(k, sub, limb_seg, origin, d, Z));
            Chain arm{{sh, ua, la, ha},
                      {-0.015f, kUpperArm, kUpperArm + kForearm},
                      {0.05f, 0.06f, 0.045f}};
            weighers.push_back([arm, d, origin](const glm::vec3& p, Weights& w) {
                chain_weights(arm, glm::dot(p - origin, d), 1.0f, w);
            });
        }
        { // Leg from inside the pelvis to inside the foot; ru is the front-back radius.
            glm::vec3 origin{side * 0.09f, 0.0f, 0.0f};
            std::vector<Key> k = {{0.99f, 0, 0, 0},
                                  {0.975f, 0.05f, 0.05f, 0},
                                  {0.94f, 0.085f, 0.08f, 0},
                                  {0.85f, 0.086f, 0.082f, 0.005f},
                                  {0.70f, 0.072f, 0.068f, 0.004f},
                                  {0.56f, 0.058f, 0.055f, 0.004f},
                                  {0.50f, 0.055f, 0.052f, 0.006f},
                                  {0.43f, 0.056f, 0.05f, -0.008f},
                                  {0.33f, 0.058f, 0.051f, -0.012f},
                                  {0.21f, 0.042f, 0.04f, -0.006f},
                                  {0.12f, 0.036f, 0.034f, -0.004f},
                                  {0.08f, 0.04f, 0.036f, -0.004f},
                                  {0.055f, 0.026f, 0.024f, 0},
                                  {0.045f, 0, 0, 0}};
            for (Key& key : k)
                key.s = -key.s; // the loft runs down: parameter = -y
            parts.push_back(loft_along(k, sub, limb_seg, origin, -Y, Z));
            Chain leg{{ul, ll, ft}, {-0.50f, -0.09f}, {0.06f, 0.04f}};
            weighers.push_back(
                [leg](const glm::vec3& p, Weights& w) { chain_weights(leg, -p.y, 1.0f, w); });
        }
        { // Foot from heel to toe tip; ru is the height radius, offset lifts the section.
            glm::vec3 origin{side * 0.09f, 0.0f, 0.0f};
            std::vector<Key> k = {{-0.075f, 0, 0, 0.04f},          {-0.065f, 0.035f, 0.03f, 0.04f},
                                  {-0.04f, 0.045f, 0.04f, 0.048f}, {0.0f, 0.05f, 0.045f, 0.055f},
                                  {0.06f, 0.04f, 0.05f, 0.045f},   {0.12f, 0.028f, 0.05f, 0.032f},
                                  {0.17f, 0.022f, 0.042f, 0.024f}, {0.20f, 0.016f, 0.03f, 0.018f},
                                  {0.215f, 0, 0, 0.016f}};
            parts.push_back(loft_along(k, sub, limb_seg, origin, Z, Y));
            Chain foot{{ft, to}, {0.125f}, {0.05f}};
            weighers.push_back(
                [foot](const glm::vec3& p, Weights& w) { chain_weights(foot, p.z, 1.0f, w); });
        }
    }

    for (size_t i = 0; i < parts.size(); ++i) {
        for (const glm::vec3& p : parts[i].positions) {
            Weights w{};
            weighers[i](p, w);
            glm::u16vec4 j;
            glm::vec4 wt;
            pack_weights(w, j, wt);
            h.joint_indices.push_back(j);
            h.weights.push_back(wt);
        }
        meshgen::append(h.mesh, parts[i]);
    }

    // Stand exactly on y = 0, then apply the requested scale to mesh and skeleton alike.
    float lowest = meshgen::bounds(h.mesh).min.y;
    glm::mat4 fix = glm::scale(glm::mat4(1.0f), glm::vec3(opt.height_scale)) *
                    glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -lowest, 0.0f));
    h.mesh = meshgen::transformed(h.mesh, fix);
    for (Joint& j : h.joints)
        j.bind_position = glm::vec3(fix * glm::vec4(j.bind_position, 1.0f));
    meshgen::compute_normals(h.mesh);
    h.clips = build_clips(h);
    return h;
}

} // namespace penumbra::contentgen
