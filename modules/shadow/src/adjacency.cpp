// Welding and edge building. Runs once per mesh topology, so it favours clarity (a hash map for
// welding, a sort for edges) over speed; both are O(n log n) at worst.
#include "penumbra/shadow/adjacency.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace penumbra::shadow {
namespace {

// Bit pattern of a float with -0 folded onto +0, so exactly equal positions hash equal.
uint32_t float_key(float f) {
    if (f == 0.0f) f = 0.0f;
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

struct ExactKey {
    uint32_t x, y, z;
    bool operator==(const ExactKey&) const = default;
};
struct ExactKeyHash {
    size_t operator()(const ExactKey& k) const noexcept {
        uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h ^= (k.y + 0x7F4A7C15ull + (h << 6) + (h >> 2)) * 0xBF58476D1CE4E5B9ull;
        h ^= (k.z + 0x94D049BBull + (h << 6) + (h >> 2)) * 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 31));
    }
};

struct CellKey {
    int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
    size_t operator()(const CellKey& k) const noexcept {
        uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= (uint64_t(k.y) + (h << 6) + (h >> 2)) * 0xBF58476D1CE4E5B9ull;
        h ^= (uint64_t(k.z) + (h << 6) + (h >> 2)) * 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 31));
    }
};

// weld[i] = welded id, representative[id] = first input vertex of that id.
void weld_exact(std::span<const glm::vec3> positions, std::vector<uint32_t>& weld,
                std::vector<uint32_t>& representative) {
    std::unordered_map<ExactKey, uint32_t, ExactKeyHash> ids;
    ids.reserve(positions.size());
    for (uint32_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        ExactKey key{float_key(p.x), float_key(p.y), float_key(p.z)};
        auto [it, inserted] = ids.try_emplace(key, uint32_t(representative.size()));
        if (inserted) representative.push_back(i);
        weld[i] = it->second;
    }
}

void weld_epsilon(std::span<const glm::vec3> positions, float epsilon, std::vector<uint32_t>& weld,
                  std::vector<uint32_t>& representative) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    double radius = double(epsilon) * double(glm::length(hi - lo));
    if (!(radius > 0.0)) {
        weld_exact(positions, weld, representative);
        return;
    }
    // Cells of size radius: a neighbour within radius lies in one of the 27 surrounding cells.
    std::unordered_map<CellKey, std::vector<uint32_t>, CellKeyHash> cells;
    cells.reserve(positions.size());
    double r2 = radius * radius;
    auto cell_of = [&](const glm::vec3& p) {
        return CellKey{int64_t(std::floor(double(p.x) / radius)),
                       int64_t(std::floor(double(p.y) / radius)),
                       int64_t(std::floor(double(p.z) / radius))};
    };
    for (uint32_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        CellKey c = cell_of(p);
        uint32_t found = kNoIndex;
        for (int64_t dz = -1; dz <= 1 && found == kNoIndex; ++dz)
            for (int64_t dy = -1; dy <= 1 && found == kNoIndex; ++dy)
                for (int64_t dx = -1; dx <= 1 && found == kNoIndex; ++dx) {
                    auto it = cells.find(CellKey{c.x + dx, c.y + dy, c.z + dz});
                    if (it == cells.end()) continue;
                    for (uint32_t id : it->second) {
                        glm::dvec3 q = glm::dvec3(positions[representative[id]]) - glm::dvec3(p);
                        if (glm::dot(q, q) <= r2) {
                            found = id;
                            break;
                        }
                    }
                }
        if (found == kNoIndex) {
            found = uint32_t(representative.size());
            representative.push_back(i);
            cells[c].push_back(found);
        }
        weld[i] = found;
    }
}

// Input errors, named (the checks build_adjacency documents).
Status check_input(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                   const AdjacencyOptions& options) {
    if (indices.size() % 3 != 0)
        return Error::make(Errc::InvalidData,
                           "shadow adjacency: {} indices is not a whole number of triangles",
                           indices.size());
    if (positions.size() >= kNoIndex)
        return Error::make(Errc::InvalidData, "shadow adjacency: {} vertices is too many",
                           positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error::make(Errc::InvalidData,
                               "shadow adjacency: vertex {} has a non-finite position", i);
    }
    for (size_t i = 0; i < indices.size(); ++i)
        if (indices[i] >= positions.size())
            return Error::make(Errc::OutOfBounds,
                               "shadow adjacency: index {} (triangle {}) is {}, but there are "
                               "only {} vertices",
                               i, i / 3, indices[i], positions.size());
    if (!(options.weld_epsilon >= 0.0f))
        return Error::make(Errc::InvalidArgument, "shadow adjacency: weld_epsilon {} < 0",
                           options.weld_epsilon);
    return {};
}

