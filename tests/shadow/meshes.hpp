// Procedural test meshes for the shadow tests and benchmark: closed casters (sphere, box,
// torus, a humanoid-like blob, a torus knot), open and non-manifold ones (quad, triangle,
// bow-tie, boxes touching at a corner or an edge) and helpers (merge, deform, signed volume).
// Closed meshes wind counter-clockwise seen from outside (glTF front faces).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace penumbra::shadow::test {

struct TestMesh {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    size_t triangle_count() const { return indices.size() / 3; }
};

// UV sphere with a UV seam (the last column duplicates the first position exactly, as a glTF
// exporter writes it) and single pole vertices.
TestMesh uv_sphere(glm::vec3 centre, float radius, uint32_t slices, uint32_t stacks);
// Axis-aligned box with 24 vertices (4 per face, split as at normal seams).
TestMesh box(glm::vec3 lo, glm::vec3 hi);
// Box whose faces are n x n grids (collinear silhouette edges), 24-style split per face.
TestMesh grid_box(glm::vec3 lo, glm::vec3 hi, uint32_t n);
TestMesh torus(glm::vec3 centre, float major, float minor, uint32_t segments, uint32_t sides);
// A tube around a (p, q) torus knot: closed, self-occluding, many silhouette loops.
TestMesh torus_knot(float scale, float tube, uint32_t p, uint32_t q, uint32_t segments,
                    uint32_t sides);
// Overlapping ellipsoids (torso, head, arms, legs): several closed components.
TestMesh humanoid_blob(glm::vec3 base, float height);
// A sphere displaced by smooth noise: closed, non-convex, branchy silhouettes.
TestMesh noisy_sphere(glm::vec3 centre, float radius, uint32_t slices, uint32_t stacks,
                      float amplitude, uint32_t seed);
// Open quad a, b, c, d (counter-clockwise seen from its front).
TestMesh quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d);
TestMesh triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c);
// Two triangles sharing one vertex (apex), both facing +z.
TestMesh bow_tie(glm::vec3 apex, float size);

void append(TestMesh& to, const TestMesh& from);
// Sum of the triangles' signed tetrahedron volumes: > 0 for an outward-wound closed mesh.
double signed_volume(const TestMesh& m);
// A smooth wobble (mimics skinning): p += amplitude * sin(...) along a few directions.
void deform(const std::vector<glm::vec3>& rest, std::vector<glm::vec3>& out, float time,
            float amplitude);

// Deterministic random numbers for tests.
struct Rng {
    uint64_t state;
    explicit Rng(uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    uint64_t next();
    float uniform(); // [0, 1)
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
    glm::vec3 in_box(glm::vec3 lo, glm::vec3 hi);
    glm::vec3 on_sphere(); // unit vector
};

} // namespace penumbra::shadow::test
