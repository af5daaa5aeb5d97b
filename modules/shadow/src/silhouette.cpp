// Fast silhouette path: SoA triangle planes, a byte per triangle of facing, and one branch-light
// pass over the flat manifold edge arrays (the general edges, rare, take the slow road).
#include "penumbra/shadow/silhouette.hpp"

#include "penumbra/core/check.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace penumbra::shadow {

void compute_triangle_planes(const MeshAdjacency& adj, std::span<const glm::vec3> positions,
                             TrianglePlanes& planes) {
    PENUMBRA_CHECK(positions.size() == adj.vertex_count,
                   "positions do not match the adjacency's vertex count");
    const size_t n = adj.triangle_count;
    planes.nx.resize(n + 1);
    planes.ny.resize(n + 1);
    planes.nz.resize(n + 1);
    planes.d.resize(n + 1);
    const uint32_t* tri = adj.triangles.data();
    const glm::vec3* pos = positions.data();
    float* nx = planes.nx.data();
    float* ny = planes.ny.data();
    float* nz = planes.nz.data();
    float* d = planes.d.data();
    for (size_t t = 0; t < n; ++t) {
        glm::vec4 p = triangle_plane(pos[tri[3 * t]], pos[tri[3 * t + 1]], pos[tri[3 * t + 2]]);
        nx[t] = p.x;
        ny[t] = p.y;
        nz[t] = p.z;
        d[t] = p.w;
    }
    nx[n] = ny[n] = nz[n] = d[n] = 0.0f; // sentinel: never lit
    // Bounds once per caster per frame, shared by every light's enclosure test.
    glm::vec3 lo(0.0f), hi(0.0f);
    if (!positions.empty()) lo = hi = positions[0];
    for (const glm::vec3& v : positions)
        lo = glm::min(lo, v), hi = glm::max(hi, v);
    planes.lo = lo;
    planes.hi = hi;
}

void compute_facing(const TrianglePlanes& planes, glm::vec3 light, std::vector<uint8_t>& lit) {
    const size_t n = planes.size();
    lit.resize(n);
    const float* nx = planes.nx.data();
    const float* ny = planes.ny.data();
    const float* nz = planes.nz.data();
    const float* d = planes.d.data();
    uint8_t* out = lit.data();
    const float cx = light.x, cy = light.y, cz = light.z;
    // Same expression as faces_light(); written out so the compiler vectorises it.
    for (size_t t = 0; t < n; ++t)
        out[t] = uint8_t(nx[t] * cx + ny[t] * cy + nz[t] * cz + d[t] > 0.0f);
}

void find_silhouette_edges(const MeshAdjacency& adj, std::span<const uint8_t> lit,
                           std::vector<SilhouetteEdge>& edges) {
    PENUMBRA_CHECK(lit.size() == size_t(adj.triangle_count) + 1,
                   "facing does not match the adjacency's triangle count");
    const size_t n = adj.edge_v0.size();
    const uint32_t* v0 = adj.edge_v0.data();
    const uint32_t* v1 = adj.edge_v1.data();
    const uint32_t* tf = adj.edge_tri_fwd.data();
    const uint32_t* tb = adj.edge_tri_back.data();
    const uint8_t* l = lit.data();
    // Manifold and open edges: multiplicity lit[fwd] - lit[back] in {-1, 0, 1}. Only a few
    // percent of the edges are on the silhouette, so the branch is well predicted and the
    // endpoints are read only for those.
    for (size_t e = 0; e < n; ++e) {
        const int m = int(l[tf[e]]) - int(l[tb[e]]);
        if (m != 0) [[unlikely]]
            edges.push_back(m > 0 ? SilhouetteEdge{v0[e], v1[e]} : SilhouetteEdge{v1[e], v0[e]});
    }
    // General edges: the signed sum of lit incidences, emitted with multiplicity.
    for (const GeneralEdge& g : adj.general_edges) {
        int m = 0;
        for (uint32_t k = 0; k < g.count; ++k) {
            const EdgeIncidence& inc = adj.general_incidence[g.first + k];
            if (l[inc.triangle]) m += inc.forward ? 1 : -1;
        }
        for (int k = 0; k < std::abs(m); ++k)
            edges.push_back(m > 0 ? SilhouetteEdge{g.v0, g.v1} : SilhouetteEdge{g.v1, g.v0});
    }
}

