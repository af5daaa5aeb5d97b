#version 450 core
// World-space geometry (skinning and baking already happened on the CPU): one transform.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;

// The depth pre-pass and the shading pass must produce bit-identical depth (depth func EQUAL).
invariant gl_Position;

void main() {
    v_world = a_position;
    v_normal = a_normal;
    v_uv = a_uv;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
