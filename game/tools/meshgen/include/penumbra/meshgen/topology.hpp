// Checks the promise every generator makes to the shadow module: the mesh is closed (every
// undirected edge is used by exactly two triangles), consistently oriented (the two uses run in
// opposite directions), outward-facing (positive signed volume) and welded (no two vertices share
// a position). Penumbra wedges need closed casters: an open edge has no second triangle to decide
// whether it is a silhouette [paper §3].
#pragma once

#include "penumbra/meshgen/mesh.hpp"

#include <cstddef>

namespace penumbra::meshgen {

struct TopologyReport {
    size_t triangles = 0;
    size_t edges = 0;                // undirected
    size_t open_edges = 0;           // used by one triangle
    size_t nonmanifold_edges = 0;    // used by three or more triangles
    size_t misoriented_edges = 0;    // used twice in the same direction
    size_t degenerate_triangles = 0; // repeated index or (near) zero area
    size_t duplicate_positions = 0;  // vertices closer than the weld tolerance to an earlier one
    size_t components = 0;           // connected through shared vertices
    double signed_volume = 0.0;      // > 0 when outward-facing

    bool closed_manifold() const {
        return triangles > 0 && open_edges == 0 && nonmanifold_edges == 0 &&
               misoriented_edges == 0 && degenerate_triangles == 0 && duplicate_positions == 0;
    }
    bool watertight() const { return closed_manifold() && signed_volume > 0.0; }
};

// weld_tolerance: two vertices nearer than this count as a duplicate position.
TopologyReport analyse(const Mesh& mesh, float weld_tolerance = 1e-6f);

double signed_volume(const Mesh& mesh);

} // namespace penumbra::meshgen
