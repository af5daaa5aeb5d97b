// The GPU form of a penumbra wedge and of its rasterized bounding polyhedron. Both are plain
// arrays of vec4s meant to be uploaded as-is into std430 shader storage buffers (or, for the
// vertices, a vertex buffer); the static_asserts below pin the layout the GLSL side mirrors.
//
// A wedge [§4.1] is the convex region inside four planes. Every plane is (n, d) with
// dot(n, x) + d = 0, |n| = 1 and n pointing OUT of the wedge, so x is inside the wedge when all
// four signed distances are <= 0:
//   front  outer boundary (towards the lit side), through the edge and f = c - r*n; s = 1 on it
//   back   inner boundary (towards the umbra),    through the edge and b = c + r*n; s = 0 on it
//   left   side plane at the edge's start A, shared with the previous wedge of the loop
//   right  side plane at the edge's end B, shared with the next wedge of the loop
// Two more planes carry the hard shadow volume the wedge softens (see li_eval.hpp):
//   quad   the shadow-volume quad's plane through the light centre and the edge, its normal n
//          pointing out of the shadow volume (towards the lit side)
//   edge   through the edge, square to the quad, normal towards the light: the quad itself is
//          the part of its plane inside the side planes with edge(x) <= 0
// and two cut planes bound the region where the wedge corrects the hard shadow:
//   cut_left, cut_right  at a vertex with extra corner wedges (Fig. 7) the fan covers only the
//          outer side, and the two edge wedges' inner halves would overlap opposite it; on the
//          shadow side of the quad (quad(x) <= 0) the wedge is also bounded by these cuts, the
//          bisector planes of the two edges as seen from the light, which split that overlap.
//          (0, 0, 0, -1) where there is no fan: always satisfied.
// Radius 0 gives back == -front == -quad bit for bit: the wedge is the hard shadow-volume quad.
//
// GLSL mirror (std430, 192 bytes, no padding):
//   struct GpuWedge {
//       vec4 front, back, left, right; // planes, normals out of the wedge
//       vec4 quad, edge;               // the hard shadow-volume quad's plane and its edge plane
//       vec4 cut_left, cut_right;      // inner cuts next to corner fans
//       vec4 left_dir;  // xyz: side direction in the left plane (Eq. 2); w: 1/|dot(left.xyz,
//       edge_dir.xyz)| vec4 right_dir; // xyz: side direction in the right plane;        w:
//       1/|dot(right.xyz, edge_dir.xyz)| vec4 edge_dir;  // xyz: unit direction A->B, the direction
//       of t_l, t_r (Eq. 3); w: kind vec4 recip;     // 1/|dot(front.xyz, left_dir.xyz)|,
//       1/|dot(back.xyz, left_dir.xyz)|,
//                       // 1/|dot(front.xyz, right_dir.xyz)|, 1/|dot(back.xyz, right_dir.xyz)|
//   };
// The reciprocals [§5] turn every ray/plane distance of Eq. 2-3 into one multiply: the distance
// from p along a unit direction u to a plane P, measured as a positive length, is
// -dist(P, p) / |dot(P.n, u)| for p inside. The signs of the side directions do not matter.
#pragma once

#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>

namespace penumbra::shadow {

// What edge_dir.w holds (as a float, for debug views).
enum class WedgeKind : uint32_t {
    Edge = 0,   // one silhouette edge
    Corner = 1, // an extra wedge with a zero-length edge at an acute silhouette vertex (Fig. 7)
};

struct alignas(16) GpuWedge {
    glm::vec4 front;
    glm::vec4 back;
    glm::vec4 left;
    glm::vec4 right;
    glm::vec4 quad;
    glm::vec4 edge;
    glm::vec4 cut_left;
    glm::vec4 cut_right;
    glm::vec4 left_dir;
    glm::vec4 right_dir;
    glm::vec4 edge_dir;
    glm::vec4 recip;
};

static_assert(sizeof(GpuWedge) == 192, "std430 layout: 12 x vec4");
static_assert(offsetof(GpuWedge, front) == 0);
static_assert(offsetof(GpuWedge, back) == 16);
static_assert(offsetof(GpuWedge, left) == 32);
static_assert(offsetof(GpuWedge, right) == 48);
static_assert(offsetof(GpuWedge, quad) == 64);
static_assert(offsetof(GpuWedge, edge) == 80);
static_assert(offsetof(GpuWedge, cut_left) == 96);
static_assert(offsetof(GpuWedge, cut_right) == 112);
static_assert(offsetof(GpuWedge, left_dir) == 128);
static_assert(offsetof(GpuWedge, right_dir) == 144);
static_assert(offsetof(GpuWedge, edge_dir) == 160);
static_assert(offsetof(GpuWedge, recip) == 176);

// The cut plane that never cuts.
inline constexpr glm::vec4 kNoCut{0.0f, 0.0f, 0.0f, -1.0f};

// Which face of the bounding polyhedron a rasterized triangle lies on. The far face is the
// polyhedron's cap at infinity (all its vertices have w = 0); it closes the hull so that a
// camera inside a wedge can rasterize back faces instead.
enum class WedgeFace : uint32_t { Front = 0, Back = 1, Left = 2, Right = 3, Far = 4 };

// One vertex of the indexed triangle list that covers the wedges' bounding polyhedra (at most 6
// per wedge, never shared between wedges). position is homogeneous: w = 1 for finite points,
// w = 0 for points at infinity (the wedge extends to infinity away from the light; the renderer
// uses an infinite far plane). Triangles (WedgeOutput::hull_indices, three per triangle) wind
// counter-clockwise seen from outside the polyhedron, so back-face culling keeps the faces the
// GPU must rasterize; WedgeOutput::hull_faces holds each triangle's WedgeFace (gl_PrimitiveID
// indexes it) for debug views: the LI evaluation itself does not need it.
//   GLSL / vertex attributes: vec4 position; uint wedge; uint facing; (then 8 bytes of padding)
// facing is the exact method's (exact.hpp): which k a piece of an influence hull is for.
constexpr uint32_t kAnyFacing = 0, kFacingPlus = 1, kFacingMinus = 2;
struct alignas(16) GpuWedgeVertex {
    glm::vec4 position;
    uint32_t wedge; // index into the light's GpuWedge array (flat: same for all its vertices)
    uint32_t facing = kAnyFacing;
    uint32_t pad1 = 0;
    uint32_t pad2 = 0;
};

static_assert(sizeof(GpuWedgeVertex) == 32);
static_assert(offsetof(GpuWedgeVertex, position) == 0);
static_assert(offsetof(GpuWedgeVertex, wedge) == 16);
static_assert(offsetof(GpuWedgeVertex, facing) == 20);

} // namespace penumbra::shadow
