// The figure sheets' building blocks: glyph bitmaps, text placement, blits and the panels.
#include "canvas.hpp"

#include <gtest/gtest.h>

using namespace penumbra;
using namespace penumbra::compare;

namespace {

// The canvas as a string of '#' (ink) and '.' per pixel, one line per row.
std::string ascii(const Canvas& c, Rgb ink) {
    std::string s;
    const Image8& img = c.image();
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x)
            s += img.at(x, y, 0) == ink.r && img.at(x, y, 1) == ink.g ? '#' : '.';
        s += '\n';
    }
    return s;
}

} // namespace

TEST(CompareCanvas, DrawsTheOneGlyph) {
    Canvas c(5, 7, {0, 0, 0});
    Rgb ink{255, 255, 255};
    EXPECT_EQ(c.text("1", 0, 0, ink), Canvas::kLineH);
    EXPECT_EQ(ascii(c, ink), "..#..\n"
                             ".##..\n"
                             "..#..\n"
                             "..#..\n"
                             "..#..\n"
                             "..#..\n"
                             ".###.\n");
}

TEST(CompareCanvas, LowerCaseDrawsAsUpperAndUnknownAsQuestionMark) {
    EXPECT_EQ(glyph_rows('m'), glyph_rows('M'));
    EXPECT_EQ(glyph_rows('~'), glyph_rows('?'));
    EXPECT_NE(glyph_rows('0'), glyph_rows('O'));
}

TEST(CompareCanvas, ScaledTextAdvancesAndWrapsAndClips) {
    Canvas c(30, 40, {0, 0, 0});
    Rgb ink{200, 10, 10};
    // Two lines at scale 2 starting partly outside the canvas: must not write out of bounds.
    int h = c.text("-\n-", -3, 0, ink, 2);
    EXPECT_EQ(h, 2 * Canvas::kLineH * 2);
    // '-' is row 3 of the glyph: canvas rows 6-7, then 6-7 + 18.
    for (int y : {6, 7, 24, 25})
        EXPECT_EQ(c.image().at(0, y, 0), 200) << y;
    EXPECT_EQ(c.image().at(0, 5, 0), 0);
    EXPECT_EQ(c.image().at(7, 6, 0), 0); // glyph ends at x = -3 + 10 = 7 (exclusive)
    EXPECT_EQ(Canvas::text_width("ab\nlonger", 2), 6 * Canvas::kAdvance * 2);
}

TEST(CompareCanvas, BlitCopiesRgbaAndClips) {
    Canvas c(4, 4, {1, 2, 3});
    Image8 img(3, 3, 4);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = uint8_t(100 + i);
    c.blit(img, 2, 2);
    EXPECT_EQ(c.image().at(1, 1, 0), 1);
    EXPECT_EQ(c.image().at(2, 2, 0), img.at(0, 0, 0));
    EXPECT_EQ(c.image().at(3, 3, 2), img.at(1, 1, 2));
}

TEST(CompareCanvas, PanelsMapValuesAndMask) {
    std::vector<float> li{0.0f, 0.5f, 1.0f, 2.0f};
    std::vector<uint8_t> mask{1, 1, 1, 0};
    Image8 g = li_panel(li, mask, 2, 2);
    EXPECT_EQ(g.at(0, 0, 0), 0);
    EXPECT_EQ(g.at(1, 0, 1), 128);
    EXPECT_EQ(g.at(0, 1, 2), 255);
    EXPECT_EQ(g.at(1, 1, 0), kNoSurface.r);
    EXPECT_EQ(g.at(1, 1, 2), kNoSurface.b);
    Image8 hm = heat_panel({0.0f, 0.05f, 0.1f, 0.0f}, mask, 2, 2, 0.1f);
    EXPECT_EQ(hm.at(0, 0, 0), 0);   // no error: black
    EXPECT_EQ(hm.at(1, 0, 0), 255); // half: saturated red, some green, no blue
    EXPECT_GT(hm.at(1, 0, 1), 0);
    EXPECT_EQ(hm.at(1, 0, 2), 0);
    EXPECT_EQ(hm.at(0, 1, 2), 255); // full: white
    EXPECT_EQ(hm.at(1, 1, 0), 40);  // no surface
}
