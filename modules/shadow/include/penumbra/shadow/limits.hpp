// Hard limits of the shadow module, each with the reason for its value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace penumbra::shadow::limits {

// Wedges per light per frame. A GpuWedge is 192 bytes and its hull 24 vertices of 32 bytes, so
// 65536 wedges are 12 MiB of planes and 48 MiB of triangles: far beyond what llvmpipe can fill
// in a frame, and a wedge index still fits the 16 bits a debug view may pack it into. A light
// over budget drops the remaining wedges and says so in its stats (no silent garbage).
inline constexpr size_t kMaxWedgesPerLight = 65536;

// Extra wedges around one acute silhouette vertex (Fig. 7). One per ~20 degrees of turning
// needs at most 9 for a hairpin; 16 leaves room for a finer step without letting a bad option
// value explode the wedge count.
inline constexpr uint32_t kMaxCornerWedgesPerVertex = 16;

// Vertices of one wedge's bounding polyhedron and triangles of its hull: 6 vertices (two edge
// endpoints, four far points or crossing points) and 8 triangles in every case of Fig. 6. Cut to
// the receivers' box (clip_hull_to_box: up to 7 planes, each adding a face) a hull has up to 12
// convex faces, fan-triangulated; a hull whose cut form would not fit is left uncut (and
// infinite), a valid, larger bound.
inline constexpr uint32_t kMaxHullVertices = 24;
inline constexpr uint32_t kMaxHullTriangles = 48;

} // namespace penumbra::shadow::limits
