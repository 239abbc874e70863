#version 330 core
// Round points of a fixed pixel size (vertices, circumcentres, the candidate).
layout(location = 0) in vec3 a_centre;
layout(location = 1) in vec2 a_corner; // -1..1
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_size;
uniform mat4 u_view_projection;
uniform vec2 u_viewport;
out vec4 v_color;
out vec2 v_corner;
void main() {
    vec4 c = u_view_projection * vec4(a_centre, 1.0);
    c.xy += a_corner * a_size / u_viewport * c.w;
    gl_Position = c;
    v_color = a_color;
    v_corner = a_corner;
}
