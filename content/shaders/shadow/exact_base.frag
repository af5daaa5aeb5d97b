#version 450 core
// The exact method's resolve, first draw: V from the hard count alone (1 where h <= 0, or where
// nothing is drawn), for every pixel. The second draw (exact_resolve.frag) adds V minus this at
// the pixels whose list is not empty and discards the rest: on llvmpipe a discard is the only
// way a fragment skips code, so the pixels with nothing to count cost this draw only.
layout(binding = 2) uniform sampler2D u_scene_depth; // a copy of the pre-pass depth
layout(binding = 3) uniform sampler2D u_hard;        // 1 - h: the quads' count, unscaled

uniform float u_scale;     // 255 into the light's layer (0: not written)
uniform float u_mix_scale; // 255/n into the mix (0: not written)

layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    bool lit = texelFetch(u_scene_depth, px, 0).r <= 0.0 || // no receiver (reversed-Z clear)
               int(round(1.0 - texelFetch(u_hard, px, 0).r)) <= 0;
    float v = lit ? 1.0 : 0.0;
    o_li = u_scale * v;
    o_mix = u_mix_scale * v;
}
