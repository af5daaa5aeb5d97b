#include "meshes.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace penumbra::shadow::test {
namespace {
constexpr float kPi = std::numbers::pi_v<float>;

void fix_orientation(TestMesh& m) {
    if (signed_volume(m) >= 0.0) return;
    for (size_t i = 0; i < m.indices.size(); i += 3)
        std::swap(m.indices[i + 1], m.indices[i + 2]);
}

// Grid of (rows + 1) x (cols + 1) vertices from f(u, v), u, v in [0, 1]; quads split in two.
template <class F>
TestMesh param_grid(uint32_t rows, uint32_t cols, F f) {
    TestMesh m;
    for (uint32_t i = 0; i <= rows; ++i)
        for (uint32_t j = 0; j <= cols; ++j)
            m.positions.push_back(f(float(i) / rows, float(j) / cols));
    auto id = [&](uint32_t i, uint32_t j) { return i * (cols + 1) + j; };
    for (uint32_t i = 0; i < rows; ++i)
        for (uint32_t j = 0; j < cols; ++j) {
            uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    return m;
}
} // namespace

uint64_t Rng::next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
float Rng::uniform() {
    return float(next() >> 40) * (1.0f / 16777216.0f);
}
glm::vec3 Rng::in_box(glm::vec3 lo, glm::vec3 hi) {
    return {uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z)};
}
glm::vec3 Rng::on_sphere() {
    for (;;) {
        glm::vec3 v = in_box(glm::vec3(-1), glm::vec3(1));
        float l = glm::length(v);
        if (l > 0.1f && l <= 1.0f) return v / l;
    }
}

TestMesh uv_sphere(glm::vec3 centre, float radius, uint32_t slices, uint32_t stacks) {
    TestMesh m;
    m.positions.push_back(centre + glm::vec3(0, 0, radius)); // north pole: 0
    for (uint32_t i = 1; i < stacks; ++i) {
        float theta = kPi * float(i) / float(stacks);
        for (uint32_t j = 0; j <= slices; ++j) {
            if (j == slices) { // the seam: the first column's position, bit for bit
                m.positions.push_back(m.positions[1 + (i - 1) * (slices + 1)]);
                continue;
            }
            float phi = 2.0f * kPi * float(j) / float(slices);
            m.positions.push_back(centre + radius * glm::vec3(std::sin(theta) * std::cos(phi),
                                                              std::sin(theta) * std::sin(phi),
                                                              std::cos(theta)));
        }
    }
    const uint32_t south = uint32_t(m.positions.size());
    m.positions.push_back(centre + glm::vec3(0, 0, -radius));
    auto id = [&](uint32_t i, uint32_t j) { return 1 + (i - 1) * (slices + 1) + j; };
    for (uint32_t j = 0; j < slices; ++j)
        m.indices.insert(m.indices.end(), {0, id(1, j), id(1, j + 1)});
    for (uint32_t i = 1; i + 1 < stacks; ++i)
        for (uint32_t j = 0; j < slices; ++j) {
            uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
        }
    for (uint32_t j = 0; j < slices; ++j)
        m.indices.insert(m.indices.end(), {id(stacks - 1, j), south, id(stacks - 1, j + 1)});
    fix_orientation(m);
    return m;
}

TestMesh grid_box(glm::vec3 lo, glm::vec3 hi, uint32_t n) {
    TestMesh m;
    // Each face: origin corner, two edge vectors (u x v points outward).
    const glm::vec3 s = hi - lo;
    struct Face {
        glm::vec3 o, u, v;
    } faces[6] = {
        {{lo.x, lo.y, hi.z}, {s.x, 0, 0}, {0, s.y, 0}}, // +z
        {{lo.x, lo.y, lo.z}, {0, s.y, 0}, {s.x, 0, 0}}, // -z
        {{hi.x, lo.y, lo.z}, {0, s.y, 0}, {0, 0, s.z}}, // +x
        {{lo.x, lo.y, lo.z}, {0, 0, s.z}, {0, s.y, 0}}, // -x
        {{lo.x, hi.y, lo.z}, {0, 0, s.z}, {s.x, 0, 0}}, // +y
        {{lo.x, lo.y, lo.z}, {s.x, 0, 0}, {0, 0, s.z}}, // -y
    };
    for (const Face& f : faces) {
        TestMesh g = param_grid(n, n, [&](float a, float b) { return f.o + a * f.u + b * f.v; });
        // param_grid winds (i, j) -> (i + 1, j) -> (i + 1, j + 1): u then v, normal u x v.
        append(m, g);
    }
    // Exact corner/edge positions: a + (i/n) * s is computed identically on every face that
    // shares the point only when the arithmetic matches; snap coordinates to the grid values.
    for (glm::vec3& p : m.positions)
        for (int k = 0; k < 3; ++k) {
            float t = std::round((p[k] - lo[k]) / s[k] * float(n));
            p[k] = t == 0.0f ? lo[k] : (t == float(n) ? hi[k] : lo[k] + s[k] * (t / float(n)));
        }
    fix_orientation(m);
    return m;
}

TestMesh box(glm::vec3 lo, glm::vec3 hi) {
    return grid_box(lo, hi, 1);
}

