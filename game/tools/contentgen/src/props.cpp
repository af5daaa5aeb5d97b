#include "penumbra/contentgen/props.hpp"

#include "penumbra/meshgen/glyphs.hpp"
#include "penumbra/meshgen/primitives.hpp"

#include <glm/gtc/constants.hpp>

namespace penumbra::contentgen {
using namespace meshgen;

Mesh teapot(int segments) {
    // Body and lid as one surface of revolution (radius, height), knob on top.
    Mesh m = lathe({{0.0f, 0.0f},
                    {0.30f, 0.0f},
                    {0.36f, 0.02f},
                    {0.44f, 0.08f},
                    {0.50f, 0.18f},
                    {0.53f, 0.30f},
                    {0.51f, 0.42f},
                    {0.45f, 0.52f},
                    {0.36f, 0.59f},
                    {0.30f, 0.62f},
                    {0.31f, 0.64f},
                    {0.27f, 0.655f},
                    {0.18f, 0.70f},
                    {0.08f, 0.73f},
                    {0.04f, 0.75f},
                    {0.06f, 0.78f},
                    {0.07f, 0.81f},
                    {0.04f, 0.84f},
                    {0.0f, 0.85f}},
                   segments);
    // Handle: a torus standing in the xy plane, its inner half buried in the body.
    Mesh handle = torus(0.2f, 0.04f, segments, 12);
    append(m, transformed(handle, trs({-0.5f, 0.36f, 0.0f},
                                      glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0)))));
    // Spout: a tapering closed tube from inside the body up and out along +x.
    glm::vec3 from{0.30f, 0.18f, 0.0f}, to{0.80f, 0.60f, 0.0f};
    glm::vec3 axis = glm::normalize(to - from);
    float len = glm::length(to - from);
    std::vector<LoftRing> rings;
    const float keys[][2] = {{0.0f, 0.0f},    {0.04f, 0.085f}, {0.3f, 0.07f}, {0.6f, 0.05f},
                             {0.85f, 0.045f}, {0.95f, 0.055f}, {1.0f, 0.0f}};
    glm::vec3 across{0, 0, 1}, other = glm::normalize(glm::cross(axis, across));
    for (const auto& k : keys)
        rings.push_back(LoftRing{from + k[0] * len * axis, across, other, k[1], k[1]});
    append(m, loft(rings, segments / 2));
    return m;
}

Mesh at_sign(int segments) {
    Mesh m = torus(1.6f, 0.28f, segments * 2, 16);
    append(m, torus(0.65f, 0.25f, segments, 14));
    // The stem of the "a", from the small ring's right side towards the outer ring.
    Mesh stem = capsule(0.22f, 0.8f, 20, 5);
    append(m, transformed(stem, trs({0.9f, 0.0f, 0.1f},
                                    glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0)))));
    return m;
}

Result<Mesh> eg_logo(float cap_height, float depth) {
    return extrude_text("EG", cap_height, depth);
}

} // namespace penumbra::contentgen
