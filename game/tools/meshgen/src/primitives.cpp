#include "penumbra/meshgen/primitives.hpp"

#include "penumbra/core/check.hpp"
#include "penumbra/meshgen/polygon.hpp"
#include "penumbra/meshgen/topology.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace penumbra::meshgen {
namespace {

constexpr float kTwoPi = glm::two_pi<float>();

bool is_pole(const LoftRing& r) {
    return r.ru == 0.0f && r.rv == 0.0f;
}

void make_outward(Mesh& m) {
    if (signed_volume(m) < 0.0) flip(m);
}

} // namespace

Mesh loft(const std::vector<LoftRing>& rings, int segments) {
    PENUMBRA_CHECK(segments >= 3, "a loft needs at least 3 segments");
    PENUMBRA_CHECK(rings.size() >= 3, "a loft needs two poles and at least one ring");
    PENUMBRA_CHECK(is_pole(rings.front()) && is_pole(rings.back()), "loft ends must be poles");
    Mesh m;
    // Vertex index of ring r, segment k (k wraps: the seam reuses column 0).
    std::vector<uint32_t> first(rings.size());
    for (size_t r = 0; r < rings.size(); ++r) {
        const LoftRing& ring = rings[r];
        first[r] = uint32_t(m.positions.size());
        if (is_pole(ring)) {
            PENUMBRA_CHECK(r == 0 || r + 1 == rings.size(), "only the end rings may be poles");
            m.positions.push_back(ring.center);
            continue;
        }
        for (int k = 0; k < segments; ++k) {
            float t = kTwoPi * float(k) / float(segments);
            m.positions.push_back(ring.center + ring.ru * std::cos(t) * ring.u +
                                  ring.rv * std::sin(t) * ring.v);
        }
    }
    auto at = [&](size_t r, int k) {
        return is_pole(rings[r]) ? first[r] : first[r] + uint32_t(k % segments);
    };
    for (size_t r = 0; r + 1 < rings.size(); ++r) {
        for (int k = 0; k < segments; ++k) {
            uint32_t a = at(r, k), b = at(r, k + 1), c = at(r + 1, k + 1), d = at(r + 1, k);
            if (is_pole(rings[r]))
                m.indices.insert(m.indices.end(), {a, c, d});
            else if (is_pole(rings[r + 1]))
                m.indices.insert(m.indices.end(), {a, b, d});
            else
                m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    }
    make_outward(m);
    compute_normals(m);
    return m;
}

Mesh lathe(const std::vector<glm::vec2>& profile, int segments) {
    PENUMBRA_CHECK(profile.size() >= 3, "a lathe profile needs at least 3 points");
    std::vector<LoftRing> rings;
    rings.reserve(profile.size());
    for (size_t i = 0; i < profile.size(); ++i) {
        bool end = i == 0 || i + 1 == profile.size();
        PENUMBRA_CHECK(end == (profile[i].x == 0.0f), "only the profile's ends lie on the axis");
        PENUMBRA_CHECK(profile[i].x >= 0.0f, "profile radii must be non-negative");
        rings.push_back(LoftRing{glm::vec3(0.0f, profile[i].y, 0.0f), glm::vec3(1, 0, 0),
                                 glm::vec3(0, 0, -1), profile[i].x, profile[i].x});
    }
    return loft(rings, segments);
}

Mesh uv_sphere(float radius, int segments, int rings) {
    PENUMBRA_CHECK(radius > 0.0f && rings >= 2, "sphere needs a radius and 2 rings");
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= rings; ++i) {
        float phi = glm::pi<float>() * float(i) / float(rings);
        float r = (i == 0 || i == rings) ? 0.0f : radius * std::sin(phi);
        profile.emplace_back(r, -radius * std::cos(phi));
    }
    return lathe(profile, segments);
}

Mesh capsule(float radius, float half_length, int segments, int cap_rings) {
    PENUMBRA_CHECK(radius > 0.0f && half_length >= 0.0f && cap_rings >= 1, "bad capsule");
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= cap_rings; ++i) { // bottom hemisphere, pole to equator
        float phi = glm::half_pi<float>() * float(i) / float(cap_rings);
        profile.emplace_back(i == 0 ? 0.0f : radius * std::sin(phi),
                             -half_length - radius * std::cos(phi));
    }
    int start = half_length > 0.0f ? 0 : 1; // a zero-length capsule shares the equator
    for (int i = start; i <= cap_rings; ++i) {
        float phi = glm::half_pi<float>() * float(i) / float(cap_rings);
        profile.emplace_back(i == cap_rings ? 0.0f : radius * std::cos(phi),
                             half_length + radius * std::sin(phi));
    }
    return lathe(profile, segments);
}

