#version 450 core
// Homogeneous world positions (w = 0 at infinity) for debug lines.
#include "../frame.glsl"
layout(location = 0) in vec4 a_position;
void main() { gl_Position = u_view_proj * a_position; }
