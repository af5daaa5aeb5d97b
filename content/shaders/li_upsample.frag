#version 450 core
// LI layers from half resolution to full (RendererOptions::half_res_visibility), all in one
// draw (UPSAMPLE_COUNT targets, the layers UPSAMPLE_LAYERS): where the four half-resolution
// samples around the pixel lie on its surface (view depths within 1 % plus the surface's
// slope) the hardware's bilinear filter between them, else the one nearest in depth
// (nearest-depth upsampling: no LI bleeds across a silhouette). One filtered fetch per layer:
// a bilinear fetch at that sample's centre is the sample itself. Clamped to [0, 255], as the
// shading pass reads it.
#include "frame.glsl"
layout(binding = 0) uniform sampler2D u_depth;        // full resolution
layout(binding = 1) uniform sampler2D u_half_depth;   // half resolution, nearest filter
layout(binding = 2) uniform sampler2DArray u_half_li; // half resolution, linear filter
layout(location = 0) out float o_li[UPSAMPLE_COUNT];

const int kLayers[UPSAMPLE_COUNT] = int[UPSAMPLE_COUNT](UPSAMPLE_LAYERS);

// Reversed-Z with an infinite far plane: view distance is near / depth.
float view_depth(float d) { return u_camera_pos.w / max(d, 1e-30); }

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    float d = texelFetch(u_depth, px, 0).r;
    float z = view_depth(d);
    // A surface's own depth changes across the 1.5 pixels to a half-resolution sample: the
    // tolerance follows its slope (bounded, so a silhouette does not widen it without limit).
    float slope = abs(dFdx(z)) + abs(dFdy(z));
    float tolerance = 0.01 * z + min(2.0 * slope, 0.05 * z);
    vec2 half_size = vec2(textureSize(u_half_depth, 0));
    vec2 uv = (vec2(px) + 0.5) * 0.5 / half_size;
    // The bilinear footprint's four samples, in textureGather's order: (0,1) (1,1) (1,0) (0,0).
    vec4 hd = textureGather(u_half_depth, uv, 0);
    vec2 corner = floor(uv * half_size - 0.5) + 0.5; // the (0,0) sample's centre, texels
    const vec2 offsets[4] = vec2[4](vec2(0, 1), vec2(1, 1), vec2(1, 0), vec2(0, 0));
    bool same = true;
    float best = 1e30;
    vec2 nearest = corner;
    for (int k = 0; k < 4; ++k) {
        float dz = hd[k] > 0.0 ? abs(view_depth(hd[k]) - z) : 1e30;
        same = same && dz <= tolerance;
        if (dz < best) {
            best = dz;
            nearest = corner + offsets[k];
        }
    }
    vec2 at = same ? uv : nearest / half_size;
    for (int i = 0; i < UPSAMPLE_COUNT; ++i)
        o_li[i] = d <= 0.0 ? 255.0
                           : clamp(texture(u_half_li, vec3(at, float(kLayers[i]))).r, 0.0, 255.0);
}
