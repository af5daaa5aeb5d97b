// Hard shadow volumes from a point [§3] (Everitt & Kilgard's z-fail form, closed with both caps),
// as homogeneous triangle soups: the hard-shadow method and the Heckbert/Herf reference (one
// volume per sample point on the light) build them here. No GL.
//
// Orientation. Every triangle is counter-clockwise seen from outside its volume: the near cap is
// the light-facing triangles as they are (pushed a hair away from the point so the lit surface
// is outside its own volume instead of z-fighting it), the far cap the same triangles projected to
// infinity (w = 0) with the winding reversed, and the quad of a silhouette edge a -> b (which runs
// the way its light-facing triangle traverses it) is (b, a, a∞, b∞): it traverses the edge
// opposite to the cap, as a closed surface must. The stencil test "count == 0" is blind to the
// sign of a count, so a volume with reversed sides still looks right wherever a ray crosses only
// sides; it breaks exactly where a ray behind the receiver enters through a side and leaves
// through the far cap.
//
// A point inside a closed caster (enclosure.hpp) caps its volume with the triangles facing away
// from it, reversed, so that they too face the point; the sides are the same quads.
#pragma once

#include "penumbra/shadow/adjacency.hpp"
#include "penumbra/shadow/silhouette.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>
#include <vector>

namespace penumbra::shadow {

struct PointVolumeScratch {
    TrianglePlanes planes;
    std::vector<uint8_t> lit;
    std::vector<SilhouetteEdge> edges;
    bool point_inside = false; // the last point was inside the closed caster
};

// Appends the closed volume for a facing already computed: caps from `lit` (or from the faces
// away, reversed, when `point_inside`), one quad per silhouette edge. Shared by
// build_point_volume and the shadow system's per-frame hard volumes.
void append_shadow_volume(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                          std::span<const uint8_t> lit, bool point_inside,
                          std::span<const SilhouetteEdge> edges, glm::vec3 point,
                          std::vector<glm::vec4>& out);

// Appends the closed shadow volume of one caster seen from `point` (3 vec4 per triangle).
// Returns the number of silhouette edges. `planes_ready`: scratch.planes already hold this
// frame's planes of this caster (they do not depend on the point).
uint32_t build_point_volume(const MeshAdjacency& adjacency, std::span<const glm::vec3> positions,
                            glm::vec3 point, PointVolumeScratch& scratch,
                            std::vector<glm::vec4>& out, bool planes_ready = false);

// Makes a volume soup's side quads consistent with its caps in place: a side triangle with a
// finite edge that runs the same way as a near-cap edge is reversed, then every triangle with
// one finite vertex is oriented against its quad partner. Returns how many it reversed. Needed
// for soups built elsewhere with the other winding; a correct soup comes back unchanged.
size_t orient_volume_sides(std::span<glm::vec4> triangles);

// Net count of volume faces a ray o + t·d crosses for t in (t0, t1), each +1 entering (front
// face), -1 leaving; points at infinity stand in at distance `far` from `point_for_infinity`.
// Brute force, for tests: z-pass is (0, tP), z-fail is -(tP, far·2).
int ray_volume_count(std::span<const glm::vec4> triangles, glm::dvec3 o, glm::dvec3 d, double t0,
                     double t1, glm::dvec3 point_for_infinity, double far = 1e5);

} // namespace penumbra::shadow
