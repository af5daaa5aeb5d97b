#include "penumbra/meshgen/topology.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace penumbra::meshgen {

double signed_volume(const Mesh& mesh) {
    double v = 0.0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        glm::dvec3 a = mesh.positions[mesh.indices[t]];
        glm::dvec3 b = mesh.positions[mesh.indices[t + 1]];
        glm::dvec3 c = mesh.positions[mesh.indices[t + 2]];
        v += glm::dot(a, glm::cross(b, c));
    }
    return v / 6.0;
}

namespace {

struct DisjointSets {
    std::vector<uint32_t> parent;
    explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

size_t count_duplicates(const std::vector<glm::vec3>& positions, float tol) {
    // Hash grid with cells of size tol: a near pair lies in the same or an adjacent cell.
    const double cell = std::max(double(tol), 1e-12);
    auto key = [](int64_t x, int64_t y, int64_t z) {
        return uint64_t(x) * 0x9E3779B97F4A7C15ull ^ uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
               uint64_t(z) * 0x165667B19E3779F9ull;
    };
    std::unordered_multimap<uint64_t, uint32_t> grid;
    grid.reserve(positions.size());
    size_t dups = 0;
    for (uint32_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        auto cx = int64_t(std::floor(p.x / cell)), cy = int64_t(std::floor(p.y / cell)),
             cz = int64_t(std::floor(p.z / cell));
        bool dup = false;
        for (int dx = -1; dx <= 1 && !dup; ++dx)
            for (int dy = -1; dy <= 1 && !dup; ++dy)
                for (int dz = -1; dz <= 1 && !dup; ++dz) {
                    auto range = grid.equal_range(key(cx + dx, cy + dy, cz + dz));
                    for (auto it = range.first; it != range.second; ++it)
                        if (glm::distance(positions[it->second], p) <= tol) {
                            dup = true;
                            break;
                        }
                }
        if (dup) ++dups;
        grid.emplace(key(cx, cy, cz), i);
    }
    return dups;
}

} // namespace

TopologyReport analyse(const Mesh& mesh, float weld_tolerance) {
    PENUMBRA_CHECK(mesh.indices.size() % 3 == 0, "index count must be a multiple of 3");
    TopologyReport r;
    r.triangles = mesh.indices.size() / 3;
    const auto n = uint32_t(mesh.positions.size());

    // Per undirected edge (lo, hi): uses in the lo->hi and hi->lo directions.
    struct Uses {
        uint32_t forward = 0, backward = 0;
    };
    std::unordered_map<uint64_t, Uses> edges;
    edges.reserve(mesh.indices.size());
    DisjointSets sets(n);
    std::vector<bool> used(n, false);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        PENUMBRA_CHECK(v[0] < n && v[1] < n && v[2] < n, "index out of range");
        glm::dvec3 a = mesh.positions[v[0]], b = mesh.positions[v[1]], c = mesh.positions[v[2]];
        double area2 = glm::length(glm::cross(b - a, c - a));
        double scale = std::max({glm::length(b - a), glm::length(c - a), 1e-30});
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || area2 <= 1e-10 * scale * scale)
            ++r.degenerate_triangles;
        for (int e = 0; e < 3; ++e) {
            uint32_t from = v[e], to = v[(e + 1) % 3];
            uint32_t lo = std::min(from, to), hi = std::max(from, to);
            Uses& u = edges[(uint64_t(lo) << 32) | hi];
            (from == lo ? u.forward : u.backward)++;
            sets.unite(from, to);
            used[from] = true;
        }
    }
    r.edges = edges.size();
    for (const auto& [key, u] : edges) {
        uint32_t total = u.forward + u.backward;
        if (total == 1)
            ++r.open_edges;
        else if (total > 2)
            ++r.nonmanifold_edges;
        else if (u.forward != 1)
            ++r.misoriented_edges;
    }
    for (uint32_t i = 0; i < n; ++i)
        if (used[i] && sets.find(i) == i) ++r.components;
    r.duplicate_positions = count_duplicates(mesh.positions, weld_tolerance);
    r.signed_volume = signed_volume(mesh);
    return r;
}

} // namespace penumbra::meshgen
