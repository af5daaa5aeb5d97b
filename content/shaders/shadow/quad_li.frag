#version 450 core
// The hard part of the LI pass apart (WedgePassOptions::split_hard): a hard shadow-volume quad in
// front of the scene point changes the count by one, -k entering the volume (its front face) and
// +k leaving it; the wedge fragments then add only their corrections.
layout(early_fragment_tests) in;

uniform float u_scale;     // 255 or 255/n
uniform float u_mix_scale; // 255/n into the second target (LiMode::Both; else unattached)

layout(location = 0) out float o_li;
layout(location = 1) out float o_mix;

void main() {
    const float sign = gl_FrontFacing ? -1.0 : 1.0;
    o_li = sign * u_scale;
    o_mix = sign * u_mix_scale;
}
