// Pieces of the humanoid shared between its source files (not public).
#pragma once

#include "penumbra/contentgen/humanoid.hpp"

namespace penumbra::contentgen::detail {

// Joint order of the skeleton (the glTF skin lists joints in this order).
enum J : int {
    Hips,
    Spine,
    Chest,
    Neck,
    Head,
    ShoulderL,
    UpperArmL,
    LowerArmL,
    HandL,
    ShoulderR,
    UpperArmR,
    LowerArmR,
    HandR,
    UpperLegL,
    LowerLegL,
    FootL,
    ToesL,
    UpperLegR,
    LowerLegR,
    FootR,
    ToesR,
    JointCount
};

// Arm direction in the bind pose and the elbow hinge axis, per side (+1 left, -1 right).
glm::vec3 arm_direction(float side);
glm::vec3 elbow_axis(float side);

// The three clips, keyed on the finished skeleton (grounding uses forward kinematics).
std::vector<Clip> build_clips(const Humanoid& h);

} // namespace penumbra::contentgen::detail
