#version 450 core
// PCSS for a spherical point light with a cube distance map (pcss_pass.hpp): blocker search,
// penumbra estimate from the light radius, percentage-closer filtering. Out: u_scale × lit share.
#include "../frame.glsl"
layout(binding = 2) uniform sampler2D u_depth;
layout(binding = 3) uniform sampler2DArray u_cube; // 6 layers of distance to the light
uniform mat4 u_face_vp[6];
uniform vec3 u_light;
uniform float u_radius;
uniform int u_blocker_samples;
uniform int u_pcf_samples;
uniform float u_search_scale;
uniform float u_filter_scale;
uniform float u_bias;
uniform bool u_rotate;
uniform float u_scale;
layout(location = 0) out float o_li;

float stored_distance(vec3 dir) {
    vec3 a = abs(dir);
    int face = a.x >= a.y && a.x >= a.z ? (dir.x > 0.0 ? 0 : 1)
             : a.y >= a.z              ? (dir.y > 0.0 ? 2 : 3)
                                       : (dir.z > 0.0 ? 4 : 5);
    vec4 c = u_face_vp[face] * vec4(u_light + dir, 1.0);
    vec2 uv = c.xy / c.w * 0.5 + 0.5;
    return texture(u_cube, vec3(uv, float(face))).r;
}

// Tap i of n on a unit disk (Vogel: golden-angle spiral, equal area per tap), rotated by `rot`.
vec2 vogel(int i, int n, float rot) {
    float r = sqrt((float(i) + 0.5) / float(n));
    float phi = float(i) * 2.39996323 + rot;
    return r * vec2(cos(phi), sin(phi));
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_depth, px, 0).r;
    if (depth <= 0.0) {
        o_li = u_scale;
        return;
    }
    vec3 p = world_from_depth(gl_FragCoord.xy, depth);
    vec3 v = p - u_light;
    float d = length(v);
    vec3 w = v / d;
    vec3 helper = abs(w.x) < 0.7 ? vec3(1, 0, 0) : vec3(0, 1, 0);
    vec3 t1 = normalize(cross(helper, w)), t2 = cross(w, t1);
    // Interleaved gradient noise (Jimenez 2014): a per-pixel rotation of both tap patterns.
    float rot = u_rotate ? 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy,
                                                                     vec2(0.06711056, 0.00583715))))
                         : 0.0;
    float receiver = d * (1.0 - u_bias);
    if (u_radius <= 0.0) {
        o_li = u_scale * float(stored_distance(v) >= receiver);
        return;
    }
    // Blocker search over the cone tan θ = search_scale · r / d.
    float search = u_search_scale * u_radius / d;
    float sum = 0.0;
    int found = 0;
    for (int i = 0; i < u_blocker_samples; ++i) {
        vec2 o = vogel(i, u_blocker_samples, rot) * search;
        float s = stored_distance(w + o.x * t1 + o.y * t2);
        if (s < receiver) sum += s, ++found;
    }
    if (found == 0) {
        o_li = u_scale;
        return;
    }
    float blocker = sum / float(found);
    // Penumbra half-width at the receiver, as an angle from the light centre.
    float half_width = u_filter_scale * u_radius * max(d - blocker, 0.0) / blocker;
    float filt = half_width / d;
    int lit = 0;
    for (int i = 0; i < u_pcf_samples; ++i) {
        vec2 o = vogel(i, u_pcf_samples, rot) * filt;
        lit += int(stored_distance(w + o.x * t1 + o.y * t2) >= receiver);
    }
    o_li = u_scale * float(lit) / float(u_pcf_samples);
}
