#version 450 core
// Influence hulls of the exact method's edges (homogeneous world positions, cut to the
// receivers' box): the vertex hands its edge, the light and the window-to-world matrix to the
// fragments as flat inputs (cheaper per fragment than uniforms on llvmpipe).
#include "../frame.glsl"
#include "exact_eval.glsl"

layout(std430, binding = 1) readonly buffer Edges { ExactEdge edges[]; };
uniform uint u_edge_first; // this light's first edge in `edges`
uniform vec4 u_light;      // centre, radius

layout(location = 0) in vec4 a_position;
layout(location = 1) in uint a_edge;
layout(location = 2) in uint a_facing; // the k this piece is for: 0 any, 1 for +1, 2 for -1

flat out ExactEdge v_edge;
flat out uint v_edge_index;
flat out vec4 v_light;
flat out mat4 v_window_to_world;
flat out int v_k;

void main() {
    v_edge = edges[u_edge_first + a_edge];
    v_edge_index = a_edge;
    v_light = u_light;
    v_window_to_world = window_to_world();
    v_k = a_facing == 1u ? 1 : a_facing == 2u ? -1 : 0;
    gl_Position = u_view_proj * a_position;
}