std::vector<SilhouetteEdge> find_silhouette_edges_reference(const MeshAdjacency& adj,
                                                            std::span<const glm::vec3> positions,
                                                            glm::vec3 light) {
    PENUMBRA_CHECK(positions.size() == adj.vertex_count,
                   "positions do not match the adjacency's vertex count");
    // Directed multiplicity of every undirected edge (lo, hi): +1 per lit triangle running
    // lo -> hi, -1 per lit triangle running hi -> lo.
    std::map<std::pair<uint32_t, uint32_t>, int> chain;
    for (uint32_t t = 0; t < adj.triangle_count; ++t) {
        const uint32_t* v = &adj.triangles[3 * t];
        glm::vec4 p = triangle_plane(positions[v[0]], positions[v[1]], positions[v[2]]);
        if (!faces_light(p.x, p.y, p.z, p.w, light)) continue;
        for (int k = 0; k < 3; ++k) {
            uint32_t a = adj.weld[v[k]], b = adj.weld[v[(k + 1) % 3]];
            if (a < b)
                chain[{a, b}] += 1;
            else
                chain[{b, a}] -= 1;
        }
    }
    std::vector<SilhouetteEdge> edges;
    for (const auto& [key, m] : chain)
        for (int k = 0; k < std::abs(m); ++k)
            edges.push_back(m > 0 ? SilhouetteEdge{key.first, key.second}
                                  : SilhouetteEdge{key.second, key.first});
    std::sort(edges.begin(), edges.end());
    return edges;
}

