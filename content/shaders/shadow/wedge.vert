#version 450 core
// Wedge hull triangles: homogeneous world positions (w = 0 at infinity: the infinite far plane
// keeps them), the wedge index passed flat to the fragment shader.
#include "../frame.glsl"

layout(location = 0) in vec4 a_position;
layout(location = 1) in uint a_wedge;

flat out uint v_wedge;

void main() {
    v_wedge = a_wedge;
    gl_Position = u_view_proj * a_position;
}
