#version 450 core
// One face of a point light's cube shadow map: world positions, linear distance out.
layout(location = 0) in vec3 a_position;
uniform mat4 u_face_view_proj;
out vec3 v_world;
void main() {
    v_world = a_position;
    gl_Position = u_face_view_proj * vec4(a_position, 1.0);
}
