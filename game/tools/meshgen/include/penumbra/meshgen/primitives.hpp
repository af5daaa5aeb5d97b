// Welded, closed, outward-facing primitives for casters and receivers. Every function returns a
// mesh that topology.hpp's analyse() reports as watertight: poles are single vertices, seams
// reuse the first column, caps share their rim with the side. Sharp edges get a thin "support"
// strip beside them so that area-weighted smooth normals keep the faces flat (mesh.hpp) without
// splitting vertices.
//
// Conventions: y is up; sizes are in scene units (metres); segment counts are clamped to sane
// minimums by PENUMBRA_CHECK (they come from code, not data).
#pragma once

#include "penumbra/core/error.hpp"
#include "penumbra/meshgen/mesh.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace penumbra::meshgen {

// One cross-section of a loft: an ellipse centre + ru*cos(t)*u + rv*sin(t)*v. A ring with
// ru == rv == 0 is a pole (one vertex).
struct LoftRing {
    glm::vec3 center{0.0f};
    glm::vec3 u{1.0f, 0.0f, 0.0f};
    glm::vec3 v{0.0f, 0.0f, 1.0f};
    float ru = 0.0f;
    float rv = 0.0f;
};

// A tube through the rings, closed by the first and last rings, which must be poles. The
// winding is chosen so the volume is positive. The generalised cylinder behind the lathe, the
// capsule and the humanoid's limbs.
Mesh loft(const std::vector<LoftRing>& rings, int segments);

// Surface of revolution about +y of a profile of (radius, y) points; the first and last points
// must have radius 0 (the poles) and no other may.
Mesh lathe(const std::vector<glm::vec2>& profile, int segments);

// Centred at the origin. `rings` counts latitude bands (pole to pole).
Mesh uv_sphere(float radius, int segments = 32, int rings = 16);

// Axis +y, centred; half_length is the straight part's half length (0 gives a sphere).
Mesh capsule(float radius, float half_length, int segments = 24, int cap_rings = 6);

// Standing on y = 0, axis +y, with flat caps. `edge` is the support strip width (0: none).
Mesh cylinder(float radius, float height, int segments = 32, float edge = -1.0f);

// A cone frustum from y = 0 (radius r0) to y = height (radius r1), flat caps, r1 may be 0.
Mesh cone(float r0, float r1, float height, int segments = 32);

// Centred at the origin, in the xz plane, axis +y.
Mesh torus(float major_radius, float minor_radius, int major_segments = 48,
           int minor_segments = 16);

// Centred, with half extents; `edge_fraction` of the smallest half extent is the support strip
// width (0: a plain 8-vertex box).
Mesh box(const glm::vec3& half_extents, float edge_fraction = 0.04f);

// Extrudes a simple polygon (x, y; either winding) along z from -depth/2 to +depth/2. Fails with
// InvalidArgument when the polygon cannot be triangulated (self-intersecting or degenerate).
Result<Mesh> extrude(const std::vector<glm::vec2>& outline, float depth, float edge = -1.0f);

// A heightfield over the xz rectangle [-size.x/2, size.x/2] x [-size.y/2, size.y/2] with
// cells_x * cells_z cells; heights has (cells_x + 1) * (cells_z + 1) entries, row-major in z
// (index = j * (cells_x + 1) + i). Closed by a vertical skirt down to base_y and a flat bottom.
Mesh heightfield(int cells_x, int cells_z, const glm::vec2& size, const std::vector<float>& heights,
                 float base_y);

// Closes an open surface whose boundary is one loop, star-shaped from its centroid seen from
// above (a heightfield's rectangle): a skirt from each boundary edge down to base_y and a fan
// over the bottom. The surface must be welded and consistently oriented with up-facing normals.
Mesh close_with_skirt(const Mesh& open_surface, float base_y);

} // namespace penumbra::meshgen
