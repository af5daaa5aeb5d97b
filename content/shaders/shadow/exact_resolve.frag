#version 450 core
// The exact method's resolve (modules/shadow/include/penumbra/shadow/exact.hpp, the model this
// ports): per pixel the solid-angle weight of the light samples whose depth complexity is 0.
// Every sample starts at the hard count h from the light's centre (the quads' pass); each edge
// that is a silhouette from the scene point and whose projection crosses the light moves the
// samples behind it by ±1. Counters are bit-sliced, 4 bits per sample (mod 16), one 32-bit word
// per 32 samples and bit plane. The edges come from the pixel's list (exact_list.frag) and the
// list of edges no screen rectangle bounds.
#include "../frame.glsl"
#include "exact_eval.glsl"

// Drawn against the stencil of the pixels with a list (exact_mark.frag): early tests skip the
// blocks without one.
layout(early_fragment_tests) in;

#ifndef EXACT_WORDS
#define EXACT_WORDS 2
#endif

layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth
layout(binding = 3) uniform sampler2D u_hard;        // 1 - h: the quads' count, unscaled

layout(std430, binding = 1) readonly buffer Edges { ExactEdge edges[]; };
layout(std430, binding = 6) readonly buffer Unbounded { uint unbounded[]; };
// The unit-disk samples (exact_disk_sample), compiled in by the pass: constants, not loads.
const vec2 pattern[32 * EXACT_WORDS] = vec2[](EXACT_PATTERN);
layout(r32ui, binding = 0) uniform readonly uimage2D u_heads;
layout(std430, binding = 8) readonly buffer Nodes {
    uint count;    // this light's nodes
    uint capacity;
    uint pad;      // (each light's count is copied out after its list pass)
    ExactNode nodes[];
};

uniform vec4 u_light;      // centre, radius
uniform uint u_edge_first; // this light's first edge in `edges`
uniform uint u_unbounded_first, u_unbounded_count;
uniform bool u_closed_form;
uniform float u_scale;     // 255 into the light's layer (0: not written)
uniform float u_mix_scale; // 255/n into the mix (0: not written)

layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

uint c0[EXACT_WORDS], c1[EXACT_WORDS], c2[EXACT_WORDS], c3[EXACT_WORDS];
int crossing = 0;
ProjectedEdge only;

// exact_segment_fraction: the cone's solid angle beyond a plane at angle delta off its axis.
float segment_fraction(float delta, float theta) {
    if (!(delta < theta)) return 0.0;
    if (theta < 0.01) { // the flat disk's segment: as exact_segment_fraction (kExactPlanarTheta)
        float x = clamp(tan(delta) / tan(theta), 0.0, 1.0);
        return clamp((acos(x) - x * sqrt(1.0 - x * x)) / 3.14159265, 0.0, 0.5);
    }
    float s = sin(0.5 * theta);
    float cap = 4.0 * 3.14159265 * s * s; // 2 pi (1 - cos theta)
    float seg = 2.0 * (acos(clamp(sin(delta) / sin(theta), -1.0, 1.0)) -
                       cos(theta) * acos(clamp(tan(delta) / tan(theta), -1.0, 1.0)));
    return clamp(seg / cap, 0.0, 0.5);
}

void count_projected(ProjectedEdge q) {
    ++crossing;
    only = q;
    // The three half-planes of "behind the edge", each o·L(g) with L linear in g; a full chord
    // needs only the third (the disk beyond it lies inside the sector). One loop for both:
    // llvmpipe runs both sides of a divergent branch.
    vec2 d = q.x1 - q.x0;
    vec3 l0 = q.full ? vec3(0, 0, 1) : q.o * vec3(-q.x0.y, q.x0.x, 0.0); // cross2(x0, g) >= 0
    vec3 l1 = q.full ? vec3(0, 0, 1) : q.o * vec3(q.x1.y, -q.x1.x, 0.0); // cross2(g, x1) >= 0
    vec3 l2 = q.o * vec3(-d.y, d.x, -cross2(d, q.x0));                  // cross2(d, g - x0) < 0
    for (int wi = 0; wi < EXACT_WORDS; ++wi) {
        uint m = 0u;
        for (int j = 0; j < 32; ++j) {
            vec2 g = pattern[32 * wi + j];
            bool b = dot(l0.xy, g) + l0.z >= 0.0 && dot(l1.xy, g) + l1.z >= 0.0 &&
                     dot(l2.xy, g) + l2.z < 0.0;
            m |= (b ? 1u : 0u) << j;
        }
        uint t0;
        if (q.delta > 0) { // ripple-carry increment of the masked counters
            t0 = c0[wi] & m; c0[wi] ^= m; m = t0;
            t0 = c1[wi] & m; c1[wi] ^= m; m = t0;
            t0 = c2[wi] & m; c2[wi] ^= m; m = t0;
            c3[wi] ^= m;
        } else { // ripple-borrow decrement
            t0 = ~c0[wi] & m; c0[wi] ^= m; m = t0;
            t0 = ~c1[wi] & m; c1[wi] ^= m; m = t0;
            t0 = ~c2[wi] & m; c2[wi] ^= m; m = t0;
            c3[wi] ^= m;
        }
    }
}

