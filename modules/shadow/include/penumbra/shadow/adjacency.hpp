// Mesh adjacency for silhouette extraction, built once per mesh topology (not per frame: the
// deformed positions change, the connectivity does not).
//
// Welding. glTF splits vertices at UV and normal seams, so the same corner appears several
// times; silhouettes need the topology of the surface, so positions are welded first: exactly
// equal positions always, and optionally positions within weld_epsilon times the bounding-box
// diagonal (a grid lookup; the first vertex seen in a neighbourhood stands for it). A welded
// vertex's position is always read from one representative input vertex, so the welded mesh is
// closed even when its seam copies drift apart by rounding.
//
// Edges. Every unique undirected edge is stored with the triangles that use it. The silhouette
// policy (silhouette.hpp) treats the silhouette as the boundary of the set of light-facing
// triangles taken as a 1-chain, which needs, per edge, which triangles traverse it in which
// direction. The common case, a manifold edge used once in each direction, is stored in flat
// arrays for the fast pass; an open edge (one triangle) is stored there too with the sentinel
// triangle `triangle_count` in place of the missing neighbour (it never faces the light: the
// missing neighbour counts as back-facing). Everything else (more than two triangles, or two
// triangles in the same direction) is a "general" edge with an explicit incidence list.
//
// Degenerate triangles. A triangle with two welded corners equal contributes a zero chain and is
// dropped from the topology. A zero-area triangle with distinct corners is kept (deformation may
// open it); its facing test, an exact zero, says "not light-facing".
#pragma once

#include "penumbra/core/error.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

inline constexpr uint32_t kNoIndex = 0xFFFFFFFFu;

struct AdjacencyOptions {
    // Also weld positions closer than this fraction of the bounding-box diagonal (0: exact
    // equality only). Useful for meshes whose seam copies were written with rounding.
    float weld_epsilon = 0.0f;
};

struct AdjacencyStats {
    uint32_t input_vertices = 0;
    uint32_t welded_vertices = 0;
    uint32_t triangles = 0;            // kept in the topology
    uint32_t collapsed_triangles = 0;  // dropped: two corners welded together
    uint32_t degenerate_triangles = 0; // zero area at build time (collapsed ones included)
    uint32_t edges = 0;                // unique undirected edges
    uint32_t open_edges = 0;           // used by one triangle
    uint32_t non_manifold_edges = 0;   // used by more than two triangles
    uint32_t inconsistent_edges = 0;   // two triangles traversing it the same way (bad winding)
};

// One edge outside the flat manifold arrays: its welded endpoints and its incidences in
// MeshAdjacency::general_incidence[first, first + count).
struct GeneralEdge {
    uint32_t v0 = 0;
    uint32_t v1 = 0;
    uint32_t first = 0;
    uint32_t count = 0;
};

// A triangle's use of a general edge: traverses it v0 -> v1 (forward) or v1 -> v0.
struct EdgeIncidence {
    uint32_t triangle = 0;
    bool forward = true;
};

struct MeshAdjacency {
    uint32_t vertex_count = 0;   // input vertices: every frame's positions must have this many
    uint32_t welded_count = 0;   // welded vertices
    uint32_t triangle_count = 0; // triangles kept in the topology

    std::vector<uint32_t> weld;           // input vertex -> welded id
    std::vector<uint32_t> representative; // welded id -> the input vertex whose position it uses
    // Triangles of the topology, 3 input-vertex indices each (representatives, so neighbouring
    // triangles read the very same positions), in the input's winding.
    std::vector<uint32_t> triangles;
    std::vector<uint32_t> source_triangle; // kept triangle -> index in the input index list / 3

    // Manifold and open edges, structure of arrays. The edge runs edge_v0 -> edge_v1 (welded ids)
    // in triangle edge_tri_fwd and the other way in edge_tri_back (triangle_count if open).
    std::vector<uint32_t> edge_v0;
    std::vector<uint32_t> edge_v1;
    std::vector<uint32_t> edge_tri_fwd;
    std::vector<uint32_t> edge_tri_back;

    std::vector<GeneralEdge> general_edges;
    std::vector<EdgeIncidence> general_incidence;

    AdjacencyStats stats;

    // Input-vertex index of a welded vertex's position.
    uint32_t position_index(uint32_t welded) const { return representative[welded]; }
};

// Builds the adjacency of a triangle list. Data errors (an index out of range, an index count
// that is not a multiple of 3, a non-finite position) come back as an Error naming the problem.
Result<MeshAdjacency> build_adjacency(std::span<const glm::vec3> positions,
                                      std::span<const uint32_t> indices,
                                      const AdjacencyOptions& options = {});

} // namespace penumbra::shadow
