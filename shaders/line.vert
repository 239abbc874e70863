#version 330 core
// Thick lines: every segment is a quad; each vertex knows both ends and moves sideways by
// half the width in pixels, so the width is the same at any zoom.
layout(location = 0) in vec3 a_from;
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec2 a_corner; // x: 0 at from, 1 at to; y: -1 or +1 side
layout(location = 3) in vec4 a_color;
layout(location = 4) in float a_width;
uniform mat4 u_view_projection;
uniform vec2 u_viewport;
out vec4 v_color;
void main() {
    vec4 c0 = u_view_projection * vec4(a_from, 1.0);
    vec4 c1 = u_view_projection * vec4(a_to, 1.0);
    vec2 s0 = c0.xy / c0.w * u_viewport, s1 = c1.xy / c1.w * u_viewport;
    vec2 dir = s1 - s0;
    float len = length(dir);
    dir = len > 0.0 ? dir / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    vec4 c = mix(c0, c1, a_corner.x);
    c.xy += normal * a_corner.y * a_width / u_viewport * c.w;
    gl_Position = c;
    v_color = a_color;
}
