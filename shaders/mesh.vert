#version 330 core
// Flat-shaded triangles, not indexed: vertex 3k+i is corner i of triangle k, so the corner
// (and the barycentric coordinate the edges are drawn from) comes from gl_VertexID.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view_projection;
uniform mat4 u_view;
out vec3 v_view_position;
out vec4 v_color;
out vec3 v_bary;
void main() {
    int corner = gl_VertexID % 3;
    v_bary = vec3(corner == 0, corner == 1, corner == 2);
    v_view_position = (u_view * vec4(a_position, 1.0)).xyz;
    v_color = a_color;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
