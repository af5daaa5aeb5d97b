#version 450 core
// Flat colour for debug wireframes (wedge hulls, silhouettes).
uniform vec4 u_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = u_color; }