Mesh cylinder(float radius, float height, int segments, float edge) {
    PENUMBRA_CHECK(radius > 0.0f && height > 0.0f, "bad cylinder");
    if (edge < 0.0f) edge = 0.02f * std::min(radius, height);
    std::vector<glm::vec2> p{{0.0f, 0.0f}};
    if (edge > 0.0f) p.emplace_back(radius - edge, 0.0f);
    p.emplace_back(radius, 0.0f);
    if (edge > 0.0f) p.emplace_back(radius, edge);
    if (edge > 0.0f) p.emplace_back(radius, height - edge);
    p.emplace_back(radius, height);
    if (edge > 0.0f) p.emplace_back(radius - edge, height);
    p.emplace_back(0.0f, height);
    return lathe(p, segments);
}

Mesh cone(float r0, float r1, float height, int segments) {
    PENUMBRA_CHECK(r0 > 0.0f && r1 >= 0.0f && height > 0.0f, "bad cone");
    std::vector<glm::vec2> p{{0.0f, 0.0f}, {r0 * 0.97f, 0.0f}, {r0, 0.0f}};
    if (r1 > 0.0f) {
        p.emplace_back(r1, height);
        p.emplace_back(r1 * 0.97f, height);
    }
    p.emplace_back(0.0f, height);
    return lathe(p, segments);
}

Mesh torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
    PENUMBRA_CHECK(major_radius > minor_radius && minor_radius > 0.0f, "bad torus");
    PENUMBRA_CHECK(major_segments >= 3 && minor_segments >= 3, "torus needs 3 segments");
    Mesh m;
    for (int i = 0; i < major_segments; ++i) {
        float u = kTwoPi * float(i) / float(major_segments);
        for (int j = 0; j < minor_segments; ++j) {
            float v = kTwoPi * float(j) / float(minor_segments);
            float rr = major_radius + minor_radius * std::cos(v);
            m.positions.emplace_back(rr * std::cos(u), minor_radius * std::sin(v),
                                     rr * std::sin(u));
        }
    }
    auto at = [&](int i, int j) {
        return uint32_t((i % major_segments) * minor_segments + (j % minor_segments));
    };
    for (int i = 0; i < major_segments; ++i)
        for (int j = 0; j < minor_segments; ++j) {
            uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    make_outward(m);
    compute_normals(m);
    return m;
}

Mesh box(const glm::vec3& h, float edge_fraction) {
    PENUMBRA_CHECK(h.x > 0.0f && h.y > 0.0f && h.z > 0.0f, "box needs positive half extents");
    PENUMBRA_CHECK(edge_fraction >= 0.0f && edge_fraction < 0.5f, "edge fraction in [0, 0.5)");
    float e = edge_fraction * std::min({h.x, h.y, h.z});
    std::vector<float> coords[3];
    for (int a = 0; a < 3; ++a) {
        coords[a] = e > 0.0f ? std::vector<float>{-h[a], -h[a] + e, h[a] - e, h[a]}
                             : std::vector<float>{-h[a], h[a]};
    }
    Mesh m;
    for (int a = 0; a < 3; ++a) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        for (float s : {-1.0f, 1.0f}) {
            const auto& cb = coords[b];
            const auto& cc = coords[c];
            auto base = uint32_t(m.positions.size());
            for (float vc : cc)
                for (float vb : cb) {
                    glm::vec3 p;
                    p[a] = s * h[a];
                    p[b] = vb;
                    p[c] = vc;
                    m.positions.push_back(p);
                }
            auto idx = [&](size_t ib, size_t ic) { return base + uint32_t(ic * cb.size() + ib); };
            for (size_t ic = 0; ic + 1 < cc.size(); ++ic)
                for (size_t ib = 0; ib + 1 < cb.size(); ++ib) {
                    // e_b x e_c = e_a: this order faces +a; reversed for the -a face.
                    uint32_t p0 = idx(ib, ic), p1 = idx(ib + 1, ic), p2 = idx(ib + 1, ic + 1),
                             p3 = idx(ib, ic + 1);
                    if (s > 0.0f)
                        m.indices.insert(m.indices.end(), {p0, p1, p2, p0, p2, p3});
                    else
                        m.indices.insert(m.indices.end(), {p0, p2, p1, p0, p3, p2});
                }
        }
    }
    weld_exact(m);
    compute_normals(m);
    return m;
}

