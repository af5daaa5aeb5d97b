#version 450 core
// The exact method's resolve (modules/shadow/include/penumbra/shadow/exact.hpp, the model this
// ports): per pixel the solid-angle weight of the light samples whose depth complexity is 0.
// Every sample starts at the hard count h from the light's centre (the quads' pass); each
// potential silhouette edge in the pixel's screen tile that is a silhouette from the scene point
// and whose projection crosses the light moves the samples behind it by ±1. Counters are
// bit-sliced, 4 bits per sample (mod 16), one 32-bit word per 32 samples and bit plane.
#include "../frame.glsl"

layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth
layout(binding = 3) uniform sampler2D u_hard;        // 1 - h: the quads' count, unscaled

struct ExactEdge {
    vec4 a, b, plane_fwd, plane_back;
};
layout(std430, binding = 1) readonly buffer Edges { ExactEdge edges[]; };
layout(std430, binding = 5) readonly buffer TileFirst { uint tile_first[]; };
layout(std430, binding = 6) readonly buffer TileItems { uint tile_items[]; };
layout(std430, binding = 7) readonly buffer Pattern { vec2 pattern[]; }; // unit-disk samples

uniform vec4 u_light;      // centre, radius
uniform uint u_edge_first; // this light's first edge in `edges`
uniform int u_tile;        // tile size in pixels
uniform int u_tiles_x;
uniform int u_words;       // samples / 32
uniform bool u_closed_form;
uniform float u_scale;     // 255 into the light's layer (0: not written)
uniform float u_mix_scale; // 255/n into the mix (0: not written)

layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

const int MAX_WORDS = 8;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// exact_segment_fraction: the cone's solid angle beyond a plane at angle delta off its axis.
float segment_fraction(float delta, float theta) {
    if (delta >= theta) return 0.0;
    float cap = 2.0 * 3.14159265 * (1.0 - cos(theta));
    float seg = 2.0 * (acos(clamp(sin(delta) / sin(theta), -1.0, 1.0)) -
                       cos(theta) * acos(clamp(tan(delta) / tan(theta), -1.0, 1.0)));
    return clamp(seg / cap, 0.0, 0.5);
}

