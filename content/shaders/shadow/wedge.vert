#version 450 core
// Wedge hull triangles: homogeneous world positions (w = 0 at infinity: the infinite far plane
// keeps them). The vertex fetches its wedge and hands it to the fragment shader as flat inputs:
// constant per triangle, set up once per triangle instead of 12 buffer loads per fragment (on
// llvmpipe a third of the LI pass).
#include "../frame.glsl"
#include "wedge_eval.glsl"

layout(std430, binding = 1) readonly buffer Wedges { GpuWedge wedges[]; };

layout(location = 0) in vec4 a_position;
layout(location = 1) in uint a_wedge;

flat out GpuWedge v_wedge;

void main() {
    v_wedge = wedges[a_wedge];
    gl_Position = u_view_proj * a_position;
}
