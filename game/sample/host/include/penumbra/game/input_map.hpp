// From the platform's per-frame Input (keyboard, mouse, gamepad) to one GameInput per fixed step.
// Held controls (move, run, jump) are read at every step; what happens once per frame (mouse
// motion, key presses) is collected once per rendered frame and handed to the next step, so
// nothing is lost on frames that run no step and nothing is counted twice on frames that run
// several.
//
// Controls: W A S D / arrows move, Shift runs, Space jumps, Q / E or right-mouse drag turn the
// camera, P / Esc pause, R restart. Gamepad: left stick moves (pushed far = run), right stick
// looks, A jumps, X or right bumper runs, Start pauses, Back restarts.
#pragma once

#include "penumbra/game/logic.hpp"
#include "penumbra/platform/input.hpp"

#include <cstdint>

namespace penumbra::game {

struct InputMapOptions {
    float mouse_radians_per_pixel = 0.005f;
    float key_turn_speed = 2.2f;   // rad/s for Q / E
    float stick_turn_speed = 3.0f; // rad/s at full deflection
    float stick_deadzone = 0.18f;
};

class InputMap {
public:
    explicit InputMap(InputMapOptions options = {}) : options_(options) {}

    // Collects this frame's once-per-frame input (call once per rendered frame, after
    // poll_events). `ui_has_mouse` / `ui_has_keyboard`: the debug overlay is using them.
    void collect_frame(const platform::Input& in, bool ui_has_mouse, bool ui_has_keyboard);
    // The input of the next fixed step of dt seconds; consumes the collected edges and motion.
    GameInput next_step(const platform::Input& in, double dt);

    const InputMapOptions& options() const { return options_; }

private:
    InputMapOptions options_;
    float look_x_ = 0.0f, look_y_ = 0.0f;
    bool pause_ = false, restart_ = false, jump_ = false;
    bool keyboard_blocked_ = false;
};

} // namespace penumbra::game
