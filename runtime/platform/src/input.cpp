// Input bookkeeping: edges (pressed/released) live for one frame; held state persists.
#include "penumbra/platform/input.hpp"

namespace penumbra::platform {
namespace {
bool in_range(int v, int n) {
    return v >= 0 && v < n;
}
} // namespace

bool Input::key_down(int k) const {
    return in_range(k, kMaxKeys) && keys_down_[size_t(k)];
}
bool Input::key_pressed(int k) const {
    return in_range(k, kMaxKeys) && keys_pressed_[size_t(k)];
}
bool Input::key_released(int k) const {
    return in_range(k, kMaxKeys) && keys_released_[size_t(k)];
}
bool Input::mouse_down(int b) const {
    return in_range(b, kMaxButtons) && buttons_down_[size_t(b)];
}
bool Input::mouse_pressed(int b) const {
    return in_range(b, kMaxButtons) && buttons_pressed_[size_t(b)];
}

bool Input::gamepad_connected(int pad) const {
    return in_range(pad, kMaxGamepads) && pads_[size_t(pad)].connected;
}
float Input::gamepad_axis(int axis, int pad) const {
    if (!gamepad_connected(pad) || !in_range(axis, kGamepadAxes)) return 0.0f;
    return pads_[size_t(pad)].axes[size_t(axis)];
}
bool Input::gamepad_button(int button, int pad) const {
    return gamepad_connected(pad) && in_range(button, kGamepadButtons) &&
           pads_[size_t(pad)].down[size_t(button)];
}
bool Input::gamepad_pressed(int button, int pad) const {
    return gamepad_connected(pad) && in_range(button, kGamepadButtons) &&
           pads_[size_t(pad)].pressed[size_t(button)];
}

void Input::begin_frame() {
    keys_pressed_.reset();
    keys_released_.reset();
    buttons_pressed_.reset();
    mouse_delta_ = glm::dvec2(0.0);
    scroll_ = glm::dvec2(0.0);
    text_.clear();
    for (Pad& p : pads_)
        p.pressed.reset();
}

void Input::on_key(int k, bool down) {
    if (!in_range(k, kMaxKeys)) return; // GLFW_KEY_UNKNOWN is -1
    const size_t i = size_t(k);
    if (down && !keys_down_[i]) keys_pressed_[i] = true;
    if (!down && keys_down_[i]) keys_released_[i] = true;
    keys_down_[i] = down;
}

void Input::on_mouse_button(int b, bool down) {
    if (!in_range(b, kMaxButtons)) return;
    const size_t i = size_t(b);
    if (down && !buttons_down_[i]) buttons_pressed_[i] = true;
    buttons_down_[i] = down;
}

void Input::on_cursor(glm::dvec2 pos) {
    // The first position after start-up is not a movement.
    if (have_cursor_) mouse_delta_ += pos - mouse_pos_;
    mouse_pos_ = pos;
    have_cursor_ = true;
}

void Input::on_scroll(glm::dvec2 offset) {
    scroll_ += offset;
}
void Input::on_char(char32_t c) {
    text_.push_back(c);
}

void Input::set_gamepad(int pad, bool connected, const float* axes, const unsigned char* buttons) {
    if (!in_range(pad, kMaxGamepads)) return;
    Pad& p = pads_[size_t(pad)];
    if (!connected || !axes || !buttons) {
        p = Pad{};
        return;
    }
    p.connected = true;
    for (int a = 0; a < kGamepadAxes; ++a)
        p.axes[size_t(a)] = axes[a];
    for (int b = 0; b < kGamepadButtons; ++b) {
        const bool down = buttons[b] != 0;
        if (down && !p.down[size_t(b)]) p.pressed[size_t(b)] = true;
        p.down[size_t(b)] = down;
    }
}

} // namespace penumbra::platform
