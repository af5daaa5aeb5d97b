#version 450 core
// Wedge hull triangles: homogeneous world positions (w = 0 at infinity: the infinite far plane
// keeps them). The vertex fetches its wedge, moves its planes to window space
// (wedge_window.glsl) and hands them to the fragment shader as flat inputs: set up once per
// triangle instead of buffer loads, uniform loads and a world-position reconstruction per
// fragment (on llvmpipe each of those costs more than the wedge itself).
#include "../frame.glsl"
#include "wedge_window.glsl"

layout(std430, binding = 1) readonly buffer Wedges { GpuWedge wedges[]; };

layout(location = 0) in vec4 a_position;
layout(location = 1) in uint a_wedge;

flat out WindowWedge v_wedge;

void main() {
    v_wedge = window_wedge(wedges[a_wedge], u_camera_pos.xyz, window_to_world());
    gl_Position = u_view_proj * a_position;
}
