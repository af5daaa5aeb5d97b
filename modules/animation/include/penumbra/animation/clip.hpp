// Clip playback state: which animation of a Model plays, where its playhead is, and how it
// moves. Sampling the clip at the playhead is pose.hpp's job; this file only moves time.
#pragma once

#include <penumbra/assets/model.hpp>

namespace penumbra::animation {

struct ClipState {
    int animation = 0;  // index into Model::animations
    float time = 0.0f;  // seconds, in [0, duration] after advance()
    float speed = 1.0f; // playback rate; negative plays backwards
    bool loop = true;   // wrap around at the ends, else clamp and hold the end pose

    // Moves the playhead by dt * speed. Looping wraps into [0, duration) (also backwards);
    // clamping holds at 0 or duration. A clip of duration <= 0 stays at time 0.
    void advance(float dt, float duration);
};

// advance() with the duration of the state's animation in `model`.
void advance(ClipState& state, const assets::Model& model, float dt);

} // namespace penumbra::animation
