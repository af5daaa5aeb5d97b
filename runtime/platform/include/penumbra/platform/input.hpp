// Per-frame input state for a windowed Context: keys, mouse buttons, cursor, scroll and gamepads.
// Context::poll_events() fills it from GLFW callbacks, so a key pressed and released within one
// frame is still seen as pressed that frame. Key and button codes are GLFW's (GLFW_KEY_W,
// GLFW_MOUSE_BUTTON_LEFT, GLFW_GAMEPAD_AXIS_LEFT_X, ...); see penumbra/platform/glfw.hpp.
// A headless context's Input stays all zero/false, which is what a scripted run wants.
#pragma once

#include <glm/vec2.hpp>

#include <array>
#include <bitset>
#include <string>

namespace penumbra::platform {

class Input {
public:
    static constexpr int kMaxKeys = 512;       // GLFW_KEY_LAST is 348
    static constexpr int kMaxButtons = 8;      // GLFW_MOUSE_BUTTON_LAST + 1
    static constexpr int kMaxGamepads = 4;     // the first four joysticks that are gamepads
    static constexpr int kGamepadAxes = 6;     // GLFW_GAMEPAD_AXIS_LAST + 1
    static constexpr int kGamepadButtons = 15; // GLFW_GAMEPAD_BUTTON_LAST + 1

    bool key_down(int glfw_key) const;
    bool key_pressed(int glfw_key) const;  // went down during the last poll_events()
    bool key_released(int glfw_key) const; // went up during the last poll_events()
    bool mouse_down(int button) const;
    bool mouse_pressed(int button) const;
    glm::dvec2 mouse_pos() const { return mouse_pos_; }     // window coordinates, top-left origin
    glm::dvec2 mouse_delta() const { return mouse_delta_; } // since the previous poll_events()
    double scroll_delta() const { return scroll_.y; }       // vertical wheel, this frame
    glm::dvec2 scroll_delta2() const { return scroll_; }    // both wheel axes, this frame
    // UTF-32 code points typed this frame (for text fields).
    const std::u32string& text() const { return text_; }

    // Gamepads (GLFW's standard mapping); all false/0 when none is connected.
    bool gamepad_connected(int pad = 0) const;
    float gamepad_axis(int axis, int pad = 0) const;     // sticks in [-1, 1], triggers in [-1, 1]
    bool gamepad_button(int button, int pad = 0) const;  // held
    bool gamepad_pressed(int button, int pad = 0) const; // went down this frame

    // --- fed by the context (public so tests and replays can script input) ---
    void begin_frame(); // clears per-frame edges and deltas
    void on_key(int glfw_key, bool down);
    void on_mouse_button(int button, bool down);
    void on_cursor(glm::dvec2 pos);
    void on_scroll(glm::dvec2 offset);
    void on_char(char32_t code_point);
    void set_gamepad(int pad, bool connected, const float* axes, const unsigned char* buttons);

private:
    std::bitset<kMaxKeys> keys_down_, keys_pressed_, keys_released_;
    std::bitset<kMaxButtons> buttons_down_, buttons_pressed_;
    glm::dvec2 mouse_pos_{0.0}, mouse_delta_{0.0}, scroll_{0.0};
    bool have_cursor_ = false;
    std::u32string text_;
    struct Pad {
        bool connected = false;
        std::array<float, kGamepadAxes> axes{};
        std::bitset<kGamepadButtons> down, pressed;
    };
    std::array<Pad, kMaxGamepads> pads_{};
};

} // namespace penumbra::platform
