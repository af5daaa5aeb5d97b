#version 450 core
// The LI pass [§4]: one fragment per wedge per pixel adds round(k * c) to the LI buffer by
// additive blending, k = 255 for one light or 255/n in the paper's mix mode [§7]. c is the
// wedge's hard-shadow quad crossing plus its correction s - h at the scene point, which sums to
// the paper's s_i - s_f over neighbouring wedges without their sliver leaks (li_eval.hpp).
// The scene point P comes from the depth pre-pass; E is the camera. In LiMode::Both the same
// fragment also adds into a second target, the 255/n mix layer, so a frame that needs the
// per-light layers and the mix rasterizes each wedge once.
#include "../frame.glsl"
#include "wedge_eval.glsl"

// Hull faces behind the scene never run the shader (the pass writes no depth).
layout(early_fragment_tests) in;

layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth

uniform float u_scale;      // 255 or 255/n
uniform float u_mix_scale;  // 255/n into the second target (LiMode::Both; else unattached)
uniform bool u_falloff;
uniform bool u_round;       // the paper's integer LI buffer (round before adding)
uniform bool u_correction_only; // the quads' pass counts the hard part (split_hard)

flat in GpuWedge v_wedge;
layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

void main() {
    float depth = texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (depth <= 0.0) discard; // nothing drawn here (reversed-Z clear): no receiver
    vec3 p = world_from_depth(gl_FragCoord.xy, depth);
    float c;
    if (u_correction_only) {
        if (!wedge_corrects(v_wedge, p)) discard; // outside the wedge: nothing to add
        c = wedge_correction(v_wedge, p, u_falloff);
    } else {
        c = pixel_contribution(v_wedge, u_camera_pos.xyz, p, u_falloff);
    }
    o_li = u_round ? round(u_scale * c) : u_scale * c;
    o_mix = u_round ? round(u_mix_scale * c) : u_mix_scale * c;
}
