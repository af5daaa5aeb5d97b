// The viewer's orbit camera driven by scripted input: a left drag orbits, a right drag pans, the
// wheel zooms (clamped), R resets to the framed view; the framing is the scene module's.
#include "orbit_control.hpp"

#include "penumbra/platform/glfw.hpp"

#include <gtest/gtest.h>

using namespace penumbra;

namespace {

viewer::OrbitControl framed() {
    viewer::OrbitControl c;
    scene::Aabb b{glm::vec3(-1.0f), glm::vec3(1.0f)};
    c.set_home(scene::frame_orbit(b, {0.8f, 0.05f}, 320, 240));
    return c;
}

void drag(platform::Input& in, int button, glm::dvec2 from, glm::dvec2 to) {
    in.begin_frame();
    in.on_cursor(from);
    in.on_mouse_button(button, true);
    in.begin_frame();
    in.on_cursor(to);
}

TEST(OrbitControl, FramingMatchesFrameBounds) {
    scene::Aabb b{glm::vec3(-1.0f, 0.0f, -2.0f), glm::vec3(3.0f, 1.0f, 2.0f)};
    const scene::CameraParams p{0.8f, 0.05f};
    const auto a = scene::orbit_view(scene::frame_orbit(b, p, 320, 240), p, 320, 240);
    const auto f = scene::frame_bounds(b, p, 320, 240);
    EXPECT_EQ(a.view_proj, f.view_proj);
}

TEST(OrbitControl, LeftDragOrbitsRightDragPansWheelZoomsRResets) {
    auto c = framed();
    const scene::Orbit home = c.home();
    platform::Input in;
    drag(in, GLFW_MOUSE_BUTTON_LEFT, {100, 100}, {160, 100});
    c.handle(in, true, true, 240, 1.0 / 60);
    EXPECT_NE(c.orbit().yaw, home.yaw);
    EXPECT_EQ(c.orbit().target, home.target);

    c.reset();
    platform::Input pan;
    drag(pan, GLFW_MOUSE_BUTTON_RIGHT, {100, 100}, {100, 140});
    c.handle(pan, true, true, 240, 1.0 / 60);
    EXPECT_NE(c.orbit().target, home.target);
    EXPECT_EQ(c.orbit().yaw, home.yaw);

    platform::Input wheel;
    wheel.begin_frame();
    wheel.on_scroll({0.0, 3.0});
    c.handle(wheel, true, true, 240, 1.0 / 60);
    EXPECT_LT(c.orbit().distance, home.distance);
    c.zoom(1e4f);
    EXPECT_GT(c.orbit().distance, 0.0f);

    platform::Input r;
    r.begin_frame();
    r.on_key(GLFW_KEY_R, true);
    c.handle(r, true, true, 240, 1.0 / 60);
    EXPECT_EQ(c.orbit(), home);
}

TEST(OrbitControl, TheUiKeepsTheMouse) {
    auto c = framed();
    platform::Input in;
    drag(in, GLFW_MOUSE_BUTTON_LEFT, {100, 100}, {160, 100});
    c.handle(in, false, true, 240, 1.0 / 60);
    EXPECT_EQ(c.orbit(), c.home());
}

TEST(OrbitControl, PitchStaysOffThePoles) {
    auto c = framed();
    c.rotate(0.0f, 10.0f);
    EXPECT_LT(c.orbit().pitch, 1.5708f);
    c.rotate(0.0f, -20.0f);
    EXPECT_GT(c.orbit().pitch, -1.5708f);
}

} // namespace
