// Screen-tile bins of one light's wedge hulls, for the LI pass's binned form (a compute pass
// that walks, per tile, the wedges whose hull may cover it instead of rasterizing the hulls;
// gpu/README.md "Binned"). Each wedge goes into every tile its hull's screen rectangle touches:
// the rectangle of its hull triangles clipped to the side of the near plane where scene points
// lie (clip w >= near_w), so a hull reaching behind the eye still bins only what it covers.
// Pure function over the frame's arrays; bins hold global wedge indices, ascending.
#pragma once

#include "penumbra/shadow/gpu_wedge.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra::shadow {

struct WedgeBins {
    int tile = 16; // pixels per side
    int tiles_x = 0, tiles_y = 0;
    // tiles_x * tiles_y + 1 entries: bin t is ids[offsets[t], offsets[t + 1]), t = y * tiles_x + x.
    std::vector<uint32_t> offsets;
    std::vector<uint32_t> ids;
};

// A wedge's tile rectangle, inclusive; empty when x0 > x1.
struct TileRect {
    int x0 = 1, y0 = 1, x1 = 0, y1 = 0;
    bool empty() const { return x0 > x1 || y0 > y1; }
};

// Kept between frames so a steady frame allocates nothing.
struct WedgeBinScratch {
    std::vector<TileRect> rects; // per wedge of the light
};

struct BinView {
    glm::mat4 view_proj{1.0f};
    int width = 1, height = 1; // pixels
    float near_w = 0.0f;       // clip w of the nearest scene point (the near plane's distance)
    int tile = 16;
};

// The tile rectangle of the triangles `indices` (into `vertices`) of wedges
// [wedge_first, wedge_first + wedge_count), one rectangle per wedge.
void wedge_tile_rects(std::span<const GpuWedgeVertex> vertices, std::span<const uint32_t> indices,
                      uint32_t wedge_first, uint32_t wedge_count, const BinView& view,
                      std::vector<TileRect>& rects);

// Bins of one light's wedges: the rectangles of its far and near hull triangles (both index
// ranges of FrameShadows::indices) into `out` (overwritten).
void bin_wedges(std::span<const GpuWedgeVertex> vertices, std::span<const uint32_t> far_indices,
                std::span<const uint32_t> near_indices, uint32_t wedge_first, uint32_t wedge_count,
                const BinView& view, WedgeBinScratch& scratch, WedgeBins& out);

} // namespace penumbra::shadow