namespace {

// Angle of direction d around the axis w (unit, light -> vertex), counter-clockwise as seen
// from the light, in [-pi, pi].
struct LightFrame {
    glm::vec3 x, y;
    explicit LightFrame(glm::vec3 w) {
        glm::vec3 a = std::abs(w.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        x = glm::normalize(a - w * glm::dot(a, w));
        y = glm::cross(x, w); // x cross y = -w: counter-clockwise seen from the light
    }
    float angle(glm::vec3 d) const { return std::atan2(glm::dot(d, y), glm::dot(d, x)); }
};

// Per vertex, the lists of arriving and leaving edges (prepended, so in decreasing edge index).
void link_edges(const MeshAdjacency& adj, std::span<const SilhouetteEdge> edges, LoopScratch& s) {
    const size_t n = edges.size();
    if (s.out_head.size() != adj.welded_count) {
        s.out_head.assign(adj.welded_count, -1);
        s.in_head.assign(adj.welded_count, -1);
    }
    s.next_out.resize(n);
    s.next_in.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const SilhouetteEdge& e = edges[i];
        PENUMBRA_DCHECK(e.v0 < adj.welded_count && e.v1 < adj.welded_count, "edge vertex");
        s.next_out[i] = s.out_head[e.v0];
        s.out_head[e.v0] = int32_t(i);
        s.next_in[i] = s.in_head[e.v1];
        s.in_head[e.v1] = int32_t(i);
    }
}

// Successors where one edge leaves the end vertex; the vertices where several leave go to
// s.branch, once each, for match_branch.
void unambiguous_successors(std::span<const SilhouetteEdge> edges, LoopScratch& s) {
    s.successor.resize(edges.size());
    s.branch.clear();
    for (size_t i = 0; i < edges.size(); ++i) {
        const uint32_t v = edges[i].v1;
        const int32_t h = s.out_head[v];
        PENUMBRA_CHECK(h >= 0, "silhouette chain is not closed (a 1-chain boundary always is)");
        if (s.next_out[h] < 0) {
            s.successor[i] = h;
        } else {
            s.successor[i] = -1;
            if (s.in_head[v] == int32_t(i)) s.branch.push_back(v); // once per vertex
        }
    }
}

// The edges arriving at and leaving branch vertex v, in increasing edge index, with the angles
// of their other ends around the light ray through v.
void gather_branch_edges(const MeshAdjacency& adj, std::span<const glm::vec3> positions,
                         glm::vec3 light, std::span<const SilhouetteEdge> edges, uint32_t v,
                         LoopScratch& s) {
    const glm::vec3 pv = positions[adj.position_index(v)];
    const glm::vec3 w = pv - light;
    const float wl = glm::length(w);
    const LightFrame frame(wl > 0.0f ? w / wl : glm::vec3(0, 0, 1));
    s.arrivals.clear();
    s.departures.clear();
    s.arrival_angle.clear();
    s.departure_angle.clear();
    for (int32_t i = s.in_head[v]; i >= 0; i = s.next_in[i]) {
        s.arrivals.push_back(i);
        s.arrival_angle.push_back(frame.angle(positions[adj.position_index(edges[i].v0)] - pv));
    }
    for (int32_t i = s.out_head[v]; i >= 0; i = s.next_out[i]) {
        s.departures.push_back(i);
        s.departure_angle.push_back(frame.angle(positions[adj.position_index(edges[i].v1)] - pv));
    }
    PENUMBRA_CHECK(s.arrivals.size() == s.departures.size(), "unbalanced silhouette vertex");
    // The lists were built by prepending; match in increasing edge index for determinism.
    std::reverse(s.arrivals.begin(), s.arrivals.end());
    std::reverse(s.arrival_angle.begin(), s.arrival_angle.end());
    std::reverse(s.departures.begin(), s.departures.end());
    std::reverse(s.departure_angle.begin(), s.departure_angle.end());
}

// Pairs each arriving edge at a branch vertex, in order, with the first unused leaving edge
// reached turning clockwise from back along the arriving edge (silhouette.hpp, "Loops").
void match_branch(LoopScratch& s) {
    constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
    for (size_t a = 0; a < s.arrivals.size(); ++a) {
        size_t best = s.departures.size();
        float best_turn = INFINITY;
        for (size_t d = 0; d < s.departures.size(); ++d) {
            if (s.departures[d] < 0) continue; // used
            float turn = std::fmod(s.arrival_angle[a] - s.departure_angle[d], kTwoPi);
            if (turn < 0.0f) turn += kTwoPi;
            if (turn <= 1e-6f) turn += kTwoPi;          // straight back: the last resort
            if (std::isnan(turn)) turn = 4.0f * kTwoPi; // degenerate geometry: any will do
            if (best == s.departures.size() || turn < best_turn) {
                best = d;
                best_turn = turn;
            }
        }
        PENUMBRA_CHECK(best < s.departures.size(), "no leaving edge left to match");
        s.successor[s.arrivals[a]] = s.departures[best];
        s.departures[best] = -1;
    }
}

// Follows successors: a permutation of the edges, so every walk closes.
void follow_successors(std::span<const SilhouetteEdge> edges, LoopScratch& s,
                       SilhouetteLoops& loops) {
    s.visited.assign(edges.size(), 0);
    for (size_t i = 0; i < edges.size(); ++i) {
        if (s.visited[i]) continue;
        SilhouetteLoop loop{uint32_t(loops.vertices.size()), 0};
        int32_t j = int32_t(i);
        do {
            PENUMBRA_CHECK(j >= 0 && !s.visited[j], "silhouette successor is not a permutation");
            s.visited[j] = 1;
            loops.vertices.push_back(edges[j].v0);
            ++loop.count;
            j = s.successor[j];
        } while (j != int32_t(i));
        loops.loops.push_back(loop);
    }
}

} // namespace

void chain_loops(const MeshAdjacency& adj, std::span<const glm::vec3> positions, glm::vec3 light,
                 std::span<const SilhouetteEdge> edges, LoopScratch& s, SilhouetteLoops& loops) {
    PENUMBRA_CHECK(positions.size() == adj.vertex_count,
                   "positions do not match the adjacency's vertex count");
    loops.clear();
    link_edges(adj, edges, s);
    unambiguous_successors(edges, s);
    for (uint32_t v : s.branch) {
        ++loops.branch_vertices;
        gather_branch_edges(adj, positions, light, edges, v, s);
        match_branch(s);
    }
    follow_successors(edges, s, loops);
    for (const SilhouetteEdge& e : edges) { // reset only what was touched
        s.out_head[e.v0] = -1;
        s.in_head[e.v1] = -1;
    }
}

} // namespace penumbra::shadow
