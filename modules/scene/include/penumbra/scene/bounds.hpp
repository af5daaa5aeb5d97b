// Axis-aligned bounding boxes for framing cameras and culling.
#pragma once

#include <glm/glm.hpp>

#include <limits>
#include <span>

namespace penumbra::scene {

struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};

    bool empty() const { return min.x > max.x; }
    void grow(glm::vec3 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Aabb& o) {
        if (!o.empty()) grow(o.min), grow(o.max);
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
    float radius() const { return glm::length(extent()) * 0.5f; }

    static Aabb of(std::span<const glm::vec3> points) {
        Aabb b;
        for (auto p : points)
            b.grow(p);
        return b;
    }
};

} // namespace penumbra::scene
