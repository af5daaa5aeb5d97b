// The humanoid's clips. Each is a pose function of the cycle phase (0..1), sampled at a fixed
// rate; the last key repeats the first so LINEAR playback loops. The hips' height is solved per
// key by forward kinematics so the lowest point of the soles touches y = 0 (walk, idle); the run
// adds a short flight after each push-off.
//
// Angles follow the rig: every joint's bind rotation is the identity and the character faces +z,
// so a positive rotation about +x tilts a bone's upper end forward (torso lean) and swings a
// hanging bone backward (legs, arms). The left side is +x; side = +1 left, -1 right.
#include "humanoid_internal.hpp"

#include <glm/gtc/constants.hpp>

#include <array>
#include <cmath>

namespace penumbra::contentgen::detail {
namespace {

constexpr float kTwoPi = glm::two_pi<float>();
const glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

struct Pose {
    std::array<glm::quat, JointCount> r;
    glm::vec3 root_offset{0.0f}; // x and z; y is solved by grounding
    Pose() { r.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)); }
};

glm::quat rot(const glm::vec3& axis, float degrees) {
    return glm::angleAxis(glm::radians(degrees), axis);
}
float wave(float p) {
    return std::sin(kTwoPi * p);
}
// A smooth periodic pulse centred on phase c; larger k is narrower.
float bump(float p, float c, float k) {
    return std::pow(0.5f + 0.5f * std::cos(kTwoPi * (p - c)), k);
}

struct Side {
    float s; // +1 left, -1 right
    int shoulder, upper_arm, lower_arm, hand, upper_leg, lower_leg, foot, toes;
};
const Side kSides[2] = {
    {1.0f, ShoulderL, UpperArmL, LowerArmL, HandL, UpperLegL, LowerLegL, FootL, ToesL},
    {-1.0f, ShoulderR, UpperArmR, LowerArmR, HandR, UpperLegR, LowerLegR, FootR, ToesR}};

// Arms hang 12 degrees closer to the body than the bind A-pose, then swing about x.
glm::quat arm(const Side& sd, float swing_degrees) {
    return rot(kX, swing_degrees) * rot(kZ, -sd.s * 12.0f);
}

// Gait parameters shared by walk and run.
struct Gait {
    float hip_bias, hip_amp; // thigh swing (negative is forward)
    float knee_stance, knee_swing, knee_swing_phase, knee_load;
    float push_off, heel_strike; // ankle
    float arm_amp, elbow, elbow_amp;
    float lean_hips, lean_spine, lean_chest, neck;
    float pelvis_yaw, chest_yaw, sway;
};

Pose gait(const Gait& g, float phi) {
    Pose pose;
    for (int i = 0; i < 2; ++i) {
        const Side& sd = kSides[i];
        float p = phi + 0.5f * float(i); // the right leg runs half a cycle behind
        // Thigh: forward extreme at p = 0.25 (heel strike), back at 0.75 (toe-off). The hips'
        // forward lean is taken out so the legs swing about the vertical.
        float hip = -(g.hip_bias + g.hip_amp * wave(p)) - g.lean_hips;
        // Knee: strong flexion early in the swing, a little under load after heel strike.
        float knee = g.knee_stance + g.knee_swing * bump(p, g.knee_swing_phase, 2.5f) +
                     g.knee_load * bump(p, 0.35f, 6.0f);
        // Ankle: keep the sole level, plantarflex at push-off, toes up at heel strike.
        float ankle = -(hip + g.lean_hips + knee) + g.push_off * bump(p, 0.70f, 8.0f) -
                      g.heel_strike * bump(p, 0.24f, 8.0f);
        pose.r[size_t(sd.upper_leg)] = rot(kX, hip);
        pose.r[size_t(sd.lower_leg)] = rot(kX, knee);
        pose.r[size_t(sd.foot)] = rot(kX, ankle);
        pose.r[size_t(sd.toes)] = rot(kX, -0.8f * g.push_off * bump(p, 0.72f, 8.0f));
        // Arms swing against the leg of their side; elbows bend more as the arm comes forward.
        float swing = g.arm_amp * wave(p);
        pose.r[size_t(sd.upper_arm)] = arm(sd, swing);
        float bend = g.elbow + g.elbow_amp * (0.5f - 0.5f * wave(p));
        pose.r[size_t(sd.lower_arm)] = glm::angleAxis(glm::radians(-bend), elbow_axis(sd.s));
        pose.r[size_t(sd.hand)] = rot(kX, -6.0f);
        pose.r[size_t(sd.shoulder)] = rot(kY, sd.s * 0.15f * g.arm_amp * wave(p));
    }
    // Pelvis turns with the forward leg (left hip forward at phi = 0.25), chest against it.
    float pelvis = -g.pelvis_yaw * wave(phi);
    float spine = 0.5f * g.chest_yaw * wave(phi), chest = 0.5f * g.chest_yaw * wave(phi);
    pose.r[Hips] = rot(kY, pelvis) * rot(kX, g.lean_hips);
    pose.r[Spine] = rot(kY, spine) * rot(kX, g.lean_spine);
    pose.r[Chest] = rot(kY, chest) * rot(kX, g.lean_chest);
    pose.r[Neck] = rot(kX, g.neck);
    // The head keeps looking ahead: undo the yaw of the chain below it.
    pose.r[Head] = rot(kY, -(pelvis + spine + chest)) *
                   rot(kX, -0.5f * (g.lean_hips + g.lean_spine + g.lean_chest + g.neck));
    // Weight shifts over the stance leg (left stance around phi = 0.5).
    pose.root_offset = glm::vec3(-g.sway * std::cos(kTwoPi * phi), 0.0f, 0.0f);
    return pose;
}

