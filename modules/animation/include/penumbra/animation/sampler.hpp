// Keyframe samplers: evaluate one glTF animation sampler (times + values) at a time, for
// STEP, LINEAR and CUBICSPLINE interpolation (glTF 2.0 spec, "Animations" and Appendix C).
// Before the first key a sampler holds its first value, after the last key its last value.
// These are the leaves of clip sampling (pose.hpp); they allocate nothing.
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <span>

namespace penumbra::animation {

// How LINEAR rotation keys are interpolated. Both take the shortest path (q and -q are the
// same rotation; the second key is negated when the dot product is negative).
enum class RotationInterp {
    Slerp, // constant angular velocity, what the glTF spec asks for
    Nlerp, // normalised lerp: cheaper, slightly uneven speed inside a key interval
};

// Runtime switches for sampling.
struct SampleOptions {
    RotationInterp rotation = RotationInterp::Slerp;
};

// Translation or scale channel (components == 3).
glm::vec3 sample_vec3(const assets::AnimationSampler& sampler, float time);

// Rotation channel (components == 4, stored x, y, z, w). Keys are normalised before use (files
// store them slightly off unit length) and CUBICSPLINE results after.
glm::quat sample_rotation(const assets::AnimationSampler& sampler, float time,
                          const SampleOptions& options = {});

// Morph-weight channel (components == target count): writes min(out.size(), components)
// weights; the rest of `out` is left untouched.
void sample_weights(const assets::AnimationSampler& sampler, float time, std::span<float> out);

// One channel at `time` into its target's transform (or morph weights): what clip sampling does
// for every channel it plays, whole-model or scoped (pose.hpp, scope.hpp).
void apply_channel(const assets::AnimationChannel& channel, const assets::AnimationSampler& sampler,
                   float time, const SampleOptions& options, assets::Transform& target,
                   std::span<float> weights);

// Quaternion helpers shared with blending. Both negate b when dot(a, b) < 0 (shortest path).
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float u);
glm::quat nlerp_shortest(const glm::quat& a, const glm::quat& b, float u);

} // namespace penumbra::animation
