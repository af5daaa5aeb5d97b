#version 450 core
// The LI pass [§4]: one fragment per wedge per pixel adds round(k * c) to the LI buffer by
// additive blending, k = 255 for one light or 255/n in the paper's mix mode [§7]. c is the
// wedge's hard-shadow quad crossing plus its correction s - h at the scene point, which sums to
// the paper's s_i - s_f over neighbouring wedges without their sliver leaks (li_eval.hpp).
// The scene point P comes from the depth pre-pass; E is the camera.
#include "../frame.glsl"
#include "wedge_eval.glsl"

layout(std430, binding = 1) readonly buffer Wedges { GpuWedge wedges[]; };
layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth

uniform float u_scale;      // 255 or 255/n
uniform bool u_falloff;
uniform bool u_round;       // the paper's integer LI buffer (round before adding)

flat in uint v_wedge;
layout(location = 0) out float o_li;

void main() {
    float depth = texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (depth <= 0.0) discard; // nothing drawn here (reversed-Z clear): no receiver
    vec3 p = world_from_depth(gl_FragCoord.xy, depth);
    float c = u_scale * pixel_contribution(wedges[v_wedge], u_camera_pos.xyz, p, u_falloff);
    o_li = u_round ? round(c) : c;
}
