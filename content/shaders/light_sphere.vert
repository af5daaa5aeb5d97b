#version 450 core
// A light's sphere (a unit sphere scaled to the light's radius) or, with u_glow set, a quad
// facing the camera around it for the halo. Nothing here is geometry of the scene: no shadow
// pass sees it.
#include "frame.glsl"

layout(location = 0) in vec3 a_position; // unit sphere (unused for the glow quad)

uniform vec4 u_sphere; // xyz centre, w radius drawn
uniform bool u_glow;
uniform float u_glow_size; // halo radius over sphere radius

out vec3 v_world;
out vec3 v_normal;
out vec2 v_quad;

void main() {
    vec3 p;
    if (u_glow) {
        vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 2.0 - 1.0; // triangle strip
        vec3 to_eye = normalize(u_camera_pos.xyz - u_sphere.xyz);
        vec3 right = normalize(cross(abs(to_eye.y) > 0.99 ? vec3(1, 0, 0) : vec3(0, 1, 0), to_eye));
        vec3 up = cross(to_eye, right);
        float r = u_sphere.w * u_glow_size;
        p = u_sphere.xyz + (right * corner.x + up * corner.y) * r;
        v_quad = corner * u_glow_size; // in sphere radii
        v_normal = to_eye;
    } else {
        p = u_sphere.xyz + a_position * u_sphere.w;
        v_normal = a_position;
        v_quad = vec2(0.0);
    }
    v_world = p;
    gl_Position = u_view_proj * vec4(p, 1.0);
}
