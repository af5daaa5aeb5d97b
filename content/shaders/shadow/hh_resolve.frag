#version 450 core
// Heckbert/Herf resolve: LI = u_scale × (lit weight) / (total weight of every sample seen from
// this point): the fraction of the light sphere's solid angle visible. u_scale is 255 for a
// light's own layer, 255/n added into the mix [§7].
#include "../frame.glsl"
layout(binding = 2) uniform sampler2D u_depth;
layout(binding = 3) uniform sampler2DArray u_accum; // layer = light
layout(std430, binding = 4) readonly buffer Samples { vec4 samples[]; }; // pos, normal pairs
uniform int u_layer;
uniform int u_first; // this light's samples: [u_first, u_first + u_count)
uniform int u_count;
uniform float u_scale;
layout(location = 0) out float o_li;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float d = texelFetch(u_depth, px, 0).r;
    if (d <= 0.0) {
        o_li = u_scale;
        return;
    }
    vec3 p = world_from_depth(gl_FragCoord.xy, d);
    float total = 0.0;
    for (int j = 0; j < u_count; ++j) {
        int i = u_first + j;
        vec3 v = p - samples[2 * i].xyz;
        float len2 = dot(v, v);
        vec3 n = samples[2 * i + 1].xyz;
        float c = dot(n, v);
        total += dot(n, n) == 0.0 ? 1.0 : c > 0.0 ? c / (len2 * sqrt(len2)) : 0.0;
    }
    float lit = texelFetch(u_accum, ivec3(px, u_layer), 0).r;
    o_li = total > 0.0 ? u_scale * clamp(lit / total, 0.0, 1.0) : u_scale;
}
