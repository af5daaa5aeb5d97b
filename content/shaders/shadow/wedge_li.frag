#version 450 core
// The LI pass [§4]: one fragment per wedge per pixel adds round(k * c) to the LI buffer by
// additive blending, k = 255 for one light or 255/n in the paper's mix mode [§7]. c is the
// wedge's hard-shadow quad crossing plus its correction s - h at the scene point, which sums to
// the paper's s_i - s_f over neighbouring wedges without their sliver leaks (li_eval.hpp).
// The scene point comes from the depth pre-pass, in window space (wedge_window.glsl); E is the
// camera. In LiMode::Both the same fragment also adds into a second target, the 255/n mix
// layer, so a frame that needs the per-light layers and the mix rasterizes each wedge once.
// The switches are compiled in (WEDGE_FALLOFF, WEDGE_ROUND, WEDGE_CORRECTION_ONLY,
// WEDGE_RASTER_ONLY and SCENE_DEPTH_FETCH, scene_depth.glsl): on llvmpipe every uniform a
// fragment reads costs about as much as a plane test.
#if SCENE_DEPTH_FETCH
#extension GL_ARM_shader_framebuffer_fetch_depth_stencil : require
#else
// Hull faces behind the scene never run the shader (the pass writes no depth).
layout(early_fragment_tests) in;
#endif
#ifndef WEDGE_RASTER_ONLY
#define WEDGE_RASTER_ONLY 0
#endif
#include "scene_depth.glsl"
#include "wedge_window.glsl"

// Read once, at the end, by the fragments that get that far (a flat input costs every block).
uniform float u_scale;     // 255 or 255/n
uniform float u_mix_scale; // 255/n into the second target (LiMode::Both; else unattached)

flat in WindowWedge v_wedge;
layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

void main() {
#if WEDGE_RASTER_ONLY
    // WedgePassOptions::raster_only, a diagnostic: the hulls drawn, nothing evaluated.
    o_li = 0.0;
    o_mix = 0.0;
    return;
#endif
    float depth = scene_depth();
    if (depth <= 0.0) discard; // nothing drawn here (reversed-Z clear): no receiver
    vec3 x = vec3(gl_FragCoord.xy, depth);
    WindowPoint d = window_point(v_wedge, x);
#if WEDGE_CORRECTION_ONLY
    // The quads' pass counts the hard part (WedgePassOptions::split_hard).
    if (!window_corrects(d)) discard; // outside the wedge: nothing to add
    float c = window_correction(v_wedge, d, WEDGE_FALLOFF != 0);
#else
    float c = window_quad_crossing(v_wedge, d, x) +
              window_correction(v_wedge, d, WEDGE_FALLOFF != 0);
#endif
#if WEDGE_ROUND
    o_li = round(u_scale * c); // the paper's integer LI buffer
    o_mix = round(u_mix_scale * c);
#else
    o_li = u_scale * c;
    o_mix = u_mix_scale * c;
#endif
}