void count_edge(ExactEdge e, vec3 p, LightFrame f) {
    ProjectedEdge q;
    if (exact_project(e, p, f, q)) count_projected(q);
}

bool any_negative() { // bit 3 set: a count of 8..15 reads as -8..-1
    uint neg = 0u;
    for (int wi = 0; wi < EXACT_WORDS; ++wi)
        neg |= c3[wi];
    return neg != 0u;
}

void lift_all() { // every counter + 1
    for (int wi = 0; wi < EXACT_WORDS; ++wi) {
        uint m = ~0u, t0;
        t0 = c0[wi] & m; c0[wi] ^= m; m = t0;
        t0 = c1[wi] & m; c1[wi] ^= m; m = t0;
        t0 = c2[wi] & m; c2[wi] ^= m; m = t0;
        c3[wi] ^= m;
    }
}

// No count is below zero: where one is, h was (a quad grazing the surface at a terminator), and
// every sample is lifted until none is (exact.cpp: exact_visibility).
float visibility(int h, LightFrame f) {
    if (crossing == 0) return h <= 0 ? 1.0 : 0.0;
    if (u_closed_form && crossing == 1 && only.full) {
        float frac = segment_fraction(atan(only.line_distance * f.tan_theta), asin(f.sin_theta));
        int low = min(h, h + only.delta);
        int hh = low < 0 ? h - low : h;
        return (hh == 0 ? 1.0 - frac : 0.0) + (hh + only.delta == 0 ? frac : 0.0);
    }
    for (int lift = 0; lift < 8 && any_negative(); ++lift)
        lift_all();
    float lit = 0.0, total = 0.0;
    float tt = f.tan_theta * f.tan_theta;
    for (int wi = 0; wi < EXACT_WORDS; ++wi) {
        uint zero = ~(c0[wi] | c1[wi] | c2[wi] | c3[wi]);
        for (int j = 0; j < 32; ++j) {
            vec2 g = pattern[32 * wi + j];
            float q = 1.0 + tt * dot(g, g);
            float wk = 1.0 / (q * sqrt(q)); // solid angle per unit gnomonic area
            total += wk;
            if ((zero & (1u << j)) != 0u) lit += wk;
        }
    }
    return lit / total;
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_scene_depth, px, 0).r;
    uint head = imageLoad(u_heads, px).r;
    // exact_base.frag wrote V from h alone. On llvmpipe an `if` or a loop runs its body for
    // every lane, masked; a discard is what lets a block with nothing to count leave.
    if (depth <= 0.0 || (head == ~0u && u_unbounded_count == 0u)) discard;
    int h = int(round(1.0 - texelFetch(u_hard, px, 0).r));
    float v0 = h <= 0 ? 1.0 : 0.0; // what exact_base.frag wrote
    float v = v0;
    LightFrame f;
    vec3 p = exact_point(window_to_world(), gl_FragCoord.xy, depth);
    if (light_frame(p, u_light, f)) { // else V is the hard count's
        for (int i = 0; i < EXACT_WORDS; ++i) {
            c0[i] = (h & 1) != 0 ? ~0u : 0u;
            c1[i] = (h & 2) != 0 ? ~0u : 0u;
            c2[i] = (h & 4) != 0 ? ~0u : 0u;
            c3[i] = (h & 8) != 0 ? ~0u : 0u;
        }
        for (uint n = head; n != kExactEnd && n < capacity;) {
            ExactNode node = nodes[n];
            count_edge(edges[u_edge_first + node.edge], p, f);
            n = node.link;
        }
        for (uint i = 0u; i < u_unbounded_count; ++i)
            count_edge(edges[u_edge_first + unbounded[u_unbounded_first + i]], p, f);
        v = visibility(h, f);
    }
    o_li = u_scale * (v - v0);
    o_mix = u_mix_scale * (v - v0);
}
