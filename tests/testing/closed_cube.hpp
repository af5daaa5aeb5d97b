// A closed unit cube (outward, counter-clockwise faces) and the signed volume of a triangle mesh,
// for tests of winding: the volume is positive exactly when the faces wind outwards.
// Header-only: tests that include it already link penumbra::assets.
#pragma once

#include <penumbra/assets/model.hpp>

#include <glm/geometric.hpp>

#include <cstdint>
#include <span>

namespace penumbra::test {

// The cube [0,1]^3 moved by `offset`, with normals pointing away from its centre.
inline assets::Primitive closed_cube(glm::vec3 offset = glm::vec3(0.0f)) {
    assets::Primitive p;
    for (int i = 0; i < 8; ++i)
        p.positions.push_back(offset + glm::vec3(float(i & 1), float((i >> 1) & 1), float(i >> 2)));
    p.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    for (const glm::vec3& v : p.positions)
        p.normals.push_back(glm::normalize(v - offset - glm::vec3(0.5f)));
    return p;
}

inline double signed_volume(std::span<const glm::vec3> positions,
                            std::span<const uint32_t> indices) {
    double v = 0.0;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]),
            c(positions[indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

} // namespace penumbra::test
