// The exact pass's adaptive choice of hull faces (hull_faces.hpp): pure bookkeeping, no GL.
#include "penumbra/shadow/hull_faces.hpp"

#include <gtest/gtest.h>

using penumbra::shadow::HullFaceChooser;

namespace {

// Front faces until they are measured, then back faces once, then the set with fewer fragments.
TEST(HullFaceChooser, MeasuresBothSetsThenDrawsTheCheaper) {
    HullFaceChooser c(8);
    EXPECT_FALSE(c.next_back());
    EXPECT_FALSE(c.next_back()); // no result yet: front again
    c.measured(false, 1000);
    EXPECT_TRUE(c.next_back());
    c.measured(true, 400);
    EXPECT_TRUE(c.favours_back());
    for (int i = 0; i < 5; ++i)
        EXPECT_TRUE(c.next_back());
}

// Every probe_interval frames the set not drawn is drawn once more; a new count can turn the
// choice.
TEST(HullFaceChooser, ProbesTheOtherSetAndFollowsTheView) {
    HullFaceChooser c(4);
    c.measured(false, 1000);
    c.measured(true, 400);
    int front_frames = 0;
    for (int i = 0; i < 8; ++i)
        front_frames += !c.next_back();
    EXPECT_EQ(front_frames, 2); // frames 4 and 8
    c.measured(false, 100);     // the view changed: the front faces are now cheaper
    EXPECT_FALSE(c.favours_back());
    EXPECT_FALSE(c.next_back());
}

} // namespace