// The triangles of the topology (representatives' indices) and their welded corners; those with
// two welded corners equal are dropped.
void collect_triangles(std::span<const glm::vec3> positions, std::span<const uint32_t> indices,
                       MeshAdjacency& adj, std::vector<uint32_t>& welded_corners) {
    AdjacencyStats& st = adj.stats;
    const size_t input_triangles = indices.size() / 3;
    adj.triangles.reserve(indices.size());
    welded_corners.reserve(indices.size());
    for (size_t t = 0; t < input_triangles; ++t) {
        const uint32_t w[3] = {adj.weld[indices[3 * t]], adj.weld[indices[3 * t + 1]],
                               adj.weld[indices[3 * t + 2]]};
        if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) {
            ++st.collapsed_triangles;
            ++st.degenerate_triangles;
            continue;
        }
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = adj.representative[w[k]];
            adj.triangles.push_back(v);
            welded_corners.push_back(w[k]);
            p[k] = glm::dvec3(positions[v]);
        }
        const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (n == glm::dvec3(0.0)) ++st.degenerate_triangles;
        adj.source_triangle.push_back(uint32_t(t));
    }
    adj.triangle_count = uint32_t(adj.source_triangle.size());
    st.triangles = adj.triangle_count;
}

struct DirectedEdge {
    uint64_t key; // (min welded id << 32) | max welded id
    uint32_t triangle;
    bool forward; // traverses min -> max
};

// Every triangle's directed edges, sorted so that the uses of one undirected edge are adjacent.
std::vector<DirectedEdge> directed_edges(const MeshAdjacency& adj,
                                         const std::vector<uint32_t>& welded_corners) {
    std::vector<DirectedEdge> directed;
    directed.reserve(welded_corners.size());
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = welded_corners[3 * t + k];
            const uint32_t b = welded_corners[3 * t + (k + 1) % 3];
            const uint32_t lo = std::min(a, b), hi = std::max(a, b);
            directed.push_back({(uint64_t(lo) << 32) | hi, t, a == lo});
        }
    }
    std::sort(directed.begin(), directed.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
        return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
    });
    return directed;
}

// One undirected edge from its uses directed[first, end): into the flat arrays when open or
// manifold, else a general edge.
void add_edge(const std::vector<DirectedEdge>& directed, size_t first, size_t end,
              MeshAdjacency& adj) {
    AdjacencyStats& st = adj.stats;
    const size_t uses = end - first;
    const uint32_t lo = uint32_t(directed[first].key >> 32);
    const uint32_t hi = uint32_t(directed[first].key & 0xFFFFFFFFu);
    ++st.edges;
    if (uses == 1) {
        ++st.open_edges;
        const DirectedEdge& e = directed[first];
        adj.edge_v0.push_back(e.forward ? lo : hi);
        adj.edge_v1.push_back(e.forward ? hi : lo);
        adj.edge_tri_fwd.push_back(e.triangle);
        adj.edge_tri_back.push_back(adj.triangle_count); // the sentinel: never lit
    } else if (uses == 2 && directed[first].forward != directed[first + 1].forward) {
        const DirectedEdge& f = directed[first].forward ? directed[first] : directed[first + 1];
        const DirectedEdge& b = directed[first].forward ? directed[first + 1] : directed[first];
        adj.edge_v0.push_back(lo);
        adj.edge_v1.push_back(hi);
        adj.edge_tri_fwd.push_back(f.triangle);
        adj.edge_tri_back.push_back(b.triangle);
    } else {
        if (uses > 2)
            ++st.non_manifold_edges;
        else
            ++st.inconsistent_edges;
        const GeneralEdge g{lo, hi, uint32_t(adj.general_incidence.size()), uint32_t(uses)};
        for (size_t k = first; k < end; ++k)
            adj.general_incidence.push_back({directed[k].triangle, directed[k].forward});
        adj.general_edges.push_back(g);
    }
}

} // namespace

Result<MeshAdjacency> build_adjacency(std::span<const glm::vec3> positions,
                                      std::span<const uint32_t> indices,
                                      const AdjacencyOptions& options) {
    if (Status input = check_input(positions, indices, options); !input) return input.error();

    MeshAdjacency adj;
    adj.vertex_count = uint32_t(positions.size());
    adj.weld.resize(positions.size());
    if (options.weld_epsilon > 0.0f)
        weld_epsilon(positions, options.weld_epsilon, adj.weld, adj.representative);
    else
        weld_exact(positions, adj.weld, adj.representative);
    adj.welded_count = uint32_t(adj.representative.size());
    adj.stats.input_vertices = adj.vertex_count;
    adj.stats.welded_vertices = adj.welded_count;

    std::vector<uint32_t> welded_corners;
    collect_triangles(positions, indices, adj, welded_corners);
    const std::vector<DirectedEdge> directed = directed_edges(adj, welded_corners);
    for (size_t first = 0; first < directed.size();) {
        size_t end = first;
        while (end < directed.size() && directed[end].key == directed[first].key)
            ++end;
        add_edge(directed, first, end, adj);
        first = end;
    }
    return adj;
}

} // namespace penumbra::shadow
