// Moving a clip's playhead: loop (wrap) or clamp (hold the end).
#include <penumbra/animation/clip.hpp>
#include <penumbra/core/check.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::animation {

void ClipState::advance(float dt, float duration) {
    if (!(duration > 0.0f)) {
        time = 0.0f;
        return;
    }
    float t = time + dt * speed;
    if (std::isnan(t)) t = 0.0f; // a NaN dt or speed must not poison the clip for good
    if (!loop) {
        time = std::clamp(t, 0.0f, duration);
        return;
    }
    float wrapped = std::fmod(t, duration); // in (-duration, duration)
    if (wrapped < 0.0f) wrapped += duration;
    // fmod is exact, but the += above can round up to duration itself.
    time = wrapped < duration ? wrapped : 0.0f;
}

void advance(ClipState& state, const assets::Model& model, float dt) {
    PENUMBRA_CHECK(state.animation >= 0 && size_t(state.animation) < model.animations.size(),
                   "clip names an animation the model does not have");
    state.advance(dt, model.animations[size_t(state.animation)].duration);
}

} // namespace penumbra::animation
