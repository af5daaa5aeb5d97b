#version 450 core
// The LI pass [§4] in binned form: one workgroup per screen tile walks the wedges whose hull may
// cover the tile (wedge_bins.hpp, built on the CPU) and adds, per pixel, what the hull
// rasterization's fragments add: round(k * c), c = quad crossing + correction at the scene point
// (wedge_li.frag). The tile's scene depth range culls first [§5's depth bounds, per tile]: a
// wedge whose four planes or quad cannot hold any point of the tile's window-space box is
// skipped by the whole tile. The loop over survivors is uniform across the workgroup, so its
// loads are one per wedge rather than one per pixel (on llvmpipe the difference that matters).
#include "wedge_window.glsl"

#define TILE 8
layout(local_size_x = TILE, local_size_y = TILE) in;

layout(std430, binding = 3) readonly buffer Windows { WindowWedge windows[]; };
layout(std430, binding = 4) readonly buffer Bins { uint bins[]; }; // offsets (tiles + 1), ids
layout(binding = 2) uniform sampler2D u_scene_depth;
layout(r32f, binding = 0) uniform image2DArray u_li;

uniform int u_tiles_x;
uniform int u_bins_first; // where this light's offsets start in bins[]
uniform int u_ids_first;  // and its ids
uniform int u_layer;     // the target layer, scaled by u_scale
uniform int u_mix_layer; // < 0: none; else also adds u_mix_scale * c there (LiMode::Both)
uniform float u_scale, u_mix_scale;

shared uint s_zmin, s_zmax;
shared uint s_keep[TILE * TILE / 32]; // survivors of the current chunk of the bin, one bit each

// Minimum of plane . (x, y, z, 1) over the box [lo, hi].
float box_min(vec4 p, vec3 lo, vec3 hi) {
    return dot(min(p.xyz * lo, p.xyz * hi), vec3(1.0)) + p.w;
}
float rect_min(vec3 l, vec2 lo, vec2 hi) { return dot(min(l.xy * lo, l.xy * hi), vec2(1.0)) + l.z; }

// Can the wedge add anything at a point of the box? Its correction needs a point inside its
// four planes; its quad crossing a point on the far side of the quad from E, inside the three
// planes through E and the quad's boundary (window_quad_crossing).
bool may_touch(WindowWedge w, vec3 lo, vec3 hi) {
    if (box_min(w.front, lo, hi) <= 0.0 && box_min(w.back, lo, hi) <= 0.0 &&
        box_min(w.left, lo, hi) <= 0.0 && box_min(w.right, lo, hi) <= 0.0)
        return true;
    bool e_lit = w.cross2.y > 0.0;
    // E lit: a crossing point has quad distance <= 0; else > 0.
    bool quad_side = e_lit ? box_min(w.quad, lo, hi) <= 0.0 : box_min(-w.quad, lo, hi) < 0.0;
    return quad_side && rect_min(w.cross0.xyz, lo.xy, hi.xy) <= 0.0 &&
           rect_min(vec3(w.cross0.w, w.cross1.xy), lo.xy, hi.xy) <= 0.0 &&
           rect_min(vec3(w.cross1.zw, w.cross2.x), lo.xy, hi.xy) <= 0.0;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = textureSize(u_scene_depth, 0);
    bool on_screen = p.x < size.x && p.y < size.y;
    float depth = on_screen ? texelFetch(u_scene_depth, p, 0).r : 0.0;
    bool receiver = depth > 0.0; // reversed-Z clear: nothing drawn here
    vec3 x = vec3(vec2(p) + 0.5, depth);
    uint lid = gl_LocalInvocationIndex;

    if (lid == 0u) {
        s_zmin = floatBitsToUint(1.0);
        s_zmax = 0u;
    }
    barrier();
    // Depths are >= 0: their bit patterns order as the floats do.
    if (receiver) {
        atomicMin(s_zmin, floatBitsToUint(depth));
        atomicMax(s_zmax, floatBitsToUint(depth));
    }
    barrier();
    float li = 0.0, mix_li = 0.0;
    if (s_zmax != 0u) {
        vec2 tile0 = vec2(gl_WorkGroupID.xy * uint(TILE));
        vec3 lo = vec3(tile0 + 0.5, uintBitsToFloat(s_zmin));
        vec3 hi = vec3(tile0 + float(TILE) - 0.5, uintBitsToFloat(s_zmax));
        uint tile = gl_WorkGroupID.y * uint(u_tiles_x) + gl_WorkGroupID.x;
        uint first = bins[uint(u_bins_first) + tile], last = bins[uint(u_bins_first) + tile + 1u];
        for (uint chunk = first; chunk < last; chunk += uint(TILE * TILE)) {
            if (lid < uint(TILE * TILE / 32)) s_keep[lid] = 0u;
            barrier();
            uint i = chunk + lid;
            if (i < last && may_touch(windows[bins[u_ids_first + i]], lo, hi))
                atomicOr(s_keep[lid >> 5], 1u << (lid & 31u));
            barrier();
            for (uint word = 0u; word < uint(TILE * TILE / 32); ++word) {
                uint bits = s_keep[word];
                while (bits != 0u) {
                    int b = findLSB(bits);
                    bits &= bits - 1u;
                    WindowWedge w = windows[bins[u_ids_first + chunk + word * 32u + uint(b)]];
                    float c = window_quad_crossing(w, x) + window_correction(w, x, WEDGE_FALLOFF != 0);
#if WEDGE_ROUND
                    li += round(u_scale * c);
                    mix_li += round(u_mix_scale * c);
#else
                    li += u_scale * c;
                    mix_li += u_mix_scale * c;
#endif
                }
            }
            barrier();
        }
    }
    if (receiver && li != 0.0)
        imageStore(u_li, ivec3(p, u_layer), imageLoad(u_li, ivec3(p, u_layer)) + vec4(li));
    if (receiver && u_mix_layer >= 0 && mix_li != 0.0)
        imageStore(u_li, ivec3(p, u_mix_layer), imageLoad(u_li, ivec3(p, u_mix_layer)) + vec4(mix_li));
}
