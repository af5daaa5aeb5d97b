// Ear clipping with collinear points, corner supports, glyph outlines and the noise functions.
#include "penumbra/meshgen/glyphs.hpp"
#include "penumbra/meshgen/noise.hpp"
#include "penumbra/meshgen/polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace penumbra::meshgen;

namespace {

// Checks the triangulation covers the polygon exactly: n - 2 CCW non-degenerate triangles whose
// areas add up to the polygon's.
void expect_valid_triangulation(const std::vector<glm::vec2>& poly) {
    auto tris = triangulate_polygon(poly);
    ASSERT_TRUE(tris) << tris.error().message;
    ASSERT_EQ(tris->size(), 3 * (poly.size() - 2));
    double total = 0.0;
    for (size_t t = 0; t < tris->size(); t += 3) {
        glm::dvec2 a = poly[(*tris)[t]], b = poly[(*tris)[t + 1]], c = poly[(*tris)[t + 2]];
        double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        EXPECT_GT(area, 1e-9) << "triangle " << t / 3 << " is degenerate or clockwise";
        total += area;
    }
    EXPECT_NEAR(total, polygon_area(poly), 1e-5 * std::abs(polygon_area(poly)));
}

} // namespace

TEST(ToolsPolygon, AreaSign) {
    std::vector<glm::vec2> sq = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_FLOAT_EQ(polygon_area(sq), 4.0f);
    std::reverse(sq.begin(), sq.end());
    EXPECT_FLOAT_EQ(polygon_area(sq), -4.0f);
}

TEST(ToolsPolygon, ConvexAndConcave) {
    expect_valid_triangulation({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    expect_valid_triangulation({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}); // L
    expect_valid_triangulation({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}});         // deep notch
}

TEST(ToolsPolygon, CollinearPointsGiveNoDegenerateTriangles) {
    // A square with extra points along every side, and a triangle with a point on an edge.
    expect_valid_triangulation(
        {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {2, 3}, {1, 3}, {0, 3}, {0, 2}});
    expect_valid_triangulation({{0, 0}, {2, 0}, {1, 1}, {0.5f, 0.5f}});
}

TEST(ToolsPolygon, RejectsClockwiseAndTooSmall) {
    EXPECT_FALSE(triangulate_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));
    EXPECT_FALSE(triangulate_polygon({{0, 0}, {1, 0}}));
    EXPECT_FALSE(triangulate_polygon({{0, 0}, {1, 0}, {2, 0}}));
}

TEST(ToolsPolygon, CornerSupportsKeepTheShape) {
    std::vector<glm::vec2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    auto s = insert_corner_supports(sq, 0.1f);
    EXPECT_EQ(s.size(), 12u);
    EXPECT_FLOAT_EQ(polygon_area(s), 1.0f);
    expect_valid_triangulation(s);
    // A gentle polygon (a 64-gon) gets no supports.
    std::vector<glm::vec2> circle;
    for (int i = 0; i < 64; ++i)
        circle.emplace_back(std::cos(float(i) * 0.09817477f), std::sin(float(i) * 0.09817477f));
    EXPECT_EQ(insert_corner_supports(circle, 0.01f).size(), 64u);
}

TEST(ToolsPolygon, EveryGlyphTriangulates) {
    for (char c : std::string("CEGLTU")) {
        SCOPED_TRACE(std::string(1, c));
        auto g = glyph(c);
        ASSERT_TRUE(g);
        EXPECT_GT(polygon_area(g->outline), 0.1f);
        expect_valid_triangulation(g->outline);
        expect_valid_triangulation(insert_corner_supports(g->outline, 0.02f));
        for (auto p : g->outline) {
            EXPECT_GE(p.x, -1e-6f);
            EXPECT_LE(p.x, g->advance + 1e-5f);
            EXPECT_GE(p.y, -1e-6f);
            EXPECT_LE(p.y, 1.0f + 1e-6f);
        }
    }
}

TEST(ToolsNoise, DeterministicAndInRange) {
    std::set<uint32_t> seen;
    for (int i = 0; i < 1000; ++i) {
        float x = 0.37f * float(i), y = 0.11f * float(i);
        float v = value_noise(x, y, 7);
        EXPECT_EQ(v, value_noise(x, y, 7));
        EXPECT_GE(v, 0.0f);
        EXPECT_LT(v, 1.0f);
        float f = fbm(x, y);
        EXPECT_GE(f, 0.0f);
        EXPECT_LT(f, 1.0f);
        seen.insert(hash32(uint32_t(i)));
    }
    EXPECT_EQ(seen.size(), 1000u); // the hash is a bijection on 32 bits
    EXPECT_NE(value_noise(3.3f, 4.4f, 1), value_noise(3.3f, 4.4f, 2));
}

TEST(ToolsNoise, ValueNoiseIsContinuous) {
    // Lattice values are hit exactly at integer points; small steps make small changes.
    EXPECT_FLOAT_EQ(value_noise(3.0f, 5.0f, 9), lattice_value(3, 5, 9));
    for (int i = 0; i < 200; ++i) {
        float x = 0.05f * float(i);
        EXPECT_LT(std::abs(value_noise(x + 1e-3f, 1.7f, 3) - value_noise(x, 1.7f, 3)), 0.01f);
    }
}

TEST(ToolsNoise, RngIsReproducible) {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        float va = a.uniform(-1.0f, 1.0f);
        EXPECT_EQ(va, b.uniform(-1.0f, 1.0f));
        EXPECT_GE(va, -1.0f);
        EXPECT_LT(va, 1.0f);
        differs |= va != c.uniform(-1.0f, 1.0f);
    }
    EXPECT_TRUE(differs);
}