Result<Mesh> extrude(const std::vector<glm::vec2>& outline_in, float depth, float edge) {
    if (outline_in.size() < 3 || !(depth > 0.0f))
        return Error::make(Errc::InvalidArgument,
                           "extrude: need at least 3 outline points and a positive depth");
    std::vector<glm::vec2> outline = outline_in;
    if (polygon_area(outline) < 0.0f) std::reverse(outline.begin(), outline.end());
    if (edge < 0.0f) edge = 0.04f * depth;
    edge = std::min(edge, 0.45f * depth);
    auto tris = triangulate_polygon(outline);
    if (!tris) return tris.error();

    const auto n = uint32_t(outline.size());
    const float zf = 0.5f * depth, zb = -0.5f * depth;
    std::vector<float> layers =
        edge > 0.0f ? std::vector<float>{zb, zb + edge, zf - edge, zf} : std::vector<float>{zb, zf};
    Mesh m;
    for (float z : layers)
        for (const auto& p : outline)
            m.positions.emplace_back(p.x, p.y, z);
    const auto back = 0u, front = uint32_t(layers.size() - 1) * n;
    // Caps: CCW in xy faces +z (front); the back cap is reversed.
    for (size_t t = 0; t + 2 < tris->size(); t += 3) {
        uint32_t a = (*tris)[t], b = (*tris)[t + 1], c = (*tris)[t + 2];
        m.indices.insert(m.indices.end(), {front + a, front + b, front + c});
        m.indices.insert(m.indices.end(), {back + a, back + c, back + b});
    }
    // Walls: for the CCW edge a->b, (a0, b0, b1) faces outward (right of the edge).
    for (uint32_t l = 0; l + 1 < layers.size(); ++l)
        for (uint32_t i = 0; i < n; ++i) {
            uint32_t a0 = l * n + i, b0 = l * n + (i + 1) % n;
            uint32_t a1 = a0 + n, b1 = b0 + n;
            m.indices.insert(m.indices.end(), {a0, b0, b1, a0, b1, a1});
        }
    compute_normals(m);
    return m;
}

Mesh heightfield(int cells_x, int cells_z, const glm::vec2& size, const std::vector<float>& heights,
                 float base_y) {
    PENUMBRA_CHECK(cells_x >= 1 && cells_z >= 1, "heightfield needs at least one cell");
    PENUMBRA_CHECK(heights.size() == size_t(cells_x + 1) * size_t(cells_z + 1),
                   "heightfield needs (cells_x + 1) * (cells_z + 1) heights");
    PENUMBRA_CHECK(*std::min_element(heights.begin(), heights.end()) > base_y,
                   "the skirt's base must lie below the surface");
    Mesh top;
    const int nx = cells_x + 1;
    for (int j = 0; j <= cells_z; ++j)
        for (int i = 0; i <= cells_x; ++i) {
            float x = size.x * (float(i) / float(cells_x) - 0.5f);
            float z = size.y * (float(j) / float(cells_z) - 0.5f);
            top.positions.emplace_back(x, heights[size_t(j * nx + i)], z);
        }
    for (int j = 0; j < cells_z; ++j)
        for (int i = 0; i < cells_x; ++i) {
            uint32_t a = uint32_t(j * nx + i), b = uint32_t((j + 1) * nx + i);
            uint32_t c = b + 1, d = a + 1;
            // (i,j) (i,j+1) (i+1,j+1) faces +y. Alternate the diagonal for isotropy.
            if ((i + j) % 2 == 0)
                top.indices.insert(top.indices.end(), {a, b, c, a, c, d});
            else
                top.indices.insert(top.indices.end(), {a, b, d, b, c, d});
        }
    return close_with_skirt(top, base_y);
}

Mesh close_with_skirt(const Mesh& surface, float base_y) {
    // Boundary edges are the directed edges whose reverse is never used.
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t + 2 < surface.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e)
            directed[{surface.indices[t + e], surface.indices[t + (e + 1) % 3]}]++;
    std::map<uint32_t, uint32_t> next; // boundary a -> b
    for (const auto& [edge, count] : directed) {
        PENUMBRA_CHECK(count == 1, "surface must be consistently oriented and manifold");
        if (!directed.count({edge.second, edge.first})) {
            PENUMBRA_CHECK(!next.count(edge.first), "surface boundary must be one simple loop");
            next[edge.first] = edge.second;
        }
    }
    PENUMBRA_CHECK(!next.empty(), "surface has no boundary to close");
    Mesh m = surface;
    std::map<uint32_t, uint32_t> below; // boundary vertex -> its skirt base vertex
    glm::vec3 centroid(0.0f);
    for (const auto& [a, b] : next) {
        below[a] = uint32_t(m.positions.size());
        glm::vec3 p = surface.positions[a];
        centroid += p;
        m.positions.emplace_back(p.x, base_y, p.z);
    }
    centroid /= float(next.size());
    uint32_t center = uint32_t(m.positions.size());
    m.positions.emplace_back(centroid.x, base_y, centroid.z);
    size_t walked = 0;
    uint32_t start = next.begin()->first, a = start;
    do {
        PENUMBRA_CHECK(next.count(a), "surface boundary must be one closed loop");
        uint32_t b = next[a];
        uint32_t a1 = below[a], b1 = below[b];
        // Top uses a->b, so the skirt uses b->a; the bottom uses b1->a1.
        m.indices.insert(m.indices.end(), {b, a, a1, b, a1, b1, center, b1, a1});
        a = b;
        ++walked;
    } while (a != start && walked <= next.size());
    PENUMBRA_CHECK(walked == next.size(), "surface boundary must be a single loop");
    compute_normals(m);
    return m;
}

} // namespace penumbra::meshgen
