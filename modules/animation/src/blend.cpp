// Cross-fades and N-way blends of poses.
#include <penumbra/animation/blend.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::animation {

void cross_fade(const Pose& a, const Pose& b, float w, Pose& out) {
    PENUMBRA_CHECK(a.local.size() == b.local.size() && a.weights.size() == b.weights.size(),
                   "cross-fade of poses of different models");
    w = std::clamp(w, 0.0f, 1.0f);
    out.local.resize(a.local.size()); // no-ops once `out` has the shape
    out.weights.resize(a.weights.size());
    for (size_t i = 0; i < a.local.size(); ++i) {
        const assets::Transform& ta = a.local[i];
        const assets::Transform& tb = b.local[i];
        assets::Transform& t = out.local[i];
        t.translation = glm::mix(ta.translation, tb.translation, w);
        t.rotation = slerp_shortest(ta.rotation, tb.rotation, w);
        t.scale = glm::mix(ta.scale, tb.scale, w);
    }
    for (size_t i = 0; i < a.weights.size(); ++i) {
        const auto& wa = a.weights[i];
        const auto& wb = b.weights[i];
        PENUMBRA_CHECK(wa.size() == wb.size(), "cross-fade of poses with different morph weights");
        auto& wo = out.weights[i];
        wo.resize(wa.size());
        for (size_t k = 0; k < wa.size(); ++k)
            wo[k] = (1.0f - w) * wa[k] + w * wb[k];
    }
}

void blend_poses(std::span<const Pose* const> poses, std::span<const float> weights, Pose& out) {
    PENUMBRA_CHECK(poses.size() == weights.size() && !poses.empty(),
                   "blend_poses needs one weight per pose");
    float total = 0.0f;
    for (size_t i = 0; i < poses.size(); ++i) {
        PENUMBRA_CHECK(weights[i] >= 0.0f, "blend weights must not be negative");
        PENUMBRA_CHECK(poses[i] != &out, "blend_poses output aliases an input");
        const float w = weights[i];
        if (w == 0.0f) continue;
        if (total == 0.0f) {
            out = *poses[i]; // vector assignment reuses out's storage
        } else {
            cross_fade(out, *poses[i], w / (total + w), out);
        }
        total += w;
    }
    PENUMBRA_CHECK(total > 0.0f, "blend weights sum to zero");
}

void speed_blend_weights(std::span<const float> clip_speeds, float speed, std::span<float> out) {
    PENUMBRA_CHECK(!clip_speeds.empty() && out.size() == clip_speeds.size(),
                   "speed blend needs one weight per clip");
    std::fill(out.begin(), out.end(), 0.0f);
    const size_t n = clip_speeds.size();
    if (!(speed > clip_speeds[0])) {
        out[0] = 1.0f;
        return;
    }
    if (speed >= clip_speeds[n - 1]) {
        out[n - 1] = 1.0f;
        return;
    }
    size_t k = 0;
    while (k + 2 < n && speed >= clip_speeds[k + 1])
        ++k;
    const float span = clip_speeds[k + 1] - clip_speeds[k];
    PENUMBRA_CHECK(span > 0.0f, "clip speeds must increase strictly");
    const float u = (speed - clip_speeds[k]) / span;
    out[k] = 1.0f - u;
    out[k + 1] = u;
}

} // namespace penumbra::animation