const Gait kWalk = {4.0f,  24.0f, 4.0f, 56.0f, 0.9f, 12.0f, 18.0f, 10.0f, 16.0f,
                    12.0f, 10.0f, 0.0f, 2.0f,  1.0f, 0.0f,  5.0f,  8.0f,  0.015f};
const Gait kRun = {8.0f,  36.0f, 14.0f, 92.0f, 0.88f, 20.0f, 24.0f, 8.0f,  42.0f,
                   72.0f, 16.0f, 8.0f,  7.0f,  4.0f,  -9.0f, 9.0f,  16.0f, 0.02f};

Pose idle(float phi) {
    Pose pose;
    float breathe = wave(2.0f * phi); // two breaths per loop
    float shift = wave(phi);          // weight from one foot to the other and back
    pose.r[Hips] = rot(kZ, 1.5f * shift);
    pose.r[Spine] = rot(kX, 0.8f * breathe) * rot(kZ, -0.8f * shift);
    pose.r[Chest] = rot(kX, -1.2f * breathe) * rot(kZ, -0.5f * shift);
    pose.r[Neck] = rot(kX, 1.0f);
    pose.r[Head] = rot(kY, 7.0f * wave(phi + 0.1f)) * rot(kX, 2.5f * wave(2.0f * phi + 0.3f));
    for (const Side& sd : kSides) {
        pose.r[size_t(sd.shoulder)] = rot(kZ, sd.s * 1.5f * breathe);
        pose.r[size_t(sd.upper_arm)] = arm(sd, 2.5f * wave(phi + 0.25f * sd.s));
        pose.r[size_t(sd.lower_arm)] = glm::angleAxis(glm::radians(-10.0f), elbow_axis(sd.s));
        pose.r[size_t(sd.hand)] = rot(kX, -8.0f);
        // Legs stay vertical under the rolling pelvis; the knee of the unloaded leg softens.
        pose.r[size_t(sd.upper_leg)] = rot(kZ, -1.5f * shift) * rot(kX, -2.0f);
        float soft = 3.0f + 4.0f * (0.5f - 0.5f * sd.s * shift);
        pose.r[size_t(sd.lower_leg)] = rot(kX, soft);
        pose.r[size_t(sd.foot)] = rot(kX, 2.0f - soft);
    }
    pose.root_offset = glm::vec3(0.02f * shift, 0.0f, 0.0f);
    return pose;
}

// Lowest sole point for a pose with the hips at `root`.
float lowest_sole(const Humanoid& h, const Pose& pose, const glm::vec3& root) {
    auto g = pose_joints(h, pose.r, root);
    float lowest = 1e9f;
    for (const Side& sd : kSides) {
        glm::vec3 foot = h.joints[size_t(sd.foot)].bind_position;
        // Heel, mid-foot and ball ride the foot joint, the toe tip the toes joint.
        const std::pair<int, glm::vec3> points[] = {{sd.foot, {foot.x, 0.0f, -0.065f}},
                                                    {sd.foot, {foot.x, 0.0f, 0.04f}},
                                                    {sd.foot, {foot.x, 0.0f, 0.11f}},
                                                    {sd.toes, {foot.x, 0.0f, 0.19f}}};
        for (const auto& [j, p] : points) {
            glm::vec3 bind = h.joints[size_t(j)].bind_position;
            glm::vec4 world = g[size_t(j)] * glm::vec4(p - bind, 1.0f);
            lowest = std::min(lowest, world.y);
        }
    }
    return lowest;
}

template <class PoseFn, class FlightFn>
Clip sample(const Humanoid& h, const char* name, float duration, int intervals, PoseFn pose_at,
            FlightFn flight) {
    Clip c;
    c.name = name;
    c.duration = duration;
    c.tracks.resize(JointCount);
    for (int j = 0; j < JointCount; ++j)
        c.tracks[size_t(j)].joint = j;
    const glm::vec3 bind_root = h.joints[Hips].bind_position;
    for (int k = 0; k <= intervals; ++k) {
        c.times.push_back(duration * float(k) / float(intervals));
        if (k == intervals) { // the loop closes on exactly the first key
            for (auto& t : c.tracks)
                t.keys.push_back(t.keys.front());
            c.root_translation.push_back(c.root_translation.front());
            break;
        }
        float phi = float(k) / float(intervals);
        Pose pose = pose_at(phi);
        glm::vec3 root = bind_root + pose.root_offset;
        root.y -= lowest_sole(h, pose, root);
        root.y += flight(phi);
        for (int j = 0; j < JointCount; ++j) {
            glm::quat q = glm::normalize(pose.r[size_t(j)]);
            if (q.w < 0.0f) q = -q; // one hemisphere: every angle here is below 180 degrees
            c.tracks[size_t(j)].keys.push_back(q);
        }
        c.root_translation.push_back(root);
    }
    return c;
}

} // namespace

std::vector<Clip> build_clips(const Humanoid& h) {
    auto none = [](float) { return 0.0f; };
    std::vector<Clip> clips;
    clips.push_back(sample(h, "idle", 4.0f, 40, idle, none));
    clips.push_back(sample(
        h, "walk", 1.0f, 24, [](float p) { return gait(kWalk, p); }, none));
    // Flight: a short lift after each push-off (left toe-off near 0.7, right near 0.2).
    auto flight = [](float p) { return 0.03f * (bump(p, 0.75f, 6.0f) + bump(p, 0.25f, 6.0f)); };
    clips.push_back(sample(
        h, "run", 0.7f, 21, [](float p) { return gait(kRun, p); }, flight));
    return clips;
}

} // namespace penumbra::contentgen::detail
