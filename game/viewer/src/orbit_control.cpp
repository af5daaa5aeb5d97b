#include "orbit_control.hpp"

#include "penumbra/platform/glfw.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::viewer {

void OrbitControl::rotate(float dyaw, float dpitch) {
    orbit_.yaw = std::remainder(orbit_.yaw + dyaw, 6.28318531f);
    orbit_.pitch = std::clamp(orbit_.pitch + dpitch, -1.55f, 1.55f); // never straight up or down
}

void OrbitControl::pan(float dx, float dy) {
    const glm::vec3 fwd = -orbit_.direction();
    const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, fwd);
    orbit_.target += (right * dx + up * dy) * orbit_.distance;
}

void OrbitControl::zoom(float steps) {
    // Never through the target, never farther than 100 framed views.
    orbit_.distance = std::clamp(orbit_.distance * std::pow(0.88f, steps), home_.distance * 1e-3f,
                                 home_.distance * 100.0f);
}

void OrbitControl::handle(const platform::Input& in, bool mouse, bool keys, int height, double dt) {
    const float per_pixel = 3.14159265f / float(std::max(height, 1)); // a window's height: 180°
    if (mouse) {
        const glm::vec2 d(in.mouse_delta());
        const bool shift = in.key_down(GLFW_KEY_LEFT_SHIFT) || in.key_down(GLFW_KEY_RIGHT_SHIFT);
        const bool left = in.mouse_down(GLFW_MOUSE_BUTTON_LEFT);
        if ((left && shift) || in.mouse_down(GLFW_MOUSE_BUTTON_RIGHT) ||
            in.mouse_down(GLFW_MOUSE_BUTTON_MIDDLE))
            pan(-d.x / float(std::max(height, 1)), d.y / float(std::max(height, 1)));
        else if (left)
            rotate(-d.x * per_pixel, d.y * per_pixel);
        if (in.scroll_delta() != 0.0) zoom(float(in.scroll_delta()));
    }
    if (!keys) return;
    const float step = float(dt) * 1.5f; // radians (or view heights) per second
    const bool shift = in.key_down(GLFW_KEY_LEFT_SHIFT) || in.key_down(GLFW_KEY_RIGHT_SHIFT);
    const float x = float(in.key_down(GLFW_KEY_RIGHT)) - float(in.key_down(GLFW_KEY_LEFT));
    const float y = float(in.key_down(GLFW_KEY_UP)) - float(in.key_down(GLFW_KEY_DOWN));
    if (shift)
        pan(x * step * 0.5f, y * step * 0.5f);
    else
        rotate(-x * step, y * step);
    const float z = float(in.key_down(GLFW_KEY_EQUAL) || in.key_down(GLFW_KEY_KP_ADD) ||
                          in.key_down(GLFW_KEY_PAGE_UP)) -
                    float(in.key_down(GLFW_KEY_MINUS) || in.key_down(GLFW_KEY_KP_SUBTRACT) ||
                          in.key_down(GLFW_KEY_PAGE_DOWN));
    if (z != 0.0f) zoom(z * float(dt) * 8.0f);
    if (in.key_pressed(GLFW_KEY_R) || in.key_pressed(GLFW_KEY_HOME)) reset();
}

} // namespace penumbra::viewer
