#version 450 core
// Heckbert/Herf: a pixel the current sample point lights (stencil count 0) adds the solid angle
// that sample's patch of the light sphere subtends from the pixel's surface point, cos α / d²
// (light_samples.hpp: sample_weight). Additive blending into an R32F accumulator.
#include "../frame.glsl"
layout(binding = 2) uniform sampler2D u_depth;
uniform vec3 u_sample_pos;
uniform vec3 u_sample_normal;
layout(location = 0) out float o_weight;
void main() {
    float d = texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (d <= 0.0) discard;
    vec3 p = world_from_depth(gl_FragCoord.xy, d);
    vec3 v = p - u_sample_pos;
    float len2 = dot(v, v);
    float c = dot(u_sample_normal, v);
    // A point light (radius 0) is one sample with a zero normal: weight 1.
    o_weight = dot(u_sample_normal, u_sample_normal) == 0.0 ? 1.0
               : c > 0.0                                   ? c / (len2 * sqrt(len2))
                                                           : 0.0;
}
