#version 450 core
// Distance from the light centre (not depth: the six faces then agree at their seams).
uniform vec3 u_light;
in vec3 v_world;
layout(location = 0) out float o_distance;
void main() { o_distance = length(v_world - u_light); }
