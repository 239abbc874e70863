#version 330 core
// Flat-shaded triangles: positions in world space, one colour per vertex.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_projection;
uniform mat4 u_view;
out vec3 v_view_position;
out vec4 v_color;
void main() {
    v_view_position = (u_view * vec4(a_position, 1.0)).xyz;
    v_color = a_color;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
