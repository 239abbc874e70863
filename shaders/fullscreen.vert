#version 330 core
// One triangle that covers the viewport; no vertex buffer (gl_VertexID 0, 1, 2).
out vec2 v_uv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    v_uv = p;
    gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
