#version 450 core
// Forward shading: diffuse + specular of every light, each modulated by its light intensity
// (LI) from the shadow pass, then ambient added last. Output is linear; the sRGB framebuffer
// encodes it.
#include "lighting.glsl"

// The renderer compiles the light count and the visibility mode in (one program per pair): a
// loop with a constant trip count is unrolled, and on llvmpipe that alone saves a quarter of
// the pass. Without them, the frame uniforms' values.
#ifndef FORWARD_LIGHTS
#define FORWARD_LIGHTS u_counts.x
#define FORWARD_VIS u_counts.y
#endif

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;

layout(location = 0) out vec4 o_color;

layout(binding = 0) uniform sampler2D u_base_color_tex;
layout(binding = 1) uniform sampler2DArray u_li; // R32F, 255 = lit; layer k = light k, layer 8 = mix

uniform vec4 u_base_color;
uniform vec3 u_emissive;
uniform float u_metallic;
uniform float u_roughness;
uniform bool u_has_base_color_tex;
uniform bool u_two_sided; // glTF doubleSided (back faces are culled otherwise)
uniform vec3 u_rim;       // edge glow, unlit and unshadowed (WorldGeometry::rim)

float li_layer(int layer) {
    float li = texelFetch(u_li, ivec3(gl_FragCoord.xy, layer), 0).r;
    return clamp(li, 0.0, 255.0) / 255.0; // paper §4: clamp to [0,255] after all wedges
}

void main() {
    vec4 base = u_base_color;
    if (u_has_base_color_tex) base *= texture(u_base_color_tex, v_uv);
    Surface s;
    s.albedo = base.rgb;
    s.metallic = u_metallic;
    s.roughness = u_roughness;
    s.position = v_world;
    vec3 n = normalize(v_normal);
    vec3 v = normalize(u_camera_pos.xyz - v_world);
    // Double-sided materials are lit on the side seen; a single-sided surface keeps its normal
    // (its back faces are culled, and a smooth normal turning away at a silhouette stays dark).
    s.normal = u_two_sided && dot(n, v) < 0.0 ? -n : n;

    const int mode = FORWARD_VIS;
    vec3 direct = vec3(0.0);
    for (int i = 0; i < FORWARD_LIGHTS; ++i) {
        float vis = mode == VIS_PER_LIGHT ? li_layer(i) : 1.0;
        direct += vis * shade_light(i, s, v);
    }
    if (mode == VIS_MIX) direct *= li_layer(PENUMBRA_MAX_LIGHTS);

    float edge = 1.0 - max(dot(s.normal, v), 0.0);
    vec3 color = direct + u_ambient.rgb * s.albedo + u_emissive + u_rim * (edge * edge * edge);
    int debug_view = u_counts.z;
    if (debug_view == 1) { // the LI buffer as an image (mix, or light 0 in per-light mode)
        float li = mode == VIS_PER_LIGHT ? li_layer(0) : li_layer(PENUMBRA_MAX_LIGHTS);
        color = vec3(li);
    }
    o_color = vec4(color, base.a);
}