float exact_visibility(vec3 p, int h, uint first, uint last) {
    vec3 rel = u_light.xyz - p;
    float dist = length(rel);
    float radius = u_light.w;
    if (!(dist > radius * 1.000001) || radius <= 0.0) return h <= 0 ? 1.0 : 0.0;
    vec3 w = rel / dist;
    vec3 ref = abs(w.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1);
    vec3 t1 = normalize(ref - dot(ref, w) * w);
    vec3 t2 = cross(w, t1);
    float s = radius / dist;
    float tan_theta = s / sqrt(1.0 - s * s);
    float zmin = 1e-5 * dist;

    uint c0[MAX_WORDS], c1[MAX_WORDS], c2[MAX_WORDS], c3[MAX_WORDS];
    for (int i = 0; i < u_words; ++i) {
        c0[i] = (h & 1) != 0 ? ~0u : 0u;
        c1[i] = (h & 2) != 0 ? ~0u : 0u;
        c2[i] = (h & 4) != 0 ? ~0u : 0u;
        c3[i] = (h & 8) != 0 ? ~0u : 0u;
    }
    int crossing = 0;
    bool only_full = false;
    float only_distance = 0.0;
    int only_delta = 0;
    for (uint it = first; it < last; ++it) {
        ExactEdge e = edges[u_edge_first + tile_items[it]];
        int k = int(dot(e.plane_fwd.xyz, p) + e.plane_fwd.w < 0.0) -
                int(dot(e.plane_back.xyz, p) + e.plane_back.w < 0.0);
        if (k == 0) continue; // not a silhouette from p
        vec3 r0 = e.a.xyz - p, r1 = e.b.xyz - p;
        float z0 = dot(r0, w), z1 = dot(r1, w);
        // Only what lies between p and the light: depths in (zmin, dist).
        if (z0 < zmin && z1 < zmin) continue;
        if (z0 < zmin || z1 < zmin) {
            vec3 x = r0 + ((zmin - z0) / (z1 - z0)) * (r1 - r0);
            if (z0 < zmin) { r0 = x; z0 = zmin; } else { r1 = x; z1 = zmin; }
        }
        if (z0 > dist && z1 > dist) continue;
        if (z0 > dist || z1 > dist) {
            vec3 x = r0 + ((dist - z0) / (z1 - z0)) * (r1 - r0);
            if (z0 > dist) { r0 = x; z0 = dist; } else { r1 = x; z1 = dist; }
        }
        vec2 x0 = vec2(dot(r0, t1), dot(r0, t2)) / (z0 * tan_theta);
        vec2 x1 = vec2(dot(r1, t1), dot(r1, t2)) / (z1 * tan_theta);
        vec2 d = x1 - x0;
        float len2 = dot(d, d);
        float t = len2 > 0.0 ? clamp(-dot(x0, d) / len2, 0.0, 1.0) : 0.0;
        vec2 nearest = x0 + t * d;
        if (dot(nearest, nearest) >= 1.0) continue; // misses the light
        float c = cross2(x0, x1);
        if (c == 0.0) continue;
        float o = c > 0.0 ? 1.0 : -1.0;
        int delta = -k * int(o);
        bool full = dot(x0, x0) > 1.0 && dot(x1, x1) > 1.0;
        ++crossing;
        only_full = full;
        only_distance = abs(c) / sqrt(len2);
        only_delta = delta;
        // The three half-planes of "behind the edge", as o·L(g) with L linear in g.
        vec3 l0 = o * vec3(-x0.y, x0.x, 0.0);  // cross2(x0, g) >= 0: past ray x0
        vec3 l1 = o * vec3(x1.y, -x1.x, 0.0);  // cross2(g, x1) >= 0: before ray x1
        vec3 l2 = o * vec3(-d.y, d.x, -cross2(d, x0)); // cross2(d, g - x0) < 0: beyond
        for (int wi = 0; wi < u_words; ++wi) {
            uint m = 0u;
            int base = 32 * wi;
            if (full) {
                for (int j = 0; j < 32; ++j) {
                    vec2 g = pattern[base + j];
                    m |= (dot(l2.xy, g) + l2.z < 0.0 ? 1u : 0u) << j;
                }
            } else {
                for (int j = 0; j < 32; ++j) {
                    vec2 g = pattern[base + j];
                    bool b = dot(l0.xy, g) >= 0.0 && dot(l1.xy, g) >= 0.0 &&
                             dot(l2.xy, g) + l2.z < 0.0;
                    m |= (b ? 1u : 0u) << j;
                }
            }
            if (m == 0u) continue;
            if (delta > 0) { // ripple-carry increment of the masked counters
                uint carry = m, t0;
                t0 = c0[wi] & carry; c0[wi] ^= carry; carry = t0;
                t0 = c1[wi] & carry; c1[wi] ^= carry; carry = t0;
                t0 = c2[wi] & carry; c2[wi] ^= carry; carry = t0;
                c3[wi] ^= carry;
            } else { // ripple-borrow decrement
                uint borrow = m, t0;
                t0 = ~c0[wi] & borrow; c0[wi] ^= borrow; borrow = t0;
                t0 = ~c1[wi] & borrow; c1[wi] ^= borrow; borrow = t0;
                t0 = ~c2[wi] & borrow; c2[wi] ^= borrow; borrow = t0;
                c3[wi] ^= borrow;
            }
        }
    }
    if (crossing == 0) return h == 0 ? 1.0 : 0.0;
    if (u_closed_form && crossing == 1 && only_full) {
        float frac = segment_fraction(atan(only_distance * tan_theta), asin(s));
        return (h == 0 ? 1.0 - frac : 0.0) + (h + only_delta == 0 ? frac : 0.0);
    }
    float lit = 0.0, total = 0.0;
    float tt = tan_theta * tan_theta;
    for (int wi = 0; wi < u_words; ++wi) {
        uint zero = ~(c0[wi] | c1[wi] | c2[wi] | c3[wi]);
        for (int j = 0; j < 32; ++j) {
            vec2 g = pattern[32 * wi + j];
            float q = 1.0 + tt * dot(g, g);
            float wk = 1.0 / (q * sqrt(q));
            total += wk;
            if ((zero & (1u << j)) != 0u) lit += wk;
        }
    }
    return lit / total;
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_scene_depth, px, 0).r;
    float v = 1.0;
    if (depth > 0.0) { // else nothing drawn here: no receiver, fully lit
        vec3 p = world_from_depth(gl_FragCoord.xy, depth);
        int h = int(round(1.0 - texelFetch(u_hard, px, 0).r));
        int tile = (px.y / u_tile) * u_tiles_x + px.x / u_tile;
        v = exact_visibility(p, h, tile_first[tile], tile_first[tile + 1]);
    }
    o_li = u_scale * v;
    o_mix = u_mix_scale * v;
}
