#version 450 core
// The exact method's list pass: a hull fragment whose scene point the edge can change a light
// sample's count at (exact_project) pushes the edge's index onto the pixel's list, a linked list
// through one atomic counter (Yang et al.'s per-pixel lists). A convex hull gives each pixel one
// fragment per edge: front faces in front of the scene point, or back faces behind it where the
// eye may be inside; edges without a hull, a rectangle at their box's far depth. Hulls cut to
// their two dihedral pieces (BuildSettings::exact_dihedral_pieces) may give two, and each piece
// keeps only the points of its own k.
#include "../frame.glsl"
#include "exact_eval.glsl"

layout(early_fragment_tests) in;

#ifndef EXACT_LIST_EMPTY
#define EXACT_LIST_EMPTY 0
#endif

layout(binding = 2) uniform sampler2D u_scene_depth;
layout(r32ui, binding = 0) uniform coherent uimage2D u_heads; // ~0u: empty
layout(std430, binding = 8) coherent buffer Nodes {
    uint count;    // this light's nodes
    uint capacity;
    uint pad;      // (each light's count is copied out after its list pass)
    ExactNode nodes[];
};
flat in ExactEdge v_edge;
flat in uint v_edge_index; // in the light's edges
flat in vec4 v_light; // centre, radius
flat in mat4 v_window_to_world;
flat in int v_k; // 0: any k

void main() {
#if EXACT_LIST_EMPTY
    return; // ExactStages::HullRaster: what the hulls cost without this shader (a diagnostic)
#endif
    ivec2 px = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(u_scene_depth, px, 0).r;
    if (depth <= 0.0) return;
    vec3 p = exact_point(v_window_to_world, gl_FragCoord.xy, depth);
    LightFrame f;
    ProjectedEdge q;
    if (!light_frame(p, v_light, f) || !exact_project(v_edge, p, f, q)) return;
    if (v_k != 0 && q.k != v_k) return;
    uint node = atomicAdd(count, 1u);
    if (node >= capacity) return; // still counted: the pass grows the store next frame
    nodes[node] = ExactNode(v_edge_index, imageAtomicExchange(u_heads, px, node));
}
