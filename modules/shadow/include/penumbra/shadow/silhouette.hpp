// Silhouettes of one caster as seen from a light centre, per light per frame, from the deformed
// positions [§3, §8].
//
// Policy. The silhouette is the boundary of the set of light-facing triangles taken as a
// 1-chain: each light-facing triangle contributes its three directed edges, opposite directions
// cancel, and what is left, with multiplicity, is the silhouette. On a closed manifold this is
// the classic "one triangle faces the light, the other does not"; it also handles open edges
// (the missing neighbour counts as back-facing), non-manifold edges and bad winding, and it
// always yields closed loops (at every vertex as many silhouette edges arrive as leave). An edge
// runs the way its light-facing triangle traverses it, which is counter-clockwise seen from the
// light around the shadow, so the shadow-quad normal n = cross(p0 - c, p1 - p0) points out of
// the shadow volume.
//
// Facing. A triangle faces the light when the light centre is strictly in front of its plane
// (N = cross(b - a, c - a), counter-clockwise front faces as in glTF). Both the fast and the
// reference path evaluate the very same float expression (triangle_plane, faces_light), so
// they agree bit for bit; only their structure differs.
//
// Loops. Where exactly one silhouette edge arrives at and one leaves a vertex, the chain is
// unambiguous. Where more meet (two boxes touching at a corner, a bow-tie; the paper leaves
// this open, §8) each arriving edge is paired with the leaving edge reached first when turning
// clockwise, seen from the light, from the direction back along the arriving edge: the pair
// that bounds the same sector of the shadow. For the boundary of a region seen from the light
// this splits pinched loops into their simple parts (a bow-tie becomes two triangles, not a
// figure eight), every pair shares one side plane, and every loop is closed, so there is no
// free side plane to leak light through. Arriving edges are matched in index order to the
// first unused leaving edge, so the matching is a perfect one whatever the configuration.
#pragma once

#include "penumbra/shadow/adjacency.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

// A directed silhouette edge between welded vertices.
struct SilhouetteEdge {
    uint32_t v0 = 0;
    uint32_t v1 = 0;
    friend bool operator==(const SilhouetteEdge&, const SilhouetteEdge&) = default;
    friend auto operator<=>(const SilhouetteEdge&, const SilhouetteEdge&) = default;
};

// The plane of a triangle, unnormalised: (N, d) with N = cross(b - a, c - a), d = -dot(N, a).
inline glm::vec4 triangle_plane(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    glm::vec3 e1 = b - a;
    glm::vec3 e2 = c - a;
    glm::vec3 n(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
    return glm::vec4(n, -(n.x * a.x + n.y * a.y + n.z * a.z));
}

// True when the light centre is strictly in front of the plane. A zero-area triangle (N = 0)
// never faces the light.
inline bool faces_light(float nx, float ny, float nz, float d, glm::vec3 light) {
    return nx * light.x + ny * light.y + nz * light.z + d > 0.0f;
}

// One frame's triangle planes of one caster, structure of arrays, shared by every light. Holds
// triangle_count + 1 entries: the last is the sentinel for open edges (all zero: never lit).
struct TrianglePlanes {
    std::vector<float> nx, ny, nz, d;
    glm::vec3 lo{0.0f}, hi{0.0f}; // bounds of the positions (for the enclosure test)
    size_t size() const { return d.size(); }
};

// Fast path: fills planes from the deformed positions (reuses the vectors' storage).
void compute_triangle_planes(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                             TrianglePlanes& planes);

// lit[t] = 1 when triangle t faces the light, for t in [0, triangle_count]; the sentinel is 0.
void compute_facing(const TrianglePlanes& planes, glm::vec3 light, std::vector<uint8_t>& lit);

// The silhouette as the boundary of the lit set (see the policy above), appended to `edges`.
// Branch-light pass over the flat manifold arrays, then the general edges.
void find_silhouette_edges(const MeshAdjacency& adjacency, std::span<const uint8_t> lit,
                           std::vector<SilhouetteEdge>& edges);

// Reference: plain loops over triangles and a map of directed-edge multiplicities, from the
// positions directly. Same edge multiset as the fast path, in sorted order.
std::vector<SilhouetteEdge> find_silhouette_edges_reference(const MeshAdjacency& adjacency,
                                                            std::span<const glm::vec3> positions,
                                                            glm::vec3 light);

// Closed loops of silhouette edges: loop k is vertices[loops[k].first .. + count), edge i of
// the loop runs from its vertex i to vertex i + 1 (cyclically). A loop may pass a vertex twice.
struct SilhouetteLoop {
    uint32_t first = 0;
    uint32_t count = 0;
};

struct SilhouetteLoops {
    std::vector<uint32_t> vertices; // welded ids
    std::vector<SilhouetteLoop> loops;
    uint32_t branch_vertices = 0; // vertices where more than two silhouette edges met
    void clear() {
        vertices.clear();
        loops.clear();
        branch_vertices = 0;
    }
};

// Per-light working memory of chain_loops, kept between frames so a steady frame does not
// allocate. The per-vertex heads are reset after use, not cleared wholesale.
struct LoopScratch {
    std::vector<int32_t> out_head, in_head;            // per welded vertex, -1 when empty
    std::vector<int32_t> next_out, next_in, successor; // per silhouette edge
    std::vector<uint8_t> visited;
    std::vector<uint32_t> branch; // branch vertices found this frame
    std::vector<int32_t> arrivals, departures;
    std::vector<float> arrival_angle, departure_angle;
};

// Chains silhouette edges into closed loops (the policy above), seen from `light`.
void chain_loops(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                 glm::vec3 light, std::span<const SilhouetteEdge> edges, LoopScratch& scratch,
                 SilhouetteLoops& loops);

} // namespace penumbra::shadow
