#version 450 core
// Writes one value (LI from the stencil test: 255 lit, or 255/n added to the mix).
uniform float u_value;
layout(location = 0) out float o_li;
void main() { o_li = u_value; }
