// Composing figure sheets: an RGB canvas, panels blitted into it (LI as grey, error heat maps,
// shaded frames) and captions in a built-in 5×7 bitmap font (stb has no font renderer and the
// numbers belong under the images, as the issue asks). Upper-case letters, digits and the
// punctuation the captions use; anything else draws as '?'.
#pragma once

#include "penumbra/core/image.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace penumbra::compare {

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
};

inline constexpr Rgb kNoSurface{28, 32, 48}; // LI panels: pixels without a surface

// LI in [0,1] as grey (clamped); masked-out pixels kNoSurface.
Image8 li_panel(const std::vector<float>& li, const std::vector<uint8_t>& mask, int w, int h);
// |error|: black 0 → red → yellow → white at `full` and above; masked-out pixels dark grey.
Image8 heat_panel(const std::vector<float>& err, const std::vector<uint8_t>& mask, int w, int h,
                  float full);

class Canvas {
public:
    Canvas(int width, int height, Rgb background);
    // Copies an RGB or RGBA image with its top-left corner at (x, y), clipped to the canvas.
    void blit(const Image8& image, int x, int y);
    // Text with its top-left corner at (x, y), each font pixel `scale` canvas pixels; '\n' starts
    // a new line. Returns the height drawn.
    int text(std::string_view s, int x, int y, Rgb color, int scale = 1);
    const Image8& image() const { return image_; }

    static constexpr int kGlyphW = 5, kGlyphH = 7, kAdvance = 6, kLineH = 9; // font pixels
    // Width in canvas pixels of the longest line of `s`.
    static int text_width(std::string_view s, int scale = 1);

private:
    void set(int x, int y, Rgb c);
    Image8 image_;
};

// The 7 rows of a glyph, bit 4 = leftmost column (upper-cases letters; unknown → '?').
const uint8_t* glyph_rows(char c);

} // namespace penumbra::compare
