#include "penumbra/meshgen/mesh.hpp"

#include "penumbra/core/check.hpp"

#include <array>
#include <cstring>
#include <limits>
#include <map>

namespace penumbra::meshgen {

void compute_normals(Mesh& mesh) {
    PENUMBRA_CHECK(mesh.indices.size() % 3 == 0, "index count must be a multiple of 3");
    std::vector<glm::dvec3> acc(mesh.positions.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        PENUMBRA_CHECK(a < acc.size() && b < acc.size() && c < acc.size(), "index out of range");
        glm::dvec3 pa = mesh.positions[a], pb = mesh.positions[b], pc = mesh.positions[c];
        glm::dvec3 n = glm::cross(pb - pa, pc - pa); // length = 2 * area: area weighting
        acc[a] += n;
        acc[b] += n;
        acc[c] += n;
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < acc.size(); ++i) {
        double len = glm::length(acc[i]);
        mesh.normals[i] = len > 0.0 ? glm::vec3(acc[i] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

void append(Mesh& into, const Mesh& part) {
    PENUMBRA_CHECK(into.normals.size() == into.positions.size() || into.positions.empty(),
                   "append target must have one normal per position");
    auto base = uint32_t(into.positions.size());
    into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
    if (part.normals.size() == part.positions.size())
        into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
    else
        into.normals.resize(into.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
    into.indices.reserve(into.indices.size() + part.indices.size());
    for (uint32_t i : part.indices)
        into.indices.push_back(base + i);
}

glm::mat4 trs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
    glm::mat4 m = glm::mat4_cast(r);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

Mesh transformed(const Mesh& mesh, const glm::mat4& m) {
    Mesh out = mesh;
    glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(m)));
    for (auto& p : out.positions)
        p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (auto& v : out.normals) {
        glm::vec3 t = n * v;
        float len = glm::length(t);
        v = len > 0.0f ? t / len : v;
    }
    if (glm::determinant(glm::mat3(m)) < 0.0f) {
        for (size_t t = 0; t + 2 < out.indices.size(); t += 3)
            std::swap(out.indices[t + 1], out.indices[t + 2]);
    }
    return out;
}

namespace {
std::array<uint32_t, 3> bits_of(const glm::vec3& p) {
    std::array<uint32_t, 3> k{};
    for (int i = 0; i < 3; ++i) {
        float f = p[i] == 0.0f ? 0.0f : p[i]; // fold -0 into +0
        std::memcpy(&k[size_t(i)], &f, sizeof f);
    }
    return k;
}
} // namespace

void weld_exact(Mesh& mesh) {
    std::map<std::array<uint32_t, 3>, uint32_t> first;
    std::vector<uint32_t> remap(mesh.positions.size());
    Mesh out;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        auto [it, inserted] =
            first.emplace(bits_of(mesh.positions[i]), uint32_t(out.positions.size()));
        if (inserted) {
            out.positions.push_back(mesh.positions[i]);
            out.normals.push_back(i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 1, 0));
        }
        remap[i] = it->second;
    }
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]],
                 c = remap[mesh.indices[t + 2]];
        if (a == b || b == c || a == c) continue;
        out.indices.insert(out.indices.end(), {a, b, c});
    }
    mesh = std::move(out);
}

void flip(Mesh& mesh) {
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    for (auto& n : mesh.normals)
        n = -n;
}

Bounds bounds(const Mesh& mesh) {
    Bounds b{glm::vec3(std::numeric_limits<float>::infinity()),
             glm::vec3(-std::numeric_limits<float>::infinity())};
    for (const auto& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

} // namespace penumbra::meshgen
