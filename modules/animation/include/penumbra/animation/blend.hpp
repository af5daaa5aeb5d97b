// Pose blending: a cross-fade between two poses and an N-way blend by weights (idle, walk and
// run mixed by speed). Translations, scales and morph weights are lerped; rotations take the
// shortest-path slerp. Poses must have the same shape (same model).
#pragma once

#include <penumbra/animation/pose.hpp>

#include <span>

namespace penumbra::animation {

// out = a at w == 0, b at w == 1 (w is clamped to [0, 1]). `out` may be `a` or `b`.
void cross_fade(const Pose& a, const Pose& b, float w, Pose& out);

// Weighted blend of N poses. Weights must be >= 0 with a positive sum; they are normalised.
// It is folded as successive cross-fades (pose i enters with weight w_i / (w_0 + ... + w_i)),
// so two poses give exactly cross_fade(). Zero-weight poses are skipped. `out` must not be
// one of the inputs.
void blend_poses(std::span<const Pose* const> poses, std::span<const float> weights, Pose& out);

// One-dimensional blend space: clips authored at strictly increasing speeds (for example idle
// 0, walk 1.4, run 4 m/s). Writes one weight per clip: the two clips around `speed` share the
// weight linearly, below the first or above the last one clip gets it all.
void speed_blend_weights(std::span<const float> clip_speeds, float speed, std::span<float> out);

} // namespace penumbra::animation
