// Normal generation, strip/fan triangulation and TRS decomposition (see geometry.hpp).
#include "penumbra/assets/geometry.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cmath>

namespace penumbra::assets {

std::vector<glm::vec3> area_weighted_normals(std::span<const glm::vec3> positions,
                                             std::span<const uint32_t> indices) {
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        PENUMBRA_CHECK(a < positions.size() && b < positions.size() && c < positions.size(),
                       "area_weighted_normals: index out of range");
        // |cross| is twice the triangle's area, so summing it weights by area.
        glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        normals[a] += n;
        normals[b] += n;
        normals[c] += n;
    }
    for (glm::vec3& n : normals) {
        float len = glm::length(n);
        n = (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

std::vector<uint32_t> triangulate_strip(std::span<const uint32_t> strip) {
    std::vector<uint32_t> out;
    if (strip.size() < 3) return out;
    out.reserve((strip.size() - 2) * 3);
    for (size_t i = 0; i + 2 < strip.size(); ++i) {
        // Odd triangles swap their first two corners so that all keep the same winding.
        size_t odd = i % 2;
        out.push_back(strip[i]);
        out.push_back(strip[i + 1 + odd]);
        out.push_back(strip[i + 2 - odd]);
    }
    return out;
}

std::vector<uint32_t> triangulate_fan(std::span<const uint32_t> fan) {
    std::vector<uint32_t> out;
    if (fan.size() < 3) return out;
    out.reserve((fan.size() - 2) * 3);
    for (size_t i = 0; i + 2 < fan.size(); ++i) {
        out.push_back(fan[0]);
        out.push_back(fan[i + 1]);
        out.push_back(fan[i + 2]);
    }
    return out;
}

namespace {

// Any unit vector perpendicular to v (v unit length).
glm::vec3 perpendicular(const glm::vec3& v) {
    glm::vec3 axis = std::abs(v.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(v, axis));
}

} // namespace

std::optional<Transform> decompose_trs(const glm::mat4& m, float tolerance) {
    float largest = 1.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) return std::nullopt;
            largest = std::max(largest, std::abs(m[c][r]));
        }
    Transform t;
    t.translation = glm::vec3(m[3]);
    glm::vec3 u[3];
    bool zero[3];
    int zeros = 0;
    for (int i = 0; i < 3; ++i) {
        glm::vec3 c(m[i]);
        t.scale[i] = glm::length(c);
        zero[i] = !(t.scale[i] > 1e-12f * largest);
        zeros += zero[i];
        u[i] = zero[i] ? glm::vec3(0.0f) : c / t.scale[i];
    }
    // Zero scale is legal in glTF (it hides a node); complete the rotation basis from the
    // surviving axes so that the result is still a valid TRS.
    if (zeros == 3) {
        u[0] = {1, 0, 0};
        u[1] = {0, 1, 0};
        u[2] = {0, 0, 1};
    } else if (zeros == 2) {
        int k = !zero[0] ? 0 : (!zero[1] ? 1 : 2);
        int a = (k + 1) % 3, b = (k + 2) % 3;
        u[a] = perpendicular(u[k]);
        u[b] = glm::cross(u[k], u[a]);
    } else if (zeros == 1) {
        int k = zero[0] ? 0 : (zero[1] ? 1 : 2);
        u[k] = glm::normalize(glm::cross(u[(k + 1) % 3], u[(k + 2) % 3]));
    }
    for (int i = 0; i < 3; ++i)
        if (zero[i]) t.scale[i] = 0.0f;
    // A mirror (negative determinant) is expressed as a negative x scale.
    if (glm::determinant(glm::mat3(u[0], u[1], u[2])) < 0.0f) {
        t.scale.x = -t.scale.x;
        u[0] = -u[0];
    }
    t.rotation = glm::normalize(glm::quat_cast(glm::mat3(u[0], u[1], u[2])));
    glm::mat4 back = t.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(back[c][r] - m[c][r]) > tolerance * largest) return std::nullopt;
    return t;
}

} // namespace penumbra::assets
