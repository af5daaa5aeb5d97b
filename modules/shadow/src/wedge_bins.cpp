#include "penumbra/shadow/wedge_bins.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra::shadow {

namespace {

// Grows a pixel-space box by the window position of clip-space point c (c.w >= near_w > 0).
struct PixelBox {
    float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    void add(glm::vec4 c, const BinView& v) {
        const float x = (c.x / c.w * 0.5f + 0.5f) * float(v.width);
        const float y = (c.y / c.w * 0.5f + 0.5f) * float(v.height);
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
};

// The triangle's part with clip w >= near_w (Sutherland-Hodgman against one plane), into box.
void add_clipped_triangle(const glm::vec4 (&c)[3], const BinView& v, PixelBox& box) {
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 a = c[i], b = c[(i + 1) % 3];
        const bool ina = a.w >= v.near_w, inb = b.w >= v.near_w;
        if (ina) box.add(a, v);
        if (ina != inb) box.add(a + (b - a) * ((v.near_w - a.w) / (b.w - a.w)), v);
    }
}

} // namespace

void wedge_tile_rects(std::span<const GpuWedgeVertex> vertices, std::span<const uint32_t> indices,
                      uint32_t wedge_first, uint32_t wedge_count, const BinView& view,
                      std::vector<TileRect>& rects) {
    rects.resize(wedge_count);
    const int tx = (view.width + view.tile - 1) / view.tile;
    const int ty = (view.height + view.tile - 1) / view.tile;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const GpuWedgeVertex& v0 = vertices[indices[t]];
        const uint32_t w = v0.wedge - wedge_first;
        if (w >= wedge_count) continue; // not this light's (never, for the frame's own ranges)
        const glm::vec4 c[3] = {view.view_proj * v0.position,
                                view.view_proj * vertices[indices[t + 1]].position,
                                view.view_proj * vertices[indices[t + 2]].position};
        PixelBox box;
        add_clipped_triangle(c, view, box);
        if (!(box.x0 <= box.x1 && box.y0 <= box.y1)) continue; // wholly in front of the near plane
        // A pixel is in the box when its centre is; a margin of one pixel covers rounding.
        const float lo_x = std::max(box.x0 - 1.0f, 0.0f),
                    hi_x = std::min(box.x1 + 1.0f, float(view.width));
        const float lo_y = std::max(box.y0 - 1.0f, 0.0f),
                    hi_y = std::min(box.y1 + 1.0f, float(view.height));
        if (lo_x > hi_x || lo_y > hi_y) continue; // off screen
        TileRect r{int(lo_x) / view.tile, int(lo_y) / view.tile,
                   std::min(int(hi_x) / view.tile, tx - 1),
                   std::min(int(hi_y) / view.tile, ty - 1)};
        TileRect& o = rects[w];
        if (o.empty()) {
            o = r;
        } else {
            o.x0 = std::min(o.x0, r.x0), o.y0 = std::min(o.y0, r.y0);
            o.x1 = std::max(o.x1, r.x1), o.y1 = std::max(o.y1, r.y1);
        }
    }
}

void bin_wedges(std::span<const GpuWedgeVertex> vertices, std::span<const uint32_t> far_indices,
                std::span<const uint32_t> near_indices, uint32_t wedge_first, uint32_t wedge_count,
                const BinView& view, WedgeBinScratch& scratch, WedgeBins& out) {
    out.tile = view.tile;
    out.tiles_x = (view.width + view.tile - 1) / view.tile;
    out.tiles_y = (view.height + view.tile - 1) / view.tile;
    std::vector<TileRect>& rects = scratch.rects;
    rects.assign(wedge_count, TileRect{});
    wedge_tile_rects(vertices, far_indices, wedge_first, wedge_count, view, rects);
    wedge_tile_rects(vertices, near_indices, wedge_first, wedge_count, view, rects);
    // Counting sort by tile: wedges in ascending order within each bin.
    const size_t tiles = size_t(out.tiles_x) * size_t(out.tiles_y);
    out.offsets.assign(tiles + 1, 0);
    for (const TileRect& r : rects)
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                ++out.offsets[size_t(y) * size_t(out.tiles_x) + size_t(x) + 1];
    for (size_t t = 0; t < tiles; ++t)
        out.offsets[t + 1] += out.offsets[t];
    out.ids.resize(out.offsets[tiles]);
    // The running write position of each bin, in offsets[t] shifted by one (restored below).
    for (uint32_t w = 0; w < wedge_count; ++w) {
        const TileRect& r = rects[w];
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                out.ids[out.offsets[size_t(y) * size_t(out.tiles_x) + size_t(x)]++] =
                    wedge_first + w;
    }
    for (size_t t = tiles; t > 0; --t)
        out.offsets[t] = out.offsets[t - 1];
    out.offsets[0] = 0;
}

} // namespace penumbra::shadow
