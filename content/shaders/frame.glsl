// Per-frame uniforms shared by every Penumbra shader (std140, binding 0). Mirrors
// modules/render/include/penumbra/render/frame_uniforms.hpp; keep the two in step.
#pragma once

#define PENUMBRA_MAX_LIGHTS 8
#define VIS_NONE 0
#define VIS_MIX 1
#define VIS_PER_LIGHT 2

layout(std140, binding = 0) uniform Frame {
    mat4 u_view_proj;
    mat4 u_inv_view_proj;
    vec4 u_camera_pos;  // xyz eye, w = near plane distance
    vec4 u_viewport;    // width, height, 1/width, 1/height
    vec4 u_ambient;     // rgb ambient radiance
    ivec4 u_counts;     // x = lights, y = visibility mode, z = debug view, w unused
    vec4 u_light_pos_radius[PENUMBRA_MAX_LIGHTS]; // xyz centre, w = sphere radius
    vec4 u_light_color[PENUMBRA_MAX_LIGHTS];      // rgb = colour * intensity, w = range (0 = inf)
};

// World position of the pixel centre at `frag` with reversed-Z depth `depth`.
vec3 world_from_depth(vec2 frag, float depth) {
    vec4 ndc = vec4(frag * u_viewport.zw * 2.0 - 1.0, depth, 1.0);
    vec4 w = u_inv_view_proj * ndc;
    return w.xyz / w.w;
}

// Window (gl_FragCoord.xy, depth, 1) -> homogeneous world: world_from_depth as one matrix, for
// a vertex shader to hand to its fragments (on llvmpipe a fragment's uniform loads cost more
// than its flat inputs).
mat4 window_to_world() {
    return u_inv_view_proj * mat4(vec4(2.0 * u_viewport.z, 0.0, 0.0, 0.0),
                                  vec4(0.0, 2.0 * u_viewport.w, 0.0, 0.0),
                                  vec4(0.0, 0.0, 1.0, 0.0), vec4(-1.0, -1.0, 0.0, 1.0));
}

vec3 world_from_window(mat4 window_to_world, vec2 frag, float depth) {
    vec4 w = window_to_world * vec4(frag, depth, 1.0);
    return w.xyz / w.w;
}
