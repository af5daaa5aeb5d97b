#include "penumbra/game/input_map.hpp"

#include "penumbra/platform/glfw.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::game {

void InputMap::collect_frame(const platform::Input& in, bool ui_has_mouse, bool ui_has_keyboard) {
    keyboard_blocked_ = ui_has_keyboard;
    if (!ui_has_mouse && in.mouse_down(GLFW_MOUSE_BUTTON_RIGHT)) {
        glm::dvec2 d = in.mouse_delta();
        look_x_ += float(d.x) * options_.mouse_radians_per_pixel;
        look_y_ += float(d.y) * options_.mouse_radians_per_pixel;
    }
    if (!ui_has_keyboard) {
        pause_ |= in.key_pressed(GLFW_KEY_P) || in.key_pressed(GLFW_KEY_ESCAPE);
        restart_ |= in.key_pressed(GLFW_KEY_R);
        jump_ |= in.key_pressed(GLFW_KEY_SPACE);
    }
    pause_ |= in.gamepad_pressed(GLFW_GAMEPAD_BUTTON_START);
    restart_ |= in.gamepad_pressed(GLFW_GAMEPAD_BUTTON_BACK);
    jump_ |= in.gamepad_pressed(GLFW_GAMEPAD_BUTTON_A);
}

GameInput InputMap::next_step(const platform::Input& in, double dt) {
    GameInput g{};
    auto key = [&](int k) { return !keyboard_blocked_ && in.key_down(k); };
    g.move_x = float(key(GLFW_KEY_D) || key(GLFW_KEY_RIGHT)) -
               float(key(GLFW_KEY_A) || key(GLFW_KEY_LEFT));
    g.move_y =
        float(key(GLFW_KEY_W) || key(GLFW_KEY_UP)) - float(key(GLFW_KEY_S) || key(GLFW_KEY_DOWN));
    g.run = key(GLFW_KEY_LEFT_SHIFT) || key(GLFW_KEY_RIGHT_SHIFT);
    float turn = float(key(GLFW_KEY_E)) - float(key(GLFW_KEY_Q));
    g.look_x = look_x_ + turn * options_.key_turn_speed * float(dt);
    g.look_y = look_y_;
    if (in.gamepad_connected()) {
        auto axis = [&](int a) {
            float v = in.gamepad_axis(a);
            return std::abs(v) < options_.stick_deadzone ? 0.0f : v;
        };
        float lx = axis(GLFW_GAMEPAD_AXIS_LEFT_X), ly = -axis(GLFW_GAMEPAD_AXIS_LEFT_Y);
        if (lx != 0.0f || ly != 0.0f) g.move_x = lx, g.move_y = ly;
        if (std::hypot(lx, ly) > 0.92f || in.gamepad_button(GLFW_GAMEPAD_BUTTON_X) ||
            in.gamepad_button(GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER))
            g.run = 1;
        g.look_x += axis(GLFW_GAMEPAD_AXIS_RIGHT_X) * options_.stick_turn_speed * float(dt);
        g.look_y += axis(GLFW_GAMEPAD_AXIS_RIGHT_Y) * options_.stick_turn_speed * float(dt);
    }
    g.move_x = std::clamp(g.move_x, -1.0f, 1.0f);
    g.move_y = std::clamp(g.move_y, -1.0f, 1.0f);
    g.jump = jump_ || key(GLFW_KEY_SPACE);
    g.pause = pause_;
    g.restart = restart_;
    look_x_ = look_y_ = 0.0f;
    pause_ = restart_ = jump_ = false;
    return g;
}

} // namespace penumbra::game
