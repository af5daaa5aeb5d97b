#include "penumbra/meshgen/polygon.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::meshgen {
namespace {

constexpr double kCollinear = 1e-6; // sine of the smallest turn that counts as a corner

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Inside or on the boundary of the CCW triangle abc.
bool in_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double eps) {
    return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}

} // namespace

float polygon_area(const std::vector<glm::vec2>& poly) {
    double a = 0.0;
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::vec2& p = poly[i];
        const glm::vec2& q = poly[(i + 1) % poly.size()];
        a += double(p.x) * q.y - double(q.x) * p.y;
    }
    return float(0.5 * a);
}

Result<std::vector<uint32_t>> triangulate_polygon(const std::vector<glm::vec2>& poly) {
    if (poly.size() < 3)
        return Error::make(Errc::InvalidArgument, "triangulate: {} points, need 3", poly.size());
    if (polygon_area(poly) <= 0.0f)
        return Error::make(Errc::InvalidArgument,
                           "triangulate: polygon is clockwise or has no area");
    double extent = 0.0;
    for (const auto& p : poly)
        extent = std::max({extent, double(std::abs(p.x)), double(std::abs(p.y))});
    const double eps = 1e-12 * std::max(extent * extent, 1e-30);

    std::vector<uint32_t> ring(poly.size());
    for (uint32_t i = 0; i < ring.size(); ++i)
        ring[i] = i;
    std::vector<uint32_t> out;
    out.reserve(3 * (poly.size() - 2));
    while (ring.size() > 3) {
        bool clipped = false;
        const size_t n = ring.size();
        for (size_t i = 0; i < n && !clipped; ++i) {
            uint32_t ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
            glm::dvec2 a = poly[ia], b = poly[ib], c = poly[ic];
            // Reflex or (within rounding) collinear: not an ear. The test is relative to the
            // edge lengths so points inserted on an edge by insert_corner_supports count as
            // collinear.
            if (cross(a, b, c) <= kCollinear * glm::length(b - a) * glm::length(c - b) + eps)
                continue;
            bool empty = true;
            for (size_t j = 0; j < n && empty; ++j) {
                uint32_t k = ring[j];
                if (k == ia || k == ib || k == ic) continue;
                glm::dvec2 p = poly[k];
                if (p == a || p == b || p == c) continue;
                // Points on the boundary block the ear too: clipping past a collinear point
                // would leave a zero-area triangle behind.
                if (in_triangle(p, a, b, c, eps)) empty = false;
            }
            if (!empty) continue;
            out.insert(out.end(), {ia, ib, ic});
            ring.erase(ring.begin() + std::ptrdiff_t(i));
            clipped = true;
        }
        if (!clipped)
            return Error::make(Errc::InvalidArgument,
                               "triangulate: no ear among {} remaining points (self-intersecting "
                               "or degenerate polygon)",
                               ring.size());
    }
    glm::dvec2 a = poly[ring[0]], b = poly[ring[1]], c = poly[ring[2]];
    if (cross(a, b, c) <= kCollinear * glm::length(b - a) * glm::length(c - b) + eps)
        return Error::make(Errc::InvalidArgument, "triangulate: degenerate final triangle");
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
    return out;
}

std::vector<glm::vec2> insert_corner_supports(const std::vector<glm::vec2>& poly, float distance,
                                              float min_turn_degrees) {
    const size_t n = poly.size();
    std::vector<glm::vec2> out;
    out.reserve(3 * n);
    const float min_turn = glm::radians(min_turn_degrees);
    for (size_t i = 0; i < n; ++i) {
        glm::vec2 prev = poly[(i + n - 1) % n], p = poly[i], next = poly[(i + 1) % n];
        glm::vec2 din = p - prev, dout = next - p;
        float lin = glm::length(din), lout = glm::length(dout);
        float turn = (lin > 0.0f && lout > 0.0f)
                         ? std::acos(std::clamp(glm::dot(din, dout) / (lin * lout), -1.0f, 1.0f))
                         : 0.0f;
        // Only where both edges are long enough to keep the inserted points ordered.
        bool support = turn > min_turn && lin > 3.0f * distance && lout > 3.0f * distance;
        if (support) out.push_back(p - din * (distance / lin));
        out.push_back(p);
        if (support) out.push_back(p + dout * (distance / lout));
    }
    return out;
}

} // namespace penumbra::meshgen
