// The one mesh type of the generators: welded positions, smooth normals, a triangle list.
// "Welded" is the invariant every generator keeps: a position that several triangles share is one
// vertex index, so the mesh can be checked for closedness by its indices alone (topology.hpp) and
// the shadow module finds every silhouette edge without re-welding.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <vector>

namespace penumbra::meshgen {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals; // one per position, unit length (compute_normals)
    std::vector<uint32_t> indices;  // counter-clockwise seen from outside, 3 per triangle

    size_t vertex_count() const { return positions.size(); }
    size_t triangle_count() const { return indices.size() / 3; }
};

// Area-weighted vertex normals: a large face dominates the thin support strips that primitives
// put next to sharp edges, which keeps flat faces flat without splitting vertices.
void compute_normals(Mesh& mesh);

// Appends `part` (its indices offset); the parts stay separate connected components.
void append(Mesh& into, const Mesh& part);

// Applies an affine transform to positions and its inverse transpose to normals. A transform
// with negative determinant also flips the winding so the mesh stays outward-facing.
Mesh transformed(const Mesh& mesh, const glm::mat4& m);

// Convenience: translate * rotate * scale.
glm::mat4 trs(const glm::vec3& t, const glm::quat& r = glm::quat(1, 0, 0, 0),
              const glm::vec3& s = glm::vec3(1.0f));

// Merges vertices whose positions are bitwise equal (after +0/-0 folding), drops triangles that
// became degenerate and recomputes nothing else. Generators that build faces separately (box)
// use it to meet the welded invariant.
void weld_exact(Mesh& mesh);

// Reverses every triangle's winding and negates normals.
void flip(Mesh& mesh);

// Axis-aligned bounds of the positions; {+inf, -inf} for an empty mesh.
struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};
Bounds bounds(const Mesh& mesh);

} // namespace penumbra::meshgen
