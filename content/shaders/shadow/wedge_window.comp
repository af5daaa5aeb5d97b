#version 450 core
// The binned LI pass's first step: every wedge's window-space planes (wedge_window.glsl), once
// per wedge and frame, for the tile pass (wedge_binned.comp) to load instead of rebuilding them
// per tile. The same function as the hull vertex shader's, so both forms agree to the bit.
#include "../frame.glsl"
#include "wedge_window.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 1) readonly buffer Wedges { GpuWedge wedges[]; };
layout(std430, binding = 3) writeonly buffer Windows { WindowWedge windows[]; };

uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < u_count) windows[i] = window_wedge(wedges[i], u_camera_pos.xyz, window_to_world());
}
