#include "penumbra/meshgen/glyphs.hpp"

#include "penumbra/meshgen/polygon.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace penumbra::meshgen {
namespace {

constexpr float kStroke = 0.18f; // stroke width in cap heights

// A "C"-like ring segment: outer arc counter-clockwise from a0 to a1 (radians), inner arc back.
void ring_arc(std::vector<glm::vec2>& out, glm::vec2 c, float r_out, float r_in, float a0, float a1,
              int steps) {
    for (int i = 0; i <= steps; ++i) {
        float a = a0 + (a1 - a0) * float(i) / float(steps);
        out.emplace_back(c.x + r_out * std::cos(a), c.y + r_out * std::sin(a));
    }
    for (int i = steps; i >= 0; --i) {
        float a = a0 + (a1 - a0) * float(i) / float(steps);
        out.emplace_back(c.x + r_in * std::cos(a), c.y + r_in * std::sin(a));
    }
}

} // namespace

Result<Glyph> glyph(char letter) {
    const float s = kStroke;
    Glyph g;
    switch (letter) {
    case 'E':
        g.outline = {{0, 0},
                     {0.7f, 0},
                     {0.7f, s},
                     {s, s},
                     {s, 0.5f - s / 2},
                     {0.6f, 0.5f - s / 2},
                     {0.6f, 0.5f + s / 2},
                     {s, 0.5f + s / 2},
                     {s, 1 - s},
                     {0.7f, 1 - s},
                     {0.7f, 1},
                     {0, 1}};
        g.advance = 0.7f;
        break;
    case 'L':
        g.outline = {{0, 0}, {0.65f, 0}, {0.65f, s}, {s, s}, {s, 1}, {0, 1}};
        g.advance = 0.65f;
        break;
    case 'T':
        g.outline = {{0.35f - s / 2, 0},
                     {0.35f + s / 2, 0},
                     {0.35f + s / 2, 1 - s},
                     {0.7f, 1 - s},
                     {0.7f, 1},
                     {0, 1},
                     {0, 1 - s},
                     {0.35f - s / 2, 1 - s}};
        g.advance = 0.7f;
        break;
    case 'U': {
        // Two stems joined by a half ring at the bottom.
        const float r = 0.36f, cx = 0.36f, cy = r;
        g.outline.emplace_back(0.0f, 1.0f);
        for (int i = 0; i <= 16; ++i) { // outer half ring, left to right through the bottom
            float a = glm::pi<float>() + glm::pi<float>() * float(i) / 16.0f;
            g.outline.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
        }
        g.outline.emplace_back(2 * r, 1.0f);
        g.outline.emplace_back(2 * r - s, 1.0f);
        for (int i = 16; i >= 0; --i) {
            float a = glm::pi<float>() + glm::pi<float>() * float(i) / 16.0f;
            g.outline.emplace_back(cx + (r - s) * std::cos(a), cy + (r - s) * std::sin(a));
        }
        g.outline.emplace_back(s, 1.0f);
        g.advance = 2 * r;
        break;
    }
    case 'C':
        ring_arc(g.outline, {0.5f, 0.5f}, 0.5f, 0.5f - s, glm::radians(45.0f), glm::radians(315.0f),
                 28);
        g.advance = 0.95f;
        break;
    case 'G': {
        // Outer arc from 40 degrees round to 360, then a bar into the bowl, then the inner arc
        // back. Simple (no holes), counter-clockwise.
        const glm::vec2 c{0.5f, 0.5f};
        const float ro = 0.5f, ri = 0.5f - s;
        const int steps = 28;
        const float a0 = glm::radians(40.0f), a1 = glm::two_pi<float>();
        for (int i = 0; i <= steps; ++i) {
            float a = a0 + (a1 - a0) * float(i) / float(steps);
            g.outline.emplace_back(c.x + ro * std::cos(a), c.y + ro * std::sin(a));
        }
        const float bar_y = c.y - s * 0.9f;
        g.outline.emplace_back(0.55f, c.y);
        g.outline.emplace_back(0.55f, bar_y);
        // Where the inner circle meets the bar's lower edge (angle below the x axis).
        const float ab = glm::two_pi<float>() + std::asin((bar_y - c.y) / ri);
        for (int i = 0; i <= steps; ++i) {
            float a = ab + (a0 - ab) * float(i) / float(steps);
            g.outline.emplace_back(c.x + ri * std::cos(a), c.y + ri * std::sin(a));
        }
        g.advance = 1.0f;
        break;
    }
    default:
        return Error::make(Errc::Unsupported, "glyph: no outline for letter '{}'", letter);
    }
    return g;
}

Result<Mesh> extrude_text(std::string_view text, float cap_height, float depth, float letter_gap) {
    Mesh out;
    float x = 0.0f;
    for (char ch : text) {
        if (ch == ' ') {
            x += 0.5f + letter_gap;
            continue;
        }
        auto g = glyph(ch);
        if (!g) return g.error();
        std::vector<glm::vec2> outline;
        for (auto p : g->outline)
            outline.push_back((p + glm::vec2(x, 0.0f)) * cap_height);
        outline = insert_corner_supports(outline, 0.02f * cap_height);
        auto m = extrude(outline, depth);
        if (!m) return Error::make(m.error().code, "extrude_text '{}': {}", ch, m.error().message);
        append(out, *m);
        x += g->advance + letter_gap;
    }
    float width = (x - letter_gap) * cap_height;
    return transformed(out, trs(glm::vec3(-0.5f * width, -0.5f * cap_height, 0.0f)));
}

} // namespace penumbra::meshgen
