#version 450 core
// The scene depth at half resolution (RendererOptions::half_res_visibility): the nearest of the
// 2x2 full-resolution depths (reversed-Z: the largest), so a thin foreground surface keeps its
// samples and the upsampler finds a matching one for it.
layout(binding = 0) uniform sampler2D u_depth; // full resolution
void main() {
    ivec2 p = 2 * ivec2(gl_FragCoord.xy);
    ivec2 hi = textureSize(u_depth, 0) - 1;
    float d = texelFetch(u_depth, min(p, hi), 0).r;
    d = max(d, texelFetch(u_depth, min(p + ivec2(1, 0), hi), 0).r);
    d = max(d, texelFetch(u_depth, min(p + ivec2(0, 1), hi), 0).r);
    d = max(d, texelFetch(u_depth, min(p + ivec2(1, 1), hi), 0).r);
    gl_FragDepth = d;
}
