// Input: edges last one frame, held state persists, deltas accumulate within a frame.
#include "penumbra/platform/input.hpp"

#include <gtest/gtest.h>

namespace penumbra::platform {
namespace {

TEST(Input, KeyEdgesLastOneFrame) {
    Input in;
    in.begin_frame();
    in.on_key(87, true);
    EXPECT_TRUE(in.key_down(87));
    EXPECT_TRUE(in.key_pressed(87));
    in.begin_frame();
    EXPECT_TRUE(in.key_down(87));
    EXPECT_FALSE(in.key_pressed(87));
    in.on_key(87, false);
    EXPECT_TRUE(in.key_released(87));
    EXPECT_FALSE(in.key_down(87));
}

TEST(Input, PressAndReleaseInOneFrameIsStillAPress) {
    Input in;
    in.begin_frame();
    in.on_key(32, true);
    in.on_key(32, false);
    EXPECT_TRUE(in.key_pressed(32));
    EXPECT_FALSE(in.key_down(32));
}

TEST(Input, OutOfRangeCodesAreIgnored) {
    Input in;
    in.on_key(-1, true); // GLFW_KEY_UNKNOWN
    in.on_key(100000, true);
    in.on_mouse_button(99, true);
    EXPECT_FALSE(in.key_down(-1));
    EXPECT_FALSE(in.key_down(100000));
    EXPECT_FALSE(in.mouse_down(99));
    EXPECT_EQ(in.gamepad_axis(0, 17), 0.0f);
}

TEST(Input, MouseDeltaAndScroll) {
    Input in;
    in.on_cursor({10, 10}); // the first position is not a movement
    EXPECT_EQ(in.mouse_delta(), glm::dvec2(0, 0));
    in.begin_frame();
    in.on_cursor({13, 8});
    in.on_cursor({15, 9});
    in.on_scroll({0, 1});
    in.on_scroll({0, 2});
    EXPECT_EQ(in.mouse_pos(), glm::dvec2(15, 9));
    EXPECT_EQ(in.mouse_delta(), glm::dvec2(5, -1));
    EXPECT_EQ(in.scroll_delta(), 3.0);
    in.on_mouse_button(0, true);
    EXPECT_TRUE(in.mouse_down(0));
    EXPECT_TRUE(in.mouse_pressed(0));
    in.begin_frame();
    EXPECT_EQ(in.mouse_delta(), glm::dvec2(0, 0));
    EXPECT_EQ(in.scroll_delta(), 0.0);
    EXPECT_FALSE(in.mouse_pressed(0));
    EXPECT_TRUE(in.mouse_down(0));
}

TEST(Input, Gamepad) {
    Input in;
    EXPECT_FALSE(in.gamepad_connected());
    float axes[Input::kGamepadAxes] = {0.5f, -1.0f, 0, 0, -1, -1};
    unsigned char buttons[Input::kGamepadButtons] = {1};
    in.set_gamepad(0, true, axes, buttons);
    EXPECT_TRUE(in.gamepad_connected());
    EXPECT_EQ(in.gamepad_axis(1), -1.0f);
    EXPECT_TRUE(in.gamepad_button(0));
    EXPECT_TRUE(in.gamepad_pressed(0));
    in.begin_frame();
    in.set_gamepad(0, true, axes, buttons);
    EXPECT_FALSE(in.gamepad_pressed(0));
    in.set_gamepad(0, false, nullptr, nullptr);
    EXPECT_FALSE(in.gamepad_button(0));
}

TEST(Input, Text) {
    Input in;
    in.on_char(U'a');
    in.on_char(U'é');
    EXPECT_EQ(in.text(), U"aé");
    in.begin_frame();
    EXPECT_TRUE(in.text().empty());
}

} // namespace
} // namespace penumbra::platform
