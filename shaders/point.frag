#version 330 core
in vec4 v_color;
in vec2 v_corner;
out vec4 frag_color;
void main() {
    float r = length(v_corner);
    if (r > 1.0) discard;
    // A dark rim so light points read on a light background.
    frag_color = r > 0.7 ? vec4(0.0, 0.0, 0.0, 1.0) : v_color;
}
