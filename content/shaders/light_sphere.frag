#version 450 core
// Emissive light spheres: the light's colour, whiter where the sphere faces the eye so the orb
// reads as a glowing ball; the halo fades from the sphere's edge to the quad's and is added
// (blend ONE, ONE).
#include "frame.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec2 v_quad;

layout(location = 0) out vec4 o_color;

uniform vec3 u_color; // the light's colour, brightest channel 1
uniform bool u_glow;
uniform float u_glow_size;
uniform float u_glow_strength;

void main() {
    if (u_glow) {
        float t = length(v_quad); // in sphere radii from the centre
        float halo = 1.0 - smoothstep(1.0, u_glow_size, t);
        o_color = vec4(u_color * halo * halo * u_glow_strength, 1.0);
        return;
    }
    vec3 v = normalize(u_camera_pos.xyz - v_world);
    float facing = max(dot(normalize(v_normal), v), 0.0);
    o_color = vec4(mix(u_color, vec3(1.0), 0.7 * facing * facing) * 1.5, 1.0);
}