TestMesh torus(glm::vec3 centre, float major, float minor, uint32_t segments, uint32_t sides) {
    TestMesh m = param_grid(segments, sides, [&](float a, float b) {
        float u = 2.0f * kPi * (a == 1.0f ? 0.0f : a);
        float v = 2.0f * kPi * (b == 1.0f ? 0.0f : b);
        return centre + glm::vec3((major + minor * std::cos(v)) * std::cos(u),
                                  (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v));
    });
    fix_orientation(m);
    return m;
}

TestMesh torus_knot(float scale, float tube, uint32_t p, uint32_t q, uint32_t segments,
                    uint32_t sides) {
    auto curve = [&](float t) {
        float r = 2.0f + std::cos(float(q) * t);
        return scale * glm::vec3(r * std::cos(float(p) * t), r * std::sin(float(p) * t),
                                 std::sin(float(q) * t));
    };
    TestMesh m = param_grid(segments, sides, [&](float a, float b) {
        float t = 2.0f * kPi * (a == 1.0f ? 0.0f : a);
        float v = 2.0f * kPi * (b == 1.0f ? 0.0f : b);
        const float h = 1e-3f;
        glm::vec3 c = curve(t);
        glm::vec3 tan = glm::normalize(curve(t + h) - curve(t - h));
        glm::vec3 acc = curve(t + h) - 2.0f * c + curve(t - h);
        glm::vec3 bin = glm::normalize(glm::cross(tan, acc));
        glm::vec3 nrm = glm::cross(bin, tan);
        return c + tube * (std::cos(v) * nrm + std::sin(v) * bin);
    });
    fix_orientation(m);
    return m;
}

TestMesh noisy_sphere(glm::vec3 centre, float radius, uint32_t slices, uint32_t stacks,
                      float amplitude, uint32_t seed) {
    TestMesh m = uv_sphere(glm::vec3(0), 1.0f, slices, stacks);
    Rng rng(seed);
    glm::vec3 k[4];
    float ph[4];
    for (int i = 0; i < 4; ++i) {
        k[i] = rng.on_sphere() * rng.uniform(2.0f, 5.0f);
        ph[i] = rng.uniform(0.0f, 6.28f);
    }
    for (glm::vec3& p : m.positions) {
        float n = 0.0f;
        for (int i = 0; i < 4; ++i)
            n += std::sin(glm::dot(k[i], p) + ph[i]);
        p = centre + radius * p * (1.0f + amplitude * n / 4.0f);
    }
    fix_orientation(m);
    return m;
}

TestMesh humanoid_blob(glm::vec3 base, float h) {
    TestMesh m;
    auto ellipsoid = [&](glm::vec3 c, glm::vec3 r) {
        TestMesh s = uv_sphere(glm::vec3(0), 1.0f, 16, 10);
        for (glm::vec3& p : s.positions)
            p = base + h * (c + p * r);
        append(m, s);
    };
    ellipsoid({0, 0, 0.62f}, {0.16f, 0.10f, 0.22f});      // torso
    ellipsoid({0, 0, 0.93f}, {0.09f, 0.09f, 0.10f});      // head
    ellipsoid({-0.24f, 0, 0.66f}, {0.16f, 0.05f, 0.05f}); // arms
    ellipsoid({0.24f, 0, 0.66f}, {0.16f, 0.05f, 0.05f});
    ellipsoid({-0.08f, 0, 0.22f}, {0.06f, 0.06f, 0.24f}); // legs
    ellipsoid({0.08f, 0, 0.22f}, {0.06f, 0.06f, 0.24f});
    return m;
}

TestMesh quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    return TestMesh{{a, b, c, d}, {0, 1, 2, 0, 2, 3}};
}

TestMesh triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return TestMesh{{a, b, c}, {0, 1, 2}};
}

TestMesh bow_tie(glm::vec3 apex, float s) {
    return TestMesh{{apex, apex + glm::vec3(-s, s * 0.5f, 0), apex + glm::vec3(-s, -s * 0.5f, 0),
                     apex + glm::vec3(s, -s * 0.5f, 0), apex + glm::vec3(s, s * 0.5f, 0)},
                    {0, 1, 2, 0, 3, 4}};
}

void append(TestMesh& to, const TestMesh& from) {
    uint32_t base = uint32_t(to.positions.size());
    to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
    for (uint32_t i : from.indices)
        to.indices.push_back(base + i);
}

double signed_volume(const TestMesh& m) {
    double v = 0.0;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        glm::dvec3 a(m.positions[m.indices[i]]), b(m.positions[m.indices[i + 1]]),
            c(m.positions[m.indices[i + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

void deform(const std::vector<glm::vec3>& rest, std::vector<glm::vec3>& out, float time,
            float amplitude) {
    out.resize(rest.size());
    for (size_t i = 0; i < rest.size(); ++i) {
        const glm::vec3& p = rest[i];
        out[i] = p + amplitude * glm::vec3(std::sin(1.3f * p.z + time),
                                           std::sin(1.7f * p.x + 0.7f * time),
                                           std::sin(1.1f * p.y + 1.3f * time));
    }
}

} // namespace penumbra::shadow::test
